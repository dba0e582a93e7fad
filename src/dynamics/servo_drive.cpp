// The servo drive: a stiff stroke and velocity tracking force on top of the static holding
// force, following the stroke reference through a first-order filter of the cylinder's
// `servo.bandwidth_hz`:
//   F = F_hold + k (z_f - s) + c (dz_f/dt - ds/dt) + F_cushion(s, ds/dt),
//   dz_f/dt = w (s_ref - z_f),  w = 2 pi bandwidth_hz.
// One state per cylinder: z_f, the filtered stroke reference [m] (of order one in metres).
#include <cmath>

#include "dynamics/cylinder_drive.h"
#include "dynamics/hydraulic_cylinder.h"

namespace tiplab {
namespace {

class ServoDrive final : public CylinderDrive {
 public:
  explicit ServoDrive(const DriveSetup& s)
      : model_(s.model), scenario_(s.scenario), hold_(s.hold) {}

  Action action() const override { return Action::kForce; }
  int statesPerCylinder() const override { return 1; }
  void initialStates(int i, double* z) const override { z[0] = scenario_.initial_stroke[i]; }

  double force(int i, const CylinderMotion& m, const double* z) const override {
    const CylinderParams& c = model_.cylinders[i];
    const double zf = z[0];
    const double zf_dot = bandwidth(i) * (CommandedStroke(scenario_, i, m.t).stroke - zf);
    return hold_[i] + c.servo_stiffness * (zf - m.stroke) + c.servo_damping * (zf_dot - m.rate) +
           CushionForce(c, m.stroke, m.rate);
  }

  void stateRates(int i, const CylinderMotion& m, const double* z, double* z_dot) const override {
    z_dot[0] = bandwidth(i) * (CommandedStroke(scenario_, i, m.t).stroke - z[0]);
  }

  void readStates(int, const double* z, CylinderReading* r) const override {
    r->stroke_filtered = z[0];
  }

 private:
  double bandwidth(int i) const { return 2.0 * M_PI * model_.cylinders[i].servo_bandwidth_hz; }

  const ExcavatorModel& model_;
  const Scenario& scenario_;
  std::array<double, kNumCylinders> hold_;
};

}  // namespace

std::unique_ptr<CylinderDrive> MakeServoDrive(const DriveSetup& setup) {
  return std::make_unique<ServoDrive>(setup);
}

}  // namespace tiplab

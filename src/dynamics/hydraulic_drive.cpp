// The hydraulic drive: valve-controlled double-acting cylinders (dynamics/hydraulic_cylinder.h
// holds the physics, tested on its own). Three states per cylinder: the spool opening [-] and
// the cap- and rod-side pressures divided by the supply pressure, so that every state is of
// order one for the integrator's error control. It starts from the chamber pressures that hold
// the initial posture, the lower chamber at a tenth of the supply pressure, spool centred.
#include "dynamics/cylinder_drive.h"
#include "dynamics/hydraulic_cylinder.h"

namespace tiplab {
namespace {

class HydraulicDrive final : public CylinderDrive {
 public:
  explicit HydraulicDrive(const DriveSetup& s)
      : model_(s.model), scenario_(s.scenario), hold_(s.hold) {}

  Action action() const override { return Action::kForce; }
  int statesPerCylinder() const override { return 3; }

  void initialStates(int i, double* z) const override {
    const CylinderParams& c = model_.cylinders[i];
    const double p_low = 0.1 * model_.hydraulics.supply_pressure;
    const HydraulicState x = HoldingState(c, hold_[i], p_low);
    z[0] = 0.0;
    z[1] = x.p1 / pressureScale();
    z[2] = x.p2 / pressureScale();
  }

  double force(int i, const CylinderMotion& m, const double* z) const override {
    return HydraulicForce(model_.cylinders[i], state(z), m.stroke, m.rate);
  }

  void stateRates(int i, const CylinderMotion& m, const double* z, double* z_dot) const override {
    const CylinderParams& c = model_.cylinders[i];
    const StrokeSample ref = CommandedStroke(scenario_, i, m.t);
    const HydraulicState x = state(z);
    const double cmd = ValveCommand(c, model_.hydraulics, x, m.stroke, ref.stroke, ref.rate);
    const HydraulicRates r = HydraulicDerivatives(c, model_.hydraulics, x, m.stroke, m.rate, cmd);
    z_dot[0] = r.spool;
    z_dot[1] = r.p1 / pressureScale();
    z_dot[2] = r.p2 / pressureScale();
  }

  void readStates(int, const double* z, CylinderReading* r) const override {
    const HydraulicState x = state(z);
    r->p1 = x.p1, r->p2 = x.p2, r->spool = x.spool;
  }

 private:
  double pressureScale() const { return model_.hydraulics.supply_pressure; }
  HydraulicState state(const double* z) const {
    return HydraulicState{z[0], z[1] * pressureScale(), z[2] * pressureScale()};
  }

  const ExcavatorModel& model_;
  const Scenario& scenario_;
  std::array<double, kNumCylinders> hold_;
};

}  // namespace

std::unique_ptr<CylinderDrive> MakeHydraulicDrive(const DriveSetup& setup) {
  return std::make_unique<HydraulicDrive>(setup);
}

}  // namespace tiplab

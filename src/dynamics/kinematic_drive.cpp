// The kinematic drive: the boom, arm and rocker angles follow the commanded strokes exactly,
// through the kinematics library's inverse L -> q (CylinderJoint::angleAt, with its first and
// second derivatives):
//   q = q(L),  qd = q' dL/dt,  qdd = q' d2L/dt2 + q'' (dL/dt)^2,  L = length_min + s_ref(t).
// The force each cylinder needs is read back from the motion's multiplier by the system.
#include <sstream>
#include <stdexcept>

#include "dynamics/cylinder_drive.h"

namespace tiplab {
namespace {

class KinematicDrive final : public CylinderDrive {
 public:
  explicit KinematicDrive(const DriveSetup& s)
      : model_(s.model), scenario_(s.scenario), kin_(s.kin) {}

  Action action() const override { return Action::kMotion; }

  JointSample prescribedJoint(int i, double t) const override {
    const CylinderJoint& joint = kin_.cylinderJoint(static_cast<CylinderId>(i));
    const double l0 = model_.cylinders[i].length_min + scenario_.initial_stroke[i];
    const StrokeSample c = scenario_.commands[i]->at(t);
    const auto a = joint.angleAt(l0 + c.stroke);
    if (!a.ok()) {
      std::ostringstream os;
      os << "kinematic drive: at t = " << t << " s the " << CylinderName(static_cast<CylinderId>(i))
         << ": " << a.reason;
      throw std::runtime_error(os.str());
    }
    JointSample j;
    j.q = a.value.angle;
    j.qd = a.value.d1 * c.rate;
    j.qdd = a.value.d1 * c.accel + a.value.d2 * c.rate * c.rate;
    return j;
  }

 private:
  const ExcavatorModel& model_;
  const Scenario& scenario_;
  const ExcavatorKinematics& kin_;
};

}  // namespace

std::unique_ptr<CylinderDrive> MakeKinematicDrive(const DriveSetup& setup) {
  return std::make_unique<KinematicDrive>(setup);
}

}  // namespace tiplab

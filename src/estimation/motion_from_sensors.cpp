#include "estimation/motion_from_sensors.h"

namespace tiplab {

MotionFromSensors::MotionFromSensors(const ExcavatorKinematics& kin, const EstimatorParams& p)
    : kin_(kin),
      source_(p.accel_source),
      diff_{Differentiator(p.differentiation, p.sample_period),
            Differentiator(p.differentiation, p.sample_period),
            Differentiator(p.differentiation, p.sample_period)} {}

void MotionFromSensors::reset() {
  for (auto& d : diff_) d.reset();
}

bool MotionFromSensors::update(const SensorSample& sample, MechanismState* s,
                               CylinderState* cyl) {
  CylinderState c;
  c.length = sample.length;
  for (int i = 0; i < kNumCylinders; ++i) {
    const Differentiator::Output d = diff_[i].step(sample.length[i]);
    c.rate[i] = d.d1;
    c.accel[i] = d.d2;
  }
  const bool measured = source_ == AccelSource::kMeasured;
  if (measured && !sample.has_stroke_accel && !sample.has_joint_accel) return false;
  if (measured && sample.has_stroke_accel) c.accel = sample.stroke_accel;
  auto joints = kin_.jointsFromCylinders(c);
  if (!joints.ok()) return false;
  if (measured && !sample.has_stroke_accel) {
    // Joint accelerations given: the linkage follows the bucket's.
    joints.value.qdd = sample.joint_accel;
    joints = kin_.completeLinkage(joints.value);
    if (!joints.ok()) return false;
    // The stroke accelerations that go with them: q'' = d1 L'' + d2 L'^2 per cylinder triangle
    // (the bucket cylinder's angle is the rocker's).
    const MechanismState& st = joints.value;
    const double angle_dd[kNumCylinders] = {st.qdd[0], st.qdd[1], st.rocker_dd};
    for (int i = 0; i < kNumCylinders; ++i) {
      const auto d = kin_.cylinderJoint(static_cast<CylinderId>(i)).angleAt(c.length[i]);
      if (!d.ok()) return false;
      c.accel[i] = (angle_dd[i] - d.value.d2 * c.rate[i] * c.rate[i]) / d.value.d1;
    }
  }
  *s = joints.value;
  *cyl = c;
  return true;
}

}  // namespace tiplab

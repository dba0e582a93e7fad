#include "estimation/motion_from_sensors.h"

#include "estimation/stroke_jacobian.h"

namespace tiplab {

MotionFromSensors::MotionFromSensors(const ExcavatorKinematics& kin, const EstimatorParams& p)
    : kin_(kin),
      source_(p.accel_source),
      diff_{Differentiator(p.differentiation, p.sample_period),
            Differentiator(p.differentiation, p.sample_period),
            Differentiator(p.differentiation, p.sample_period)},
      swing_(p.differentiation, p.sample_period) {}

void MotionFromSensors::reset() {
  for (auto& d : diff_) d.reset();
  swing_.reset();
}

bool MotionFromSensors::update(const SensorSample& sample, MechanismState* s,
                               CylinderState* cyl, SwingState* swing,
                               Eigen::Vector3d* d1_out) {
  // The swing differentiator sees every sample, so that its history has no gaps.
  *swing = swing_.step(sample);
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
  Eigen::Vector3d d1 = Eigen::Vector3d::Zero();
  const bool joint_route = measured && !sample.has_stroke_accel;
  if (joint_route || d1_out) d1 = StrokeToAngleRates(kin_, joints.value, c.length);
  if (joint_route) {
    // Joint accelerations given. Every joint acceleration is affine in the stroke accelerations
    // at fixed lengths and rates, with slope dq/dL (the bucket through the rocker:
    // bucket'' = b1 rocker'' + b2 rocker'^2, link'' = l1 rocker'' + l2 rocker'^2), so the state
    // for the measured accelerations follows from the one for the differentiated strokes by
    // linear corrections; the stroke accelerations that go with them likewise.
    MechanismState& st = joints.value;
    const double b1 = 1.0 / st.rocker_per_bucket, l1 = st.link_per_bucket * b1;
    for (int i = 0; i < 2; ++i) {
      c.accel[i] += (sample.joint_accel[i] - st.qdd[i]) / d1[i];
      st.qdd[i] = sample.joint_accel[i];
    }
    const double d_rocker = (sample.joint_accel[2] - st.qdd[2]) / b1;
    st.rocker_dd += d_rocker;
    st.link_dd += l1 * d_rocker;
    st.qdd[2] = sample.joint_accel[2];
    c.accel[2] += d_rocker / d1[2];
  }
  *s = joints.value;
  *cyl = c;
  if (d1_out) *d1_out = d1;
  return true;
}

}  // namespace tiplab

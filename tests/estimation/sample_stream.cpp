#include "sample_stream.h"

#include "estimation/point_mass_zmp.h"

#include <cmath>

namespace tiplab {
namespace testing_support {

void SetInverseDynamicsPressures(const ExcavatorKinematics& kin, const MechanismState& s,
                                 const SwingState& swing, SensorSample* sample) {
  const ExcavatorModel& m = kin.model();
  const BodyMotions b = kin.calcBodyMotions(s, swing);
  const auto lm = kin.calcLinkMotions(s);
  const Link links[kNumLinks] = {Link::kBoom, Link::kArm, Link::kBucket, Link::kRocker,
                                 Link::kConnectingLink};
  const double iyy[kNumLinks] = {m.boom.inertia_com(1, 1), m.arm.inertia_com(1, 1),
                                 m.bucket.inertia_com(1, 1), m.rocker.inertia_com(1, 1),
                                 m.link.inertia_com(1, 1)};
  const double dtheta[kNumLinks][3] = {{1, 0, 0}, {1, 1, 0}, {1, 1, 1},
                                       {1, 1, s.rocker_per_bucket}, {1, 1, s.link_per_bucket}};
  const double c = std::cos(swing.angle), sn = std::sin(swing.angle);
  Eigen::Vector3d q = Eigen::Vector3d::Zero();
  for (int i = 0; i < kNumLinks; ++i) {
    const Eigen::Vector3d& a = b[BodySlot(links[i])].com_acc;
    // In S's side plane: x_S = (cos psi, sin psi, 0) in U; gravity (0, -g).
    const Eigen::Vector2d f = kin.masses()[BodySlot(links[i])] *
                              Eigen::Vector2d(c * a.x() + sn * a.y(), a.z() + kStandardGravity);
    const Eigen::Matrix<double, 2, 3> jac = kin.comJacobian(links[i], s);
    for (int j = 0; j < 3; ++j) q[j] += jac.col(j).dot(f) + iyy[i] * lm[i].alpha * dtheta[i][j];
  }
  const double angle[3] = {s.q[0], s.q[1], s.rocker};
  sample->has_pressures = true;
  for (int k = 0; k < 3; ++k) {
    double dl = kin.cylinderJoint(static_cast<CylinderId>(k)).lengthAt(angle[k]).d1;
    if (k == 2) dl *= s.rocker_per_bucket;
    const double force = q[k] / dl;
    const CylinderParams& cp = m.cylinders[k];
    sample->pressure_cap[k] = force > 0 ? force / cp.area_cap() : 0.0;
    sample->pressure_rod[k] = force < 0 ? -force / cp.area_rod() : 0.0;
  }
}

std::vector<StreamPoint> MakeNoisyStream(const ExcavatorKinematics& kin,
                                         const StrokeTrajectory& traj, const StreamConfig& cfg) {
  PortableRng rng(cfg.seed);
  std::vector<StreamPoint> out;
  for (int n = 0; n < cfg.samples; ++n) {
    const double t = n * cfg.sample_period;
    const CylinderState c = traj.at(t);
    const auto s = kin.jointsFromCylinders(c);
    if (!s.ok()) break;
    StreamPoint p;
    p.sample.time = t;
    p.sample.swing = traj.swingAt(t);
    for (int k = 0; k < 3; ++k) p.sample.length[k] = c.length[k] + rng.normal(0, cfg.length_sigma);
    p.sample.has_joint_accel = true;
    for (int k = 0; k < 3; ++k) {
      p.sample.joint_accel[k] = s.value.qdd[k] + rng.normal(0, cfg.joint_accel_sigma);
    }
    const ZmpResult z = PointMassZmp(kin.masses(), CalcMassMotion(kin, s.value, p.sample.swing,
                                                                     true),
                                     Eigen::Vector3d(0, 0, -kStandardGravity));
    p.true_zmp = z.zmp;
    SetInverseDynamicsPressures(kin, s.value, p.sample.swing, &p.sample);
    out.push_back(p);
  }
  return out;
}

}  // namespace testing_support
}  // namespace tiplab

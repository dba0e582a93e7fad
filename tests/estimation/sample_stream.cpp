#include "sample_stream.h"

#include "estimation/point_mass_zmp.h"

namespace tiplab {
namespace testing_support {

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
    const ZmpResult z = PointMassZmp(kin.masses(), ComputeMassMotion(kin, s.value, p.sample.swing,
                                                                     true),
                                     Eigen::Vector3d(0, 0, -kStandardGravity));
    p.true_zmp = z.zmp;
    out.push_back(p);
  }
  return out;
}

}  // namespace testing_support
}  // namespace tiplab

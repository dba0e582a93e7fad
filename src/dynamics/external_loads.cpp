#include "dynamics/external_loads.h"

#include <algorithm>
#include <cmath>

#include "dynamics/track_friction.h"

namespace tiplab {

double SmoothStep5(double x) {
  if (!(x > 0)) return 0.0;
  if (x >= 1) return 1.0;
  return x * x * x * (10.0 + x * (-15.0 + 6.0 * x));
}

std::vector<PayloadSchedule::Share> PayloadSchedule::sharesAt(double t) const {
  std::vector<Share> out;
  // The last step that has begun; the one before it fades out while this one fades in.
  int k = -1;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (t >= steps[i].t) k = static_cast<int>(i);
  }
  if (k < 0) return out;
  const double s = SmoothStep5((t - steps[k].t) / transition);
  if (k > 0 && s < 1 && steps[k - 1].mass > 0) out.push_back({(1.0 - s) * steps[k - 1].mass, k - 1});
  if (s > 0 && steps[k].mass > 0) out.push_back({s * steps[k].mass, k});
  return out;
}

double PayloadSchedule::massAt(double t) const {
  double m = 0;
  for (const Share& s : sharesAt(t)) m += s.mass;
  return m;
}

Eigen::Vector3d TipForceSeries::at(double time) const {
  if (t.empty()) return Eigen::Vector3d::Zero();
  if (time <= t.front()) return force.front();
  if (time >= t.back()) return force.back();
  const std::size_t i = static_cast<std::size_t>(
      std::upper_bound(t.begin(), t.end(), time) - t.begin());  // t[i-1] <= time < t[i]
  const double a = (time - t[i - 1]) / (t[i] - t[i - 1]);
  return (1.0 - a) * force[i - 1] + a * force[i];
}

double DiggingLaw::cuttingForce(double d) const {
  if (!(d > 0)) return 0.0;
  return width * (unit_weight * n_gamma * d * d + cohesion * n_c * d);
}

Eigen::Vector3d DiggingLaw::force(double d, const Eigen::Vector3d& v) const {
  const double f_cut = cuttingForce(d);
  if (!(f_cut > 0)) return Eigen::Vector3d::Zero();
  const Eigen::Vector2d vt = v.head<2>();
  const double root = std::sqrt(vt.squaredNorm() + transition_velocity * transition_velocity);
  const double f_n = normal_ratio * f_cut;
  const double tangential = f_cut + soil_metal_friction * f_n;
  // -tangential * v_t / root has magnitude tangential * s; the normal part is scaled by s too.
  const double s = vt.norm() / root;
  const Eigen::Vector2d ft = -tangential / root * vt;
  return Eigen::Vector3d(ft.x(), ft.y(), f_n * s);
}

Eigen::Vector3d BucketGroundContact::force(double d, double d_rate, const Eigen::Vector3d& v,
                                           const ContactSwitches& sw, double* normal) const {
  *normal = 0;
  if (!(d > 0)) return Eigen::Vector3d::Zero();
  // The tracks' Hunt-Crossley law, k now a point stiffness [N/m]: its "pressure" is the force.
  GroundParams g;
  g.stiffness = stiffness;
  g.exponent = 1.0;
  g.damping = damping;
  const std::unique_ptr<ContactLaw> law = MakeContactLaw("hunt_crossley", g, sw);
  *normal = law->pressure(d, d_rate, 0.0);
  Eigen::Vector3d f(0, 0, *normal);
  if (sw.friction && friction > 0) {
    FrictionParams fp;
    fp.model = FrictionModel::kRegularised;
    fp.coefficient = friction;
    fp.transition_velocity = transition_velocity;
    const TrackFriction tf(fp);
    f.head<2>() = tf.force(tf.capacity(*normal, 0.0), v.head<2>(), nullptr);
  }
  return f;
}

}  // namespace tiplab

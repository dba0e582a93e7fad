#include "dynamics/track_friction.h"

#include <cmath>

namespace tiplab {

Eigen::Vector2d TrackFriction::rate(const Eigen::Vector2d& slip, const double* z) const {
  const Eigen::Vector2d zv(z[0], z[1]);
  return slip - slip.norm() / f_.stiction_length * zv;
}

Eigen::Vector2d TrackFriction::force(double capacity, const Eigen::Vector2d& slip,
                                     const double* z) const {
  if (!(capacity > 0)) return Eigen::Vector2d::Zero();
  if (f_.model == FrictionModel::kRegularised) {
    const double vs = f_.transition_velocity;
    return -capacity / std::sqrt(slip.squaredNorm() + vs * vs) * slip;
  }
  const Eigen::Vector2d zv(z[0], z[1]);
  return -capacity / f_.stiction_length * (zv + f_.damping_time * rate(slip, z));
}

}  // namespace tiplab

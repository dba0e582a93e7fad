#include "dynamics/contact_law.h"

#include <cmath>

namespace tiplab {

Eigen::Vector3d ContactForce(const GroundParams& g, const ContactSwitches& sw, double area,
                             const Eigen::Vector3d& p_W, const Eigen::Vector3d& v_W) {
  const double d = -p_W.z();
  if (!(d > 0)) return Eigen::Vector3d::Zero();
  const double elastic = g.stiffness * area * (g.exponent == 1.0 ? d : std::pow(d, g.exponent));
  const double damp = sw.damping ? 1.0 - 1.5 * g.damping * v_W.z() : 1.0;
  const double fn = elastic * damp;
  if (!(fn > 0)) return Eigen::Vector3d::Zero();  // separating fast: no pull
  Eigen::Vector3d f(0, 0, fn);
  if (sw.friction && g.friction > 0) {
    const double vx = v_W.x(), vy = v_W.y();
    const double scale = -g.friction * fn /
                         std::sqrt(vx * vx + vy * vy + g.transition_velocity * g.transition_velocity);
    f.x() = scale * vx;
    f.y() = scale * vy;
  }
  return f;
}

double ContactEnergy(const GroundParams& g, double area, double height) {
  const double d = -height;
  if (!(d > 0)) return 0.0;
  return g.stiffness * area * std::pow(d, g.exponent + 1.0) / (g.exponent + 1.0);
}

}  // namespace tiplab

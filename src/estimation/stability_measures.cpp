#include "estimation/stability_measures.h"

#include <algorithm>
#include <cmath>

namespace tiplab {

double EdgeMargins::min() const { return std::min(std::min(front, rear), std::min(left, right)); }

SupportRectangle SupportOf(const ExcavatorModel& model) {
  const Undercarriage& u = model.undercarriage;
  return SupportRectangle{0.5 * u.track_length, 0.5 * (u.gauge + u.shoe_width)};
}

EdgeMargins EdgeMarginsOf(const SupportRectangle& r, const Eigen::Vector2d& p) {
  EdgeMargins m;
  m.front = r.half_length - p.x();
  m.rear = r.half_length + p.x();
  m.left = r.half_width - p.y();
  m.right = r.half_width + p.y();
  return m;
}

double NormalizedMargin(const SupportRectangle& r, const Eigen::Vector2d& p) {
  return std::min(1.0 - std::abs(p.x()) / r.half_length, 1.0 - std::abs(p.y()) / r.half_width);
}

double ForceAngleMeasure(const SupportRectangle& r, const Eigen::Vector3d& p_c,
                         const Eigen::Vector3d& f_r) {
  const double lx = r.half_length, wy = r.half_width;
  // Corners counter-clockwise seen from above (z up): the interior is left of each edge. The
  // edges are axis-aligned, so projecting onto the plane normal to the axis a_i zeroes one
  // coordinate. With cross = (l_i x f_i) . a_i and dot = l_i . f_i:
  //   theta_i = sigma_i acos(f_hat . l_hat) = atan2(cross, dot)   (sigma_i = sign of cross),
  //   |d_i| = |l_i x f_hat_i| = |cross| / |f_i|.
  const Eigen::Vector3d v[4] = {{-lx, -wy, 0}, {lx, -wy, 0}, {lx, wy, 0}, {-lx, wy, 0}};
  const Eigen::Vector3d axis[4] = {{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
  const double f_norm = f_r.norm();
  double cross[4], dot[4], arm[4], lower[4];
  for (int i = 0; i < 4; ++i) {
    const int along = i % 2 == 0 ? 0 : 1;  // coordinate along the axis
    Eigen::Vector3d l = v[(i + 1) % 4] - p_c;  // p_c -> tip-over axis
    Eigen::Vector3d f = f_r;
    l[along] = 0;
    f[along] = 0;
    cross[i] = l.cross(f).dot(axis[i]);
    dot[i] = l.dot(f);
    const double f_perp = f.norm(), l_norm = l.norm();
    arm[i] = f_perp > 0 ? std::abs(cross[i]) / f_perp : l_norm;
    // Lower bound of theta_i |d_i| |f_r| without atan2: theta >= sin(theta) for theta >= 0;
    // a negative theta has no cheap bound, so it is always evaluated.
    const double denom = l_norm * f_perp;
    lower[i] = cross[i] > 0 && denom > 0 ? cross[i] / denom * arm[i] * f_norm : -HUGE_VAL;
  }
  // Exact values in order of increasing lower bound, until no bound can beat the minimum.
  bool done[4] = {false, false, false, false};
  double beta = HUGE_VAL;
  for (int n = 0; n < 4; ++n) {
    int i = -1;
    for (int j = 0; j < 4; ++j) {
      if (!done[j] && (i < 0 || lower[j] < lower[i])) i = j;
    }
    if (lower[i] >= beta) break;
    done[i] = true;
    beta = std::min(beta, std::atan2(cross[i], dot[i]) * arm[i] * f_norm);
  }
  return beta;
}

void CompleteEstimate(const SupportRectangle& r, double fasm_at_rest, double warning_threshold,
                      const Eigen::Vector3d& f_r, double com_height, Estimate* e) {
  e->margins = EdgeMarginsOf(r, e->point);
  e->normalized_margin = NormalizedMargin(r, e->point);
  // The point of f_r's line of action at the centre-of-mass height (f_r.z < 0 while the machine
  // is pressed onto the ground).
  Eigen::Vector3d p_c(e->point.x(), e->point.y(), 0.0);
  if (f_r.z() < 0) p_c += (com_height / f_r.z()) * f_r;
  p_c.z() = com_height;
  e->fasm = ForceAngleMeasure(r, p_c, f_r) / fasm_at_rest;
  e->warning = !e->valid || e->normalized_margin < warning_threshold;
}

}  // namespace tiplab

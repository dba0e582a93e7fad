#include "estimation/stability_measures.h"

#include <algorithm>
#include <cmath>

namespace tiplab {

double EdgeMargins::min() const { return std::min(std::min(front, rear), std::min(left, right)); }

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
  // Edges counter-clockwise seen from above (z up), the interior left of each: 0 right side
  // (y = -W/2, axis +x), 1 front (x = +L/2, axis +y), 2 left side (y = +W/2, axis -x), 3 rear
  // (x = -L/2, axis -y). Projecting onto the plane normal to an axis-aligned edge axis a_i keeps
  // the horizontal coordinate u normal to the edge and z: l_i = (u_edge - u_c, -z_c),
  // f_i = (f_u, f_z). With cross = (l_i x f_i) . a_i and dot = l_i . f_i:
  //   theta_i = sigma_i acos(f_hat . l_hat) = atan2(cross, dot)   (sigma_i = sign of cross),
  //   |d_i| = |l_i x f_hat_i| = |cross| / |f_i|.
  const double u_edge[4] = {-r.half_width, r.half_length, r.half_width, -r.half_length};
  const double f_norm = f_r.norm();
  const double lz = -p_c.z(), fz = f_r.z();
  double cross[4], dot[4], arm[4], lower[4];
  for (int i = 0; i < 4; ++i) {
    const bool side = i % 2 == 0;  // edge along x: u is y
    const double lu = u_edge[i] - (side ? p_c.y() : p_c.x());
    const double fu = side ? f_r.y() : f_r.x();
    // (l x f) . a: for a = +x it is l_y f_z - l_z f_y, for a = +y it is l_z f_x - l_x f_z.
    const double c = side ? lu * fz - lz * fu : lz * fu - lu * fz;
    cross[i] = i < 2 ? c : -c;
    dot[i] = lu * fu + lz * fz;
    const double f_perp = std::sqrt(fu * fu + fz * fz), l_norm = std::sqrt(lu * lu + lz * lz);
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

#include "validation/andrews_compare.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "validation/andrews_equations.h"

namespace tiplab::validation {

AndrewsAgreement CompareAndrews(const Angles& qa, const Angles& va, const Angles& qb,
                                const Angles& vb) {
  AndrewsAgreement a;
  double max_rate = 0.0, max_rate_diff = 0.0;
  for (int i = 0; i < 7; ++i) {
    const double angle_rel = std::abs(qa[i] - qb[i]) / std::abs(qb[i]);
    if (angle_rel > a.angle_rel) {
      a.angle_rel = angle_rel;
      a.worst_angle = i;
    }
    const double rate_diff = std::abs(va[i] - vb[i]);
    a.rate_rel_component = std::max(a.rate_rel_component, rate_diff / std::abs(vb[i]));
    max_rate = std::max(max_rate, std::abs(vb[i]));
    max_rate_diff = std::max(max_rate_diff, rate_diff);
  }
  a.rate_rel_norm = max_rate_diff / max_rate;
  a.significant_digits = -std::log10(a.angle_rel);
  return a;
}

AndrewsAgreement CompareAndrewsAtEnd(const AndrewsTrajectory& a, const AndrewsTrajectory& b) {
  if (a.time.empty() || b.time.empty() || a.time.back() != b.time.back()) {
    throw std::invalid_argument("CompareAndrewsAtEnd: " + a.method + " and " + b.method +
                                " do not end at the same time");
  }
  return CompareAndrews(a.q.back(), a.v.back(), b.q.back(), b.v.back());
}

AndrewsAgreement CompareAndrewsToReference(const AndrewsTrajectory& a) {
  if (a.time.empty() || a.time.back() != kAndrewsEndTime) {
    throw std::invalid_argument("CompareAndrewsToReference: " + a.method +
                                " does not end at t = 0.03 s");
  }
  return CompareAndrews(a.q.back(), a.v.back(), kAndrewsQEnd, kAndrewsVEnd);
}

double CalcMaxConstraintError(const AndrewsParameters& p, const AndrewsTrajectory& a) {
  double worst = 0.0;
  for (const Angles& q : a.q) {
    worst = std::max(worst, CalcAndrewsConstraints(p, Eigen::Map<const Vector7>(q.data()))
                                .cwiseAbs()
                                .maxCoeff());
  }
  return worst;
}

}  // namespace tiplab::validation

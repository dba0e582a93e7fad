// Agreement measures between two solutions of Andrews' squeezing mechanism at one time.
//   angles: componentwise relative difference max_i |qa_i - qb_i| / |qb_i| (no angle is near
//           zero at t = 0.03: the smallest is gamma = 0.041 rad);
//   rates:  normwise relative difference max_i |va_i - vb_i| / max_i |vb_i|, because the rates
//           span 0.3 to 1400 rad/s and a componentwise measure would be set by the slowest body;
//           the componentwise value is reported as well.
#pragma once

#include "validation/andrews_parameters.h"
#include "validation/andrews_trajectory.h"

namespace tiplab::validation {

struct AndrewsAgreement {
  double angle_rel = 0.0;           // max_i |qa_i - qb_i| / |qb_i|
  int worst_angle = 0;              // index i attaining angle_rel
  double rate_rel_norm = 0.0;       // max_i |va_i - vb_i| / max_i |vb_i|
  double rate_rel_component = 0.0;  // max_i |va_i - vb_i| / |vb_i|
  double significant_digits = 0.0;  // -log10(angle_rel), as in the Test Set's scd
};

AndrewsAgreement CompareAndrews(const Angles& qa, const Angles& va, const Angles& qb,
                                const Angles& vb);
// Agreement of the last samples of a and b (both must end at the same time).
AndrewsAgreement CompareAndrewsAtEnd(const AndrewsTrajectory& a, const AndrewsTrajectory& b);
// Agreement of the last sample of a with the published solution at t = 0.03.
AndrewsAgreement CompareAndrewsToReference(const AndrewsTrajectory& a);
// Max over the samples of |g(q)|_inf, m: how well the loop closures hold.
double CalcMaxConstraintError(const AndrewsParameters& p, const AndrewsTrajectory& a);

}  // namespace tiplab::validation

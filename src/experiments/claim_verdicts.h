// Verdicts of a claim "a < b" between two summary statistics (mean ± 95 % CI
// over seeds), and their wording; shared by claims.md of the paper reproduction
// and of the fair comparison.
#pragma once

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <string>

#include "experiments/summary_table.h"

namespace tiplab {

enum class Verdict { kSupported, kMeansOnly, kNotSupported, kNotTestable };

inline const char *VerdictText(Verdict v) {
  switch (v) {
    case Verdict::kSupported:
      return "**supported**";
    case Verdict::kMeansOnly:
      return "supported on the means, within the confidence intervals";
    case Verdict::kNotSupported:
      return "**not supported**";
    case Verdict::kNotTestable:
      break;
  }
  return "not testable here";
}

// A time [s] of a statistic, "none" when there is none.
inline std::string SecText(const Stat &s) {
  return s.n == 0 || !std::isfinite(s.mean) ? std::string("none") : fmt::format("{:.3f} s", s.mean);
}

// A lead time for comparisons: no warning before any event counts as the latest
// possible.
inline double LeadOrNever(const Stat &s) {
  return s.n == 0 || !std::isfinite(s.mean) ? -std::numeric_limits<double>::infinity() : s.mean;
}

// A length [m] as "mean ± ci mm".
inline std::string MmText(const Stat &s) {
  if (s.n == 0 || !std::isfinite(s.mean)) return "-";
  return std::isfinite(s.ci) ? fmt::format("{:.2f} ± {:.2f} mm", 1e3 * s.mean, 1e3 * s.ci)
                             : fmt::format("{:.2f} mm", 1e3 * s.mean);
}

// "a < b" holds beyond the confidence intervals, holds on the means only, or
// fails.
inline Verdict Less(const Stat &a, const Stat &b) {
  if (a.n == 0 || b.n == 0 || !std::isfinite(a.mean) || !std::isfinite(b.mean)) {
    return Verdict::kNotTestable;
  }
  const double ca = std::isfinite(a.ci) ? a.ci : 0.0, cb = std::isfinite(b.ci) ? b.ci : 0.0;
  if (a.mean + ca < b.mean - cb) return Verdict::kSupported;
  if (a.mean < b.mean) return Verdict::kMeansOnly;
  return Verdict::kNotSupported;
}

inline Verdict Holds(bool b) { return b ? Verdict::kSupported : Verdict::kNotSupported; }

}  // namespace tiplab

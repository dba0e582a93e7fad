#include "analysis/lift_verification_report.h"

#include <fmt/format.h>

#include <cmath>

#include "common/text_escape.h"

namespace tiplab {

std::vector<LiftCheckPoint> ChooseVerificationPoints(const LiftChart& chart) {
  std::vector<LiftCheckPoint> out;
  for (int d = 0; d < 2; ++d) {
    std::vector<LiftCheckPoint> candidates;
    // Radii outer loop: candidates end up ordered by radius, then height.
    for (std::size_t k = 0; k < chart.grid.radii.size(); ++k) {
      for (std::size_t h = 0; h < chart.grid.heights.size(); ++h) {
        const LiftPointResult& p = chart.points[d][h][k];
        if (p.posture.reachable && p.tipping_load > 0 && std::isfinite(p.tipping_load)) {
          candidates.push_back({p.radius, p.height, p.direction});
        }
      }
    }
    if (candidates.empty()) continue;
    const std::size_t n = candidates.size();
    for (std::size_t i : {std::size_t{0}, n / 2, n - 1}) {
      if (!out.empty() && out.back().direction == candidates[i].direction &&
          out.back().radius == candidates[i].radius && out.back().height == candidates[i].height) {
        continue;
      }
      out.push_back(candidates[i]);
    }
  }
  return out;
}

std::string LiftVerificationCsv(const std::vector<LiftVerification>& vs) {
  std::string out =
      "direction,radius_m,height_m,static_tipping_load_N,simulated_tipping_load_N,"
      "relative_difference,tilt_rad,edge_sinkage_m,bound_N,within_bound,reached,failure\n";
  for (const LiftVerification& v : vs) {
    const LiftPointResult& s = v.static_result;
    out += fmt::format("{},{:.4f},{:.4f},{:.3f},{:.3f},{:.6f},{:.6f},{:.6e},{:.3f},{},{},{}\n",
                       LiftDirectionName(s.direction), s.radius, s.height, s.tipping_load,
                       v.simulated_load, v.relative_difference, v.tilt, v.edge_sinkage, v.bound,
                       v.reached && std::abs(v.simulated_load - s.tipping_load) <= v.bound ? 1 : 0,
                       v.reached ? 1 : 0, CsvField(v.failure));
  }
  return out;
}

std::string LiftVerificationMarkdown(const std::string& model_name, const std::string& ground,
                                     const std::vector<LiftVerification>& vs,
                                     const LiftVerificationOptions& o) {
  std::string out = fmt::format(
      "# Lift chart verification: {} on {}\n\nA vertical load on the arm's front pin grows from "
      "zero to {:.2f} x the static tipping load in {} s (bucket on, posture held, swing locked); "
      "the simulated tipping load is the load at the point of no return. Bound: W tan|tilt| "
      "(|h_c| / a + |h_l| / b) + {:.1f} % (src/analysis/lift_verification.h).\n\n"
      "| over the | radius [m] | height [m] | static [N] | simulated [N] | difference | tilt "
      "[deg] | edge sinkage [mm] | bound [N] | within |\n|---|---:|---:|---:|---:|---:|---:|---:|"
      "---:|---|\n",
      MarkdownCell(model_name), MarkdownCell(ground), o.overload, o.duration,
      100 * o.numerical_margin);
  for (const LiftVerification& v : vs) {
    const LiftPointResult& s = v.static_result;
    if (!v.reached) {
      out +=
          fmt::format("| {} | {:.3f} | {:.3f} | {:.1f} | - | - | - | - | - | not reached: {} |\n",
                      LiftDirectionName(s.direction), s.radius, s.height, s.tipping_load,
                      MarkdownCell(v.failure));
      continue;
    }
    const bool within = std::abs(v.simulated_load - s.tipping_load) <= v.bound;
    out += fmt::format(
        "| {} | {:.3f} | {:.3f} | {:.1f} | {:.1f} | {:+.2f} % | {:.3f} | {:.3f} | "
        "{:.1f} | {} |\n",
        LiftDirectionName(s.direction), s.radius, s.height, s.tipping_load, v.simulated_load,
        100 * v.relative_difference, v.tilt * 180 / M_PI, 1e3 * v.edge_sinkage, v.bound,
        within ? "yes" : "**no**");
  }
  return out;
}

}  // namespace tiplab

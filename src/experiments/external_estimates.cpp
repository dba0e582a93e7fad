#include "experiments/external_estimates.h"

#include <fmt/format.h>

#include <cmath>

#include "common/csv_table.h"
#include "common/input_error.h"
#include "estimation/stability_measures.h"

namespace tiplab {

std::vector<Estimate> ParseEstimateCsv(const std::string& text, const std::string& file_name,
                                       const std::vector<double>& sample_times,
                                       const SupportRectangle& support) {
  const CsvTable t = CsvTable::Parse(text, file_name);
  for (const char* c : {"t", "x", "y"}) {
    if (!t.has(c)) {
      throw InputError(fmt::format(
          "{}: no column '{}' (an estimate CSV has t, x, y and optionally warning, valid)",
          file_name, c));
    }
  }
  if (t.rows() != sample_times.size()) {
    throw InputError(fmt::format("{}: {} rows, but the case has {} sensor samples (one row each)",
                                 file_name, t.rows(), sample_times.size()));
  }
  // Order first (a swapped pair is reported as such, not as a time mismatch).
  for (std::size_t k = 1; k < t.rows(); ++k) {
    const double prev = t.at(k - 1, "t"), now = t.at(k, "t");
    if (std::isfinite(prev) && std::isfinite(now) && !(now > prev)) {
      throw InputError(fmt::format("{}: line {}: t = {} does not increase (previous row: {})",
                                   file_name, k + 2, now, prev));
    }
  }
  const bool has_warning = t.has("warning"), has_valid = t.has("valid");
  std::vector<Estimate> out(t.rows());
  for (std::size_t k = 0; k < t.rows(); ++k) {
    const std::size_t line = k + 2;  // the header is line 1
    const auto value = [&](const char* c) {
      const double v = t.at(k, c);
      if (!std::isfinite(v)) {
        throw InputError(fmt::format("{}: line {}: {}: not a finite number", file_name, line, c));
      }
      return v;
    };
    const auto flag = [&](const char* c) {
      const double v = value(c);
      if (v != 0 && v != 1) {
        throw InputError(fmt::format("{}: line {}: {}: must be 0 or 1, got {}", file_name, line, c, v));
      }
      return v == 1;
    };
    Estimate& e = out[k];
    e.time = value("t");
    if (std::abs(e.time - sample_times[k]) > kEstimateTimeTolerance) {
      throw InputError(fmt::format(
          "{}: line {}: t = {} is not the time of sensor sample {} ({} s): one row per sample",
          file_name, line, e.time, k, sample_times[k]));
    }
    e.time = sample_times[k];
    e.point = {value("x"), value("y")};
    e.valid = has_valid ? flag("valid") : true;
    e.warning = has_warning ? flag("warning") : false;
    e.margins = EdgeMarginsOf(support, e.point);
    e.normalized_margin = NormalizedMargin(support, e.point);
  }
  return out;
}

}  // namespace tiplab

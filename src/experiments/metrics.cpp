#include "experiments/metrics.h"

#include <algorithm>
#include <cmath>

#include "estimation/stability_measures.h"

namespace tiplab {
namespace {

AxisMetrics Axis(const std::vector<double>& est, const std::vector<double>& tru, double dt) {
  AxisMetrics m;
  const std::size_t n = est.size();
  if (n == 0) return m;
  std::vector<double> abs_err(n);
  double sum = 0, sq = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double e = est[i] - tru[i];
    sum += e;
    sq += e * e;
    abs_err[i] = std::abs(e);
    m.max_abs = std::max(m.max_abs, abs_err[i]);
  }
  m.bias = sum / static_cast<double>(n);
  double dsq = 0;
  for (std::size_t i = 1; i < n; ++i) {
    const double d = (est[i] - tru[i]) - (est[i - 1] - tru[i - 1]);
    dsq += d * d;
  }
  m.jitter = n > 1 ? std::sqrt(dsq / static_cast<double>(n - 1)) : 0.0;
  m.rmse = std::sqrt(sq / static_cast<double>(n));
  std::sort(abs_err.begin(), abs_err.end());
  // Nearest-rank 95th percentile.
  const std::size_t rank = static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(n)));
  m.p95 = abs_err[std::min(n - 1, rank == 0 ? 0 : rank - 1)];
  // Lag: the shift k (samples, -K..K) of the truth that minimises the RMSE of est(i) - tru(i-k).
  const int kmax = std::min<int>(static_cast<int>(n / 4), static_cast<int>(std::lround(0.3 / dt)));
  double best = m.rmse * m.rmse;
  int best_k = 0;
  for (int k = -kmax; k <= kmax; ++k) {
    double s = 0;
    int cnt = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const long j = static_cast<long>(i) - k;
      if (j < 0 || j >= static_cast<long>(n)) continue;
      const double e = est[i] - tru[static_cast<std::size_t>(j)];
      s += e * e;
      ++cnt;
    }
    if (cnt > 0 && s / cnt < best - 1e-18) best = s / cnt, best_k = k;
  }
  m.lag = best_k * dt;
  return m;
}

}  // namespace

EstimatorMetrics EvaluateEstimator(const std::string& label, const std::vector<TruthRecord>& truth,
                                   std::size_t stride, const std::vector<Estimate>& estimates,
                                   const ExcavatorModel& truth_model, const MetricsConfig& config) {
  EstimatorMetrics m;
  m.label = label;
  const SupportRectangle rect = SupportOf(truth_model);
  std::vector<double> ex, ey, tx, ty;
  double margin_sq = 0;
  bool warned_prev = false;
  std::vector<double> warning_onsets;
  const double dt = estimates.size() > 1 ? estimates[1].time - estimates[0].time : 0.01;
  for (std::size_t k = 0; k < estimates.size(); ++k) {
    const std::size_t i = k * stride;
    if (i >= truth.size()) break;
    const TruthRecord& r = truth[i];
    const Estimate& e = estimates[k];
    const bool standing = r.contact_force_W.z() > 0 && std::isfinite(r.cop_U.x());
    const double true_margin = standing ? NormalizedMargin(rect, r.cop_U) : -1.0;
    if (!m.event && true_margin < config.event_margin) {
      m.event = true;
      m.event_time = r.t;
    }
    if (e.warning && !warned_prev) warning_onsets.push_back(e.time);
    warned_prev = e.warning;
    if (e.warning && m.first_warning < 0) m.first_warning = e.time;
    if (!e.valid) {
      ++m.invalid;
      continue;
    }
    // Accuracy is scored while the machine stands: up to the tip-over onset. Past it the base
    // rotates about an edge, which no on-board estimator here models.
    if (!standing || (m.event && r.t > m.event_time)) continue;
    ex.push_back(e.point.x()), ey.push_back(e.point.y());
    tx.push_back(r.cop_U.x()), ty.push_back(r.cop_U.y());
    const double dm = e.normalized_margin - true_margin;
    margin_sq += dm * dm;
  }
  m.samples = static_cast<int>(ex.size());
  m.x = Axis(ex, tx, dt);
  m.y = Axis(ey, ty, dt);
  m.margin_rmse = m.samples > 0 ? std::sqrt(margin_sq / m.samples) : 0.0;
  if (m.event) {
    m.missed = !(m.first_warning >= 0 && m.first_warning <= m.event_time);
    m.lead_time = m.missed ? 0.0 : m.event_time - m.first_warning;
  }
  for (double t : warning_onsets) {
    if (m.event && t >= m.event_time) continue;  // warnings during the event are not false
    if (!(m.event && m.event_time - t <= config.warning_horizon)) {
      ++m.false_alarms;
    }
  }
  return m;
}

}  // namespace tiplab

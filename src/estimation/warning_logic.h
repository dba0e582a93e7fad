// The tip-over warning of every estimator: a threshold on the normalised margin with hysteresis
// and debounce (docs/estimators.md, "Warnings").
//   raise: the margin is below `threshold` (or the estimate invalid) for n consecutive samples;
//   clear: the margin is at or above `threshold + hysteresis` (and valid) for n consecutive
//          samples;  n = max(1, round(debounce / T)).
// With hysteresis 0 and debounce 0 the warning is exactly "margin < threshold or invalid".
// A pure function of the (margin, valid) sequence, so a warning at another threshold can be
// recomputed from an estimate series without running the estimator again (trade-off curves).
#pragma once

namespace tiplab {

struct WarningConfig {
  double threshold = 0.1;   // normalised margin below which to warn [-]
  double hysteresis = 0.0;  // the margin must climb this far above threshold to clear [-], >= 0
  double debounce = 0.0;    // how long a condition must hold before the state changes [s], >= 0
};

class WarningLogic {
 public:
  WarningLogic(const WarningConfig& config, double sample_period);
  // The warning state after this sample.
  bool step(double normalized_margin, bool valid);
  void reset() { on_ = false, count_ = 0; }
  bool on() const { return on_; }
  int debounceSamples() const { return n_; }

 private:
  WarningConfig config_;
  int n_ = 1;
  bool on_ = false;
  int count_ = 0;  // consecutive samples for which the state-changing condition held
};

}  // namespace tiplab

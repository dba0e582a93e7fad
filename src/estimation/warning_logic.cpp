#include "estimation/warning_logic.h"

#include <algorithm>
#include <cmath>

namespace tiplab {

WarningLogic::WarningLogic(const WarningConfig& config, double sample_period)
    : config_(config),
      n_(std::max(1, static_cast<int>(std::lround(config.debounce / sample_period)))) {}

bool WarningLogic::step(double margin, bool valid) {
  const bool change = on_ ? (valid && margin >= config_.threshold + config_.hysteresis)
                          : (!valid || margin < config_.threshold);
  count_ = change ? count_ + 1 : 0;
  if (count_ >= n_) {
    on_ = !on_;
    count_ = 0;
  }
  return on_;
}

}  // namespace tiplab

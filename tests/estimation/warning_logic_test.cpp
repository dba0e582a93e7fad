// The warning's threshold, hysteresis and debounce on hand-built margin series.
#include "estimation/warning_logic.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace tiplab {
namespace {

std::string Series(const WarningConfig& c, const std::vector<double>& margins,
                const std::vector<bool>& valid = {}) {
  WarningLogic w(c, 0.01);
  std::string out;
  for (std::size_t k = 0; k < margins.size(); ++k) {
    out += w.step(margins[k], valid.empty() ? true : valid[k]) ? '1' : '0';
  }
  return out;
}

TEST(WarningLogic, PlainThresholdIsMarginBelowThresholdOrInvalid) {
  const WarningConfig c{0.1, 0.0, 0.0};
  EXPECT_EQ(Series(c, {0.5, 0.09, 0.1, 0.11, 0.05, 0.2}), "010010");
  EXPECT_EQ(Series(c, {0.5, 0.5, 0.5}, {true, false, true}), "010");
}

TEST(WarningLogic, HysteresisClearsOnlyAboveThresholdPlusHysteresis) {
  const WarningConfig c{0.1, 0.05, 0.0};
  EXPECT_EQ(Series(c, {0.2, 0.09, 0.12, 0.149, 0.151, 0.12, 0.09}), "0111001");
}

TEST(WarningLogic, DebounceNeedsConsecutiveSamples) {
  // 0.03 s at T = 0.01 s: 3 samples to raise, 3 to clear.
  const WarningConfig c{0.1, 0.0, 0.03};
  EXPECT_EQ(WarningLogic(c, 0.01).debounceSamples(), 3);
  EXPECT_EQ(Series(c, {0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.5, 0.0, 0.5, 0.5, 0.5, 0.0}),
            "000001111100");
}

TEST(WarningLogic, ResetForgetsTheState) {
  WarningLogic w(WarningConfig{0.1, 0.0, 0.0}, 0.01);
  EXPECT_TRUE(w.step(0.0, true));
  w.reset();
  EXPECT_FALSE(w.on());
  EXPECT_FALSE(w.step(0.5, true));
}

}  // namespace
}  // namespace tiplab

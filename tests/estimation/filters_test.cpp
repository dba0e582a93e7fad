#include "estimation/filters.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace tiplab {
namespace {

// scipy.signal.butter(2, 5, fs=100), printed to 8 digits (reference-data.md s. 6): the
// reference itself is rounded at 5e-9.
constexpr double kScipyDigits = 1e-8;
constexpr double kRoundoff = 1e-12;

TEST(Butterworth, MatchesScipyReference) {
  const BiquadCoefficients c = DesignButterworthLowPass2(5.0, 100.0);
  EXPECT_NEAR(c.b[0], 0.02008337, kScipyDigits);
  EXPECT_NEAR(c.b[1], 0.04016673, kScipyDigits);
  EXPECT_NEAR(c.b[2], 0.02008337, kScipyDigits);
  EXPECT_NEAR(c.a[0], -1.56101808, kScipyDigits);
  EXPECT_NEAR(c.a[1], 0.64135154, kScipyDigits);
}

TEST(Butterworth, UnitDcGainAndHalfPowerAtCutoff) {
  for (double fc : {0.5, 5.0, 20.0, 45.0}) {
    const BiquadCoefficients c = DesignButterworthLowPass2(fc, 100.0);
    EXPECT_NEAR(std::abs(FrequencyResponse(c, 0.0, 100.0)), 1.0, kRoundoff) << fc;
    EXPECT_NEAR(std::abs(FrequencyResponse(c, fc, 100.0)), 1.0 / std::sqrt(2.0), kRoundoff) << fc;
    EXPECT_NEAR(std::abs(FrequencyResponse(c, 50.0, 100.0)), 0.0, kRoundoff) << fc;  // z = -1
  }
}

TEST(Butterworth, StepResponseSettlesToOne) {
  Biquad f(DesignButterworthLowPass2(5.0, 100.0));
  double y = 0, peak = 0;
  for (int n = 0; n < 200; ++n) {
    y = f.step(1.0);
    peak = std::max(peak, y);
  }
  EXPECT_NEAR(y, 1.0, 1e-9);
  // A second-order Butterworth overshoots by about 4.3 %.
  EXPECT_GT(peak, 1.03);
  EXPECT_LT(peak, 1.06);
}

TEST(Butterworth, ResetToSteadyStateHoldsTheInput) {
  Biquad f(DesignButterworthLowPass2(5.0, 100.0));
  f.reset(0.37);
  for (int n = 0; n < 10; ++n) EXPECT_NEAR(f.step(0.37), 0.37, kRoundoff);
}

TEST(Butterworth, RejectsCutoffAboveNyquist) {
  EXPECT_THROW(DesignButterworthLowPass2(50.0, 100.0), std::invalid_argument);
  EXPECT_THROW(DesignButterworthLowPass2(0.0, 100.0), std::invalid_argument);
}

TEST(FirstOrderLowPass, ExactForSteps) {
  // y[n] = 1 - exp(-2 pi fc n T) for a unit step applied from n = 1.
  const double fc = 2.0, fs = 100.0;
  FirstOrderLowPass f(fc, fs);
  for (int n = 1; n <= 100; ++n) {
    const double y = f.step(1.0);
    EXPECT_NEAR(y, 1.0 - std::exp(-2.0 * M_PI * fc * n / fs), kRoundoff) << n;
  }
  for (int n = 0; n < 1000; ++n) f.step(1.0);
  EXPECT_NEAR(f.step(1.0), 1.0, kRoundoff);
}

}  // namespace
}  // namespace tiplab

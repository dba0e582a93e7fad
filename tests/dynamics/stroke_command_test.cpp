#include "dynamics/stroke_command.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tiplab {
namespace {

// Each profile's stroke is the integral of its velocity and its acceleration the derivative:
// central differences with h = 1e-5 s agree to 1e-8 (h^2 times the third derivative).
void CheckConsistent(const StrokeCommand& c, double t_end) {
  const double h = 1e-5;
  for (double t = 0.013; t < t_end; t += 0.0371) {
    const StrokeSample a = c.at(t - h), b = c.at(t + h), m = c.at(t);
    EXPECT_NEAR((b.stroke - a.stroke) / (2 * h), m.rate, 1e-8) << c.describe() << " t=" << t;
    EXPECT_NEAR((b.rate - a.rate) / (2 * h), m.accel, 1e-6) << c.describe() << " t=" << t;
  }
}

TEST(StrokeCommand, SinusoidClosedForm) {
  const auto c = MakeSinusoidCommand(0.15, 1.0, 0.0);
  // Over a full period the stroke returns to zero; at half a period it peaks at 2 A / w.
  EXPECT_NEAR(c->at(1.0).stroke, 0.0, 1e-15);
  EXPECT_NEAR(c->at(0.5).stroke, 2 * 0.15 / (2 * M_PI), 1e-15);
  EXPECT_EQ(c->at(-0.2).stroke, 0.0);  // still before t = 0
  CheckConsistent(*c, 3.0);
}

TEST(StrokeCommand, FadedSinusoidStartsFromZeroAccelerationAndJoinsTheSinusoid) {
  const auto plain = MakeSinusoidCommand(0.15, 1.0, 0.0);
  const auto faded = MakeSinusoidCommand(0.15, 1.0, 0.0, 0.25);
  EXPECT_GT(plain->at(1e-9).accel, 0.9);            // the plain one jumps to A w at t = 0+
  EXPECT_NEAR(faded->at(1e-9).accel, 0.0, 1e-6);    // the faded one starts from zero
  CheckConsistent(*faded, 2.0);
  // After the fade the two velocities coincide; the strokes differ by the missing area.
  EXPECT_NEAR(faded->at(1.3).rate, plain->at(1.3).rate, 1e-15);
  const double lost = plain->at(0.25).stroke - faded->at(0.25).stroke;
  EXPECT_GT(lost, 0.0);
  EXPECT_NEAR(plain->at(1.7).stroke - faded->at(1.7).stroke, lost, 1e-12);
}

TEST(StrokeCommand, RampAndSeriesAreC1InVelocity) {
  const auto ramp = MakeRampCommand({0.0, 0.5, 1.5, 2.0}, {0.0, 0.1, 0.1, -0.05});
  CheckConsistent(*ramp, 2.5);
  EXPECT_NEAR(ramp->at(1.0).rate, 0.1, 1e-15);
  EXPECT_NEAR(ramp->at(0.5).accel, 0.0, 1e-12);  // smoothstep: zero acceleration at knots
  const auto series = MakeSeriesCommand({0.0, 0.3, 0.7, 1.0, 1.6}, {0.0, 0.05, -0.02, 0.04, 0.0});
  CheckConsistent(*series, 1.6);
}

}  // namespace
}  // namespace tiplab

namespace tiplab {
namespace {

// The extremes from extentOver against a dense sampling (an independent search): the sampled
// extremes may only fall short of the exact ones, by at most the stroke's change over half a
// sampling step (|v| max x dt / 2); 1e-12 covers rounding.
void CheckExtentAgainstSampling(const StrokeCommand& c, double t_end, double v_max) {
  const StrokeExtent e = c.extentOver(t_end);
  const int n = 20000;
  const double dt = t_end / n;
  double lo = 0, hi = 0;
  for (int k = 0; k <= n; ++k) {
    const double s = c.at(k * dt).stroke;
    lo = std::min(lo, s), hi = std::max(hi, s);
  }
  EXPECT_LE(e.min, lo + 1e-12) << c.describe();
  EXPECT_GE(e.max, hi - 1e-12) << c.describe();
  EXPECT_GE(e.min, lo - v_max * dt) << c.describe();
  EXPECT_LE(e.max, hi + v_max * dt) << c.describe();
  // The reported times give the reported values.
  EXPECT_DOUBLE_EQ(c.at(e.t_min).stroke, e.min);
  EXPECT_DOUBLE_EQ(c.at(e.t_max).stroke, e.max);
}

TEST(StrokeExtent, FindsThePeakThatAOneMillisecondGridAliases) {
  // 300 m/s at 1000 Hz, phase 0: on a 1 ms grid the stroke is a/w (1 - cos 2 pi k) = 0 at every
  // sample, while it peaks at 2 a / w = 0.0955 m half-way between them.
  const auto c = MakeSinusoidCommand(300.0, 1000.0, 0.0);
  for (int k = 0; k <= 10; ++k) EXPECT_NEAR(c->at(k * 1e-3).stroke, 0.0, 1e-12);
  const StrokeExtent e = c->extentOver(0.01);
  const double peak = 2 * 300.0 / (2 * M_PI * 1000.0);
  EXPECT_NEAR(e.max, peak, 1e-15);
  EXPECT_NEAR(e.t_max, 0.5e-3, 1e-15);
  EXPECT_NEAR(e.min, 0.0, 1e-15);
}

TEST(StrokeExtent, CostsNothingPerSecondOfRunTime) {
  // A billion seconds of a 1 Hz sinusoid: the closed-form extremes 0 and 2 a / w (a hang here
  // would hit the test's timeout).
  const auto c = MakeSinusoidCommand(0.1, 1.0, 0.0);
  const StrokeExtent e = c->extentOver(1e9);
  EXPECT_NEAR(e.max, 2 * 0.1 / (2 * M_PI), 1e-12);
  EXPECT_NEAR(e.min, 0.0, 1e-12);
}

TEST(StrokeExtent, AgreesWithDenseSamplingForEveryProfile) {
  CheckExtentAgainstSampling(*MakeSinusoidCommand(0.15, 1.0, 0.3), 3.0, 0.15);
  CheckExtentAgainstSampling(*MakeSinusoidCommand(-0.1, 2.5, 1.0, 0.7), 2.0, 0.1);
  CheckExtentAgainstSampling(*MakeSinusoidCommand(0.05, 3.0, 0.0, 3.0), 2.0, 0.05);  // ends in the fade
  CheckExtentAgainstSampling(*MakeRampCommand({0.0, 0.5, 1.5, 2.0}, {0.0, 0.1, -0.1, 0.05}), 2.5, 0.1);
  CheckExtentAgainstSampling(*MakeRampCommand({0.2, 0.4}, {0.1, -0.3}), 1.0, 0.3);
  CheckExtentAgainstSampling(
      *MakeSeriesCommand({0.0, 0.3, 0.7, 1.0, 1.6}, {0.0, 0.05, -0.02, 0.04, -0.01}), 2.0, 0.06);
  CheckExtentAgainstSampling(*MakeSeriesCommand({0.0, 0.1, 0.2, 0.3}, {0.2, -0.2, 0.2, -0.2}), 0.3, 0.3);
  const StrokeExtent hold = MakeHoldCommand()->extentOver(5.0);
  EXPECT_EQ(hold.min, 0.0);
  EXPECT_EQ(hold.max, 0.0);
}

}  // namespace
}  // namespace tiplab

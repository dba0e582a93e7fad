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

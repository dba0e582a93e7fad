// The complementary attitude filter of a raw IMU against closed forms.
#include "estimation/attitude_filter.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tiplab {
namespace {

// Specific force at rest with attitude R_WU = Ry(pitch) Rx(roll): f_U = R_UW (0, 0, g).
RawImuSample AtRest(double pitch, double roll) {
  const double g = 9.80665;
  RawImuSample s;
  s.present = true;
  s.specific_force = g * Eigen::Vector3d(-std::sin(pitch), std::sin(roll) * std::cos(pitch),
                                         std::cos(roll) * std::cos(pitch));
  return s;
}

TEST(AttitudeFilter, AtRestItReadsTheTiltOfGravity) {
  AttitudeFilter f(1.0, 0.01);
  ImuSample x;
  for (int k = 0; k < 10; ++k) x = f.step(AtRest(0.17, -0.05));
  // atan2 of the exact components: rounding only.
  EXPECT_NEAR(x.pitch, 0.17, 1e-12);
  EXPECT_NEAR(x.roll, -0.05, 1e-12);
  EXPECT_EQ(x.pitch_rate, 0.0);
}

TEST(AttitudeFilter, AGyroStepIsFollowedAtOnceAndGravityPullsBackWithTau) {
  // Level, then a constant pitch rate w with the accelerometer still reading level (a
  // disturbance): the pitch is the first-order response x_k = a (x_{k-1} + T w), a = tau/(tau+T).
  const double tau = 0.5, t = 0.01, w = 0.2, a = tau / (tau + t);
  AttitudeFilter f(tau, t);
  RawImuSample s = AtRest(0, 0);
  f.step(s);
  s.angular_rate = Eigen::Vector3d(0, w, 0);
  double expect = 0;
  for (int k = 0; k < 1000; ++k) {
    expect = a * (expect + t * w);
    const ImuSample x = f.step(s);
    ASSERT_NEAR(x.pitch, expect, 1e-12) << k;
    EXPECT_NEAR(x.pitch_rate, w, 1e-12);
  }
  // The steady state a T w / (1 - a) = tau w.
  EXPECT_NEAR(expect, tau * w, 1e-3);
}

}  // namespace
}  // namespace tiplab

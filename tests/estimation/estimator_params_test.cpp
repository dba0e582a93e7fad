#include "estimation/estimator_params.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"

namespace tiplab {
namespace {

EstimatorParams Parse(const std::string& text) {
  return ReadEstimatorParams(ParseYamlString(text, "params.yaml").asMap());
}

TEST(EstimatorParams, EmptyMapGivesTheDefaults) {
  const EstimatorParams p = Parse("{}");
  EXPECT_EQ(p.sample_period, 0.01);
  EXPECT_EQ(p.scope_mode, ScopeMode::kKinematic);
  EXPECT_EQ(p.filter, FilterType::kButterworth2);
  EXPECT_EQ(p.kalman.jerk_psd, 1.0);
}

TEST(EstimatorParams, ReadsEveryKey) {
  const EstimatorParams p = Parse(R"(
sample_period: 0.005
warning_threshold: 0.2
accel_source: measured
rotational_inertia: true
differentiation: {method: savitzky_golay, window: 9, order: 3}
scope: {mode: fixed, fixed: 0.02}
filter: {type: first_order, cutoff_hz: 3.0}
kalman: {jerk_psd: 2.0, length_sigma: 2.0e-4, stroke_accel_sigma: 0.3, joint_accel_sigma: 1.5,
         use_accel: false, use_imu: true, rotational_inertia: false}
)");
  EXPECT_EQ(p.sample_period, 0.005);
  EXPECT_EQ(p.warning_threshold, 0.2);
  EXPECT_EQ(p.accel_source, AccelSource::kMeasured);
  EXPECT_TRUE(p.rotational_inertia);
  EXPECT_EQ(p.differentiation.method, DiffMethod::kSavitzkyGolay);
  EXPECT_EQ(p.differentiation.window, 9);
  EXPECT_EQ(p.differentiation.order, 3);
  EXPECT_EQ(p.scope_mode, ScopeMode::kFixed);
  EXPECT_EQ(p.scope_fixed, 0.02);
  EXPECT_EQ(p.filter, FilterType::kFirstOrder);
  EXPECT_EQ(p.cutoff_hz, 3.0);
  EXPECT_EQ(p.kalman.jerk_psd, 2.0);
  EXPECT_EQ(p.kalman.length_sigma, 2.0e-4);
  EXPECT_EQ(p.kalman.stroke_accel_sigma, 0.3);
  EXPECT_EQ(p.kalman.joint_accel_sigma, 1.5);
  EXPECT_FALSE(p.kalman.use_accel);
  EXPECT_TRUE(p.kalman.use_imu);
  EXPECT_FALSE(p.kalman.rotational_inertia);
}

TEST(EstimatorParams, UnknownKeyIsAnErrorWithItsLine) {
  try {
    Parse("sample_period: 0.01\nfilter: {type: butterworth2, cutof_hz: 5}\n");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::ContainsRegex("params.yaml:2:.*cutof_hz"));
  }
}

TEST(EstimatorParams, BadChoiceAndCutoffAboveNyquistAreErrors) {
  EXPECT_THROW(Parse("scope: {mode: loose}"), InputError);
  EXPECT_THROW(Parse("filter: {cutoff_hz: 60}"), InputError);
  EXPECT_THROW(Parse("sample_period: -1"), InputError);
  EXPECT_THROW(Parse("differentiation: {method: savitzky_golay, window: 3, order: 3}"),
               InputError);
}

}  // namespace
}  // namespace tiplab

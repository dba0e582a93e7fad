#include "estimation/estimator_params.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"
#include "estimation/estimator_factory.h"

namespace tiplab {
namespace {

// Every section (the registry's estimators accept subsets of them).
constexpr unsigned kAll = kParamWarning | kParamAccelSource | kParamDifferentiation |
                          kParamRotationalInertia | kParamScope | kParamFilter | kParamKalman;

EstimatorParams Parse(const std::string& text, double sample_period = 0.01) {
  return ReadEstimatorParams(ParseYamlString(text, "params.yaml").asMap(), sample_period, "test",
                             kAll);
}
EstimatorParams ParseFor(const std::string& name, const std::string& text) {
  return ReadParamsFor(name, ParseYamlString(text, "params.yaml").asMap(), 0.01);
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
warning: {threshold: 0.2, hysteresis: 0.05, debounce: 0.1}
accel_source: measured
rotational_inertia: true
differentiation: {method: savitzky_golay, window: 9, order: 3}
scope: {mode: fixed, fixed: 0.02}
filter: {type: first_order, cutoff_hz: 3.0}
kalman: {jerk_psd: 2.0, length_sigma: 2.0e-4, stroke_accel_sigma: 0.3, joint_accel_sigma: 1.5,
         use_accel: false, use_imu: true, rotational_inertia: false, use_gyro_rates: true,
         gyro_rate_sigma: 0.02, attitude_time_constant: 2.0}
)", 0.005);
  EXPECT_EQ(p.sample_period, 0.005);
  EXPECT_EQ(p.warning.threshold, 0.2);
  EXPECT_EQ(p.warning.hysteresis, 0.05);
  EXPECT_EQ(p.warning.debounce, 0.1);
  EXPECT_TRUE(p.kalman.use_gyro_rates);
  EXPECT_EQ(p.kalman.gyro_rate_sigma, 0.02);
  EXPECT_EQ(p.kalman.attitude_time_constant, 2.0);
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
    Parse("accel_source: measured\nfilter: {type: butterworth2, cutof_hz: 5}\n");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::ContainsRegex("params.yaml:2:.*cutof_hz"));
  }
}

TEST(EstimatorParams, BadChoiceAndCutoffAboveNyquistAreErrors) {
  EXPECT_THROW(Parse("scope: {mode: loose}"), InputError);
  EXPECT_THROW(Parse("filter: {cutoff_hz: 60}"), InputError);
  // The Nyquist check uses the sample period passed in: 30 Hz is fine at 100 Hz, not at 50 Hz.
  EXPECT_NO_THROW(Parse("filter: {cutoff_hz: 30}", 0.01));
  EXPECT_THROW(Parse("filter: {cutoff_hz: 30}", 0.02), InputError);
  // The sample period is the sensors', not a key.
  EXPECT_THROW(Parse("sample_period: 0.01"), InputError);
  EXPECT_THROW(Parse("kalman: {base_rocking: true}"), InputError);
  EXPECT_THROW(Parse("differentiation: {method: savitzky_golay, window: 3, order: 3}"),
               InputError);
}

// Each estimator reads only its own keys: a key meant for another one is an error that names
// the estimator, the key and its line.
TEST(EstimatorParams, AKeyForAnotherEstimatorIsAnError) {
  EXPECT_NO_THROW(ParseFor("sczmp", "filter: {cutoff_hz: 10}\nscope: {mode: fixed}"));
  EXPECT_NO_THROW(ParseFor("kalman_zmp", "kalman: {jerk_psd: 2}\nwarning: {threshold: 0.2}"));
  EXPECT_NO_THROW(ParseFor("cog", "warning: {debounce: 0.05}"));
  const std::pair<const char*, const char*> wrong[] = {
      {"zmp", "accel_source: measured\nfilter: {cutoff_hz: 10}"},
      {"cog", "accel_source: measured"},
      {"kalman_zmp", "scope: {mode: none}"},
      {"sczmp", "kalman: {jerk_psd: 2}"}};
  for (const auto& [name, text] : wrong) {
    try {
      ParseFor(name, text);
      FAIL() << name;
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), ::testing::ContainsRegex(std::string("params.yaml:[12]:.*not a "
                                                                 "parameter of estimator '") +
                                                     name + "'"));
    }
  }
  EXPECT_THROW(LookUpEstimator("kalman"), std::invalid_argument);
}

}  // namespace
}  // namespace tiplab

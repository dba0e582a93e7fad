// RegisterEstimator: the door for estimators defined outside the project (an installed-package
// program, a plug-in). Its own test program: registering changes the process's registry.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>

#include "estimation/estimator_factory.h"
#include "model/model_loader.h"

namespace tiplab {
namespace {

using ::testing::HasSubstr;

// A fixed answer, to tell it from every built-in estimator.
class FixedPoint final : public Estimator {
 public:
  Estimate update(const SensorSample& s) override {
    Estimate e;
    e.time = s.time;
    e.valid = true;
    e.point = {0.125, -0.25};
    return e;
  }
  void reset() override {}
  const char* name() const override { return "fixed_point"; }
};

EstimatorEntry FixedEntry(const std::string& name) {
  EstimatorEntry e;
  e.name = name;
  e.param_sections = kParamWarning;
  e.make = [](const ExcavatorKinematics&, const EstimatorParams&) {
    return std::unique_ptr<Estimator>(new FixedPoint());
  };
  return e;
}

std::string ThrowMessage(const EstimatorEntry& e) {
  try {
    RegisterEstimator(e);
  } catch (const std::invalid_argument& ex) {
    return ex.what();
  }
  return "(no exception)";
}

TEST(EstimatorRegistry, RegisteredEstimatorIsFoundMadeAndListedAfterTheBuiltIns) {
  const std::size_t built_in = EstimatorNames().size();
  const EstimatorEntry* cog = &LookUpEstimator("cog");
  RegisterEstimator(FixedEntry("fixed_point"));
  ASSERT_EQ(EstimatorNames().size(), built_in + 1);
  EXPECT_EQ(EstimatorNames().back(), "fixed_point");
  EXPECT_EQ(&LookUpEstimator("cog"), cog) << "entries must not move when one is added";
  EXPECT_EQ(LookUpEstimator("fixed_point").param_sections, kParamWarning);
  const ExcavatorKinematics kin(LoadModel(std::string(TIPLAB_SOURCE_DIR) + "/models/paper_scale.yaml"));
  auto est = MakeEstimator("fixed_point", EstimatorParams{}, kin);
  SensorSample s;
  s.time = 0.5;
  const Estimate e = est->update(s);
  EXPECT_EQ(e.time, 0.5);
  EXPECT_EQ(e.point.x(), 0.125);
  EXPECT_EQ(e.point.y(), -0.25);
  // Registering the same name twice is refused.
  EXPECT_THAT(ThrowMessage(FixedEntry("fixed_point")), HasSubstr("'fixed_point' is already registered"));
}

TEST(EstimatorRegistry, ABuiltInNameCannotBeTakenAgain) {
  EXPECT_THAT(ThrowMessage(FixedEntry("sczmp")), HasSubstr("estimator 'sczmp' is already registered"));
}

TEST(EstimatorRegistry, NamesMustBeLowerCaseIdentifiers) {
  for (const char* bad : {"", "Cog", "1st", "my-est", "my est", "est!"}) {
    EXPECT_THAT(ThrowMessage(FixedEntry(bad)), HasSubstr("is not a lower-case identifier")) << bad;
  }
}

TEST(EstimatorRegistry, AnEntryWithoutFactoryIsRefused) {
  EstimatorEntry e = FixedEntry("no_factory");
  e.make = nullptr;
  EXPECT_THAT(ThrowMessage(e), HasSubstr("'no_factory' has no factory"));
  EXPECT_THROW(LookUpEstimator("no_factory"), std::invalid_argument);
}

}  // namespace
}  // namespace tiplab

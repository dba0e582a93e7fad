// The isolated CVODE as the excavator's integrator (integrator.method: cvode) on the paper's
// Table 3 inputs (first 0.5 s), in each force-free and force-driven drive mode.
#include <gtest/gtest.h>

#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "common/input_error.h"
#include "common/yaml_reader.h"
#include "model/model_loader.h"
#include "validation/integrator_check.h"

namespace tiplab {
namespace {

using validation::MaxCopDifference;
using validation::PaperTable3Scenario;

ExcavatorModel PaperModel() {
  return LoadModel(std::string(TIPLAB_SOURCE_DIR) + "/models/paper_scale.yaml");
}

double TotalMass(const ExcavatorSystem& sys) {
  double m = 0;
  for (double mi : sys.kinematics().masses()) m += mi;
  return m;
}

Scenario ReadPaperScenarioWith(const std::string& from, const std::string& to,
                               const ExcavatorModel& m) {
  std::ifstream in(std::string(TIPLAB_SOURCE_DIR) +
                   "/experiments/scenarios/paper_table3_stable.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  s.replace(s.find(from), from.size(), to);
  return ReadScenario(ParseYamlString(s, "scenario.yaml").asMap().getMap("scenario"), m);
}

TEST(ExcavatorCvode, ScenarioKeysAreStrict) {
  const ExcavatorModel m = PaperModel();
  const Scenario sc = ReadPaperScenarioWith(
      "method: rk_merson", "method: cvode, max_steps: 500", m);
  EXPECT_EQ(sc.integrator.method, IntegratorMethod::kCvode);
  EXPECT_EQ(sc.integrator.max_steps, 500);
  EXPECT_STREQ(IntegratorName(sc.integrator.method), "cvode");
  try {
    ReadPaperScenarioWith("method: rk_merson", "method: cvodes", m);
    FAIL() << "an unknown method was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cvode"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ReadPaperScenarioWith("method: rk_merson", "method: cvode, max_steps: 0", m),
               InputError);
  EXPECT_FALSE(
      ReadPaperScenarioWith("method: rk_merson", "method: cvode, project: false", m)
          .integrator.project);
  // Simbody's integrators always project.
  EXPECT_THROW(
      ReadPaperScenarioWith("method: rk_merson", "method: rk_merson, project: false", m),
      InputError);
}

class CvodeAgreement : public ::testing::TestWithParam<DriveMode> {};

// CVODE against RK-Merson, both at accuracy 1e-8: the CoP trajectories agree to 1e-5 m
// (measured with interpolated outputs: 3.1e-6 m kinematic, 3.0e-6 servo, 2.2e-7 hydraulic);
// Newton's law, ZMP = CoP and loop closure hold on CVODE's (projected) records to the bounds
// of tests/dynamics.
TEST_P(CvodeAgreement, CopMatchesRungeKuttaMersonAndPhysicsHolds) {
  const ExcavatorModel m = PaperModel();
  const double acc = 1e-8;
  const Scenario rk_sc =
      PaperTable3Scenario(m, GetParam(), IntegratorMethod::kRungeKuttaMerson, acc, 0.5);
  const Scenario cv_sc = PaperTable3Scenario(m, GetParam(), IntegratorMethod::kCvode, acc, 0.5);
  const ExcavatorSystem rk_sys(m, rk_sc), cv_sys(m, cv_sc);
  const SimulationResult rk = Simulate(rk_sys);
  const SimulationResult cv = Simulate(cv_sys);
  ASSERT_TRUE(rk.ok) << rk.failure;
  ASSERT_TRUE(cv.ok) << cv.failure;
  ASSERT_EQ(rk.records.size(), cv.records.size());
  const double diff = MaxCopDifference(cv.records, rk.records);
  std::cout << DriveModeName(GetParam()) << ": max CoP difference " << diff << " m; CVODE "
            << cv.stats.steps_taken << " steps, " << cv.stats.realizations << " rhs, "
            << cv.stats.error_test_failures << " error-test failures; RK-Merson "
            << rk.stats.steps_taken << " steps\n";
  EXPECT_LT(diff, 1e-5);
  EXPECT_GT(cv.stats.steps_taken, 0);
  EXPECT_GE(cv.stats.realizations, cv.stats.steps_taken);
  EXPECT_GT(cv.stats.projections, 0);
  const double weight = TotalMass(cv_sys) * cv_sc.gravity;
  for (const TruthRecord& r : cv.records) {
    EXPECT_LT(r.newton_residual, 1e-10 * weight) << "t = " << r.t;
    if (r.contact_force_G.z() > 0.05 * weight) {
      EXPECT_NEAR(r.zmp_G.x(), r.cop_G.x(), 1e-9) << "t = " << r.t;
      EXPECT_NEAR(r.zmp_G.y(), r.cop_G.y(), 1e-9) << "t = " << r.t;
    }
    EXPECT_LT(r.constraint_error, 1e-8) << "t = " << r.t;
  }
}

INSTANTIATE_TEST_SUITE_P(Drives, CvodeAgreement,
                         ::testing::Values(DriveMode::kKinematic, DriveMode::kServo,
                                           DriveMode::kHydraulic),
                         [](const ::testing::TestParamInfo<DriveMode>& p) { return std::string(DriveModeName(p.param)); });

// A CVODE failure (too few internal steps per output interval) ends the run as a failure with
// its time and reason; the records made before it are kept.
TEST(ExcavatorCvode, FailureKeepsPartialRecords) {
  // On a soft mat (1e8 Pa/m) the kinematic Table 3 case tips near 2 s; the rocking on the front
  // rows needs more internal steps per 5 ms interval than the start does: 60 suffice until the
  // interval near 1.57 s (measured).
  ExcavatorModel m = PaperModel();
  m.ground.type = GroundType::kElastic;
  m.ground.stiffness = 1e8;
  m.ground.exponent = 1.0;
  m.ground.damping = 20.0;
  Scenario sc = PaperTable3Scenario(m, DriveMode::kKinematic, IntegratorMethod::kCvode, 1e-8, 2.5,
                                    0.0, 200);
  sc.integrator.max_steps = 60;
  const ExcavatorSystem sys(m, sc);
  const SimulationResult res = Simulate(sys);
  ASSERT_FALSE(res.ok);
  std::cout << "failure: " << res.failure << "; " << res.records.size() << " records kept\n";
  EXPECT_NE(res.failure.find("at t = "), std::string::npos);
  EXPECT_NE(res.failure.find("CV_TOO_MUCH_WORK"), std::string::npos) << res.failure;
  ASSERT_GT(res.records.size(), 10u);
  EXPECT_LT(res.records.back().t, sc.duration);
  EXPECT_GT(res.stats.steps_taken, 0);
}

}  // namespace
}  // namespace tiplab

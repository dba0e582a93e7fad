// The RK-Merson output path (src/dynamics/simulate.cpp): every record interpolated into one
// persistent State by the stepper itself must be bit-identical to Simbody's own interpolation,
// which copies the whole advanced State per output. The second formulation is Simbody's code.
#include <gtest/gtest.h>

#include <cstring>
#include <utility>

#include "dynamics/simulate.h"
#include "dynamics_test_util.h"

namespace tiplab {
namespace {

using testing::ParseScenario;
using testing::ScenarioText;

// Bit equality (not ==): -0 against +0 or a NaN would be a difference of the path too.
bool Same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void ExpectSameRecord(const TruthRecord& a, const TruthRecord& b) {
  const auto check = [&](const char* what, double x, double y) {
    EXPECT_TRUE(Same(x, y)) << what << " at t = " << a.t << ": " << x << " vs " << y;
  };
  check("t", a.t, b.t);
  for (int i = 0; i < 2; ++i) {
    check("cop_G", a.cop_G[i], b.cop_G[i]);
    check("zmp_G", a.zmp_G[i], b.zmp_G[i]);
  }
  for (int i = 0; i < 3; ++i) {
    check("contact_force_G", a.contact_force_G[i], b.contact_force_G[i]);
    check("p_GUo", a.p_GUo[i], b.p_GUo[i]);
    check("cylinder force", a.cylinders[i].force, b.cylinders[i].force);
    for (int k = 0; k < kNumBodies; ++k) check("com_acc_G", a.com_acc_G[k][i], b.com_acc_G[k][i]);
  }
  check("pitch", a.pitch, b.pitch);
  check("roll", a.roll, b.roll);
  // The plastic soil's elastic energy depends on its memory (a discrete variable, not in y).
  check("potential_energy", a.potential_energy, b.potential_energy);
  check("constraint_error", a.constraint_error, b.constraint_error);
}

// The same run through Simbody's interpolation (first) and the stepper's own (second).
std::pair<SimulationResult, SimulationResult> BothPaths(const ExcavatorModel& m,
                                                        const std::string& scenario) {
  const ExcavatorSystem sys(m, ParseScenario(scenario, m));
  SimulateControl simbody;
  simbody.simbody_interpolation = true;
  SimulationResult ref = Simulate(sys, {}, simbody);
  return {std::move(ref), Simulate(sys)};
}

// The paper's Table 4 inputs on plastic soil (envelope memory raised at every step), hydraulic
// drive with its pressure states, 1 kHz records. After a short settling the machine is still
// sinking in and pitching forward (0.5 deg at t = 0, 3 deg near 0.09 s): a stop tilt of 3 deg
// ends the run at the first record past it, mid-step, and the tip-over time is that record's
// time in both paths (an earlier version of the stepper gave the integrator's step end).
TEST(ReportPath, RecordsAndTipTimeEqualSimbodysInterpolation) {
  const ExcavatorModel soil = testing::PaperWithGround(
      "{type: soil, name: lete_sand, damping: 20.0, friction: {model: bristle, damping_time: 0.005}}");
  const std::string commands =
      "    boom: {type: sinusoid, amplitude: 0.160, frequency: 1.0, phase_deg: 0}\n"
      "    arm: {type: sinusoid, amplitude: 0.125, frequency: 1.0, phase_deg: 0}\n"
      "    bucket: {type: sinusoid, amplitude: 0.030, frequency: 1.0, phase_deg: 0}\n";
  const std::string text = ScenarioText("hydraulic", "[0.020, 0.025, 0.020]", 0.25, 0.05, 1000,
                                        1e-6, commands) +
                           "stop_tilt_deg: 3\n";
  const auto [ref, own] = BothPaths(soil, text);
  ASSERT_TRUE(ref.ok) << ref.failure;
  ASSERT_TRUE(own.ok) << own.failure;
  ASSERT_GT(ref.tipover_time, 0.0) << "the stop tilt must end the run";
  ASSERT_EQ(own.records.size(), ref.records.size());
  EXPECT_GT(own.records.size(), 20u);
  for (std::size_t i = 0; i < own.records.size(); ++i) ExpectSameRecord(own.records[i], ref.records[i]);
  EXPECT_TRUE(Same(own.tipover_time, ref.tipover_time)) << own.tipover_time << " vs " << ref.tipover_time;
  EXPECT_TRUE(Same(own.tipover_time, own.records.back().t));
  EXPECT_EQ(own.stats.steps_taken, ref.stats.steps_taken);
  EXPECT_EQ(own.stats.steps_attempted, ref.stats.steps_attempted);
  // Simbody realizes its interpolated outputs inside the integrator; the stepper, outside.
  EXPECT_LT(own.stats.realizations, ref.stats.realizations);
}

// A step limit fails at the same output time with the same message in both paths.
TEST(ReportPath, AStepLimitFailsAtTheSameTime) {
  const ExcavatorModel floor = testing::BundledModel("paper_scale");
  // Rigid floor at rest: steps of about 0.8 ms. 3 steps fail while settling (0.02 s), 40 in the
  // first output interval (0.1 s), 200 not at all.
  for (const int max_steps : {3, 40, 200}) {
    std::string text = ScenarioText("kinematic", "[0.020, 0.025, 0.020]", 0.3, 0.02, 10, 1e-6);
    const auto at = text.find('}', text.find("integrator: {"));
    ASSERT_NE(at, std::string::npos) << text;
    text.insert(at, ", max_steps: " + std::to_string(max_steps));
    const auto [ref, own] = BothPaths(floor, text);
    EXPECT_EQ(own.ok, max_steps == 200) << max_steps << ": " << own.failure;
    EXPECT_EQ(own.record_count, std::size_t{max_steps == 3 ? 0u : max_steps == 40 ? 1u : 4u}) << max_steps;
    EXPECT_EQ(own.ok, ref.ok) << max_steps;
    EXPECT_EQ(own.failure, ref.failure) << max_steps;
    EXPECT_EQ(own.record_count, ref.record_count) << max_steps;
  }
}

}  // namespace
}  // namespace tiplab

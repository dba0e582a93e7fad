// What the simulation does with the paper's inputs, how its drives track, and how it fails.
#include <gtest/gtest.h>

#include <cmath>

#include "dynamics/simulate.h"
#include "dynamics_test_util.h"

namespace tiplab {
namespace {

using testing::BundledModel;
using testing::ParseScenario;
using testing::ScenarioText;

std::string PaperCommands(double boom, double arm, double bucket) {
  return "    boom: {type: sinusoid, amplitude: " + testing::Num(boom) +
         ", frequency: 1.0, phase_deg: 0}\n    arm: {type: sinusoid, amplitude: " +
         testing::Num(arm) + ", frequency: 1.0, phase_deg: 0}\n    bucket: {type: sinusoid, "
         "amplitude: " + testing::Num(bucket) + ", frequency: 1.0, phase_deg: 0}\n";
}

// Tracking of the stroke reference by each force drive on the paper's Table 3 inputs, until
// the machine tips: servo within 2.5 mm (its stiffness and a 20 Hz reference filter), the
// hydraulic drive within 0.5 mm (feed-forward plus stroke feedback).
TEST(SimulationBehaviour, DrivesTrackTheirCommands) {
  const ExcavatorModel m = BundledModel("paper_scale");
  for (const auto& [drive, bound] : {std::pair<const char*, double>{"servo", 2.5e-3},
                                     std::pair<const char*, double>{"hydraulic", 5e-4}}) {
    const Scenario sc = ParseScenario(
        ScenarioText(drive, "[0.020, 0.025, 0.020]", 1.5, 0.3, 200, 1e-6,
                     PaperCommands(0.150, 0.120, 0.025)), m);
    const ExcavatorSystem sys(m, sc);
    const SimulationResult res = Simulate(sys);
    ASSERT_TRUE(res.ok) << res.failure;
    double worst = 0;
    for (const TruthRecord& r : res.records) {
      for (int i = 0; i < 3; ++i) {
        const double stroke = r.cylinders[i].length - m.cylinders[i].length_min;
        worst = std::max(worst, std::abs(stroke - r.cylinders[i].stroke_ref));
      }
    }
    EXPECT_LT(worst, bound) << drive;
    EXPECT_GT(worst, 0.0) << drive;  // a force drive cannot be exact
  }
}

// The paper reports Table 3 as stable and Table 4 as tipping. On the documented default
// assumptions (1 Hz: the only frequencies at which its velocity amplitudes fit the scale
// cylinders' strokes are >= 0.62 Hz) the verdict is the ground's: on the bundled rigid floor both
// tables stand (the base pitches less than 1 deg); on a soft mat (1e8 Pa/m) both tip, Table 4
// first. This test pins down what the model does; docs/ground-truth.md gives the other grounds.
TEST(SimulationBehaviour, PaperInputsStandOnTheFloorAndTipOnASoftMat) {
  const ExcavatorModel floor = BundledModel("paper_scale");
  ASSERT_EQ(floor.ground.type, GroundType::kRigid);
  const ExcavatorModel mat = testing::PaperWithGround(
      "{type: elastic, stiffness: 1.0e8, exponent: 1.0, damping: 20.0, friction: {model: bristle, "
      "coefficient: 0.6, stiction_length: 1.0e-4, damping_time: 0.005}}");
  double tip[2];
  const double amp[2][3] = {{0.150, 0.120, 0.025}, {0.160, 0.125, 0.030}};
  for (int k = 0; k < 2; ++k) {
    const std::string text = ScenarioText("kinematic", "[0.020, 0.025, 0.020]", 3.0, 1.0, 100,
                                          1e-6, PaperCommands(amp[k][0], amp[k][1], amp[k][2]));
    {
      const ExcavatorSystem sys(floor, ParseScenario(text, floor));
      const SimulationResult res = Simulate(sys);
      ASSERT_TRUE(res.ok) << res.failure;
      EXPECT_LT(res.tipover_time, 0.0) << "table " << 3 + k;
      double pitch = 0;
      for (const TruthRecord& r : res.records) pitch = std::max(pitch, std::abs(r.pitch));
      EXPECT_LT(pitch, 1.0 * M_PI / 180) << "table " << 3 + k;
    }
    const ExcavatorSystem sys(mat, ParseScenario(text, mat));
    const SimulationResult res = Simulate(sys);
    ASSERT_TRUE(res.ok) << res.failure;
    tip[k] = res.tipover_time;
    EXPECT_GT(res.tipover_time, 0.0) << "table " << 3 + k;
    EXPECT_FALSE(res.records.back().rear_edge_loaded) << "table " << 3 + k;
  }
  // The stronger Table 4 inputs tip it no later (1.981 against 1.987 s at 1 kHz records; the
  // same 10 ms record here).
  EXPECT_LE(tip[1], tip[0]);
}

TEST(SimulationBehaviour, StrokeOutsideItsLimitsIsAnInputErrorNamingTheKey) {
  const ExcavatorModel m = BundledModel("paper_scale");
  try {
    ParseScenario(ScenarioText("hydraulic", "[0.020, 0.025, 0.200]", 1.0, 0.0, 100, 1e-6), m);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("posture.strokes: bucket stroke 0.2 m outside its limits"),
              std::string::npos) << e.what();
  }
  try {
    ParseScenario(ScenarioText("hydraulic", "[0.060, 0.025, 0.020]", 1.0, 0.0, 100, 1e-6,
                               PaperCommands(0.150, 0.120, 0.025)), m);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("commands.boom: the commanded boom stroke reaches"),
              std::string::npos) << e.what();
  }
}

// An integrator that cannot meet its accuracy above its minimum step fails with the time and
// the reason, and keeps every record made before.
TEST(SimulationBehaviour, IntegratorFailureKeepsPartialOutput) {
  const ExcavatorModel m = BundledModel("paper_scale");
  std::string text = ScenarioText("hydraulic", "[0.020, 0.025, 0.020]", 1.0, 0.0, 100, 1e-10,
                                  PaperCommands(0.150, 0.120, 0.025));
  text.replace(text.find("accuracy: "), 0, "min_step: 0.002, ");
  const Scenario sc = ParseScenario(text, m);
  const ExcavatorSystem sys(m, sc);
  const SimulationResult res = Simulate(sys);
  EXPECT_FALSE(res.ok);
  EXPECT_NE(res.failure.find("at t = "), std::string::npos) << res.failure;
  // With no settling the run starts at t = -0 (the state's time is -settle_time): never shown.
  EXPECT_EQ(res.failure.find("t = -0 "), std::string::npos) << res.failure;
  EXPECT_FALSE(res.records.empty());  // the record at t = 0 at least
  EXPECT_EQ(res.record_count, res.records.size());
}

}  // namespace
}  // namespace tiplab

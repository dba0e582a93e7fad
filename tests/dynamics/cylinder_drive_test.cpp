// The drive registry and each drive's law on hand-built states (no Simbody integration).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "dynamics/drive_registry.h"
#include "dynamics/hydraulic_cylinder.h"
#include "dynamics_test_util.h"

namespace tiplab {
namespace {

using testing::BundledModel;
using testing::ParseScenario;
using testing::ScenarioText;

// Commands that move every cylinder: sinusoids of stroke rate (amplitudes in m/s).
const char* kMovingCommands =
    "    boom: {type: sinusoid, amplitude: 0.05, frequency: 1.0, phase_deg: 0}\n"
    "    arm: {type: sinusoid, amplitude: 0.04, frequency: 1.0, phase_deg: 0}\n"
    "    bucket: {type: sinusoid, amplitude: 0.01, frequency: 1.0, phase_deg: 0}\n";
const char* kStrokes = "[0.020, 0.025, 0.020]";

// A drive built as the system builds it, with made-up holding forces.
struct Built {
  ExcavatorModel model;
  Scenario scenario;
  ExcavatorKinematics kin;
  std::unique_ptr<CylinderDrive> drive;
  static constexpr std::array<double, 3> kHold = {1500.0, -800.0, 250.0};  // [N]
  Built(const std::string& name, const std::string& commands)
      : model(BundledModel("paper_scale")),
        scenario(ParseScenario(ScenarioText(name, kStrokes, 1.0, 0.0, 100, 1e-6, commands), model)),
        kin(model),
        drive(MakeDrive(scenario.drive, DriveSetup{model, scenario, kin, kHold})) {}
};

TEST(DriveRegistry, EveryRegisteredDriveRoundTripsThroughTheScenarioKey) {
  const ExcavatorModel m = BundledModel("paper_scale");
  ASSERT_FALSE(RegisteredDrives().empty());
  for (const DriveEntry& d : RegisteredDrives()) {
    const Scenario sc = ParseScenario(ScenarioText(d.name, kStrokes, 1.0, 0.0, 100, 1e-6), m);
    EXPECT_STREQ(DriveModeName(sc.drive), d.name);
    EXPECT_TRUE(sc.drive == DriveMode::Named(d.name)) << d.name;
  }
  EXPECT_EQ(DriveNames().size(), RegisteredDrives().size());
}

TEST(DriveRegistry, BuiltInDrivesAreRegisteredWithTheirAction) {
  using A = CylinderDrive::Action;
  const std::pair<DriveMode, A> expected[] = {{DriveMode::kKinematic, A::kMotion},
                                              {DriveMode::kServo, A::kForce},
                                              {DriveMode::kHydraulic, A::kForce},
                                              {DriveMode::kPassive, A::kNone}};
  for (const auto& [mode, action] : expected) {
    EXPECT_TRUE(DriveMode::Named(mode.name()) == mode) << mode.name();
    EXPECT_EQ(Built(mode.name(), "").drive->action(), action) << mode.name();
  }
  EXPECT_TRUE(DriveMode::kServo != DriveMode::kHydraulic);
}

TEST(DriveRegistry, UnknownDriveIsAnInputErrorWithItsPlace) {
  const ExcavatorModel m = BundledModel("paper_scale");
  // ScenarioText puts `drive:` on line 5; its value starts in column 8.
  try {
    ParseScenario(ScenarioText("electric", kStrokes, 1.0, 0.0, 100, 1e-6), m);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::StartsWith(
                              "scenario.yaml:5:8: drive: unknown value 'electric' (expected one "
                              "of: kinematic, servo, hydraulic, passive)"));
  }
  EXPECT_THROW(DriveMode::Named("electric"), std::invalid_argument);
}

// F = F_hold + k (z_f - s) + c (w (s_ref - z_f) - ds/dt), w = 2 pi bandwidth, mid-stroke (no
// cushion); dz_f/dt = w (s_ref - z_f).
TEST(ServoDrive, ForceAndRatesMatchTheirClosedForm) {
  const Built b("servo", kMovingCommands);
  const CylinderDrive& d = *b.drive;
  ASSERT_EQ(d.statesPerCylinder(), 1);
  const double t = 0.3, zf = 0.036, stroke = 0.027, rate = 0.004;
  for (int i = 0; i < 3; ++i) {
    const CylinderParams& c = b.model.cylinders[i];
    ASSERT_EQ(CushionForce(c, stroke, rate), 0.0);  // mid-stroke
    double z0;
    d.initialStates(i, &z0);
    EXPECT_EQ(z0, b.scenario.initial_stroke[i]);
    const double s_ref = b.scenario.initial_stroke[i] + b.scenario.commands[i]->at(t).stroke;
    ASSERT_GT(std::abs(s_ref - zf), 1e-3);  // the filter term matters
    const double w = 2 * M_PI * c.servo_bandwidth_hz;
    const double expected = Built::kHold[i] + c.servo_stiffness * (zf - stroke) +
                            c.servo_damping * (w * (s_ref - zf) - rate);
    // Round-off of a sum of terms up to ~1e4 N.
    const double kTol = 1e-9;
    EXPECT_NEAR(d.force(i, CylinderMotion{t, stroke, rate}, &zf), expected, kTol) << i;
    double zf_dot;
    d.stateRates(i, CylinderMotion{t, stroke, rate}, &zf, &zf_dot);
    const double kRateTol = 1e-12;  // [m/s]: round-off of w (s_ref - z_f) ~ 1
    EXPECT_NEAR(zf_dot, w * (s_ref - zf), kRateTol) << i;
    CylinderReading r;
    d.readStates(i, &zf, &r);
    EXPECT_EQ(r.stroke_filtered, zf);
  }
}

// The hydraulic drive starts from the pressures that hold the posture: at the initial stroke,
// at rest, its force is the holding force, and its readings are the pressures in Pa.
TEST(HydraulicDrive, InitialStatesHoldThePostureAndReadInPascal) {
  const Built b("hydraulic", "");
  const CylinderDrive& d = *b.drive;
  ASSERT_EQ(d.statesPerCylinder(), 3);
  const double ps = b.model.hydraulics.supply_pressure;
  for (int i = 0; i < 3; ++i) {
    double z[3];
    d.initialStates(i, z);
    EXPECT_EQ(z[0], 0.0);  // spool centred
    const double stroke = b.scenario.initial_stroke[i];
    // Pressures are scaled by the supply pressure (~1e7 Pa): the force keeps ~1e-15 of p A.
    const double kTol = 1e-6;  // [N]
    EXPECT_NEAR(d.force(i, CylinderMotion{0.0, stroke, 0.0}, z), Built::kHold[i], kTol) << i;
    CylinderReading r;
    d.readStates(i, z, &r);
    EXPECT_EQ(r.spool, 0.0);
    EXPECT_EQ(r.p1, z[1] * ps);
    EXPECT_EQ(r.p2, z[2] * ps);
    const HydraulicState x{r.spool, r.p1, r.p2};
    EXPECT_NEAR(HydraulicForce(b.model.cylinders[i], x, stroke, 0), Built::kHold[i], kTol);
    EXPECT_GT(std::min(r.p1, r.p2), 0.0);
  }
}

// The kinematic drive's joint angle gives back the commanded length through the forward map
// L(q), and its rate the commanded stroke rate: L(q(t)) = length_min + s_ref(t),
// dL/dq * qd = ds_ref/dt.
TEST(KinematicDrive, PrescribedJointsReproduceTheCommandedStrokes) {
  const Built b("kinematic", kMovingCommands);
  const CylinderDrive& d = *b.drive;
  EXPECT_EQ(d.statesPerCylinder(), 0);
  for (double t : {0.0, 0.13, 0.4, 0.77}) {
    for (int i = 0; i < 3; ++i) {
      const JointSample j = d.prescribedJoint(i, t);
      const LengthDerivatives l = b.kin.cylinderJoint(static_cast<CylinderId>(i)).lengthAt(j.q);
      const StrokeSample c = b.scenario.commands[i]->at(t);
      const double kTol = 1e-12;  // [m, m/s]: the inverse is exact to round-off
      const double l_ref =
          b.model.cylinders[i].length_min + b.scenario.initial_stroke[i] + c.stroke;
      EXPECT_NEAR(l.length, l_ref, kTol) << i << " at " << t;
      EXPECT_NEAR(l.d1 * j.qd, c.rate, kTol) << i << " at " << t;
    }
  }
}

}  // namespace
}  // namespace tiplab

// Physics checks of the Simbody ground truth against independent calculations.
#include <gtest/gtest.h>

#include <cmath>

#include "dynamics/simulate.h"
#include "dynamics_test_util.h"

namespace tiplab {
namespace {

using testing::BundledModel;
using testing::ParseScenario;
using testing::ScenarioText;

double TotalMass(const ExcavatorSystem& sys) {
  double m = 0;
  for (double mi : sys.kinematics().masses()) m += mi;
  return m;
}

// Static equilibrium: after settling, the total normal force is the weight and the CoP is the
// ground projection of the mass centre (force and moment balance of the whole machine).
void CheckStatic(const std::string& model_name, const std::string& strokes, double cop_tol,
                 double settle) {
  const ExcavatorModel m = BundledModel(model_name);
  const Scenario sc = ParseScenario(ScenarioText("kinematic", strokes, 0.01, settle, 100, 1e-8), m);
  const ExcavatorSystem sys(m, sc);
  const SimulationResult res = Simulate(sys);
  ASSERT_TRUE(res.ok) << res.failure;
  const TruthRecord& r = res.records.back();
  const double weight = TotalMass(sys) * sc.gravity;
  // 3e-6 relative: the integrator's position error (about 1e-12 m at accuracy 1e-8) against the
  // rigid ground's 1 um static sinkage (measured 1.07e-6 on the scale model; it was below 1e-6
  // at 10 um); the residual rocking after 2 s of a damped settle is far below that.
  constexpr double kWeightRel = 3e-6;
  EXPECT_NEAR(r.contact_force_G.z() / weight, 1.0, kWeightRel) << model_name << " " << strokes;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  for (int i = 0; i < kNumBodies; ++i) com += sys.kinematics().masses()[i] * r.com_G[i];
  com /= TotalMass(sys);
  EXPECT_NEAR(r.cop_G.x(), com.x(), cop_tol) << model_name << " " << strokes;
  EXPECT_NEAR(r.cop_G.y(), com.y(), cop_tol) << model_name << " " << strokes;
}

TEST(GroundTruth, StaticEquilibriumPaperModelSeveralPostures) {
  // 0.05 mm: the bound for the scale model.
  for (const char* strokes : {"[0.020, 0.025, 0.020]", "[0.060, 0.010, 0.040]", "[0.005, 0.060, 0.005]"}) {
    CheckStatic("paper_scale", strokes, 5e-5, 2.0);
  }
}

TEST(GroundTruth, StaticEquilibriumFullSizeModel) {
  // 1 mm on a 4.5 m track: the same relative bound as 0.05 mm on the scale model's 0.2 m.
  for (const char* strokes : {"[0.6, 0.7, 0.5]", "[1.0, 0.3, 0.8]"}) {
    CheckStatic("full_size", strokes, 1e-3, 4.0);
  }
}

// The paper's stable inputs (Table 3), servo drive: every record obeys Newton's law, the ZMP from
// the motion of all bodies equals the contact CoP, loops stay closed, and Simbody's joint angles
// equal the kinematics library's angles for the cylinder lengths measured between the pins.
TEST(GroundTruth, PaperMotionNewtonZmpLoopClosureAndKinematics) {
  const ExcavatorModel m = BundledModel("paper_scale");
  const std::string cmd =
      "    boom: {type: sinusoid, amplitude: 0.150, frequency: 1.0, phase_deg: 0}\n"
      "    arm: {type: sinusoid, amplitude: 0.120, frequency: 1.0, phase_deg: 0}\n"
      "    bucket: {type: sinusoid, amplitude: 0.025, frequency: 1.0, phase_deg: 0}\n";
  const Scenario sc =
      ParseScenario(ScenarioText("servo", "[0.020, 0.025, 0.020]", 1.0, 0.2, 200, 1e-6, cmd), m);
  const ExcavatorSystem sys(m, sc);
  const SimulationResult res = Simulate(sys);
  ASSERT_TRUE(res.ok) << res.failure;
  const double weight = TotalMass(sys) * sc.gravity;
  const ExcavatorKinematics& kin = sys.kinematics();
  for (const TruthRecord& r : res.records) {
    // Newton: rounding of sums of O(weight) terms; 1e-10 of the weight.
    EXPECT_LT(r.newton_residual, 1e-10 * weight) << "t = " << r.t;
    // Same wrench, two formulations: differences are rounding divided by F_z.
    if (r.contact_force_G.z() > 0.05 * weight) {
      EXPECT_NEAR(r.zmp_G.x(), r.cop_G.x(), 1e-9) << "t = " << r.t;
      EXPECT_NEAR(r.zmp_G.y(), r.cop_G.y(), 1e-9) << "t = " << r.t;
    }
    EXPECT_LT(r.constraint_error, 1e-8) << "t = " << r.t;
    CylinderState cyl;
    for (int i = 0; i < 3; ++i) cyl.length[i] = r.cylinders[i].length;
    const auto joints = kin.jointsFromCylinders(cyl);
    ASSERT_TRUE(joints.ok()) << joints.reason;
    // Two formulations of the same geometry (Simbody's body frames, the pin triangles and the
    // four-bar): 1e-9 rad, above the 1e-10 loop-closure tolerance's effect on the angles.
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(joints.value.q[j], r.joints.q[j], 1e-9) << "joint " << j << " t = " << r.t;
    }
  }
}

// The kinematic drive's actuator force, read back from the motion multipliers, equals the
// static holding force from virtual work on the kinematics library's Jacobians.
TEST(GroundTruth, KinematicDriveForceMatchesVirtualWork) {
  const ExcavatorModel m = BundledModel("full_size");
  const Scenario sc =
      ParseScenario(ScenarioText("kinematic", "[0.6, 0.7, 0.5]", 0.01, 4.0, 100, 1e-8), m);
  const ExcavatorSystem sys(m, sc);
  const SimulationResult res = Simulate(sys);  // settled on the ground, mechanism at rest
  ASSERT_TRUE(res.ok) << res.failure;
  const auto& cyl = res.records.back().cylinders;
  // Independent: F_j = -(sum_i m_i g . dp_i/dq_j) / (dL_j/dq_j), with U level at rest.
  const ExcavatorKinematics& kin = sys.kinematics();
  CylinderState lengths;
  for (int i = 0; i < 3; ++i) lengths.length[i] = m.cylinders[i].length_min + sc.initial_stroke[i];
  const MechanismState js = kin.jointsFromCylinders(lengths).value;
  const Link links[5] = {Link::kBoom, Link::kArm, Link::kBucket, Link::kRocker, Link::kConnectingLink};
  Eigen::Vector3d q_gen = Eigen::Vector3d::Zero();
  for (int i = 0; i < 5; ++i) {
    q_gen += kin.masses()[2 + i] * kin.comJacobian(links[i], js).transpose() *
             Eigen::Vector2d(0, -sc.gravity);
  }
  const double angle[3] = {js.q[0], js.q[1], js.rocker};
  for (int i = 0; i < 3; ++i) {
    double dl = kin.cylinderJoint(static_cast<CylinderId>(i)).lengthAt(angle[i]).d1;
    if (i == 2) dl *= js.rocker_per_bucket;
    const double expected = -q_gen[i] / dl;
    // Settled: the base tilts by the ground's static sinkage (about 1e-3 rad), which turns
    // gravity in S; 1e-2 relative covers it.
    EXPECT_NEAR(cyl[i].force, expected, 1e-2 * std::abs(expected)) << "cylinder " << i;
  }
}

// With friction, contact damping and cylinders off, mechanical energy (kinetic + gravity +
// ground elastic) is conserved; the machine's front falls and rocks on the ground.
TEST(GroundTruth, EnergyConservedWithoutDissipation) {
  const ExcavatorModel m = BundledModel("paper_scale");
  const Scenario sc = ParseScenario(ScenarioText("passive", "[0.020, 0.025, 0.020]", 0.5, 0.0,
                                                 100, 1e-9, "", "friction: false, damping: false"),
                                    m);
  const ExcavatorSystem sys(m, sc);
  const SimulationResult res = Simulate(sys);
  ASSERT_TRUE(res.ok) << res.failure;
  const double e0 = res.records.front().kinetic_energy + res.records.front().potential_energy;
  double max_ke = 0;
  for (const TruthRecord& r : res.records) {
    // Integrator accuracy 1e-9 over 0.5 s: the drift stays below 1e-5 J, against kinetic
    // energies up to about 23 J (docs/validation.md measures 8e-9 J for RK-Merson).
    EXPECT_NEAR(r.kinetic_energy + r.potential_energy, e0, 1e-5) << "t = " << r.t;
    max_ke = std::max(max_ke, r.kinetic_energy);
  }
  EXPECT_GT(max_ke, 0.1);  // the test must actually move something
}

// Contact damping and friction only take energy out. With the regularised friction strictly
// (integration error bound as above). The bristle friction is not strictly passive: its
// capacity follows the normal load, so loading a deflected bristle adds energy without work;
// what it can add is bounded by the energy the bristles can hold, mu W s0 / 2 = 0.01 J here.
TEST(GroundTruth, DissipationNeverAddsEnergy) {
  const ExcavatorModel regularised = testing::PaperWithGround(
      "{type: rigid, friction: {model: regularised, coefficient: 0.6, transition_velocity: 0.005}}");
  const ExcavatorModel bristle = BundledModel("paper_scale");
  ASSERT_EQ(bristle.ground.friction.model, FrictionModel::kBristle);
  const double bristle_bound = 0.6 * bristle.totalMass() * 9.81 * 1e-4 / 2;
  for (const auto& [m, bound] : {std::pair<const ExcavatorModel*, double>{&regularised, 1e-5},
                                 std::pair<const ExcavatorModel*, double>{&bristle, bristle_bound}}) {
    const Scenario sc =
        ParseScenario(ScenarioText("passive", "[0.020, 0.025, 0.020]", 0.5, 0.0, 100, 1e-8), *m);
    const ExcavatorSystem sys(*m, sc);
    const SimulationResult res = Simulate(sys);
    ASSERT_TRUE(res.ok) << res.failure;
    double prev = res.records.front().kinetic_energy + res.records.front().potential_energy;
    double rise = 0;
    for (const TruthRecord& r : res.records) {
      const double e = r.kinetic_energy + r.potential_energy;
      rise = std::max(rise, e - prev);
      prev = std::min(prev, e);
    }
    EXPECT_LE(rise, bound) << FrictionModelName(m->ground.friction.model);
  }
}

}  // namespace
}  // namespace tiplab

// The load-sensing estimator's math against hand computations (no ground truth): the cylinder
// force from two pressures, the external wrench solve against a known point force, the whole
// estimator on a payload held by the pressures virtual work gives (a second formulation: the
// kinematics' mass-centre Jacobians), and its registry entry's strict parameters.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "common/input_error.h"
#include "estimation/estimation_test_support.h"
#include "estimation/estimator_factory.h"
#include "estimation/load_sensing_estimator.h"
#include "estimation/load_wrench.h"
#include "estimation/point_mass_zmp.h"

namespace tiplab {
namespace {

using testing_support::LengthAt;

ExcavatorModel PaperModel() {
  return LoadModel(std::string(TIPLAB_SOURCE_DIR) + "/models/paper_scale.yaml");
}

MechanismState PoseAt(const ExcavatorKinematics& kin, const Eigen::Vector3d& fractions) {
  CylinderState c;
  for (int k = 0; k < 3; ++k) c.length[k] = LengthAt(kin.model(), k, fractions[k]);
  const auto s = kin.jointsFromCylinders(c);
  EXPECT_TRUE(s.ok()) << s.reason;
  return s.value;
}

TEST(LoadSensing, CylinderForceFromTwoPressuresAndTheSealFriction) {
  // Bore 25 mm, rod 12 mm: A_cap = pi 0.025^2 / 4, A_rod = pi (0.025^2 - 0.012^2) / 4.
  const double a_cap = M_PI * 0.025 * 0.025 / 4, a_rod = M_PI * (0.025 * 0.025 - 0.012 * 0.012) / 4;
  EXPECT_NEAR(a_cap, 4.908739e-4, 1e-9);
  EXPECT_NEAR(a_rod, 3.777765e-4, 1e-9);
  const SealFrictionModel f{5.0, 20.0, 0.005};
  // 100 bar cap, 20 bar rod, extending at 10 mm/s: friction 5 tanh(2) + 20 * 0.01 = 5.0200 N.
  const double expected = 1.0e7 * 4.908739e-4 - 2.0e6 * 3.777765e-4 - (5 * std::tanh(2.0) + 0.2);
  EXPECT_NEAR(expected, 4908.739 - 755.553 - 5.020138, 1e-3);  // hand: 4148.166 N
  // 1e-3 N: the areas above are rounded to 1e-10 m^2 (1e-3 N at 1e7 Pa).
  EXPECT_NEAR(CylinderForceFromPressures(1.0e7, 2.0e6, a_cap, a_rod, f, 0.01), expected, 1e-3);
  // Retracting, the friction changes sign; without friction only the pressures count.
  EXPECT_NEAR(CylinderForceFromPressures(1.0e7, 2.0e6, a_cap, a_rod, f, -0.01),
              4908.739 - 755.553 + 5.020138, 1e-3);
  EXPECT_EQ(CylinderForceFromPressures(1.0e7, 2.0e6, a_cap, a_rod, SealFrictionModel{}, 0.3),
            1.0e7 * a_cap - 2.0e6 * a_rod);
}

TEST(LoadSensing, TheWrenchSolveRecoversAPointForceOnTheBucket) {
  const ExcavatorModel m = PaperModel();
  const ExcavatorKinematics kin(m);
  const AttachmentLoad load(kin);
  for (const Eigen::Vector3d& f : {Eigen::Vector3d(0.5, 0.5, 0.5), Eigen::Vector3d(0.2, 0.8, 0.3),
                                   Eigen::Vector3d(0.9, 0.1, 0.7)}) {
    const MechanismState s = PoseAt(kin, f);
    // Pivots by the forward kinematics (link frames), not by load_wrench's rotations.
    const Eigen::Vector2d piv[3] = {m.pins.boom_foot,
                                    kin.pointOnLink(Link::kBoom, m.pins.arm_pivot, s),
                                    kin.pointOnLink(Link::kArm, m.pins.bucket_pivot, s)};
    Eigen::Vector2d mine[3];
    load.pivots(s, mine);
    for (int j = 0; j < 3; ++j) EXPECT_LT((mine[j] - piv[j]).norm(), 1e-12);
    // A force (30, -50) N at the bucket tip: Q_j = (P - p_j) x F by hand.
    const Eigen::Vector2d p = kin.bucketTip(s), force(30.0, -50.0);
    Eigen::Vector3d q;
    for (int j = 0; j < 3; ++j) q[j] = Cross(p - piv[j], force);
    PlanarWrench w;
    ASSERT_TRUE(load.solve(s, q, ExternalLoad::kGeneral, 0.0, &w));
    // 1e-9: a 3x3 solve of O(1) conditioning at these poses, forces of O(100) N.
    EXPECT_NEAR(w.fx, 30.0, 1e-9);
    EXPECT_NEAR(w.fz, -50.0, 1e-9);
    EXPECT_NEAR(w.m0, Cross(p, force), 1e-9);
    // A vertical force is recovered by the vertical model too (consistent rows: exact).
    const Eigen::Vector2d weight(0.0, -20.0);
    for (int j = 0; j < 3; ++j) q[j] = Cross(p - piv[j], weight);
    ASSERT_TRUE(load.solve(s, q, ExternalLoad::kVertical, 0.0, &w));
    EXPECT_EQ(w.fx, 0.0);
    EXPECT_NEAR(w.fz, -20.0, 1e-9);
    EXPECT_NEAR(w.m0, p.x() * -20.0, 1e-9);
    // Its ZMP sums: the ground carries the weight at the tip's x in U (swing 0):
    // fz = 20 N, mx = x_U 20 N, x_U = swing axis + x_S.
    const WrenchInU u = ExternalWrenchInU(m, w, 0.0);
    EXPECT_NEAR(u.sums.fz, 20.0, 1e-12);
    EXPECT_NEAR(u.sums.mx, (m.swing.axis_x + p.x()) * 20.0, 1e-9);
    EXPECT_NEAR(u.sums.my, m.mechanism_y * 20.0, 1e-9);
    // Swung by 90 deg the tip's lever is along y of U.
    const WrenchInU v = ExternalWrenchInU(m, w, M_PI / 2);
    EXPECT_NEAR(v.sums.my, (p.x()) * 20.0, 1e-9);
  }
}

// A payload held still by the pressures that virtual work with the loaded model gives: the
// load-sensing estimate is the loaded machine's CoG (statics, exact); the CoG and ZMP
// estimators, whose model has an empty bucket, are off by the payload moment.
TEST(LoadSensing, AStaticPayloadHeldByItsPressuresGivesTheLoadedCog) {
  const ExcavatorModel m = PaperModel();
  const double mp = 1.0;
  const Eigen::Vector3d p_ref(0.52, 0.0, 0.07);  // payload in S at the reference pose
  ExcavatorModel loaded = m;
  loaded.bucket.mass = m.bucket.mass + mp;
  loaded.bucket.com = (m.bucket.mass * m.bucket.com + mp * p_ref) / loaded.bucket.mass;
  const ExcavatorKinematics kin(m), kin_p(loaded);
  const Eigen::Vector3d fr(0.6, 0.7, 0.4);
  const MechanismState s = PoseAt(kin_p, fr);
  // Holding forces: F_j dL_j/dq_j + sum_i m_i g . dp_i/dq_j = 0 (the comJacobian route).
  Eigen::Vector3d gen = Eigen::Vector3d::Zero();
  const Link links[kNumLinks] = {Link::kBoom, Link::kArm, Link::kBucket, Link::kRocker,
                                 Link::kConnectingLink};
  for (Link l : links) {
    gen += kin_p.masses()[BodySlot(l)] * kin_p.comJacobian(l, s).transpose() *
           Eigen::Vector2d(0, -kStandardGravity);
  }
  const double angle[3] = {s.q[0], s.q[1], s.rocker};
  SensorSample sample;
  sample.has_pressures = true;
  sample.has_swing_rates = true;
  for (int k = 0; k < 3; ++k) {
    const CylinderJoint& j = kin_p.cylinderJoint(static_cast<CylinderId>(k));
    sample.length[k] = j.lengthAt(angle[k]).length;
    const double dl = j.lengthAt(angle[k]).d1 * (k == 2 ? s.rocker_per_bucket : 1.0);
    const double f = -gen[k] / dl;
    const CylinderParams& c = m.cylinders[k];
    sample.pressure_cap[k] = f > 0 ? f / c.area_cap() : 0.0;
    sample.pressure_rod[k] = f < 0 ? -f / c.area_rod() : 0.0;
  }
  const Eigen::Vector3d com_G = kin_p.calcCentreOfMass(s, SwingState{});
  const Eigen::Vector3d com = kin.calcCentreOfMass(s, SwingState{});
  // The payload moment by hand: x_true - x_G = m_p (x_p - x_G) / (M + m_p), x_p the payload's x
  // in U at this pose.
  const Eigen::Vector2d pp = kin.pointOnLink(Link::kBucket, PlanePoint(p_ref.x(), p_ref.z()), s);
  const double x_p = m.swing.axis_x + pp.x();
  const double moment_shift = mp * (x_p - com.x()) / (m.totalMass() + mp);
  EXPECT_NEAR(com_G.x() - com.x(), moment_shift, 1e-12);
  ASSERT_GT(moment_shift, 0.01);  // the case is worth testing: 1 kg moves the CoP by > 10 mm
  for (const char* dyn : {"static", "motion"}) {
    for (const char* load : {"general", "vertical"}) {
      EstimatorParams p = ReadParamsFor(
          "load_sensing",
          ParseYamlString(std::string("load_sensing: {dynamics: ") + dyn + ", load: " + load + "}",
                          "p.yaml").asMap(),
          0.01);
      auto est = MakeEstimator("load_sensing", p, kin);
      Estimate e;
      for (int i = 0; i < 10; ++i) {
        sample.time = 0.01 * i;
        e = est->update(sample);
      }
      ASSERT_TRUE(e.valid);
      // 1e-9 m: statics in two formulations (Jacobian columns by link frames here, by
      // unit accelerations in the estimator), round-off only.
      EXPECT_NEAR(e.point.x(), com_G.x(), 1e-9) << dyn << " " << load;
      EXPECT_NEAR(e.point.y(), com_G.y(), 1e-9) << dyn << " " << load;
      const auto* ls = dynamic_cast<const LoadSensingEstimator*>(est.get());
      ASSERT_NE(ls, nullptr);
      EXPECT_NEAR(ls->lastWrench().fz, -mp * kStandardGravity, 1e-8);
      EXPECT_NEAR(ls->lastWrench().fx, 0.0, 1e-8);
    }
  }
  for (const char* name : {"cog", "zmp"}) {
    auto est = MakeEstimator(name, EstimatorParams{}, kin);
    Estimate e;
    for (int i = 0; i < 10; ++i) {
      sample.time = 0.01 * i;
      e = est->update(sample);
    }
    EXPECT_NEAR(com_G.x() - e.point.x(), moment_shift, 1e-9) << name;
  }
}

TEST(LoadSensing, WithoutPressuresTheEstimateIsInvalid) {
  const ExcavatorModel m = PaperModel();
  const ExcavatorKinematics kin(m);
  auto est = MakeEstimator("load_sensing", EstimatorParams{}, kin);
  SensorSample s;
  for (int k = 0; k < 3; ++k) s.length[k] = LengthAt(m, k, 0.5);
  EXPECT_FALSE(est->update(s).valid);
}

TEST(LoadSensing, TheRegistryReadsItsKeysStrictly) {
  const auto parse = [](const std::string& name, const std::string& text) {
    return ReadParamsFor(name, ParseYamlString(text, "params.yaml").asMap(), 0.01);
  };
  const EstimatorParams p = parse(
      "load_sensing",
      "load_sensing: {friction: none, load: vertical, dynamics: static, filter: first_order,\n"
      "               cutoff_hz: 3.0, min_sine: 0.2}\nrotational_inertia: true");
  EXPECT_FALSE(p.load_sensing.friction_model);
  EXPECT_EQ(p.load_sensing.load, ExternalLoad::kVertical);
  EXPECT_FALSE(p.load_sensing.dynamics);
  EXPECT_TRUE(p.load_sensing.filter_enabled);
  EXPECT_EQ(p.load_sensing.filter, FilterType::kFirstOrder);
  EXPECT_EQ(p.load_sensing.cutoff_hz, 3.0);
  EXPECT_EQ(p.load_sensing.min_sine, 0.2);
  // A wrong estimator key: the registry lists the known names, load_sensing among them.
  try {
    LookUpEstimator("load_sensng");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("unknown estimator 'load_sensng'"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("load_sensing"));
  }
  // Its section for another estimator, another's section for it, unknown keys, bad values.
  const std::pair<const char*, const char*> errors[] = {
      {"zmp", "load_sensing: {load: general}"},
      {"load_sensing", "kalman: {jerk_psd: 2}"},
      {"load_sensing", "scope: {mode: none}"},
      {"load_sensing", "load_sensing: {cutof_hz: 2}"},
      {"load_sensing", "load_sensing: {load: lateral}"},
      {"load_sensing", "load_sensing: {filter: butterworth2, cutoff_hz: 60}"},
      {"load_sensing", "load_sensing: {cutoff_hz: -1}"},
      {"load_sensing", "load_sensing: {min_sine: 1.5}"},
      {"load_sensing", "load_sensing: {friction: .nan}"}};
  for (const auto& [name, text] : errors) {
    try {
      parse(name, text);
      FAIL() << name << ": " << text;
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), ::testing::ContainsRegex("params.yaml:1:")) << text;
    }
  }
}

}  // namespace
}  // namespace tiplab

#include "kinematics/excavator_kinematics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "kinematics/finite_difference.h"
#include "model/model_loader.h"

namespace tiplab {
namespace {

using namespace tiplab::testing;

// Round trips length -> angle -> length (and angle -> length -> angle): each step is a well
// conditioned law of cosines or circle intersection inside the validated stroke; 1e-12 m (rad)
// is a few thousand ulp of the full-size machine's 4 m cylinders.
constexpr double kRoundTripTol = 1e-12;
// Positions computed by hand in the test with other formulas than the library's (explicit
// cos/sin, other operation order): rounding of a few operations on coordinates up to 9 m.
constexpr double kHandPositionTol = 1e-12;
// One quantity computed two ways inside the library from the same rounded inputs (J qd against
// the velocity, J qdd + Jdot qd against the acceleration, two orders of a mass sum), relative
// to its scale: rounding of a few dozen operations.
constexpr double kIdentityRelTol = 1e-12;
// A sum of three angles, as the library forms it: one or two roundings of values below 2 rad.
constexpr double kAngleSumTol = 1e-15;

ExcavatorModel Load(const std::string& file) {
  return LoadModel(std::string(TIPLAB_SOURCE_DIR) + "/models/" + file);
}

// Explicit counter-clockwise rotation of a side-plane vector, written out independently of the
// library's Rotate().
Eigen::Vector2d RotByHand(const Eigen::Vector2d& v, double a) {
  return Eigen::Vector2d(std::cos(a) * v.x() - std::sin(a) * v.y(),
                         std::sin(a) * v.x() + std::cos(a) * v.y());
}

// A mechanism state from cylinder lengths at the given fractions of each stroke.
MechanismState AtStrokeFractions(const ExcavatorKinematics& kin, const Eigen::Vector3d& f) {
  CylinderState c;
  for (int i = 0; i < kNumCylinders; ++i) {
    const CylinderParams& p = kin.model().cylinder(static_cast<CylinderId>(i));
    c.length[i] = p.length_min + f[i] * p.stroke_range();
  }
  const auto s = kin.jointsFromCylinders(c);
  EXPECT_TRUE(s.ok()) << s.reason;
  return s.value;
}

// Poses spread over the workspace: every combination of 15 %, 50 % and 85 % of each stroke.
std::vector<MechanismState> SpreadPoses(const ExcavatorKinematics& kin) {
  std::vector<MechanismState> out;
  for (const double a : {0.15, 0.5, 0.85})
    for (const double b : {0.15, 0.5, 0.85})
      for (const double c : {0.15, 0.5, 0.85}) out.push_back(AtStrokeFractions(kin, {a, b, c}));
  return out;
}

// The same pose with joint rates and accelerations, the linkage completed to match.
MechanismState WithMotion(const ExcavatorKinematics& kin, MechanismState s) {
  s.qd = Eigen::Vector3d(0.3, -0.4, 0.5);     // [rad/s], a brisk dig cycle
  s.qdd = Eigen::Vector3d(-0.7, 0.6, 1.1);    // [rad/s^2]
  const auto full = kin.completeLinkage(s);
  EXPECT_TRUE(full.ok()) << full.reason;
  return full.value;
}

MechanismState AtJoints(const ExcavatorKinematics& kin, const Eigen::Vector3d& q) {
  MechanismState s;
  s.q = q;
  const auto full = kin.completeLinkage(s);
  EXPECT_TRUE(full.ok()) << full.reason;
  return full.value;
}

class Kinematics : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override { model_ = Load(GetParam()); }
  ExcavatorModel model_;
};

TEST_P(Kinematics, LengthAngleLengthRoundTripOverTheWholeStroke) {
  const ExcavatorKinematics kin(model_);
  // Every combination of 21 lengths per cylinder, ends of each stroke included.
  constexpr int kSamples = 21;
  int checked = 0;
  for (int a = 0; a < kSamples; ++a) {
    for (int b = 0; b < kSamples; ++b) {
      for (int c = 0; c < kSamples; ++c) {
        CylinderState cyl;
        const int idx[3] = {a, b, c};
        for (int i = 0; i < kNumCylinders; ++i) {
          const CylinderParams& p = model_.cylinder(static_cast<CylinderId>(i));
          cyl.length[i] = p.length_min + p.stroke_range() * idx[i] / (kSamples - 1.0);
        }
        const auto joints = kin.jointsFromCylinders(cyl);
        ASSERT_TRUE(joints.ok()) << cyl.length.transpose() << ": " << joints.reason;
        const auto back = kin.cylindersFromJoints(joints.value);
        ASSERT_TRUE(back.ok()) << back.reason;
        for (int i = 0; i < kNumCylinders; ++i) {
          ASSERT_NEAR(back.value.length[i], cyl.length[i], kRoundTripTol)
              << CylinderName(static_cast<CylinderId>(i)) << " at " << cyl.length.transpose();
        }
        // And the angles back again.
        const auto again = kin.jointsFromCylinders(back.value);
        ASSERT_TRUE(again.ok());
        for (int i = 0; i < 3; ++i) ASSERT_NEAR(again.value.q[i], joints.value.q[i], kRoundTripTol);
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, kSamples * kSamples * kSamples);
}

TEST_P(Kinematics, RatesAndAccelerationsRoundTrip) {
  const ExcavatorKinematics kin(model_);
  // Rates relative to their size: a product of reciprocal derivatives, a few ulp each; 1e-11
  // allows the larger transmission ratios near the ends of the bucket stroke.
  constexpr double kRateRoundTripTol = 1e-11;
  constexpr int kSamples = 201;
  for (int i = 0; i < kNumCylinders; ++i) {
    const CylinderParams& p = model_.cylinder(static_cast<CylinderId>(i));
    for (int k = 0; k < kSamples; ++k) {
      CylinderState cyl = kin.cylindersFromJoints(MechanismState{}).value;
      cyl.length[i] = p.length_min + p.stroke_range() * k / (kSamples - 1.0);
      cyl.rate = Eigen::Vector3d(0.05, -0.04, 0.03) * p.stroke_range();   // [m/s]
      cyl.accel = Eigen::Vector3d(-0.2, 0.3, 0.25) * p.stroke_range();    // [m/s^2]
      const auto joints = kin.jointsFromCylinders(cyl);
      ASSERT_TRUE(joints.ok()) << joints.reason;
      const auto back = kin.cylindersFromJoints(joints.value);
      ASSERT_TRUE(back.ok()) << back.reason;
      const double scale = cyl.rate.norm() + cyl.accel.norm();
      EXPECT_LE((back.value.rate - cyl.rate).norm(), kRateRoundTripTol * scale);
      EXPECT_LE((back.value.accel - cyl.accel).norm(), kRateRoundTripTol * scale);
    }
  }
}

TEST_P(Kinematics, JointDerivativesMatchCentralDifferences) {
  const ExcavatorKinematics kin(model_);
  const CylinderState ref = kin.cylindersFromJoints(MechanismState{}).value;
  for (int i = 0; i < kNumCylinders; ++i) {
    const auto id = static_cast<CylinderId>(i);
    const CylinderParams& p = model_.cylinder(id);
    const double stroke = p.stroke_range();
    // The joint this cylinder drives (the bucket through the four-bar), and the linkage angles.
    const auto angles_at = [&](double len) {
      CylinderState c = ref;
      c.length[i] = len;
      const MechanismState s = kin.jointsFromCylinders(c).value;
      return Eigen::Vector3d(s.q[i], s.rocker, s.link);
    };
    SweepComparison d1[3] = {{std::string(CylinderName(id)) + " dq/dL", kFirstDerivativeTol},
                             {"d rocker/dL", kFirstDerivativeTol},
                             {"d link/dL", kFirstDerivativeTol}};
    SweepComparison d2[3] = {{std::string(CylinderName(id)) + " d2q/dL2", kSecondDerivativeTol},
                             {"d2 rocker/dL2", kSecondDerivativeTol},
                             {"d2 link/dL2", kSecondDerivativeTol}};
    constexpr int kSamples = 41;
    for (int k = 0; k < kSamples; ++k) {
      const double len = p.length_min + stroke * (0.001 + 0.998 * k / (kSamples - 1.0));
      // Unit stroke rate, zero acceleration: qd = dq/dL and qdd = d2q/dL2.
      CylinderState c = ref;
      c.length[i] = len;
      c.rate.setZero();
      c.accel.setZero();
      c.rate[i] = 1.0;
      const auto s = kin.jointsFromCylinders(c);
      ASSERT_TRUE(s.ok()) << s.reason;
      const Eigen::Vector3d an1(s.value.qd[i], s.value.rocker_d, s.value.link_d);
      const Eigen::Vector3d an2(s.value.qdd[i], s.value.rocker_dd, s.value.link_dd);
      const Eigen::Vector3d fd1 = CentralFirst(angles_at, len, kFirstDerivativeStep * stroke);
      const Eigen::Vector3d fd2 = CentralSecond(angles_at, len, kSecondDerivativeStep * stroke);
      const std::string where = "L = " + std::to_string(len);
      // Rocker and link move only with the bucket cylinder.
      const int rows = i == 2 ? 3 : 1;
      for (int r = 0; r < rows; ++r) {
        d1[r].add(an1[r], fd1[r], where);
        d2[r].add(an2[r], fd2[r], where);
      }
    }
    for (int r = 0; r < (i == 2 ? 3 : 1); ++r) {
      EXPECT_TRUE(d1[r].check());
      EXPECT_TRUE(d2[r].check());
    }
  }
}

TEST_P(Kinematics, CylinderDerivativesMatchCentralDifferences) {
  const ExcavatorKinematics kin(model_);
  for (const MechanismState& base : SpreadPoses(kin)) {
    for (int k = 0; k < 3; ++k) {
      const auto lengths_at = [&](double x) {
        MechanismState s = base;
        s.q[k] = x;
        return kin.cylindersFromJoints(s).value.length;
      };
      MechanismState unit = base;
      unit.qd.setZero();
      unit.qdd.setZero();
      unit.qd[k] = 1.0;  // so rate = dL/dq_k and accel = d2L/dq_k^2
      const auto c = kin.cylindersFromJoints(unit);
      ASSERT_TRUE(c.ok()) << c.reason;
      const Eigen::Vector3d fd1 = CentralFirst(lengths_at, base.q[k], kFirstDerivativeStep);
      const Eigen::Vector3d fd2 = CentralSecond(lengths_at, base.q[k], kSecondDerivativeStep);
      // Normwise over the three cylinders (the other two do not move: both sides are 0).
      EXPECT_LE((c.value.rate - fd1).norm(), kFirstDerivativeTol * fd1.norm()) << "joint " << k;
      EXPECT_LE((c.value.accel - fd2).norm(), kSecondDerivativeTol * fd2.norm()) << "joint " << k;
    }
  }
}

TEST_P(Kinematics, ForwardKinematicsMatchesHandRotationOfThePinTable) {
  const ExcavatorKinematics kin(model_);
  const MechanismPins& pin = model_.pins;
  // Boom alone, raised by 0.3 rad: the arm pivot B3 turns about the boom foot A1.
  const double boom = 0.3;
  const MechanismState s1 = AtJoints(kin, {boom, 0, 0});
  const Eigen::Vector2d d = pin.arm_pivot - pin.boom_foot;
  const Eigen::Vector2d b3(pin.boom_foot.x() + std::cos(boom) * d.x() - std::sin(boom) * d.y(),
                           pin.boom_foot.y() + std::sin(boom) * d.x() + std::cos(boom) * d.y());
  EXPECT_NEAR((kin.pointOnLink(Link::kBoom, pin.arm_pivot, s1) - b3).norm(), 0, kHandPositionTol);
  // The arm's proximal pin is the same point seen from the arm.
  EXPECT_NEAR((kin.pointOnLink(Link::kArm, pin.arm_pivot, s1) - b3).norm(), 0, kHandPositionTol);
  // Positive boom angle raises the boom: B3 goes up.
  EXPECT_GT(b3.y(), pin.arm_pivot.y());

  // All three joints: the bucket tip by chaining explicit rotations of the pin differences.
  const Eigen::Vector3d q(0.2, -0.35, 0.4);
  const MechanismState s = AtJoints(kin, q);
  const Eigen::Vector2d b3q = pin.boom_foot + RotByHand(pin.arm_pivot - pin.boom_foot, q[0]);
  const Eigen::Vector2d c4q = b3q + RotByHand(pin.bucket_pivot - pin.arm_pivot, q[0] + q[1]);
  const Eigen::Vector2d c3q = b3q + RotByHand(pin.rocker_pivot - pin.arm_pivot, q[0] + q[1]);
  const Eigen::Vector2d tip = c4q + RotByHand(pin.bucket_tip - pin.bucket_pivot, q[0] + q[1] + q[2]);
  EXPECT_NEAR((kin.bucketTip(s) - tip).norm(), 0, kHandPositionTol);
  EXPECT_NEAR((kin.pointOnLink(Link::kArm, pin.bucket_pivot, s) - c4q).norm(), 0, kHandPositionTol);

  // Mass centres of the three main links, rotated by hand from the file's reference values.
  const auto links = kin.calcLinkMotions(s);
  const auto xz = [](const Eigen::Vector3d& v) { return Eigen::Vector2d(v.x(), v.z()); };
  const Eigen::Vector2d boom_com = pin.boom_foot + RotByHand(xz(model_.boom.com) - pin.boom_foot, q[0]);
  const Eigen::Vector2d arm_com = b3q + RotByHand(xz(model_.arm.com) - pin.arm_pivot, q[0] + q[1]);
  const Eigen::Vector2d bucket_com =
      c4q + RotByHand(xz(model_.bucket.com) - pin.bucket_pivot, q[0] + q[1] + q[2]);
  const Eigen::Vector2d rocker_com =
      c3q + RotByHand(xz(model_.rocker.com) - pin.rocker_pivot, q[0] + q[1] + s.rocker);
  EXPECT_NEAR((links[0].com - boom_com).norm(), 0, kHandPositionTol);
  EXPECT_NEAR((links[1].com - arm_com).norm(), 0, kHandPositionTol);
  EXPECT_NEAR((links[2].com - bucket_com).norm(), 0, kHandPositionTol);
  EXPECT_NEAR((links[3].com - rocker_com).norm(), 0, kHandPositionTol);
  EXPECT_NEAR(links[2].angle, q[0] + q[1] + q[2], kAngleSumTol);

  // The loop closes: E1 on the rocker and on the link, D1 on the link and on the bucket.
  EXPECT_NEAR((kin.pointOnLink(Link::kRocker, pin.rocker_link, s) -
               kin.pointOnLink(Link::kConnectingLink, pin.rocker_link, s)).norm(), 0,
              kHandPositionTol);
  EXPECT_NEAR((kin.pointOnLink(Link::kConnectingLink, pin.link_bucket, s) -
               kin.pointOnLink(Link::kBucket, pin.link_bucket, s)).norm(), 0, kHandPositionTol);
}

TEST_P(Kinematics, ReferencePoseReproducesThePinTable) {
  const ExcavatorKinematics kin(model_);
  const MechanismState s = AtJoints(kin, {0, 0, 0});
  EXPECT_NEAR(s.rocker, 0, kRoundTripTol);
  EXPECT_NEAR(s.link, 0, kRoundTripTol);
  EXPECT_NEAR((kin.bucketTip(s) - model_.pins.bucket_tip).norm(), 0, kHandPositionTol);
  EXPECT_NEAR((kin.pointOnLink(Link::kConnectingLink, model_.pins.link_bucket, s) -
               model_.pins.link_bucket).norm(), 0, kHandPositionTol);
  // Each cylinder's length at the reference is the distance between its pins in the table.
  const CylinderState c = kin.cylindersFromJoints(s).value;
  EXPECT_NEAR(c.length[0], (model_.pins.boom_cylinder_rod - model_.pins.boom_cylinder_base).norm(),
              kRoundTripTol);
  EXPECT_NEAR(c.length[1], (model_.pins.arm_cylinder_rod - model_.pins.arm_cylinder_base).norm(),
              kRoundTripTol);
  EXPECT_NEAR(c.length[2], (model_.pins.rocker_link - model_.pins.bucket_cylinder_base).norm(),
              kRoundTripTol);
}

TEST_P(Kinematics, ComJacobianMatchesCentralDifferencesOfTheComs) {
  const ExcavatorKinematics kin(model_);
  for (const MechanismState& s : SpreadPoses(kin)) {
    const auto com_at = [&](int link, int k, double x) {
      Eigen::Vector3d q = s.q;
      q[k] = x;
      return kin.calcLinkMotions(AtJoints(kin, q))[link].com;
    };
    for (int link = 0; link < kNumLinks; ++link) {
      const Eigen::Matrix<double, 2, 3> jac = kin.comJacobian(static_cast<Link>(link), s);
      Eigen::Matrix<double, 2, 3> fd;
      for (int k = 0; k < 3; ++k) {
        fd.col(k) = CentralFirst([&](double x) { return com_at(link, k, x); }, s.q[k],
                                 kFirstDerivativeStep);
      }
      EXPECT_LE((jac - fd).norm(), kFirstDerivativeTol * fd.norm())
          << LinkName(static_cast<Link>(link)) << "\n" << jac << "\nvs\n" << fd;
    }
  }
}

TEST_P(Kinematics, ComJacobianDotTimesRateMatchesCentralDifferences) {
  const ExcavatorKinematics kin(model_);
  for (const MechanismState& base : SpreadPoses(kin)) {
    const MechanismState s = WithMotion(kin, base);
    // d/dt J(q(t)) qd along q(t) = q + qd t: central difference in t of J(q + qd t) qd.
    for (int link = 0; link < kNumLinks; ++link) {
      const auto jqd = [&](double t) {
        const MechanismState st = AtJoints(kin, s.q + s.qd * t);
        return (kin.comJacobian(static_cast<Link>(link), st) * s.qd).eval();
      };
      const Eigen::Vector2d fd = CentralFirst(jqd, 0.0, kFirstDerivativeStep);
      const Eigen::Vector2d an = kin.comJacobianDotTimesRate(static_cast<Link>(link), s);
      // The scale of Jdot qd is |J| |qd|^2: compare against it (Jdot qd itself can be small).
      const double scale = kin.comJacobian(static_cast<Link>(link), s).norm() * s.qd.squaredNorm();
      EXPECT_LE((an - fd).norm(), kFirstDerivativeTol * scale) << LinkName(static_cast<Link>(link));
      // And the mass-centre acceleration is J qdd + Jdot qd (eq. 12).
      const Eigen::Vector2d acc = kin.calcLinkMotions(s)[link].com_acc;
      const Eigen::Vector2d eq12 = kin.comJacobian(static_cast<Link>(link), s) * s.qdd + an;
      EXPECT_LE((acc - eq12).norm(), kIdentityRelTol * (acc.norm() + scale)) << LinkName(static_cast<Link>(link));
      // And the velocity is J qd.
      EXPECT_LE((kin.calcLinkMotions(s)[link].com_vel - kin.comJacobian(static_cast<Link>(link), s) * s.qd).norm(),
                kIdentityRelTol * scale);
    }
  }
}

TEST_P(Kinematics, BodyMotionsWithSwingMatchCentralDifferencesOfPositions) {
  const ExcavatorKinematics kin(model_);
  // A trajectory q(t) = q0 + qd t + qdd t^2 / 2, swing psi(t) likewise; time scale 1 s.
  const MechanismState s0 = WithMotion(kin, AtStrokeFractions(kin, {0.4, 0.6, 0.3}));
  const SwingState sw0{0.7, 0.45, -0.8};  // [rad, rad/s, rad/s^2]
  const auto state_at = [&](double t) {
    MechanismState s = s0;
    s.q = s0.q + s0.qd * t + 0.5 * s0.qdd * t * t;
    s.qd = s0.qd + s0.qdd * t;
    return kin.completeLinkage(s).value;
  };
  const auto swing_at = [&](double t) {
    return SwingState{sw0.angle + sw0.rate * t + 0.5 * sw0.accel * t * t, sw0.rate + sw0.accel * t,
                      sw0.accel};
  };
  const BodyMotions m = kin.calcBodyMotions(s0, sw0);
  // Reach: the bucket tip's distance from the U origin.
  const Eigen::Vector2d tip = kin.bucketTip(s0);
  const double reach = std::hypot(tip.x() + model_.swing.axis_x, tip.y() + model_.swing.bearing_height);
  for (int b = 0; b < kNumBodies; ++b) {
    const auto pos = [&](double t) { return kin.calcBodyMotions(state_at(t), swing_at(t))[b].com; };
    const Eigen::Vector3d v_fd = CentralFirst(pos, 0.0, kFirstDerivativeStep);
    const Eigen::Vector3d a_fd = CentralSecond(pos, 0.0, kSecondDerivativeStep);
    // Scales: the machine's reach times the rates, and times rates squared plus accelerations
    // (a body near the axes can have v and a near 0, so they are not their own scale).
    const double v_scale = reach * (s0.qd.norm() + std::abs(sw0.rate));
    const double a_scale = reach * (s0.qdd.norm() + s0.qd.squaredNorm() + std::abs(sw0.accel) +
                                    sw0.rate * sw0.rate);
    EXPECT_LE((m[b].com_vel - v_fd).norm(), kFirstDerivativeTol * v_scale) << "body " << b;
    EXPECT_LE((m[b].com_acc - a_fd).norm(), kSecondDerivativeTol * a_scale) << "body " << b;
  }
  // The undercarriage does not move in U; the upper structure only swings.
  EXPECT_EQ(m[0].com_vel.norm(), 0.0);
  EXPECT_EQ(m[0].com_acc.norm(), 0.0);
}

TEST_P(Kinematics, CentreOfMassAtTheReferencePoseIsTheHandSum) {
  const ExcavatorKinematics kin(model_);
  const ExcavatorModel& m = model_;
  const Eigen::Vector3d s_origin(m.swing.axis_x, 0.0, m.swing.bearing_height);
  const Inertial* in_s[] = {&m.upper_structure, &m.boom, &m.arm, &m.bucket, &m.rocker, &m.link};
  // Swing 0: S axes equal U's, so p_U = S origin + p_S.
  Eigen::Vector3d sum = m.undercarriage.inertial.mass * m.undercarriage.inertial.com;
  double mass = m.undercarriage.inertial.mass;
  for (const Inertial* b : in_s) {
    sum += b->mass * (s_origin + b->com);
    mass += b->mass;
  }
  const MechanismState ref = AtJoints(kin, {0, 0, 0});
  EXPECT_NEAR((kin.calcCentreOfMass(ref, SwingState{}) - sum / mass).norm(), 0, kHandPositionTol);
  EXPECT_NEAR(mass, m.totalMass(), kIdentityRelTol * mass);
  // Swung a quarter turn counter-clockwise from above: S's x axis points along U's y.
  Eigen::Vector3d sum90 = m.undercarriage.inertial.mass * m.undercarriage.inertial.com;
  for (const Inertial* b : in_s) {
    sum90 += b->mass * (s_origin + Eigen::Vector3d(-b->com.y(), b->com.x(), b->com.z()));
  }
  EXPECT_NEAR((kin.calcCentreOfMass(ref, SwingState{M_PI / 2, 0, 0}) - sum90 / mass).norm(), 0,
              kHandPositionTol);
}

TEST_P(Kinematics, UnreachableLengthsAreReportedNotNan) {
  const ExcavatorKinematics kin(model_);
  const CylinderState ref = kin.cylindersFromJoints(MechanismState{}).value;
  for (int i = 0; i < kNumCylinders; ++i) {
    const auto id = static_cast<CylinderId>(i);
    for (const double len : {1.05 * kin.cylinderJoint(id).closureMax(),
                             0.95 * kin.cylinderJoint(id).closureMin(), 0.0, -1.0}) {
      CylinderState c = ref;
      c.length[i] = len;
      const auto s = kin.jointsFromCylinders(c);
      EXPECT_EQ(s.status, KinStatus::kUnreachable) << CylinderName(id) << " " << len;
      EXPECT_EQ(s.reason.rfind(std::string(CylinderName(id)) + ": ", 0), 0u) << s.reason;
      EXPECT_TRUE(s.value.q.allFinite());
    }
  }
  // A bucket angle at which neither model's four-bar closes (its crank cannot turn 86 degrees
  // forward from the reference: fromBucket fails from about 1.2 to 1.7 rad in both).
  MechanismState far;
  far.q = Eigen::Vector3d(0, 0, 1.5);
  const auto c = kin.cylindersFromJoints(far);
  EXPECT_FALSE(c.ok());
  EXPECT_NE(c.reason.find("bucket"), std::string::npos) << c.reason;
  EXPECT_TRUE(c.value.length.allFinite());
}

// "paper_scale.yaml" -> test name suffix "paper_scale".
std::string ModelTestName(const ::testing::TestParamInfo<std::string>& p) {
  return p.param.substr(0, p.param.find('.'));
}

INSTANTIATE_TEST_SUITE_P(BundledModels, Kinematics,
                         ::testing::Values("paper_scale.yaml", "full_size.yaml"),
                         ModelTestName);

// A hand-built model whose bucket four-bar has the rocker and the connecting link in line at
// the reference pose: C3 = (0, 0), E1 = (0, 20), D1 = (0, 30), C4 = (9, 18). There the bucket
// stands still for a moving rocker (d bucket / d rocker = 0): the rocker is not a function of the
// bucket angle, and the rocker-per-bucket ratio is unbounded. Must be reported, not Inf.
ExcavatorModel RockerLinkToggleModel() {
  ExcavatorModel m;
  MechanismPins& p = m.pins;
  p.boom_foot = {0, -10};
  p.boom_cylinder_base = {3, -10};
  p.boom_cylinder_rod = {0, -6};
  p.arm_pivot = {0, -1};
  p.arm_cylinder_base = {-3, -1};
  p.arm_cylinder_rod = {0, 3};
  p.rocker_pivot = {0, 0};
  p.bucket_cylinder_base = {10, 5};
  p.rocker_link = {0, 20};
  p.link_bucket = {0, 30};
  p.bucket_pivot = {9, 18};
  p.bucket_tip = {12, 30};
  for (Inertial* b : {&m.undercarriage.inertial, &m.upper_structure, &m.boom, &m.arm, &m.bucket,
                      &m.rocker, &m.link}) {
    b->mass = 1.0;
    b->com.setZero();
    b->inertia_com.setIdentity();
  }
  return m;
}

TEST(KinematicsSingular, RockerLinkToggleIsReportedNotInf) {
  const ExcavatorKinematics kin(RockerLinkToggleModel());
  const auto fwd = kin.linkage().fromRocker(0.0);
  ASSERT_TRUE(fwd.ok()) << fwd.reason;
  EXPECT_NEAR(fwd.value.bucket_d1, 0.0, kIdentityRelTol);  // the construction works as intended
  // Cylinder lengths at the reference pose: |A2 B1| = |B2 C1| = 5, |C2 E1| = |(10, -15)|.
  CylinderState c;
  c.length = Eigen::Vector3d(5.0, 5.0, (Eigen::Vector2d(10, 5) - Eigen::Vector2d(0, 20)).norm());
  c.rate = Eigen::Vector3d(0, 0, 0.1);
  const auto s = kin.jointsFromCylinders(c);
  EXPECT_EQ(s.status, KinStatus::kSingular) << "rocker per bucket " << s.value.rocker_per_bucket;
  EXPECT_NE(s.reason.find("bucket"), std::string::npos) << s.reason;
  EXPECT_TRUE(std::isfinite(s.value.rocker_per_bucket) && std::isfinite(s.value.link_per_bucket));
}

TEST(KinematicsSingular, BucketAngleTurnsBackAcrossTheRockerLinkToggle) {
  // Why the model check must keep this toggle out of the stroke: on both sides of it the bucket
  // takes the same angles, so the bucket angle does not determine the rocker (nor the cylinder).
  const ExcavatorKinematics kin(RockerLinkToggleModel());
  // Rocker 1 mrad either side: the bucket angles agree to second order, 1e-7 rad here against
  // the 2e-3 rad the rocker moved.
  constexpr double kRockerStep = 1e-3;
  constexpr double kSecondOrderTol = 1e-7;
  const auto below = kin.linkage().fromRocker(-kRockerStep);
  const auto above = kin.linkage().fromRocker(kRockerStep);
  ASSERT_TRUE(below.ok() && above.ok());
  EXPECT_LT(below.value.bucket_d1 * above.value.bucket_d1, 0.0);  // the bucket turns back
  EXPECT_NEAR(below.value.bucket, above.value.bucket, kSecondOrderTol);  // to nearly the same angle
}

}  // namespace
}  // namespace tiplab

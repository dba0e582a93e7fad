#include "kinematics/cylinder_joint.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "kinematics/excavator_kinematics.h"
#include "kinematics/finite_difference.h"
#include "model/model_loader.h"

namespace tiplab {
namespace {

// A 3-4-5 triangle is exact in doubles: one rounding of values up to 5 (ulp 8.9e-16).
constexpr double kExactTol = 1e-15;
// A derivative of it: a sqrt, a product and a division, a few ulp of 2.4.
constexpr double kFewUlpTol = 1e-14;
// dL/dq * dq/dL = 1 from two separately rounded formulas; dq/dL grows like 1/sin(phi), which
// the stroke limits keep below about 100 (amplifying the rounding).
constexpr double kReciprocalTol = 1e-12;

// A right-angled triangle at the reference: pivot at the origin, base pin 3 m along x, rod pin
// 4 m along z: L = 5 m, and the law of cosines is exact in doubles.
TEST(CylinderJoint, RightTriangleByHand) {
  const CylinderJoint j({0, 0}, {3, 0}, {0, 4});
  EXPECT_NEAR(j.lengthAt(0.0).length, 5.0, kExactTol);
  EXPECT_NEAR(j.phi_ref(), M_PI / 2, kExactTol);
  // dL/dq = rb rr sin(phi) / L = 12 / 5.
  EXPECT_NEAR(j.lengthAt(0.0).d1, 12.0 / 5.0, kFewUlpTol);
  const auto a = j.angleAt(5.0);
  ASSERT_TRUE(a.ok());
  EXPECT_NEAR(a.value.angle, 0.0, kExactTol);
  EXPECT_NEAR(a.value.d1, 5.0 / 12.0, kFewUlpTol);
}

TEST(CylinderJoint, UnreachableLengthIsReportedNotNan) {
  const CylinderJoint j({0, 0}, {3, 0}, {0, 4});
  const auto a = j.angleAt(7.5);
  EXPECT_FALSE(a.ok());
  EXPECT_EQ(a.status, KinStatus::kUnreachable);
  EXPECT_NE(a.reason.find("cannot close"), std::string::npos);
}

TEST(CylinderJoint, CollinearLengthIsSingularNotNan) {
  // L = rb + rr = 7 m exactly: cos(phi) = -1, sin(phi) = 0, dq/dL unbounded.
  const CylinderJoint j({0, 0}, {3, 0}, {0, 4});
  const auto a = j.angleAt(7.0);
  EXPECT_EQ(a.status, KinStatus::kSingular);
  EXPECT_NE(a.reason.find("in line with its pivot"), std::string::npos);
  EXPECT_TRUE(std::isfinite(a.value.angle) && std::isfinite(a.value.d1));
  EXPECT_EQ(j.angleAt(0.0).status, KinStatus::kUnreachable);
  EXPECT_EQ(j.angleAt(-1.0).status, KinStatus::kUnreachable);
  EXPECT_EQ(j.angleAt(std::nan("")).status, KinStatus::kUnreachable);
}

TEST(CylinderJoint, NegativeReferenceAngleKeepsItsBranch) {
  // Rod pin below the base line: phi_ref < 0, and the inverse must stay on that side.
  const CylinderJoint j({0, 0}, {3, 0}, {0, -4});
  EXPECT_NEAR(j.phi_ref(), -M_PI / 2, kExactTol);
  for (const double q : {-0.5, 0.0, 0.7}) {
    const auto a = j.angleAt(j.lengthAt(q).length);
    ASSERT_TRUE(a.ok());
    EXPECT_NEAR(a.value.angle, q, kFewUlpTol) << q;
  }
}

// Round trip and derivatives for the three cylinder joints of both bundled models, over each
// cylinder's whole stroke.
class ModelCylinderJoints : public ::testing::TestWithParam<std::string> {};

// Length round trip to 1e-12 m: the law of cosines and its inverse are well conditioned away
// from the collinear ends (which the model checks exclude), about 10 ulp of a 4 m length.
constexpr double kRoundTripTol = 1e-12;

TEST_P(ModelCylinderJoints, LengthAngleLengthRoundTripOverTheStroke) {
  const ExcavatorModel m = LoadModel(std::string(TIPLAB_SOURCE_DIR) + "/models/" + GetParam());
  const ExcavatorKinematics kin(m);
  for (int i = 0; i < kNumCylinders; ++i) {
    const auto id = static_cast<CylinderId>(i);
    const CylinderJoint& j = kin.cylinderJoint(id);
    const CylinderParams& c = m.cylinder(id);
    constexpr int kSamples = 501;
    for (int k = 0; k < kSamples; ++k) {
      const double len = c.length_min + c.stroke_range() * k / (kSamples - 1.0);
      const auto a = j.angleAt(len);
      ASSERT_TRUE(a.ok()) << CylinderName(id) << " " << len << ": " << a.reason;
      EXPECT_NEAR(j.lengthAt(a.value.angle).length, len, kRoundTripTol) << CylinderName(id);
      // The two first derivatives are reciprocals.
      EXPECT_NEAR(j.lengthAt(a.value.angle).d1 * a.value.d1, 1.0, kReciprocalTol) << CylinderName(id);
    }
  }
}

TEST_P(ModelCylinderJoints, DerivativesMatchCentralDifferences) {
  using namespace tiplab::testing;
  const ExcavatorModel m = LoadModel(std::string(TIPLAB_SOURCE_DIR) + "/models/" + GetParam());
  const ExcavatorKinematics kin(m);
  for (int i = 0; i < kNumCylinders; ++i) {
    const auto id = static_cast<CylinderId>(i);
    const CylinderJoint& j = kin.cylinderJoint(id);
    const CylinderParams& c = m.cylinder(id);
    const double stroke = c.stroke_range();
    const auto angle = [&](double len) { return j.angleAt(len).value.angle; };
    const auto length = [&](double q) { return j.lengthAt(q).length; };
    SweepComparison dq(std::string(CylinderName(id)) + " dq/dL", kFirstDerivativeTol);
    SweepComparison ddq(std::string(CylinderName(id)) + " d2q/dL2", kSecondDerivativeTol);
    SweepComparison dl(std::string(CylinderName(id)) + " dL/dq", kFirstDerivativeTol);
    SweepComparison ddl(std::string(CylinderName(id)) + " d2L/dq2", kSecondDerivativeTol);
    constexpr int kSamples = 41;
    for (int k = 0; k < kSamples; ++k) {
      // Inside the stroke by more than the second-difference step, so both sides stay valid.
      const double len = c.length_min + stroke * (0.001 + 0.998 * k / (kSamples - 1.0));
      const auto a = j.angleAt(len);
      ASSERT_TRUE(a.ok()) << a.reason;
      const std::string where = "L = " + std::to_string(len);
      dq.add(a.value.d1, CentralFirstScalar(angle, len, kFirstDerivativeStep * stroke), where);
      ddq.add(a.value.d2, CentralSecondScalar(angle, len, kSecondDerivativeStep * stroke), where);
      const double q = a.value.angle;
      const LengthDerivatives l = j.lengthAt(q);
      // Angles have the natural scale 1 rad.
      dl.add(l.d1, CentralFirstScalar(length, q, kFirstDerivativeStep), where);
      ddl.add(l.d2, CentralSecondScalar(length, q, kSecondDerivativeStep), where);
    }
    EXPECT_TRUE(dq.check());
    EXPECT_TRUE(ddq.check());
    EXPECT_TRUE(dl.check());
    EXPECT_TRUE(ddl.check());
  }
}

// "paper_scale.yaml" -> test name suffix "paper_scale".
std::string ModelTestName(const ::testing::TestParamInfo<std::string>& p) {
  return p.param.substr(0, p.param.find('.'));
}

INSTANTIATE_TEST_SUITE_P(BundledModels, ModelCylinderJoints,
                         ::testing::Values("paper_scale.yaml", "full_size.yaml"),
                         ModelTestName);

}  // namespace
}  // namespace tiplab

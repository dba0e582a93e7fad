#include "kinematics/bucket_linkage.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "kinematics/excavator_kinematics.h"
#include "kinematics/finite_difference.h"
#include "model/model_loader.h"

namespace tiplab {
namespace {

using namespace tiplab::testing;

// Angle round trips through the two circle intersections: each acos is well conditioned away
// from the toggles that the model checks exclude; 1e-12 rad is a few thousand ulp of 1 rad.
constexpr double kAngleRoundTripTol = 1e-12;
// Products of transmissions computed by two separate circle intersections and 2 x 2 solves,
// near 1: rounding amplified by the solves' condition, which stays below 1e3 off the toggles.
constexpr double kReciprocalTol = 1e-12;
// Hand-computed points of the 10-15-20 linkage: explicit sin/cos times 20, a few ulp of 20.
constexpr double kHandPointTol = 1e-13;
// Lengths of that linkage recomputed from solved points: a circle intersection, ulp of 30.
constexpr double kHandLengthTol = 1e-12;
// Link lengths recomputed from solved pins, relative to the link length: a few operations.
constexpr double kLoopClosureRelTol = 1e-12;

ExcavatorModel Load(const std::string& file) {
  return LoadModel(std::string(TIPLAB_SOURCE_DIR) + "/models/" + file);
}

// A hand-built four-bar with integer side lengths: C3 = (0, 0), C4 = (15, 0), rocker
// C3-E1 = 20 (E1 = (0, 20)), link E1-D1 = 10, crank C4-D1 = 15 (D1 = (6, 12)). At the reference
// |E1 C4| = 25 = link + crank exactly: the link and the crank are in line (a toggle). Turning
// the rocker clockwise (negative) shortens |E1 C4| = sqrt(625 + 600 sin r) and the loop closes;
// counter-clockwise it cannot.
BucketLinkage ToggleAtReference() {
  return BucketLinkage({0, 0}, {15, 0}, {0, 20}, {6, 12});
}

TEST(BucketLinkage, ReferencePoseIsZero) {
  const ExcavatorKinematics kin(Load("paper_scale.yaml"));
  const auto r = kin.linkage().fromRocker(0.0);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_NEAR(r.value.bucket, 0.0, kAngleRoundTripTol);
  EXPECT_NEAR(r.value.link, 0.0, kAngleRoundTripTol);
  const auto b = kin.linkage().fromBucket(0.0);
  ASSERT_TRUE(b.ok()) << b.reason;
  EXPECT_NEAR(b.value.rocker, 0.0, kAngleRoundTripTol);
}

TEST(BucketLinkage, ToggleIsSingularAndBeyondIsUnreachable) {
  const BucketLinkage l = ToggleAtReference();
  EXPECT_DOUBLE_EQ(l.rockerLength(), 20.0);
  EXPECT_DOUBLE_EQ(l.linkLength(), 10.0);
  EXPECT_DOUBLE_EQ(l.crankLength(), 15.0);
  const auto at = l.fromRocker(0.0);
  EXPECT_EQ(at.status, KinStatus::kSingular) << at.reason;
  EXPECT_NE(at.reason.find("toggle"), std::string::npos) << at.reason;
  const auto beyond = l.fromRocker(0.01);
  EXPECT_EQ(beyond.status, KinStatus::kUnreachable) << beyond.reason;
  EXPECT_NE(beyond.reason.find("cannot close"), std::string::npos) << beyond.reason;
  // Reported, not NaN: the failed value is the zero pose.
  EXPECT_EQ(beyond.value.bucket, 0.0);
  EXPECT_EQ(beyond.value.bucket_d1, 0.0);
  // Clockwise the loop closes again.
  const auto before = l.fromRocker(-0.01);
  ASSERT_TRUE(before.ok()) << before.reason;
  EXPECT_TRUE(std::isfinite(before.value.bucket_d1) && std::isfinite(before.value.bucket_d2));
}

TEST(BucketLinkage, ClosesTheLoopByHand) {
  // For any closed pose, |E1 D1| equals the link length and the link angle is that of E1 -> D1.
  const BucketLinkage l = ToggleAtReference();
  const auto p = l.fromRocker(-0.3);
  ASSERT_TRUE(p.ok());
  const Eigen::Vector2d e1 = l.rockerLinkAt(-0.3), d1 = l.linkBucketAt(p.value.bucket);
  // E1 by explicit rotation of (0, 20) by -0.3 rad.
  EXPECT_NEAR(e1.x(), -20.0 * std::sin(-0.3), kHandPointTol);
  EXPECT_NEAR(e1.y(), 20.0 * std::cos(-0.3), kHandPointTol);
  EXPECT_NEAR((d1 - e1).norm(), 10.0, kHandLengthTol);
  const double link_ref = std::atan2(12.0 - 20.0, 6.0 - 0.0);
  EXPECT_NEAR(std::remainder(std::atan2(d1.y() - e1.y(), d1.x() - e1.x()) - link_ref, 2 * M_PI),
              p.value.link, kAngleRoundTripTol);
}

class ModelLinkage : public ::testing::TestWithParam<std::string> {
 protected:
  // Rocker angles over the bucket cylinder's whole stroke.
  static std::vector<double> RockerAngles(const ExcavatorKinematics& kin, int samples) {
    const CylinderParams& c = kin.model().cylinder(CylinderId::kBucket);
    std::vector<double> out;
    for (int k = 0; k < samples; ++k) {
      const double len = c.length_min + c.stroke_range() * k / (samples - 1.0);
      const auto a = kin.cylinderJoint(CylinderId::kBucket).angleAt(len);
      EXPECT_TRUE(a.ok()) << a.reason;
      out.push_back(a.value.angle);
    }
    return out;
  }
};

TEST_P(ModelLinkage, FromRockerAndFromBucketAreInverseOverTheStroke) {
  const ExcavatorKinematics kin(Load(GetParam()));
  const BucketLinkage& l = kin.linkage();
  for (const double rocker : RockerAngles(kin, 501)) {
    const auto fwd = l.fromRocker(rocker);
    ASSERT_TRUE(fwd.ok()) << rocker << ": " << fwd.reason;
    const auto back = l.fromBucket(fwd.value.bucket);
    ASSERT_TRUE(back.ok()) << rocker << ": " << back.reason;
    EXPECT_NEAR(back.value.rocker, rocker, kAngleRoundTripTol);
    EXPECT_NEAR(back.value.link, fwd.value.link, kAngleRoundTripTol);
    // Reciprocal transmissions: d(bucket)/d(rocker) * d(rocker)/d(bucket) = 1.
    EXPECT_NEAR(fwd.value.bucket_d1 * back.value.rocker_d1, 1.0, kReciprocalTol);
    // Link rate by either route: d(link)/d(rocker) = d(link)/d(bucket) * d(bucket)/d(rocker).
    EXPECT_NEAR(fwd.value.link_d1, back.value.link_d1 * fwd.value.bucket_d1, kReciprocalTol);
    // The input's own derivatives are 1 and 0.
    EXPECT_EQ(fwd.value.rocker_d1, 1.0);
    EXPECT_EQ(fwd.value.rocker_d2, 0.0);
    EXPECT_EQ(back.value.bucket_d1, 1.0);
    EXPECT_EQ(back.value.bucket_d2, 0.0);
  }
}

TEST_P(ModelLinkage, DerivativesMatchCentralDifferences) {
  const ExcavatorKinematics kin(Load(GetParam()));
  const BucketLinkage& l = kin.linkage();
  SweepComparison db("d bucket / d rocker", kFirstDerivativeTol);
  SweepComparison ddb("d2 bucket / d rocker2", kSecondDerivativeTol);
  SweepComparison dlr("d link / d rocker", kFirstDerivativeTol);
  SweepComparison ddlr("d2 link / d rocker2", kSecondDerivativeTol);
  SweepComparison dr("d rocker / d bucket", kFirstDerivativeTol);
  SweepComparison ddr("d2 rocker / d bucket2", kSecondDerivativeTol);
  SweepComparison dlb("d link / d bucket", kFirstDerivativeTol);
  SweepComparison ddlb("d2 link / d bucket2", kSecondDerivativeTol);
  const auto bucket_of = [&](double r) { return l.fromRocker(r).value.bucket; };
  const auto link_of_r = [&](double r) { return l.fromRocker(r).value.link; };
  const auto rocker_of = [&](double b) { return l.fromBucket(b).value.rocker; };
  const auto link_of_b = [&](double b) { return l.fromBucket(b).value.link; };
  const std::vector<double> rockers = RockerAngles(kin, 41);
  // Skip the two ends: the FD stencil must stay inside the stroke (angles, natural scale 1 rad).
  for (std::size_t k = 1; k + 1 < rockers.size(); ++k) {
    const double r = rockers[k];
    const auto p = l.fromRocker(r);
    ASSERT_TRUE(p.ok()) << p.reason;
    const std::string where = "rocker " + std::to_string(r);
    db.add(p.value.bucket_d1, CentralFirstScalar(bucket_of, r, kFirstDerivativeStep), where);
    ddb.add(p.value.bucket_d2, CentralSecondScalar(bucket_of, r, kSecondDerivativeStep), where);
    dlr.add(p.value.link_d1, CentralFirstScalar(link_of_r, r, kFirstDerivativeStep), where);
    ddlr.add(p.value.link_d2, CentralSecondScalar(link_of_r, r, kSecondDerivativeStep), where);
    const double b = p.value.bucket;
    const auto q = l.fromBucket(b);
    ASSERT_TRUE(q.ok()) << q.reason;
    dr.add(q.value.rocker_d1, CentralFirstScalar(rocker_of, b, kFirstDerivativeStep), where);
    ddr.add(q.value.rocker_d2, CentralSecondScalar(rocker_of, b, kSecondDerivativeStep), where);
    dlb.add(q.value.link_d1, CentralFirstScalar(link_of_b, b, kFirstDerivativeStep), where);
    ddlb.add(q.value.link_d2, CentralSecondScalar(link_of_b, b, kSecondDerivativeStep), where);
  }
  for (const auto* c : {&db, &ddb, &dlr, &ddlr, &dr, &ddr, &dlb, &ddlb}) EXPECT_TRUE(c->check());
}

TEST_P(ModelLinkage, LoopStaysClosedOverTheStroke) {
  const ExcavatorKinematics kin(Load(GetParam()));
  const BucketLinkage& l = kin.linkage();
  const double tol = kLoopClosureRelTol * l.linkLength();
  for (const double rocker : RockerAngles(kin, 101)) {
    const auto p = l.fromRocker(rocker);
    ASSERT_TRUE(p.ok());
    const Eigen::Vector2d e1 = l.rockerLinkAt(rocker), d1 = l.linkBucketAt(p.value.bucket);
    EXPECT_NEAR((d1 - e1).norm(), l.linkLength(), tol);
    EXPECT_NEAR((e1 - l.rockerPivot()).norm(), l.rockerLength(), tol);
    EXPECT_NEAR((d1 - l.bucketPivot()).norm(), l.crankLength(), tol);
  }
}

// "paper_scale.yaml" -> test name suffix "paper_scale".
std::string ModelTestName(const ::testing::TestParamInfo<std::string>& p) {
  return p.param.substr(0, p.param.find('.'));
}

INSTANTIATE_TEST_SUITE_P(BundledModels, ModelLinkage,
                         ::testing::Values("paper_scale.yaml", "full_size.yaml"),
                         ModelTestName);

}  // namespace
}  // namespace tiplab

// The closed-form bucket linkage (model key mechanism.bucket_linkage: closed_form: the bucket
// and link prescribed from the rocker through the four-bar's closed form, no constraint)
// against the constraint version (pins and two PointInPlane constraints at D1) on the same
// motion: the second formulation of the same mechanism.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "common/input_error.h"
#include "dynamics/simulate.h"
#include "dynamics_test_util.h"

namespace tiplab {
namespace {

using testing::ParseScenario;
using testing::ScenarioText;

std::string PaperModelText() {
  std::ifstream in(std::string(TIPLAB_SOURCE_DIR) + "/models/paper_scale.yaml");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The bundled scale model with `line` added to its mechanism block.
ExcavatorModel PaperWithMechanismLine(const std::string& line) {
  std::string t = PaperModelText();
  const std::string key = "\nmechanism:\n";
  const auto at = t.find(key);
  EXPECT_NE(at, std::string::npos);
  t.insert(at + key.size(), "  " + line + "\n");
  return ParseModel(t, "paper_scale_linkage.yaml");
}

const char* kStrokeCommands =
    "    boom: {type: sinusoid, amplitude: 0.150, frequency: 1.0, phase_deg: 0}\n"
    "    arm: {type: sinusoid, amplitude: 0.120, frequency: 1.0, phase_deg: 0}\n"
    "    bucket: {type: sinusoid, amplitude: 0.025, frequency: 1.0, phase_deg: 0}\n";

// `locked`: U welded at its initial pose, so that every body's motion is a function of time
// only and the two formulations see identical motions.
SimulationResult RunScenario(const ExcavatorModel& m, const std::string& scenario_text,
                             bool locked = false) {
  const Scenario sc = ParseScenario(scenario_text, m);
  ExcavatorSystem sys(m, sc);
  if (locked) sys.lockUndercarriage();
  return Simulate(sys);
}

// Bucket and link points in S's side plane from a record's joint coordinates (Simbody's link
// coordinate is relative to the rocker).
struct LinkagePoints {
  Eigen::Vector2d d1_bucket, tip, e1_link, d1_link;
};
LinkagePoints PointsOf(const ExcavatorKinematics& kin, const ExcavatorModel& m,
                       const TruthRecord& r) {
  MechanismState s;
  s.q = Eigen::Vector3d(r.joints.q[0], r.joints.q[1], r.joints.q[2]);
  s.rocker = r.joints.q[3];
  s.link = r.joints.q[3] + r.joints.q[4];
  return {kin.pointOnLink(Link::kBucket, m.pins.link_bucket, s),
          kin.pointOnLink(Link::kBucket, m.pins.bucket_tip, s),
          kin.pointOnLink(Link::kConnectingLink, m.pins.rocker_link, s),
          kin.pointOnLink(Link::kConnectingLink, m.pins.link_bucket, s)};
}

TEST(ClosedFormLinkage, PositionsMatchTheConstraintVersionOverAMotion) {
  const ExcavatorModel constrained = PaperWithMechanismLine("bucket_linkage: constraints");
  const ExcavatorModel closed = PaperWithMechanismLine("bucket_linkage: closed_form");
  ASSERT_EQ(closed.bucket_linkage, BucketLinkageForm::kClosedForm);
  const std::string text =
      ScenarioText("kinematic", "[0.020, 0.025, 0.020]", 0.6, 0.1, 100, 1e-6, kStrokeCommands);
  const SimulationResult a = RunScenario(constrained, text);
  const SimulationResult b = RunScenario(closed, text);
  ASSERT_TRUE(a.ok) << a.failure;
  ASSERT_TRUE(b.ok) << b.failure;
  ASSERT_EQ(a.records.size(), b.records.size());
  const ExcavatorKinematics kin(constrained);
  double worst_pos = 0, worst_closure = 0;
  for (size_t k = 0; k < a.records.size(); ++k) {
    const TruthRecord& ra = a.records[k];
    const TruthRecord& rb = b.records[k];
    const LinkagePoints pa = PointsOf(kin, constrained, ra);
    const LinkagePoints pb = PointsOf(kin, closed, rb);
    worst_pos = std::max({worst_pos, (pa.d1_bucket - pb.d1_bucket).norm(),
                          (pa.tip - pb.tip).norm(), (pa.e1_link - pb.e1_link).norm(),
                          (pa.d1_link - pb.d1_link).norm()});
    // The closed form closes the loop exactly: the link's D1 on the bucket's D1.
    worst_closure = std::max(worst_closure, (pb.d1_link - pb.d1_bucket).norm());
    // No loop constraint: what remains is the prescribed motions' rounding.
    EXPECT_LT(rb.constraint_error, 1e-12);
  }
  // 1e-9 m (the bound; measured 5.9e-13 m): the constraint version holds D1 to its
  // loop-closure tolerance (1e-10 relative) and both prescribe boom, arm and rocker alike.
  EXPECT_LT(worst_pos, 1e-9);
  // Rounding of the closed form's angles on 0.05-0.1 m links (measured 1.2e-16 m).
  EXPECT_LT(worst_closure, 1e-12);
}

// The bucket cylinder's force read back from the motions: with the constraints, the rocker's
// multiplier (the loop's constraint forces carry the bucket's load to it); closed form, the
// rocker's plus the bucket's and link's multipliers on the loop's admissible direction. On a
// locked undercarriage both runs prescribe the same motion of every body, so the forces are
// the same function of time.
TEST(ClosedFormLinkage, BucketCylinderForceMatchesTheConstraintVersion) {
  const ExcavatorModel constrained = PaperWithMechanismLine("bucket_linkage: constraints");
  const ExcavatorModel closed = PaperWithMechanismLine("bucket_linkage: closed_form");
  const std::string text =
      ScenarioText("kinematic", "[0.020, 0.025, 0.020]", 0.6, 0.0, 100, 1e-6, kStrokeCommands);
  const SimulationResult a = RunScenario(constrained, text, true);
  const SimulationResult b = RunScenario(closed, text, true);
  ASSERT_TRUE(a.ok) << a.failure;
  ASSERT_TRUE(b.ok) << b.failure;
  ASSERT_EQ(a.records.size(), b.records.size());
  double worst = 0, smallest = 1e300;
  for (size_t k = 0; k < a.records.size(); ++k) {
    for (int i = 0; i < 3; ++i) {
      const double fa = a.records[k].cylinders[i].force, fb = b.records[k].cylinders[i].force;
      worst = std::max(worst, std::abs(fa - fb) / std::abs(fa));
      smallest = std::min(smallest, std::abs(fa));
    }
  }
  ASSERT_GT(smallest, 0.1);  // every force is well away from zero (relative errors meaningful)
  // 3e-8 relative (measured 5.9e-9): the constraint version holds the loop to its closure
  // tolerance, and its accelerations follow from that closure; dropping the link's term from
  // the closed form's sum gives 2.8e-2 (measured), so the bound tells the mapping apart.
  EXPECT_LT(worst, 3e-8);
}

TEST(ClosedFormLinkage, ForceDrivesAreAnInputError) {
  const ExcavatorModel closed = PaperWithMechanismLine("bucket_linkage: closed_form");
  for (const char* drive : {"servo", "hydraulic", "passive"}) {
    const Scenario sc =
        ParseScenario(ScenarioText(drive, "[0.020, 0.025, 0.020]", 0.1, 0.0, 100, 1e-6), closed);
    try {
      const ExcavatorSystem sys(closed, sc);
      ADD_FAILURE() << drive << ": no error";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("mechanism.bucket_linkage"), std::string::npos) << what;
      EXPECT_NE(what.find("paper_scale_linkage.yaml:"), std::string::npos) << what;
    }
  }
}

TEST(ClosedFormLinkage, UnknownValueIsAnInputError) {
  EXPECT_THROW(PaperWithMechanismLine("bucket_linkage: closed"), InputError);
  const ExcavatorModel dflt = ParseModel(PaperModelText(), "paper_scale.yaml");
  EXPECT_EQ(dflt.bucket_linkage, BucketLinkageForm::kConstraints);
}

}  // namespace
}  // namespace tiplab

// Andrews' squeezing mechanism built twice: the Simbody multibody model (andrews_simbody.h)
// against the published equations integrated by the isolated IDA (andrews_ida.h), and both
// against the Test Set's reference solution at t = 0.03 s.
#include <gtest/gtest.h>

#include <cmath>

#include "validation/andrews_compare.h"
#include "validation/andrews_cvode.h"
#include "validation/andrews_ida.h"
#include "validation/andrews_ida_ggl.h"
#include "validation/andrews_reference.h"
#include "validation/andrews_simbody.h"

namespace tiplab::validation {
namespace {

// Integrator accuracy of these tests: RK-Merson and IDA at 1e-10 agree to about 1e-7 in the
// angles (docs/validation.md); the issue asks for 1e-6.
constexpr double kAccuracy = 1e-10;
constexpr double kAngleRel = 1e-6;  // componentwise, angles
constexpr double kRateRel = 1e-6;   // normwise, rates (max |dv| / max |v|)
// Simbody's forward dynamics from the assembled start against the 18-digit published q''.
constexpr double kAccelRel = 1e-10;

TEST(AndrewsAgreementTest, SimbodyInitialAccelerationsMatchPublishedValues) {
  const Angles qdd = CalcAndrewsSimbodyInitialAccelerations(AndrewsParameters{});
  EXPECT_NEAR(qdd[0], kAndrewsQdd0[0], kAccelRel * std::abs(kAndrewsQdd0[0]));
  EXPECT_NEAR(qdd[1], kAndrewsQdd0[1], kAccelRel * std::abs(kAndrewsQdd0[1]));
  // q''3..7 vanish; their scale is set by q''1 (about 1e4 rad/s^2).
  for (int i = 2; i < 7; ++i) EXPECT_NEAR(qdd[i], 0.0, 1e-6) << "q''" << i + 1;
}

TEST(AndrewsAgreementTest, SimbodyAndPublishedDaeAgreeAtEndTime) {
  SimbodyRunOptions simbody;
  simbody.accuracy = kAccuracy;
  simbody.output_intervals = 3;
  const AndrewsTrajectory a = RunAndrewsSimbody(AndrewsParameters{}, simbody);
  IdaRunOptions ida;
  ida.rtol = kAccuracy;
  ida.atol = kAccuracy;
  ida.output_intervals = 3;
  const AndrewsTrajectory b = RunAndrewsIda(AndrewsParameters{}, ida);
  IdaGglRunOptions ggl;
  ggl.rtol = kAccuracy;
  ggl.atol = kAccuracy;
  ggl.output_intervals = 3;
  const AndrewsTrajectory c = RunAndrewsIdaGgl(AndrewsParameters{}, ggl);
  ASSERT_DOUBLE_EQ(a.time.back(), kAndrewsEndTime);

  for (const AndrewsTrajectory* dae : {&b, &c}) {
    const AndrewsAgreement ab = CompareAndrewsAtEnd(a, *dae);
    EXPECT_LT(ab.angle_rel, kAngleRel) << dae->method << ", worst angle " << ab.worst_angle;
    EXPECT_LT(ab.rate_rel_norm, kRateRel) << dae->method;
  }
  for (const AndrewsTrajectory* run : {&a, &b, &c}) {
    const AndrewsAgreement ref = CompareAndrewsToReference(*run);
    EXPECT_LT(ref.angle_rel, kAngleRel) << run->method;
    EXPECT_LT(ref.rate_rel_norm, kRateRel) << run->method;
  }
}

TEST(AndrewsAgreementTest, SimbodyModelDrivenByIsolatedCvodeMatchesReference) {
  SimbodyRunOptions simbody;
  simbody.integrator = SimbodyIntegratorKind::kIsolatedCvodeBdf;
  simbody.accuracy = kAccuracy;
  simbody.output_intervals = 3;
  const AndrewsTrajectory run = RunAndrewsSimbody(AndrewsParameters{}, simbody);
  const AndrewsAgreement ref = CompareAndrewsToReference(run);
  EXPECT_LT(ref.angle_rel, kAngleRel);
  EXPECT_LT(ref.rate_rel_norm, kRateRel);
  EXPECT_GT(run.projections, 0);
}

TEST(AndrewsAgreementTest, ProjectedCvodeMatchesReferenceAndKeepsConstraints) {
  CvodeRunOptions cvode;
  cvode.rtol = kAccuracy;
  cvode.atol = kAccuracy;
  cvode.output_intervals = 3;
  const AndrewsTrajectory run = RunAndrewsCvode(AndrewsParameters{}, cvode);
  const AndrewsAgreement ref = CompareAndrewsToReference(run);
  EXPECT_LT(ref.angle_rel, kAngleRel);
  EXPECT_LT(ref.rate_rel_norm, kRateRel);
  EXPECT_GT(run.projections, 0);
  // Projection after every step holds the loop closures to rounding level.
  EXPECT_LT(CalcMaxConstraintError(AndrewsParameters{}, run), 1e-14);
}

}  // namespace
}  // namespace tiplab::validation

#include "validation/andrews_validation.h"

#include "validation/andrews_compare.h"
#include "validation/andrews_cvode.h"
#include "validation/andrews_equations.h"
#include "validation/andrews_ida.h"
#include "validation/andrews_ida_ggl.h"
#include "validation/andrews_simbody.h"

namespace tiplab::validation {

AndrewsValidationResult RunAndrewsValidation(const AndrewsParameters& p,
                                             const AndrewsValidationOptions& options) {
  AndrewsValidationResult result;
  result.qdd0_simbody = CalcAndrewsSimbodyInitialAccelerations(p);
  Vector7 q0;
  for (int i = 0; i < 7; ++i) q0[i] = kAndrewsQ0[i];
  const Vector7 qdd0 = CalcAndrewsAccelerations(p, q0, Vector7::Zero()).qdd;
  for (int i = 0; i < 7; ++i) result.qdd0_equations[i] = qdd0[i];

  for (double accuracy : options.accuracies) {
    AndrewsCase c;
    c.accuracy = accuracy;
    SimbodyRunOptions simbody;
    simbody.accuracy = accuracy;
    simbody.output_intervals = options.output_intervals;
    c.runs.push_back(RunAndrewsSimbody(p, simbody));
    if (options.run_cpodes) {
      simbody.integrator = SimbodyIntegratorKind::kCPodesBdf;
      c.runs.push_back(RunAndrewsSimbody(p, simbody));
    }
    if (options.run_cvode) {
      simbody.integrator = SimbodyIntegratorKind::kIsolatedCvodeBdf;
      c.runs.push_back(RunAndrewsSimbody(p, simbody));
    }
    if (options.run_cvode) {
      CvodeRunOptions cvode;
      cvode.rtol = accuracy;
      cvode.atol = accuracy;
      cvode.output_intervals = options.output_intervals;
      c.runs.push_back(RunAndrewsCvode(p, cvode));
    }
    IdaRunOptions ida;
    ida.rtol = accuracy;
    ida.atol = accuracy;
    ida.output_intervals = options.output_intervals;
    ida.projection_threshold =
        options.projection_threshold > 0.0 ? options.projection_threshold : accuracy;
    c.runs.push_back(RunAndrewsIda(p, ida));
    IdaGglRunOptions ggl;
    ggl.rtol = accuracy;
    ggl.atol = accuracy;
    ggl.output_intervals = options.output_intervals;
    c.runs.push_back(RunAndrewsIdaGgl(p, ggl));
    for (AndrewsTrajectory& run : c.runs) run.max_constraint_error = CalcMaxConstraintError(p, run);
    result.cases.push_back(std::move(c));
  }
  return result;
}

}  // namespace tiplab::validation

#include "validation/andrews_simbody_cvode.h"

#include "dynamics/cvode_adapter.h"
#include "validation/andrews_simbody_model.h"

namespace tiplab::validation::detail {

AndrewsTrajectory RunAndrewsSimbodyWithCvode(const AndrewsParameters& p,
                                             const SimbodyRunOptions& options) {
  AndrewsSimbodyModel model(p);
  const SimTK::State initial = model.MakeInitialState();
  // Projection accuracy: as the Simbody integrators (setConstraintTolerance = accuracy).
  SimbodyCvode::Options opt;
  opt.accuracy = options.accuracy;
  opt.constraint_tolerance = options.accuracy;
  AndrewsTrajectory out;
  out.method = "simbody-isolated-cvode";
  out.accuracy = options.accuracy;
  out.time = MakeOutputTimes(options.end_time, options.output_intervals);
  const RunTimer timer;
  SimbodyCvode solver(model.system, initial, opt);
  for (double t : out.time) {
    const SimTK::State& report = solver.AdvanceTo(t);
    out.q.push_back(model.getQ(report));
    out.v.push_back(model.getU(report));
  }
  timer.Stop(out);
  const sundials::SolverStats s = solver.stats();
  out.steps = s.steps;
  out.rhs_evaluations = s.rhs_evaluations + s.jacobian_rhs_evaluations;
  out.projections = s.projections;
  return out;
}

}  // namespace tiplab::validation::detail

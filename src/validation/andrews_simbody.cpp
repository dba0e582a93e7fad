#include "validation/andrews_simbody.h"

#include <memory>
#include <stdexcept>

#include "validation/andrews_simbody_cvode.h"
#include "validation/andrews_simbody_model.h"

namespace tiplab::validation {

namespace {

using detail::AndrewsSimbodyModel;

std::unique_ptr<SimTK::Integrator> MakeIntegrator(const SimTK::MultibodySystem& system,
                                                  SimbodyIntegratorKind kind) {
  switch (kind) {
    case SimbodyIntegratorKind::kRungeKuttaMerson:
      return std::make_unique<SimTK::RungeKuttaMersonIntegrator>(system);
    case SimbodyIntegratorKind::kCPodesBdf:
      return std::make_unique<SimTK::CPodesIntegrator>(system, SimTK::CPodes::BDF,
                                                       SimTK::CPodes::Newton);
    case SimbodyIntegratorKind::kIsolatedCvodeBdf:
      break;  // not a SimTK::Integrator; see RunAndrewsSimbody
  }
  throw std::logic_error("unknown Simbody integrator kind");
}

}  // namespace

AndrewsTrajectory RunAndrewsSimbody(const AndrewsParameters& p, const SimbodyRunOptions& options) {
  if (options.integrator == SimbodyIntegratorKind::kIsolatedCvodeBdf) {
    return detail::RunAndrewsSimbodyWithCvode(p, options);
  }
  AndrewsSimbodyModel model(p);
  const SimTK::State initial = model.MakeInitialState();
  std::unique_ptr<SimTK::Integrator> integ = MakeIntegrator(model.system, options.integrator);
  integ->setAccuracy(options.accuracy);
  integ->setConstraintTolerance(options.accuracy);
  // Step exactly to each output time instead of interpolating between steps.
  integ->setAllowInterpolation(false);
  integ->setInternalStepLimit(1000000);

  AndrewsTrajectory out;
  out.method = options.integrator == SimbodyIntegratorKind::kRungeKuttaMerson
                   ? "simbody-rk-merson"
                   : "simbody-cpodes-bdf";
  out.accuracy = options.accuracy;
  out.time = MakeOutputTimes(options.end_time, options.output_intervals);
  const RunTimer timer;
  integ->initialize(initial);
  for (double t : out.time) {
    // stepTo also returns at the start of a continuous interval (right after initialize).
    while (integ->getTime() < t) integ->stepTo(t);
    out.q.push_back(model.getQ(integ->getState()));
    out.v.push_back(model.getU(integ->getState()));
  }
  timer.Stop(out);
  out.steps = integ->getNumStepsTaken();
  out.rhs_evaluations = integ->getNumRealizations();
  return out;
}

Angles CalcAndrewsSimbodyInitialAccelerations(const AndrewsParameters& p) {
  AndrewsSimbodyModel model(p);
  SimTK::State state = model.MakeInitialState();
  model.system.realize(state, SimTK::Stage::Acceleration);
  Angles qdd{};
  for (int i = 0; i < 7; ++i) qdd[i] = model.body[i].getOneUDot(state, 0);
  return qdd;
}

}  // namespace tiplab::validation

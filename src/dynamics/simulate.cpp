#include "dynamics/simulate.h"

#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>

namespace tiplab {

namespace {

std::unique_ptr<SimTK::Integrator> MakeIntegrator(const ExcavatorSystem& sys) {
  const IntegratorSettings& is = sys.scenario().integrator;
  std::unique_ptr<SimTK::Integrator> integ;
  if (is.method == IntegratorMethod::kCPodes) {
    auto c = std::make_unique<SimTK::CPodesIntegrator>(sys.system(), SimTK::CPodes::BDF,
                                                       SimTK::CPodes::Newton);
    c->setOrderLimit(5);
    integ = std::move(c);
    integ->setInternalStepLimit(1000000);
  } else {
    integ = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(sys.system());
  }
  integ->setAccuracy(is.accuracy);
  integ->setConstraintTolerance(is.constraint_tolerance);
  if (is.max_step > 0) integ->setMaximumStepSize(is.max_step);
  if (is.min_step > 0) integ->setMinimumStepSize(is.min_step);
  integ->setAllowInterpolation(true);
  integ->setProjectInterpolatedStates(true);
  return integ;
}

}  // namespace

SimulationResult Simulate(const ExcavatorSystem& sys,
                          const std::function<void(const TruthRecord&)>& on_record) {
  SimulationResult out;
  const Scenario& sc = sys.scenario();
  const auto start = std::chrono::steady_clock::now();
  std::unique_ptr<SimTK::Integrator> integ = MakeIntegrator(sys);
  const long n_out = std::lround(sc.duration * sc.output_rate);
  double t_now = -sc.settle_time;
  try {
    integ->initialize(sys.initialState());
    // Settling: the commands hold still before t = 0; nothing is recorded.
    if (sc.settle_time > 0) {
      integ->stepTo(0.0);
      t_now = 0.0;
    }
    for (long k = 0; k <= n_out; ++k) {
      const double t = static_cast<double>(k) / sc.output_rate;
      if (t > integ->getTime()) integ->stepTo(t);
      if (integ->isSimulationOver() &&
          integ->getTerminationReason() == SimTK::Integrator::AnUnrecoverableErrorOccurred) {
        throw std::runtime_error("the integrator stopped: an error occurred");
      }
      t_now = integ->getTime();
      const SimTK::State& s = integ->getState();
      sys.system().realize(s, SimTK::Stage::Acceleration);
      TruthRecord r = MeasureTruth(sys, s);
      if (out.first_front_liftoff < 0 && !r.front_edge_loaded) out.first_front_liftoff = r.t;
      if (out.first_rear_liftoff < 0 && !r.rear_edge_loaded) out.first_rear_liftoff = r.t;
      const bool tipped = std::max(std::abs(r.pitch), std::abs(r.roll)) > sc.stop_tilt;
      if (on_record) on_record(r);
      out.records.push_back(std::move(r));
      if (tipped) {
        out.tipover_time = t_now;
        break;
      }
    }
  } catch (const std::exception& e) {
    out.ok = false;
    std::ostringstream os;
    os << "at t = " << t_now << " s: " << e.what();
    out.failure = os.str();
  }
  out.stats.steps_taken = integ->getNumStepsTaken();
  out.stats.steps_attempted = integ->getNumStepsAttempted();
  out.stats.error_test_failures = integ->getNumErrorTestFailures();
  out.stats.projections = integ->getNumProjections();
  out.stats.realizations = integ->getNumRealizations();
  out.stats.simulated_seconds = out.records.empty() ? 0.0 : out.records.back().t;
  out.stats.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace tiplab

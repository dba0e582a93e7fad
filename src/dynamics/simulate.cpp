#include "dynamics/simulate.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>

#include "dynamics/cvode_adapter.h"

namespace tiplab {

namespace {

// The integrator behind Simulate's loop: advance to an output time and give the state there,
// projected onto the constraints and realized to Stage::Acceleration.
class Stepper {
 public:
  virtual ~Stepper() = default;
  virtual const SimTK::State& AdvanceTo(double t) = 0;
  virtual double time() const = 0;
  virtual void FillStats(SimulationStats& s) const = 0;
};

// Simbody's RK-Merson or CPodes; outputs from its interpolation, projected (Simbody option).
class SimbodyStepper final : public Stepper {
 public:
  explicit SimbodyStepper(const ExcavatorSystem& sys) : sys_(sys) {
    const IntegratorSettings& is = sys.scenario().integrator;
    if (is.method == IntegratorMethod::kCPodes) {
      auto c = std::make_unique<SimTK::CPodesIntegrator>(sys.system(), SimTK::CPodes::BDF,
                                                         SimTK::CPodes::Newton);
      c->setOrderLimit(5);
      integ_ = std::move(c);
      integ_->setInternalStepLimit(1000000);
    } else {
      integ_ = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(sys.system());
    }
    if (is.max_steps > 0) integ_->setInternalStepLimit(static_cast<int>(is.max_steps));
    integ_->setAccuracy(is.accuracy);
    integ_->setConstraintTolerance(is.constraint_tolerance);
    // The envelope soil memory is raised at accepted step ends: its step cap, if smaller.
    double max_step = is.max_step;
    const double memory_step = sys.model().undercarriage.soil_memory_max_step;
    if (sys.contact().envelopeMemory() && memory_step > 0) {
      max_step = max_step > 0 ? std::min(max_step, memory_step) : memory_step;
    }
    if (max_step > 0) integ_->setMaximumStepSize(max_step);
    if (is.min_step > 0) integ_->setMinimumStepSize(is.min_step);
    integ_->setAllowInterpolation(true);
    integ_->setProjectInterpolatedStates(true);
    integ_->initialize(sys.initialState());
  }

  // stepTo returns early at the start of a continuous interval (right after initialize) and
  // when the internal step limit is reached: step until t is reached.
  const SimTK::State& AdvanceTo(double t) override {
    while (integ_->getTime() < t) {
      const auto status = integ_->stepTo(t);
      if (integ_->isSimulationOver()) {
        throw std::runtime_error("the integrator stopped: " +
                                 SimTK::Integrator::getTerminationReasonString(
                                     integ_->getTerminationReason()));
      }
      if (status == SimTK::Integrator::ReachedStepLimit) {
        throw std::runtime_error("internal step limit (max_steps) reached before the output time");
      }
    }
    const SimTK::State& s = integ_->getState();
    sys_.system().realize(s, SimTK::Stage::Acceleration);
    return s;
  }

  double time() const override { return integ_->getTime(); }

  void FillStats(SimulationStats& s) const override {
    s.steps_taken = integ_->getNumStepsTaken();
    s.steps_attempted = integ_->getNumStepsAttempted();
    s.error_test_failures = integ_->getNumErrorTestFailures();
    s.projections = integ_->getNumProjections();
    s.realizations = integ_->getNumRealizations();
  }

 private:
  const ExcavatorSystem& sys_;
  std::unique_ptr<SimTK::Integrator> integ_;
};

// The isolated CVODE; each output is CVODE's interpolant, projected by the adapter.
class CvodeStepper final : public Stepper {
 public:
  explicit CvodeStepper(const ExcavatorSystem& sys)
      : cvode_(sys.system(), sys.initialState(), MakeOptions(sys.scenario().integrator)) {}

  const SimTK::State& AdvanceTo(double t) override { return cvode_.AdvanceTo(t); }
  double time() const override { return cvode_.time(); }

  void FillStats(SimulationStats& s) const override {
    const sundials::SolverStats c = cvode_.stats();
    s.steps_taken = c.steps;
    s.steps_attempted = c.steps + c.error_test_failures + c.nonlinear_convergence_failures;
    s.error_test_failures = c.error_test_failures;
    s.projections = c.projections;
    s.realizations = c.rhs_evaluations + c.jacobian_rhs_evaluations;
  }

 private:
  // z is of order one (docs: pressures scaled by the supply pressure, spool and servo filter
  // states in [-] or m), so every unit scale is 1.
  static SimbodyCvode::Options MakeOptions(const IntegratorSettings& is) {
    SimbodyCvode::Options o;
    o.accuracy = is.accuracy;
    o.constraint_tolerance = is.constraint_tolerance;
    if (is.max_steps > 0) o.max_steps = is.max_steps;
    o.max_step = is.max_step;
    o.project = is.project;
    o.max_order = is.max_order;
    // Outputs interpolated, not stepped to: a stop at every 1 kHz output cut CVODE's steps to
    // at most 1 ms (kinematic paper_gentle: 3303 steps at 1 kHz against 900 at 10 Hz).
    o.stop_at_output = false;
    return o;
  }

  SimbodyCvode cvode_;
};

std::unique_ptr<Stepper> MakeStepper(const ExcavatorSystem& sys) {
  if (sys.scenario().integrator.method == IntegratorMethod::kCvode) {
    // The isolated CVODE steps internally without the accepted-step hook that updates the
    // envelope soil memory (an auto-update discrete variable): it would never be raised.
    if (sys.contact().envelopeMemory()) {
      throw std::runtime_error(
          "the cvode integrator does not update the envelope soil memory: use rk_merson or "
          "cpodes, or undercarriage.soil_memory: nodes");
    }
    return std::make_unique<CvodeStepper>(sys);
  }
  return std::make_unique<SimbodyStepper>(sys);
}

}  // namespace

SimulationResult Simulate(const ExcavatorSystem& sys,
                          const std::function<void(const TruthRecord&)>& on_record,
                          const SimulateControl& control) {
  SimulationResult out;
  const Scenario& sc = sys.scenario();
  const auto start = std::chrono::steady_clock::now();
  std::unique_ptr<Stepper> stepper;
  const long n_out = std::lround(sc.duration * sc.output_rate);
  double t_now = 0.0 - sc.settle_time;  // (not -0.0 in messages)
  double last_t = 0.0;                  // time of the last record [s]
  try {
    stepper = MakeStepper(sys);
    // Settling: the commands hold still before t = 0; nothing is recorded.
    if (sc.settle_time > 0) {
      stepper->AdvanceTo(0.0);
      t_now = 0.0;
    }
    for (long k = 0; k <= n_out; ++k) {
      const double t = static_cast<double>(k) / sc.output_rate;
      const SimTK::State& s = stepper->AdvanceTo(t);
      t_now = stepper->time();
      TruthRecord r = MeasureTruth(sys, s);
      const bool tipped = std::max(std::abs(r.pitch), std::abs(r.roll)) > sc.stop_tilt;
      if (on_record) on_record(r);
      UpdateTipEvents(r, out.record_count == 0, &out.events);
      ++out.record_count;
      last_t = r.t;
      if (control.keep_records) out.records.push_back(std::move(r));
      if (tipped) {
        out.tipover_time = t_now;
        break;
      }
      if (control.stop && control.stop->load() != 0 && k < n_out) {
        out.ok = false;
        out.interrupted = true;
        std::ostringstream os;
        os << "interrupted by signal " << control.stop->load() << " after the record at t = "
           << last_t + 0.0 << " s";
        out.failure = os.str();
        break;
      }
    }
  } catch (const std::exception& e) {
    out.ok = false;
    // The integrator's own time if it got past the last record (+ 0.0: never "-0").
    if (stepper) t_now = std::max(t_now, stepper->time());
    std::ostringstream os;
    os << "at t = " << t_now + 0.0 << " s: " << e.what();
    out.failure = os.str();
  }
  out.events.tipover = out.tipover_time;
  if (stepper) stepper->FillStats(out.stats);
  out.stats.simulated_seconds = out.record_count == 0 ? 0.0 : last_t;
  out.stats.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace tiplab

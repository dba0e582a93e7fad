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
//
// RK-Merson's outputs are interpolated here rather than by Simbody: Simbody's
// createInterpolatedState copies the whole advanced State, cache included, into its
// interpolated State for every report (about 0.65 MIr per 1 kHz record, docs/performance.md). This
// stepper asks Simbody for every internal step instead (setReturnEveryInternalStep: the step
// sequence is the same, as steps never stop at reports when interpolation is allowed), keeps
// the last two step ends' (t, y, y') and fills one persistent State with the same cubic Hermite
// interpolant and the same projection Simbody 3.7 applies (AbstractIntegratorRep::
// createInterpolatedState: interpolateOrder3, then realizeAndProjectKinematicsWithThrow with
// LocalOnly at the integrator's constraint tolerance), with the same operations in the same
// order, and the advanced State's discrete variables (the envelope soil memory), so every
// record is bit-identical (docs/performance.md; the committed results are the check).
// CPodes keeps Simbody's own interpolation (its interpolant is CPodes' polynomial).
class SimbodyStepper final : public Stepper {
 public:
  SimbodyStepper(const ExcavatorSystem& sys, bool simbody_interpolation) : sys_(sys) {
    const IntegratorSettings& is = sys.scenario().integrator;
    if (is.method == IntegratorMethod::kCPodes) {
      auto c = std::make_unique<SimTK::CPodesIntegrator>(sys.system(), SimTK::CPodes::BDF,
                                                         SimTK::CPodes::Newton);
      c->setOrderLimit(5);
      integ_ = std::move(c);
      integ_->setInternalStepLimit(1000000);
    } else {
      integ_ = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(sys.system());
      own_interpolation_ = !simbody_interpolation;
    }
    // Simbody's limit counts the steps of one stepTo call: with every step returned, the limit
    // is counted here, per output interval, as Simbody would.
    if (is.max_steps > 0) {
      max_steps_ = is.max_steps;
      if (!own_interpolation_) integ_->setInternalStepLimit(static_cast<int>(is.max_steps));
    }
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
    if (own_interpolation_) integ_->setReturnEveryInternalStep(true);
    integ_->initialize(sys.initialState());
    if (own_interpolation_) interp_ = integ_->getState();  // topology, instance, discrete vars
  }

  const SimTK::State& AdvanceTo(double t) override {
    return own_interpolation_ ? AdvanceInterpolating(t) : AdvanceBySimbody(t);
  }

  // The time of the state last returned (Simbody's getTime is that of its interpolated state);
  // while advancing, or after a failure inside it, the integrator's own.
  double time() const override { return last_ ? last_->getTime() : integ_->getTime(); }

  void FillStats(SimulationStats& s) const override {
    s.steps_taken = integ_->getNumStepsTaken();
    s.steps_attempted = integ_->getNumStepsAttempted();
    s.error_test_failures = integ_->getNumErrorTestFailures();
    // Simbody counts the projections of its interpolated states; ours are added.
    s.projections = integ_->getNumProjections() + interp_projections_;
    s.realizations = integ_->getNumRealizations();
  }

 private:
  // stepTo returns early at the start of a continuous interval (right after initialize) and
  // when the internal step limit is reached: step until t is reached.
  const SimTK::State& AdvanceBySimbody(double t) {
    while (integ_->getTime() < t) {
      const auto status = integ_->stepTo(t);
      CheckRunning();
      if (status == SimTK::Integrator::ReachedStepLimit) ThrowStepLimit();
    }
    const SimTK::State& s = integ_->getState();
    sys_.system().realize(s, SimTK::Stage::Acceleration);
    return s;
  }

  const SimTK::State& AdvanceInterpolating(double t) {
    const SimTK::System& system = sys_.system();
    if (last_ && last_->getTime() == t) return *last_;  // asked again (t = 0)
    last_ = nullptr;
    long steps = 0;
    while (integ_->getTime() < t) {
      // The step's start is the advanced state as returned (realized to Acceleration).
      const SimTK::State& a = integ_->getState();
      system.realize(a, SimTK::Stage::Acceleration);
      t_prev_ = a.getTime();
      y_prev_ = a.getY();
      ydot_prev_ = a.getYDot();
      // No report time inside the step: every internal step returns (TimeHasAdvanced); the
      // first call after initialize returns at once (StartOfContinuousInterval, no step).
      const auto status = integ_->stepTo(SimTK::Infinity);
      CheckRunning();
      if (status == SimTK::Integrator::TimeHasAdvanced) ++steps;
      if (max_steps_ > 0 && steps >= max_steps_ && integ_->getTime() < t) ThrowStepLimit();
    }
    const SimTK::State& a = integ_->getState();
    system.realize(a, SimTK::Stage::Acceleration);
    if (a.getTime() == t) {  // Simbody reports the advanced state itself
      last_ = &a;
      return a;
    }
    Interpolate(t, a);
    system.realize(interp_, SimTK::Stage::Acceleration);
    last_ = &interp_;
    return interp_;
  }

  // Cubic Hermite between (t0, y0, y0') and (t1, y1, y1'), then prescribed motion and a local
  // projection of q and u: the operations and their order of Simbody 3.7's interpolateOrder3
  // (coefficients computed as below; yt = ((cy0 y0 + cy1 y1) + cf0 f0) + cf1 f1 per element)
  // and realizeAndProjectKinematicsWithThrow.
  void Interpolate(double t, const SimTK::State& a) {
    const double t0 = t_prev_, t1 = a.getTime();
    const double h = t1 - t0, d = (t - t0) / h, d1 = d - 1, hdd1 = h * d * d1;
    const double dd32 = d * d * (3 - 2 * d);
    const double cy1 = dd32, cy0 = 1 - dd32, cf1 = hdd1 * d, cf0 = cf1 - hdd1;
    const SimTK::Vector& y1 = a.getY();
    const SimTK::Vector& f1 = a.getYDot();
    const int n = y1.size();
    y_.resize(n);
    for (int i = 0; i < n; ++i) {
      y_[i] = cy0 * y_prev_[i] + cy1 * y1[i] + cf0 * ydot_prev_[i] + cf1 * f1[i];
    }
    sys_.copyDiscreteState(a, interp_);  // Simbody's copy of the advanced State carries them
    interp_.updY() = y_;
    interp_.updTime() = t;

    const SimTK::System& system = sys_.system();
    SimTK::ProjectOptions options;
    options.setRequiredAccuracy(integ_->getConstraintToleranceInUse());
    options.setOption(SimTK::ProjectOptions::LocalOnly);
    system.realize(interp_, SimTK::Stage::Time);
    system.prescribeQ(interp_);
    system.realize(interp_, SimTK::Stage::Position);
    SimTK::Vector no_error_estimate;
    SimTK::ProjectResults results;
    system.projectQ(interp_, no_error_estimate, options, results);
    if (results.getAnyChangeMade()) ++interp_projections_;
    system.prescribeU(interp_);
    system.realize(interp_, SimTK::Stage::Velocity);
    results.clear();
    system.projectU(interp_, no_error_estimate, options, results);
    if (results.getAnyChangeMade()) ++interp_projections_;
  }

  void CheckRunning() const {
    if (integ_->isSimulationOver()) {
      throw std::runtime_error("the integrator stopped: " +
                               SimTK::Integrator::getTerminationReasonString(
                                   integ_->getTerminationReason()));
    }
  }
  [[noreturn]] static void ThrowStepLimit() {
    throw std::runtime_error("internal step limit (max_steps) reached before the output time");
  }

  const ExcavatorSystem& sys_;
  std::unique_ptr<SimTK::Integrator> integ_;
  bool own_interpolation_ = false;  // RK-Merson: outputs interpolated by this class
  long max_steps_ = 0;              // steps per output interval (0: no limit)
  SimTK::State interp_;             // the persistent output State
  // The State last returned (interp_ or the integrator's own); nullptr while advancing.
  const SimTK::State* last_ = nullptr;
  double t_prev_ = 0;
  SimTK::Vector y_prev_, ydot_prev_, y_;
  int interp_projections_ = 0;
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

std::unique_ptr<Stepper> MakeStepper(const ExcavatorSystem& sys, bool simbody_interpolation) {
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
  return std::make_unique<SimbodyStepper>(sys, simbody_interpolation);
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
    stepper = MakeStepper(sys, control.simbody_interpolation);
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

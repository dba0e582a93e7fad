#include "validation/andrews_simbody_cvode.h"

#include <vector>

#include "sundials/cvode_bdf.h"
#include "validation/andrews_simbody_model.h"

namespace tiplab::validation::detail {

namespace {

// Adapts a Simbody system to CVODE's plain arrays: y = (q, u) of a working State.
class SimbodyOdeAdapter {
 public:
  SimbodyOdeAdapter(const SimTK::MultibodySystem& system, const SimTK::State& initial,
                    double accuracy)
      : system_(system), state_(initial), nq_(initial.getNQ()), nu_(initial.getNU()),
        accuracy_(accuracy) {}

  int size() const { return nq_ + nu_; }

  void Load(double t, const double* y) {
    state_.setTime(t);
    for (int i = 0; i < nq_; ++i) state_.updQ()[i] = y[i];
    for (int i = 0; i < nu_; ++i) state_.updU()[i] = y[nq_ + i];
  }

  void Store(double* y) const {
    for (int i = 0; i < nq_; ++i) y[i] = state_.getQ()[i];
    for (int i = 0; i < nu_; ++i) y[nq_ + i] = state_.getU()[i];
  }

  // ydot = (qdot, udot); udot satisfies the acceleration constraints.
  void CalcDerivatives(double t, const double* y, double* ydot) {
    Load(t, y);
    system_.realize(state_, SimTK::Stage::Acceleration);
    for (int i = 0; i < nq_; ++i) ydot[i] = state_.getQDot()[i];
    for (int i = 0; i < nu_; ++i) ydot[nq_ + i] = state_.getUDot()[i];
  }

  // CVODE projection: corr moves y onto the position and velocity constraints; err (if given)
  // loses its constraint-normal part.
  void Project(double t, const double* y, double* corr, double* err) {
    Load(t, y);
    SimTK::Vector q_err, u_err;
    if (err != nullptr) {
      q_err = SimTK::Vector(nq_, err);
      u_err = SimTK::Vector(nu_, err + nq_);
    }
    SimTK::ProjectOptions options(accuracy_);
    options.setOption(SimTK::ProjectOptions::UseInfinityNorm);
    SimTK::ProjectResults results;
    system_.realize(state_, SimTK::Stage::Position);
    system_.projectQ(state_, q_err, options, results);
    system_.realize(state_, SimTK::Stage::Velocity);
    system_.projectU(state_, u_err, options, results);
    Store(corr);
    for (int i = 0; i < size(); ++i) corr[i] -= y[i];
    if (err != nullptr) {
      for (int i = 0; i < nq_; ++i) err[i] = q_err[i];
      for (int i = 0; i < nu_; ++i) err[nq_ + i] = u_err[i];
    }
  }

 private:
  const SimTK::MultibodySystem& system_;
  SimTK::State state_;
  int nq_, nu_;
  double accuracy_;
};

}  // namespace

AndrewsTrajectory RunAndrewsSimbodyWithCvode(const AndrewsParameters& p,
                                             const SimbodyRunOptions& options) {
  AndrewsSimbodyModel model(p);
  const SimTK::State initial = model.MakeInitialState();
  // Projection accuracy: as the Simbody integrators (setConstraintTolerance = accuracy).
  SimbodyOdeAdapter ode(model.system, initial, options.accuracy);
  sundials::CvodeBdf::Options opt;
  opt.rtol = options.accuracy;
  opt.atol = options.accuracy;
  opt.projection = [&ode](double t, const double* y, double* corr, double, double* err) {
    ode.Project(t, y, corr, err);
  };
  sundials::CvodeBdf solver(
      ode.size(),
      [&ode](double t, const double* y, double* ydot) { ode.CalcDerivatives(t, y, ydot); }, opt);

  AndrewsTrajectory out;
  out.method = "simbody-isolated-cvode";
  out.accuracy = options.accuracy;
  out.time = MakeOutputTimes(options.end_time, options.output_intervals);
  std::vector<double> y(static_cast<std::size_t>(ode.size()));
  SimTK::State report = initial;
  const RunTimer timer;
  for (int i = 0; i < initial.getNQ(); ++i) y[i] = initial.getQ()[i];
  for (int i = 0; i < initial.getNU(); ++i) y[initial.getNQ() + i] = initial.getU()[i];
  solver.Initialize(0.0, y.data());
  for (double t : out.time) {
    if (t > 0.0) solver.AdvanceTo(t, y.data());
    for (int i = 0; i < report.getNQ(); ++i) report.updQ()[i] = y[i];
    for (int i = 0; i < report.getNU(); ++i) report.updU()[i] = y[report.getNQ() + i];
    out.q.push_back(model.GetQ(report));
    out.v.push_back(model.GetU(report));
  }
  timer.Stop(out);
  const sundials::SolverStats s = solver.stats();
  out.steps = s.steps;
  out.rhs_evaluations = s.rhs_evaluations + s.jacobian_rhs_evaluations;
  out.projections = s.projections;
  return out;
}

}  // namespace tiplab::validation::detail

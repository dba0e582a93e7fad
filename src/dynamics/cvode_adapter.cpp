#include "dynamics/cvode_adapter.h"

namespace tiplab {

SimbodyCvode::SimbodyCvode(const SimTK::MultibodySystem& system, const SimTK::State& initial,
                           const Options& options)
    : system_(system), options_(options), work_(initial), output_(initial),
      nq_(initial.getNQ()), nu_(initial.getNU()), ny_(initial.getNY()),
      time_(initial.getTime()), y_(static_cast<std::size_t>(ny_)) {
  sundials::CvodeBdf::Options opt;
  opt.rtol = options.accuracy;
  opt.atol_vector.resize(y_.size());
  for (int i = 0; i < ny_; ++i) {
    const double scale = i < nq_ ? options.q_scale : i < nq_ + nu_ ? options.u_scale
                                                                   : options.z_scale;
    opt.atol_vector[i] = options.accuracy * scale;
  }
  opt.max_steps = options.max_steps;
  opt.max_step = options.max_step;
  opt.max_order = options.max_order;
  opt.stop_at_output = options.stop_at_output;
  if (options.project) {
    opt.projection = [this](double t, const double* y, double* corr, double, double* err) {
      Project(t, y, corr, err);
    };
  }
  solver_ = std::make_unique<sundials::CvodeBdf>(
      ny_, [this](double t, const double* y, double* ydot) { CalcDerivatives(t, y, ydot); }, opt);
  for (int i = 0; i < ny_; ++i) y_[i] = initial.getY()[i];
  solver_->Initialize(time_, y_.data());
}

SimbodyCvode::~SimbodyCvode() = default;

void SimbodyCvode::Load(double t, const double* y, SimTK::State& s) const {
  s.setTime(t);
  SimTK::Vector& ys = s.updY();
  for (int i = 0; i < ny_; ++i) ys[i] = y[i];
}

void SimbodyCvode::CalcDerivatives(double t, const double* y, double* ydot) {
  Load(t, y, work_);
  SimTK::Vector no_q_err, no_u_err;
  ProjectState(work_, false, no_q_err, no_u_err);
  system_.realize(work_, SimTK::Stage::Acceleration);
  const SimTK::Vector& yd = work_.getYDot();
  for (int i = 0; i < ny_; ++i) ydot[i] = yd[i];
}

void SimbodyCvode::ProjectState(SimTK::State& s, bool project, SimTK::Vector& q_err,
                                SimTK::Vector& u_err) const {
  SimTK::ProjectOptions po(options_.constraint_tolerance);
  po.setOption(SimTK::ProjectOptions::UseInfinityNorm);
  SimTK::ProjectResults results;
  system_.realize(s, SimTK::Stage::Time);
  system_.prescribeQ(s);
  system_.realize(s, SimTK::Stage::Position);
  if (project) system_.projectQ(s, q_err, po, results);
  system_.prescribeU(s);
  system_.realize(s, SimTK::Stage::Velocity);
  if (project) system_.projectU(s, u_err, po, results);
}

void SimbodyCvode::Project(double t, const double* y, double* corr, double* err) {
  Load(t, y, work_);
  SimTK::Vector q_err, u_err;
  if (err != nullptr) {
    q_err = SimTK::Vector(nq_, err);
    u_err = SimTK::Vector(nu_, err + nq_);
  }
  ProjectState(work_, true, q_err, u_err);
  const SimTK::Vector& yp = work_.getY();
  for (int i = 0; i < ny_; ++i) corr[i] = yp[i] - y[i];
  if (err != nullptr) {
    for (int i = 0; i < nq_; ++i) err[i] = q_err[i];
    for (int i = 0; i < nu_; ++i) err[nq_ + i] = u_err[i];
  }
}

const SimTK::State& SimbodyCvode::AdvanceTo(double t) {
  if (t > time_) {
    solver_->AdvanceTo(t, y_.data());
    time_ = t;
  }
  Load(time_, y_.data(), output_);
  SimTK::Vector no_q_err, no_u_err;
  ProjectState(output_, options_.project, no_q_err, no_u_err);
  system_.realize(output_, SimTK::Stage::Acceleration);
  return output_;
}

sundials::SolverStats SimbodyCvode::stats() const { return solver_->stats(); }

}  // namespace tiplab

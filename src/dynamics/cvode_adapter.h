// Integrates any Simbody system with the isolated CVODE (tiplab::sundials::CvodeBdf):
//   y = the State's Y = (q, u, z);
//   y' = (qdot, udot, zdot) from realize(Stage::Acceleration), after prescribeQ/prescribeU
//        (prescribed motion is applied exactly, as Simbody's own integrators do), so udot
//        satisfies the acceleration constraints (multipliers included);
//   CVODE's projection = prescribeQ + projectQ, then prescribeU + projectU, which also remove
//        the constraint-normal part of CVODE's local error estimate.
// rtol = accuracy; atol per component = accuracy times a unit scale (q in m or rad, u in m/s or
// rad/s, z as the system scales it).
// CVODE's output at a requested time is its own interpolant and is not projected: AdvanceTo
// projects a copy of it (prescribe + project, as above) before returning it; the copy does
// not feed back into the integration.
#pragma once

#include <memory>
#include <vector>

#include "dynamics/simbody.h"
#include "sundials/cvode_bdf.h"

namespace tiplab {

class SimbodyCvode {
 public:
  struct Options {
    double accuracy = 1e-6;               // CVODE rtol
    double q_scale = 1.0, u_scale = 1.0, z_scale = 1.0;  // atol_i = accuracy * scale
    double constraint_tolerance = 1e-10;  // projection accuracy (infinity norm)
    long max_steps = 100000;              // internal steps per AdvanceTo
    double max_step = 0.0;                // 0: unlimited [s]
    bool project = true;                  // false: constraints drift (for drift studies only)
    int max_order = 5;                    // BDF order limit 1..5 (orders 1 and 2 are A-stable)
    // false: outputs are CVODE's interpolant between its own steps (sundials::CvodeBdf's
    // stop_at_output); true: every output time ends a step.
    bool stop_at_output = true;
  };

  // Starts at initial.getTime() from `initial` (which must satisfy the constraints).
  SimbodyCvode(const SimTK::MultibodySystem& system, const SimTK::State& initial,
               const Options& options);
  ~SimbodyCvode();
  SimbodyCvode(const SimbodyCvode&) = delete;
  SimbodyCvode& operator=(const SimbodyCvode&) = delete;

  // Integrates to t (>= time()) and returns the projected state there, realized to
  // Stage::Acceleration. Throws sundials::SolverError when CVODE fails.
  const SimTK::State& AdvanceTo(double t);
  double time() const { return time_; }
  sundials::SolverStats stats() const;

 private:
  void Load(double t, const double* y, SimTK::State& s) const;
  void CalcDerivatives(double t, const double* y, double* ydot);
  // corr = projected(y) - y; err (if not null) loses its constraint-normal part.
  void Project(double t, const double* y, double* corr, double* err);
  // Applies prescribed motion to s and, if `project`, projects it onto the constraints;
  // q_err / u_err: error estimates to project along (may be empty). s ends at Stage::Velocity.
  void ProjectState(SimTK::State& s, bool project, SimTK::Vector& q_err,
                    SimTK::Vector& u_err) const;

  const SimTK::MultibodySystem& system_;
  Options options_;
  SimTK::State work_, output_;
  int nq_, nu_, ny_;
  double time_;
  std::vector<double> y_;
  std::unique_ptr<sundials::CvodeBdf> solver_;
};

}  // namespace tiplab

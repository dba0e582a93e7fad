#include "validation/andrews_cvode.h"

#include <Eigen/Dense>

#include <vector>

#include "sundials/cvode_bdf.h"
#include "validation/andrews_equations.h"

namespace tiplab::validation {

namespace {

// x = (q, v); the projection corr = P(x) - x and err <- (I - G^T (G G^T)^-1 G) err per block.
void ProjectOntoConstraints(const AndrewsParameters& p, const double* x, double* corr,
                            double* err) {
  Vector7 q = Eigen::Map<const Vector7>(x);
  const Eigen::Map<const Vector7> v(x + 7);
  for (int iter = 0; iter < 5; ++iter) {
    const Vector6 g = CalcAndrewsConstraints(p, q);
    if (g.cwiseAbs().maxCoeff() < 1e-16) break;
    const Matrix67 gq = CalcAndrewsConstraintJacobian(p, q);
    q -= gq.transpose() * (gq * gq.transpose()).ldlt().solve(g);
  }
  const Matrix67 gq = CalcAndrewsConstraintJacobian(p, q);
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ggt(gq * gq.transpose());
  const Vector7 v_projected = v - gq.transpose() * ggt.solve(gq * v);
  Eigen::Map<Vector7> corr_q(corr), corr_v(corr + 7);
  corr_q = q - Eigen::Map<const Vector7>(x);
  corr_v = v_projected - v;
  if (err != nullptr) {
    for (int block = 0; block < 2; ++block) {
      Eigen::Map<Vector7> e(err + 7 * block);
      e -= gq.transpose() * ggt.solve(gq * e);
    }
  }
}

}  // namespace

AndrewsTrajectory RunAndrewsCvode(const AndrewsParameters& p, const CvodeRunOptions& options) {
  sundials::CvodeBdf::Options opt;
  opt.rtol = options.rtol;
  opt.atol = options.atol;
  opt.projection = [&p](double, const double* x, double* corr, double, double* err) {
    ProjectOntoConstraints(p, x, corr, err);
  };
  sundials::CvodeBdf solver(
      14,
      [&p](double, const double* x, double* xdot) {
        const Eigen::Map<const Vector7> q(x), v(x + 7);
        Eigen::Map<Vector7> qdot(xdot), vdot(xdot + 7);
        qdot = v;
        vdot = CalcAndrewsAccelerations(p, q, v).qdd;
      },
      opt);

  std::vector<double> x(14, 0.0);
  for (int i = 0; i < 7; ++i) x[i] = kAndrewsQ0[i];
  AndrewsTrajectory out;
  out.method = "cvode-bdf-projected";
  out.accuracy = options.rtol;
  out.time = MakeOutputTimes(options.end_time, options.output_intervals);
  const RunTimer timer;
  solver.Initialize(0.0, x.data());
  for (double t : out.time) {
    if (t > 0.0) solver.AdvanceTo(t, x.data());
    Angles q{}, v{};
    for (int i = 0; i < 7; ++i) {
      q[i] = x[i];
      v[i] = x[7 + i];
    }
    out.q.push_back(q);
    out.v.push_back(v);
  }
  timer.Stop(out);
  const sundials::SolverStats s = solver.stats();
  out.steps = s.steps;
  out.rhs_evaluations = s.rhs_evaluations + s.jacobian_rhs_evaluations;
  out.projections = s.projections;
  return out;
}

}  // namespace tiplab::validation

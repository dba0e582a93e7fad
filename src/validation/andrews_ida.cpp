#include "validation/andrews_ida.h"

#include <Eigen/Dense>

#include <vector>

#include "sundials/ida_dae.h"
#include "validation/andrews_equations.h"

namespace tiplab::validation {

namespace {

// Layout of the index-1 unknowns.
constexpr int kQ = 0, kV = 7, kLambda = 14, kSize = 20;

void Index1Residual(const AndrewsParameters& p, const double* y, const double* yp, double* r) {
  const Eigen::Map<const Vector7> q(y + kQ), v(y + kV), qp(yp + kQ), vp(yp + kV);
  const Eigen::Map<const Vector6> lambda(y + kLambda);
  const Matrix67 gq = CalcAndrewsConstraintJacobian(p, q);
  Eigen::Map<Vector7>(r + kQ) = qp - v;
  Eigen::Map<Vector7>(r + kV) =
      CalcAndrewsMassMatrix(p, q) * vp - CalcAndrewsForces(p, q, v) + gq.transpose() * lambda;
  Eigen::Map<Vector6>(r + kLambda) = gq * vp + CalcAndrewsConstraintBias(p, q, v);
}

// Consistent y, y' for given q, v: q' = v, v' and lambda from the index-1 problem.
void MakeConsistent(const AndrewsParameters& p, const Vector7& q, const Vector7& v,
                    std::vector<double>& y, std::vector<double>& yp) {
  const AndrewsAccelerations acc = CalcAndrewsAccelerations(p, q, v);
  Eigen::Map<Vector7>(y.data() + kQ) = q;
  Eigen::Map<Vector7>(y.data() + kV) = v;
  Eigen::Map<Vector6>(y.data() + kLambda) = acc.lambda;
  Eigen::Map<Vector7>(yp.data() + kQ) = v;
  Eigen::Map<Vector7>(yp.data() + kV) = acc.qdd;
  Eigen::Map<Vector6>(yp.data() + kLambda).setZero();
}

// Minimum-norm projection of q onto g(q) = 0 (Gauss-Newton) and of v onto G(q) v = 0.
void Project(const AndrewsParameters& p, Vector7& q, Vector7& v) {
  for (int iter = 0; iter < 5; ++iter) {
    const Vector6 g = CalcAndrewsConstraints(p, q);
    if (g.cwiseAbs().maxCoeff() < 1e-16) break;
    const Matrix67 gq = CalcAndrewsConstraintJacobian(p, q);
    q -= gq.transpose() * (gq * gq.transpose()).ldlt().solve(g);
  }
  const Matrix67 gq = CalcAndrewsConstraintJacobian(p, q);
  v -= gq.transpose() * (gq * gq.transpose()).ldlt().solve(gq * v);
}

}  // namespace

AndrewsTrajectory RunAndrewsIda(const AndrewsParameters& p, const IdaRunOptions& options) {
  sundials::IdaDae::Options opt;
  opt.rtol = options.rtol;
  opt.atol = options.atol;
  opt.differential_id.assign(kSize, 1.0);
  for (int i = kLambda; i < kSize; ++i) opt.differential_id[i] = 0.0;
  opt.suppress_algebraic_error = true;  // lambda: see andrews_ida.h
  sundials::IdaDae solver(
      kSize,
      [&p](double, const double* y, const double* yp, double* r) { Index1Residual(p, y, yp, r); },
      opt);

  std::vector<double> y(kSize, 0.0), yp(kSize, 0.0);
  Vector7 q = Eigen::Map<const Vector7>(kAndrewsQ0.data());
  Vector7 v = Vector7::Zero();
  MakeConsistent(p, q, v, y, yp);

  AndrewsTrajectory out;
  out.method = "ida-index1-projected";
  out.accuracy = options.rtol;
  out.time = MakeOutputTimes(options.end_time, options.output_intervals);
  long steps = 0, evaluations = 0;
  const RunTimer timer;
  solver.Initialize(0.0, y.data(), yp.data());
  for (double t : out.time) {
    if (t > 0.0) {
      solver.AdvanceTo(t, y.data(), yp.data());
      q = Eigen::Map<const Vector7>(y.data() + kQ);
      v = Eigen::Map<const Vector7>(y.data() + kV);
      if (CalcAndrewsConstraints(p, q).cwiseAbs().maxCoeff() > options.projection_threshold) {
        Project(p, q, v);
        MakeConsistent(p, q, v, y, yp);
        const sundials::SolverStats s = solver.stats();
        steps += s.steps;
        evaluations += s.rhs_evaluations + s.jacobian_rhs_evaluations;
        solver.Initialize(t, y.data(), yp.data());
        ++out.projections;
      }
    }
    Angles qa{}, va{};
    for (int i = 0; i < 7; ++i) {
      qa[i] = q[i];
      va[i] = v[i];
    }
    out.q.push_back(qa);
    out.v.push_back(va);
  }
  timer.Stop(out);
  const sundials::SolverStats s = solver.stats();
  out.steps = steps + s.steps;
  out.rhs_evaluations = evaluations + s.rhs_evaluations + s.jacobian_rhs_evaluations;
  return out;
}

}  // namespace tiplab::validation

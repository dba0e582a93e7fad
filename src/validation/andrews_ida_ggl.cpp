#include "validation/andrews_ida_ggl.h"

#include <vector>

#include "sundials/ida_dae.h"
#include "validation/andrews_equations.h"

namespace tiplab::validation {

namespace {

// Layout of the GGL unknowns.
constexpr int kQ = 0, kV = 7, kLambda = 14, kMu = 20, kSize = 26;

void GglResidual(const AndrewsParameters& p, const double* y, const double* yp, double* r) {
  const Eigen::Map<const Vector7> q(y + kQ), v(y + kV), qp(yp + kQ), vp(yp + kV);
  const Eigen::Map<const Vector6> lambda(y + kLambda), mu(y + kMu);
  const Matrix67 gq = CalcAndrewsConstraintJacobian(p, q);
  Eigen::Map<Vector7> r_q(r + kQ), r_v(r + kV);
  Eigen::Map<Vector6> r_g(r + kLambda), r_gv(r + kMu);
  r_q = qp - v + gq.transpose() * mu;
  r_v = CalcAndrewsMassMatrix(p, q) * vp - CalcAndrewsForces(p, q, v) + gq.transpose() * lambda;
  r_g = CalcAndrewsConstraints(p, q);
  r_gv = gq * v;
}

}  // namespace

AndrewsTrajectory RunAndrewsIdaGgl(const AndrewsParameters& p, const IdaGglRunOptions& options) {
  sundials::IdaDae::Options opt;
  opt.rtol = options.rtol;
  opt.atol_vector.assign(kSize, options.atol_algebraic);
  opt.differential_id.assign(kSize, 0.0);
  for (int i = 0; i < kLambda; ++i) {
    opt.atol_vector[i] = options.atol;
    opt.differential_id[i] = 1.0;
  }
  opt.suppress_algebraic_error = true;
  sundials::IdaDae solver(
      kSize,
      [&p](double, const double* y, const double* yp, double* r) { GglResidual(p, y, yp, r); },
      opt);

  // Consistent start: published q, v = 0, mu = 0; v' and lambda from the index-1 problem.
  std::vector<double> y(kSize, 0.0), yp(kSize, 0.0);
  const Vector7 q0 = Eigen::Map<const Vector7>(kAndrewsQ0.data());
  const AndrewsAccelerations acc = CalcAndrewsAccelerations(p, q0, Vector7::Zero());
  for (int i = 0; i < 7; ++i) {
    y[kQ + i] = q0[i];
    yp[kV + i] = acc.qdd[i];
  }
  for (int i = 0; i < 6; ++i) y[kLambda + i] = acc.lambda[i];

  AndrewsTrajectory out;
  out.method = "ida-ggl-index2";
  out.accuracy = options.rtol;
  out.time = MakeOutputTimes(options.end_time, options.output_intervals);
  const RunTimer timer;
  solver.Initialize(0.0, y.data(), yp.data());
  for (double t : out.time) {
    if (t > 0.0) solver.AdvanceTo(t, y.data(), yp.data());
    Angles q{}, v{};
    for (int i = 0; i < 7; ++i) {
      q[i] = y[kQ + i];
      v[i] = y[kV + i];
    }
    out.q.push_back(q);
    out.v.push_back(v);
  }
  timer.Stop(out);
  const sundials::SolverStats s = solver.stats();
  out.steps = s.steps;
  out.rhs_evaluations = s.rhs_evaluations + s.jacobian_rhs_evaluations;
  return out;
}

}  // namespace tiplab::validation

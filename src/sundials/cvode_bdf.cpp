#include "sundials/cvode_bdf.h"

#include <cvode/cvode.h>
#include <cvode/cvode_proj.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cstdlib>
#include <string>
#include <utility>

#include "sundials/callback_guard.h"

namespace tiplab::sundials {

struct CvodeBdf::Impl {
  int n = 0;
  RhsFn rhs;
  Options options;
  SUNContext ctx = nullptr;
  void* mem = nullptr;
  N_Vector y = nullptr;
  N_Vector atol = nullptr;
  SUNMatrix jac = nullptr;
  SUNLinearSolver ls = nullptr;
  double t = 0.0;
  bool initialized = false;
  detail::CallbackGuard guard;

  void Check(int flag, const char* what) {
    // CVodeGetReturnFlagName returns a malloc'd string.
    char* name = flag < 0 ? CVodeGetReturnFlagName(flag) : nullptr;
    const std::string flag_name = name ? name : "";
    std::free(name);
    guard.Check(flag, what, flag_name.c_str());
  }

  static int Rhs(realtype t, N_Vector y, N_Vector ydot, void* data) {
    auto* self = static_cast<Impl*>(data);
    return self->guard.Run(
        [&] { self->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot)); });
  }
  static int Jac(realtype t, N_Vector y, N_Vector fy, SUNMatrix j, void* data, N_Vector,
                 N_Vector, N_Vector) {
    auto* self = static_cast<Impl*>(data);
    return self->guard.Run([&] {
      self->options.jacobian(t, N_VGetArrayPointer(y), N_VGetArrayPointer(fy),
                             SUNDenseMatrix_Data(j));
    });
  }
  static int Proj(realtype t, N_Vector y, N_Vector corr, realtype eps, N_Vector err,
                  void* data) {
    auto* self = static_cast<Impl*>(data);
    return self->guard.Run([&] {
      self->options.projection(t, N_VGetArrayPointer(y), N_VGetArrayPointer(corr), eps,
                               err ? N_VGetArrayPointer(err) : nullptr);
    });
  }
  static void Error(int, const char*, const char* function, char* msg, void* data) {
    static_cast<Impl*>(data)->guard.SetMessage(function, msg);
  }

  ~Impl() {
    if (mem) CVodeFree(&mem);
    if (ls) SUNLinSolFree(ls);
    if (jac) SUNMatDestroy(jac);
    if (atol) N_VDestroy(atol);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }
};

CvodeBdf::CvodeBdf(int n, RhsFn rhs, Options options) : impl_(std::make_unique<Impl>()) {
  if (n <= 0) throw SolverError("CvodeBdf: size must be positive, got " + std::to_string(n), 0);
  if (!rhs) throw SolverError("CvodeBdf: no right-hand side given", 0);
  if (!options.atol_vector.empty() && static_cast<int>(options.atol_vector.size()) != n) {
    throw SolverError("CvodeBdf: atol_vector has " + std::to_string(options.atol_vector.size()) +
                          " entries, expected " + std::to_string(n),
                      0);
  }
  Impl& m = *impl_;
  m.n = n;
  m.rhs = std::move(rhs);
  m.options = std::move(options);
  m.Check(SUNContext_Create(nullptr, &m.ctx), "SUNContext_Create");
  m.y = N_VNew_Serial(n, m.ctx);
  N_VConst(0.0, m.y);
  m.mem = CVodeCreate(CV_BDF, m.ctx);
  if (!m.mem) throw SolverError("CVodeCreate failed", -1);
  m.Check(CVodeSetErrHandlerFn(m.mem, &Impl::Error, &m), "CVodeSetErrHandlerFn");
  m.Check(CVodeInit(m.mem, &Impl::Rhs, 0.0, m.y), "CVodeInit");
  m.Check(CVodeSetUserData(m.mem, &m), "CVodeSetUserData");
  if (m.options.atol_vector.empty()) {
    m.Check(CVodeSStolerances(m.mem, m.options.rtol, m.options.atol), "CVodeSStolerances");
  } else {
    m.atol = N_VNew_Serial(n, m.ctx);
    for (int i = 0; i < n; ++i) N_VGetArrayPointer(m.atol)[i] = m.options.atol_vector[i];
    m.Check(CVodeSVtolerances(m.mem, m.options.rtol, m.atol), "CVodeSVtolerances");
  }
  m.jac = SUNDenseMatrix(n, n, m.ctx);
  m.ls = SUNLinSol_Dense(m.y, m.jac, m.ctx);
  m.Check(CVodeSetLinearSolver(m.mem, m.ls, m.jac), "CVodeSetLinearSolver");
  if (m.options.jacobian) m.Check(CVodeSetJacFn(m.mem, &Impl::Jac), "CVodeSetJacFn");
  if (m.options.projection) m.Check(CVodeSetProjFn(m.mem, &Impl::Proj), "CVodeSetProjFn");
  m.Check(CVodeSetMaxNumSteps(m.mem, m.options.max_steps), "CVodeSetMaxNumSteps");
  m.Check(CVodeSetMaxOrd(m.mem, m.options.max_order), "CVodeSetMaxOrd");
  if (m.options.initial_step > 0.0) {
    m.Check(CVodeSetInitStep(m.mem, m.options.initial_step), "CVodeSetInitStep");
  }
  if (m.options.max_step > 0.0) {
    m.Check(CVodeSetMaxStep(m.mem, m.options.max_step), "CVodeSetMaxStep");
  }
}

CvodeBdf::~CvodeBdf() = default;

void CvodeBdf::Initialize(double t0, const double* y0) {
  Impl& m = *impl_;
  for (int i = 0; i < m.n; ++i) N_VGetArrayPointer(m.y)[i] = y0[i];
  m.Check(CVodeReInit(m.mem, t0, m.y), "CVodeReInit");
  m.t = t0;
  m.initialized = true;
}

void CvodeBdf::AdvanceTo(double t_out, double* y_out) {
  Impl& m = *impl_;
  if (!m.initialized) throw SolverError("CvodeBdf::AdvanceTo called before Initialize", 0);
  if (m.options.stop_at_output) m.Check(CVodeSetStopTime(m.mem, t_out), "CVodeSetStopTime");
  realtype t_reached = m.t;
  m.Check(CVode(m.mem, t_out, m.y, &t_reached, CV_NORMAL), "CVode");
  m.t = t_reached;
  for (int i = 0; i < m.n; ++i) y_out[i] = N_VGetArrayPointer(m.y)[i];
}

int CvodeBdf::size() const { return impl_->n; }

double CvodeBdf::time() const { return impl_->t; }

SolverStats CvodeBdf::stats() const {
  Impl& m = *impl_;
  SolverStats s;
  CVodeGetNumSteps(m.mem, &s.steps);
  CVodeGetNumRhsEvals(m.mem, &s.rhs_evaluations);
  CVodeGetNumLinRhsEvals(m.mem, &s.jacobian_rhs_evaluations);
  CVodeGetNumJacEvals(m.mem, &s.jacobian_evaluations);
  CVodeGetNumErrTestFails(m.mem, &s.error_test_failures);
  CVodeGetNumNonlinSolvIters(m.mem, &s.nonlinear_iterations);
  CVodeGetNumNonlinSolvConvFails(m.mem, &s.nonlinear_convergence_failures);
  if (m.options.projection) CVodeGetNumProjEvals(m.mem, &s.projections);
  CVodeGetLastOrder(m.mem, &s.last_order);
  realtype h = 0.0;
  CVodeGetLastStep(m.mem, &h);
  s.last_step = h;
  return s;
}

}  // namespace tiplab::sundials

#include "sundials/ida_dae.h"

#include <ida/ida.h>
#include <ida/ida_ls.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cstdlib>
#include <string>
#include <utility>

#include "sundials/callback_guard.h"

namespace tiplab::sundials {

struct IdaDae::Impl {
  int n = 0;
  ResidualFn residual;
  Options options;
  SUNContext ctx = nullptr;
  void* mem = nullptr;
  N_Vector y = nullptr;
  N_Vector yp = nullptr;
  N_Vector atol = nullptr;
  N_Vector id = nullptr;
  SUNMatrix jac = nullptr;
  SUNLinearSolver ls = nullptr;
  double t = 0.0;
  bool initialized = false;
  detail::CallbackGuard guard;

  void Check(int flag, const char* what) {
    // IDAGetReturnFlagName returns a malloc'd string.
    char* name = flag < 0 ? IDAGetReturnFlagName(flag) : nullptr;
    const std::string flag_name = name ? name : "";
    std::free(name);
    guard.Check(flag, what, flag_name.c_str());
  }

  static int Residual(realtype t, N_Vector y, N_Vector yp, N_Vector r, void* data) {
    auto* self = static_cast<Impl*>(data);
    return self->guard.Run([&] {
      self->residual(t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), N_VGetArrayPointer(r));
    });
  }
  static int Jac(realtype t, realtype cj, N_Vector y, N_Vector yp, N_Vector r, SUNMatrix j,
                 void* data, N_Vector, N_Vector, N_Vector) {
    auto* self = static_cast<Impl*>(data);
    return self->guard.Run([&] {
      self->options.jacobian(t, cj, N_VGetArrayPointer(y), N_VGetArrayPointer(yp),
                             N_VGetArrayPointer(r), SUNDenseMatrix_Data(j));
    });
  }
  static void Error(int, const char*, const char* function, char* msg, void* data) {
    static_cast<Impl*>(data)->guard.SetMessage(function, msg);
  }

  ~Impl() {
    if (mem) IDAFree(&mem);
    if (ls) SUNLinSolFree(ls);
    if (jac) SUNMatDestroy(jac);
    if (id) N_VDestroy(id);
    if (atol) N_VDestroy(atol);
    if (yp) N_VDestroy(yp);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }
};

namespace {

void CheckLength(const std::vector<double>& v, int n, const char* name) {
  if (!v.empty() && static_cast<int>(v.size()) != n) {
    throw SolverError(std::string("IdaDae: ") + name + " has " + std::to_string(v.size()) +
                          " entries, expected " + std::to_string(n),
                      0);
  }
}

}  // namespace

IdaDae::IdaDae(int n, ResidualFn residual, Options options) : impl_(std::make_unique<Impl>()) {
  if (n <= 0) throw SolverError("IdaDae: size must be positive, got " + std::to_string(n), 0);
  if (!residual) throw SolverError("IdaDae: no residual given", 0);
  CheckLength(options.atol_vector, n, "atol_vector");
  CheckLength(options.differential_id, n, "differential_id");
  if (options.suppress_algebraic_error && options.differential_id.empty()) {
    throw SolverError("IdaDae: suppress_algebraic_error needs differential_id", 0);
  }
  Impl& m = *impl_;
  m.n = n;
  m.residual = std::move(residual);
  m.options = std::move(options);
  m.Check(SUNContext_Create(nullptr, &m.ctx), "SUNContext_Create");
  m.y = N_VNew_Serial(n, m.ctx);
  m.yp = N_VNew_Serial(n, m.ctx);
  N_VConst(0.0, m.y);
  N_VConst(0.0, m.yp);
  m.mem = IDACreate(m.ctx);
  if (!m.mem) throw SolverError("IDACreate failed", -1);
  m.Check(IDASetErrHandlerFn(m.mem, &Impl::Error, &m), "IDASetErrHandlerFn");
  m.Check(IDAInit(m.mem, &Impl::Residual, 0.0, m.y, m.yp), "IDAInit");
  m.Check(IDASetUserData(m.mem, &m), "IDASetUserData");
  if (m.options.atol_vector.empty()) {
    m.Check(IDASStolerances(m.mem, m.options.rtol, m.options.atol), "IDASStolerances");
  } else {
    m.atol = N_VNew_Serial(n, m.ctx);
    for (int i = 0; i < n; ++i) N_VGetArrayPointer(m.atol)[i] = m.options.atol_vector[i];
    m.Check(IDASVtolerances(m.mem, m.options.rtol, m.atol), "IDASVtolerances");
  }
  if (!m.options.differential_id.empty()) {
    m.id = N_VNew_Serial(n, m.ctx);
    for (int i = 0; i < n; ++i) N_VGetArrayPointer(m.id)[i] = m.options.differential_id[i];
    m.Check(IDASetId(m.mem, m.id), "IDASetId");
  }
  if (m.options.suppress_algebraic_error) {
    m.Check(IDASetSuppressAlg(m.mem, SUNTRUE), "IDASetSuppressAlg");
  }
  m.jac = SUNDenseMatrix(n, n, m.ctx);
  m.ls = SUNLinSol_Dense(m.y, m.jac, m.ctx);
  m.Check(IDASetLinearSolver(m.mem, m.ls, m.jac), "IDASetLinearSolver");
  if (m.options.jacobian) m.Check(IDASetJacFn(m.mem, &Impl::Jac), "IDASetJacFn");
  m.Check(IDASetMaxNumSteps(m.mem, m.options.max_steps), "IDASetMaxNumSteps");
  m.Check(IDASetMaxOrd(m.mem, m.options.max_order), "IDASetMaxOrd");
  if (m.options.initial_step > 0.0) {
    m.Check(IDASetInitStep(m.mem, m.options.initial_step), "IDASetInitStep");
  }
  if (m.options.max_step > 0.0) {
    m.Check(IDASetMaxStep(m.mem, m.options.max_step), "IDASetMaxStep");
  }
}

IdaDae::~IdaDae() = default;

void IdaDae::Initialize(double t0, const double* y0, const double* yp0) {
  Impl& m = *impl_;
  for (int i = 0; i < m.n; ++i) {
    N_VGetArrayPointer(m.y)[i] = y0[i];
    N_VGetArrayPointer(m.yp)[i] = yp0[i];
  }
  m.Check(IDAReInit(m.mem, t0, m.y, m.yp), "IDAReInit");
  m.t = t0;
  m.initialized = true;
}

void IdaDae::CalcConsistentInitialValues(double t_first_out, double* y, double* yp) {
  Impl& m = *impl_;
  if (!m.initialized) throw SolverError("IdaDae: CalcConsistentInitialValues before Initialize", 0);
  if (!m.id) throw SolverError("IdaDae: CalcConsistentInitialValues needs differential_id", 0);
  m.Check(IDACalcIC(m.mem, IDA_YA_YDP_INIT, t_first_out), "IDACalcIC");
  m.Check(IDAGetConsistentIC(m.mem, m.y, m.yp), "IDAGetConsistentIC");
  for (int i = 0; i < m.n; ++i) {
    y[i] = N_VGetArrayPointer(m.y)[i];
    yp[i] = N_VGetArrayPointer(m.yp)[i];
  }
}

void IdaDae::AdvanceTo(double t_out, double* y_out, double* yp_out) {
  Impl& m = *impl_;
  if (!m.initialized) throw SolverError("IdaDae::AdvanceTo called before Initialize", 0);
  m.Check(IDASetStopTime(m.mem, t_out), "IDASetStopTime");
  realtype t_reached = m.t;
  m.Check(IDASolve(m.mem, t_out, &t_reached, m.y, m.yp, IDA_NORMAL), "IDASolve");
  m.t = t_reached;
  for (int i = 0; i < m.n; ++i) {
    y_out[i] = N_VGetArrayPointer(m.y)[i];
    yp_out[i] = N_VGetArrayPointer(m.yp)[i];
  }
}

int IdaDae::size() const { return impl_->n; }

double IdaDae::time() const { return impl_->t; }

SolverStats IdaDae::stats() const {
  Impl& m = *impl_;
  SolverStats s;
  IDAGetNumSteps(m.mem, &s.steps);
  IDAGetNumResEvals(m.mem, &s.rhs_evaluations);
  IDAGetNumLinResEvals(m.mem, &s.jacobian_rhs_evaluations);
  IDAGetNumJacEvals(m.mem, &s.jacobian_evaluations);
  IDAGetNumErrTestFails(m.mem, &s.error_test_failures);
  IDAGetNumNonlinSolvIters(m.mem, &s.nonlinear_iterations);
  IDAGetNumNonlinSolvConvFails(m.mem, &s.nonlinear_convergence_failures);
  IDAGetLastOrder(m.mem, &s.last_order);
  realtype h = 0.0;
  IDAGetLastStep(m.mem, &h);
  s.last_step = h;
  return s;
}

}  // namespace tiplab::sundials

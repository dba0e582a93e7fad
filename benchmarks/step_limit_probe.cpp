// Which states limit the explicit step: the eigenvalues of the ODE Jacobian J = d(ydot)/dy of
// the Simbody system (y = [q, u, z]) at a few times of a run, by central differences, with the
// states that dominate the eigenvector of each of the largest |lambda|. RK-Merson is stable
// for h |lambda| up to about 3.5 on the negative real axis (less near the imaginary axis), so
// the largest |lambda| bounds its step whatever the accuracy: compare 3.5 / |lambda| with the
// mean step of the run (duration / steps). A measurement, not a test. Usage:
//   ./build/opt/benchmarks/step_limit_probe [--scenario FILE] [--drive D] [--times 0.5,1.5]
// Defaults: experiments/scenarios/paper_gentle.yaml, its drive, times 0.25, 1.25, 2.25 s.
// The loop constraint's violation directions have no restoring term (Simbody does not
// stabilise the constraints in the dynamics: it projects), so they give near-zero eigenvalues
// and do not mask the physical modes.
#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "dynamics/excavator_system.h"
#include "model/model_loader.h"

namespace {

using namespace tiplab;

const char* kBodies[kNumBodies] = {"U", "S", "boom", "arm", "bucket", "rocker", "link"};

// A name for every entry of y: body q/u, contact z, drive z.
std::vector<std::string> StateNames(const ExcavatorSystem& sys, const SimTK::State& s) {
  const int nq = s.getNQ(), nu = s.getNU(), nz = s.getNZ();
  std::vector<std::string> names(nq + nu + nz);
  for (int b = 0; b < kNumBodies; ++b) {
    const SimTK::MobilizedBody& mb = sys.body(static_cast<BodyIndex>(b));
    for (int i = 0; i < mb.getNumQ(s); ++i) {
      names[mb.getFirstQIndex(s) + i] = fmt::format("q_{}[{}]", kBodies[b], i);
    }
    for (int i = 0; i < mb.getNumU(s); ++i) {
      names[nq + mb.getFirstUIndex(s) + i] = fmt::format("u_{}[{}]", kBodies[b], i);
    }
  }
  int contact0 = -1;
  if (const double* c = sys.contactStates(s)) contact0 = static_cast<int>(c - &s.getZ()[0]);
  const int nc = sys.contact().stateCount();
  for (int i = 0; i < nz; ++i) {
    const bool contact = contact0 >= 0 && i >= contact0 && i < contact0 + nc;
    names[nq + nu + i] = contact ? fmt::format("z_contact[{}]", i - contact0)
                                 : fmt::format("z_drive[{}]", i);
  }
  return names;
}

Eigen::VectorXd YDot(const SimTK::System& system, SimTK::State& s, const SimTK::Vector& y) {
  s.updY() = y;
  system.realize(s, SimTK::Stage::Acceleration);
  const SimTK::Vector& yd = s.getYDot();
  Eigen::VectorXd out(yd.size());
  for (int i = 0; i < yd.size(); ++i) out[i] = yd[i];
  return out;
}

void Probe(const ExcavatorSystem& sys, const SimTK::State& at, double h_mean) {
  const SimTK::System& system = sys.system();
  SimTK::State s = at;
  const SimTK::Vector y0 = at.getY();
  const int n = y0.size();
  Eigen::MatrixXd j(n, n);
  for (int k = 0; k < n; ++k) {
    // Relative step for large entries, absolute 1e-7 otherwise (z of order 1e-5..1: bristle
    // deflections in m, pressures scaled by the supply pressure).
    const double d = 1e-7 * std::max(1.0, std::abs(y0[k]));
    SimTK::Vector yp = y0, ym = y0;
    yp[k] += d;
    ym[k] -= d;
    j.col(k) = (YDot(system, s, yp) - YDot(system, s, ym)) / (2 * d);
  }
  const std::vector<std::string> names = StateNames(sys, at);
  Eigen::EigenSolver<Eigen::MatrixXd> es(j);
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return std::abs(es.eigenvalues()[a]) > std::abs(es.eigenvalues()[b]); });
  std::cout << fmt::format("t = {:.3f} s: {} states; mean step of the run {:.3g} ms\n", at.getTime(), n,
                           1e3 * h_mean);
  int shown = 0;
  for (int i = 0; i < n && shown < 6; ++i) {
    const std::complex<double> l = es.eigenvalues()[order[i]];
    if (l.imag() < 0) continue;  // one of each conjugate pair
    ++shown;
    const Eigen::VectorXcd v = es.eigenvectors().col(order[i]);
    // The states carrying most of the eigenvector (scaled by its largest entry).
    std::vector<int> idx(n);
    for (int k = 0; k < n; ++k) idx[k] = k;
    std::sort(idx.begin(), idx.end(), [&](int a, int b) { return std::abs(v[a]) > std::abs(v[b]); });
    std::string who;
    for (int k = 0; k < 4; ++k) {
      who += fmt::format("{}{} {:.2f}", k ? ", " : "", names[idx[k]], std::abs(v[idx[k]]) / std::abs(v[idx[0]]));
    }
    std::cout << fmt::format("  lambda = {:.4g} {:+.4g} i 1/s (|lambda| {:.4g}; 3.5/|lambda| = {:.3g} ms): {}\n",
                             l.real(), l.imag(), std::abs(l), 3.5e3 / std::abs(l), who);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::string src = TIPLAB_SOURCE_DIR;
  std::string scenario_file = src + "/experiments/scenarios/paper_gentle.yaml", drive;
  std::vector<double> times = {0.25, 1.25, 2.25};
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--scenario") scenario_file = v;
    else if (a == "--drive") drive = v;
    else if (a == "--times") {
      times.clear();
      std::stringstream ss(v);
      for (std::string t; std::getline(ss, t, ',');) times.push_back(std::stod(t));
    } else {
      std::cerr << "unknown argument " << a << "\n";
      return 2;
    }
  }
  const ExcavatorModel m = LoadModel(src + "/models/paper_scale.yaml");
  Scenario sc = LoadScenarioFile(scenario_file, m);
  if (!drive.empty()) sc.drive = DriveMode::Named(drive);
  const ExcavatorSystem sys(m, sc);
  SimTK::RungeKuttaMersonIntegrator integ(sys.system());
  integ.setAccuracy(sc.integrator.accuracy);
  integ.setConstraintTolerance(sc.integrator.constraint_tolerance);
  integ.setAllowInterpolation(false);  // probe the integrator's own states
  integ.initialize(sys.initialState());
  std::cout << fmt::format("{} ({} drive), RK-Merson {:g}\n", sc.name, DriveModeName(sc.drive),
                           sc.integrator.accuracy);
  for (double t : times) {
    const long steps0 = integ.getNumStepsTaken();
    const double t0 = integ.getTime();
    while (integ.getTime() < t) integ.stepTo(t);
    const double h = (integ.getTime() - t0) /
                     static_cast<double>(std::max(1L, integ.getNumStepsTaken() - steps0));
    Probe(sys, integ.getState(), h);
  }
  return 0;
}

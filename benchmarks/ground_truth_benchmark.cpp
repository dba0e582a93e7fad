// Cost of the ground truth per drive x integrator x accuracy: CPU and wall time, real-time
// factor with the 1 kHz truth.csv written (to a temporary file, as `tiplab simulate` writes it)
// and with output reduced to 10 records per second (the output rate does not change the step
// sequence: reports are interpolated), steps, realizations, and the largest CoP difference
// against a reference run of the same drive with RK-Merson at 100 times the tightest accuracy.
// An experiment that times itself (not a timed test). Usage:
//   ./build/opt/benchmarks/ground_truth_benchmark [--scenario FILE] [--duration S] [--settle S]
//       [--accuracies 1e-5,1e-6] [--only DRIVE:INTEGRATOR] [--no-reference] [--no-bare]
//       [--linkage constraints|closed_form|both] [--max-order N (CVODE's BDF order limit)]
// Defaults: experiments/scenarios/paper_gentle.yaml with its own duration and settling, accuracy
// 1e-6, every drive (kinematic, servo, hydraulic) x integrator (rk_merson, cpodes, cvode), the
// bucket loop as constraints. closed_form (model key mechanism.bucket_linkage) runs only with
// the kinematic drive; the reference is always the constraint version.
// benchmarks/callgrind_truth.sh runs one configuration under callgrind (instructions per
// simulated second).
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "dynamics/simulate.h"
#include "model/model_loader.h"

namespace {

using namespace tiplab;

struct Timed {
  SimulationResult result;
  double cpu_seconds = 0, wall_seconds = 0;
};

// One run; `csv`: every record is written as a truth.csv row to a temporary file.
Timed RunOnce(const ExcavatorModel& m, Scenario sc, DriveMode drive, IntegratorMethod method,
              double accuracy, bool csv, double output_rate) {
  sc.drive = drive;
  sc.integrator.method = method;
  sc.integrator.accuracy = accuracy;
  sc.output_rate = output_rate;
  Timed out;
  const std::clock_t c0 = std::clock();
  const auto w0 = std::chrono::steady_clock::now();
  const ExcavatorSystem sys(m, sc);
  std::FILE* f = csv ? std::tmpfile() : nullptr;
  if (csv && !f) throw std::runtime_error("cannot create a temporary file");
  std::string line = TruthCsvHeader() + "\n";
  if (f) std::fwrite(line.data(), 1, line.size(), f);
  std::function<void(const TruthRecord&)> on_record;
  if (f) {
    on_record = [&](const TruthRecord& r) {
      line.clear();
      AppendTruthCsvRow(r, &line);
      line.push_back('\n');
      std::fwrite(line.data(), 1, line.size(), f);
    };
  }
  out.result = Simulate(sys, on_record);
  if (f) std::fclose(f);
  out.cpu_seconds = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  out.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  return out;
}

double MaxCopDiff(const SimulationResult& a, const SimulationResult& b) {
  double diff = 0;
  const std::size_t n = std::min(a.records.size(), b.records.size());
  for (std::size_t k = 0; k < n; ++k) {
    diff = std::max(diff, (a.records[k].cop_G - b.records[k].cop_G).norm());
  }
  return n == 0 ? NAN : diff;
}

IntegratorMethod IntegratorNamed(const std::string& n) {
  for (IntegratorMethod m : {IntegratorMethod::kRungeKuttaMerson, IntegratorMethod::kCPodes,
                             IntegratorMethod::kCvode}) {
    if (n == IntegratorName(m)) return m;
  }
  throw std::runtime_error("unknown integrator " + n);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string src = TIPLAB_SOURCE_DIR;
  std::string scenario_file = src + "/experiments/scenarios/paper_gentle.yaml";
  double duration = -1, settle = -1;
  std::vector<double> accuracies = {1e-6};
  std::string only;
  bool reference = true, bare = true;
  int max_order = 5;  // CVODE's BDF order limit
  std::vector<BucketLinkageForm> linkages = {BucketLinkageForm::kConstraints};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::runtime_error(a + " needs a value");
      return argv[++i];
    };
    if (a == "--scenario") scenario_file = value();
    else if (a == "--duration") duration = std::stod(value());
    else if (a == "--settle") settle = std::stod(value());
    else if (a == "--only") only = value();
    else if (a == "--no-reference") reference = false;
    else if (a == "--no-bare") bare = false;
    else if (a == "--max-order") max_order = std::stoi(value());
    else if (a == "--linkage") {
      const std::string v = value();
      if (v == "constraints") linkages = {BucketLinkageForm::kConstraints};
      else if (v == "closed_form") linkages = {BucketLinkageForm::kClosedForm};
      else if (v == "both") linkages = {BucketLinkageForm::kConstraints, BucketLinkageForm::kClosedForm};
      else throw std::runtime_error("--linkage: constraints, closed_form or both");
    }
    else if (a == "--accuracies") {
      accuracies.clear();
      std::stringstream ss(value());
      for (std::string t; std::getline(ss, t, ',');) accuracies.push_back(std::stod(t));
    } else {
      std::cerr << "unknown argument " << a << "\n";
      return 2;
    }
  }
  const ExcavatorModel m = LoadModel(src + "/models/paper_scale.yaml");
  Scenario sc = LoadScenarioFile(scenario_file, m);
  if (duration >= 0) sc.duration = duration;
  if (settle >= 0) sc.settle_time = settle;
  sc.integrator.max_order = max_order;  // read by CVODE only
  const double rate = sc.output_rate;
  std::vector<std::pair<DriveMode, IntegratorMethod>> configs;
  for (DriveMode d : {DriveMode::kKinematic, DriveMode::kServo, DriveMode::kHydraulic}) {
    for (IntegratorMethod im : {IntegratorMethod::kRungeKuttaMerson, IntegratorMethod::kCPodes,
                                IntegratorMethod::kCvode}) {
      const std::string name = std::string(DriveModeName(d)) + ":" + IntegratorName(im);
      if (only.empty() || only == name) configs.emplace_back(d, im);
    }
  }
  if (!only.empty() && configs.empty()) {
    const auto colon = only.find(':');
    configs.emplace_back(DriveMode::Named(only.substr(0, colon)),
                         IntegratorNamed(only.substr(colon + 1)));
  }
  double tightest = accuracies[0];
  for (double a : accuracies) tightest = std::min(tightest, a);
  std::cout << fmt::format(
      "{}: {} s after {} s settling, truth.csv at {} Hz; reference: RK-Merson at {:g}; CPU "
      "seconds of this process (wall in brackets)\n\n",
      sc.name, sc.duration, sc.settle_time, rate, tightest / 100);
  std::cout << "| drive | integrator | linkage | accuracy | steps | realizations | CPU (wall) with "
               "csv [s] | RTF with csv | CPU (wall) 10 Hz output [s] | RTF 10 Hz | output share | "
               "max CoP diff [mm] |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  DriveMode ref_drive = DriveMode::kPassive;
  SimulationResult ref;
  for (const auto& [d, im] : configs) {
    if (reference && !(d == ref_drive)) {
      ref = RunOnce(m, sc, d, IntegratorMethod::kRungeKuttaMerson, tightest / 100, false, rate)
                .result;
      ref_drive = d;
    }
    for (BucketLinkageForm form : linkages) {
      const bool closed = form == BucketLinkageForm::kClosedForm;
      if (closed && !(d == DriveMode::kKinematic)) continue;  // needs a prescribed rocker
      ExcavatorModel mf = m;
      mf.bucket_linkage = form;
      for (double acc : accuracies) {
        const Timed w = RunOnce(mf, sc, d, im, acc, true, rate);
        const SimulationResult& r = w.result;
        // Settling is simulated too: the factor counts it (simulated_seconds starts at t = 0).
        const double simulated = sc.settle_time + r.stats.simulated_seconds;
        std::string bare_cols = "| - | - | -";
        if (bare) {
          const Timed b = RunOnce(mf, sc, d, im, acc, false, 10.0);
          bare_cols = fmt::format("| {:.3f} ({:.3f}) | {:.2f} | {:.0f} %", b.cpu_seconds,
                                  b.wall_seconds, simulated / b.cpu_seconds,
                                  100.0 * (1.0 - b.cpu_seconds / w.cpu_seconds));
        }
        const std::string diff =
            reference ? fmt::format("{:.4f}", 1e3 * MaxCopDiff(r, ref)) : std::string("-");
        std::cout << fmt::format("| {} | {} | {} | {:g} | {} | {} | {:.3f} ({:.3f}) | {:.2f} {} | "
                                 "{} |{}\n",
                                 DriveModeName(d), IntegratorName(im),
                                 closed ? "closed_form" : "constraints", acc, r.stats.steps_taken,
                                 r.stats.realizations, w.cpu_seconds, w.wall_seconds,
                                 simulated / w.cpu_seconds, bare_cols, diff,
                                 r.ok ? "" : " failed: " + r.failure)
                  << std::flush;
      }
    }
  }
  return 0;
}

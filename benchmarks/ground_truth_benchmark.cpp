// Wall time and real-time factor of the paper's Table 3 scenario for each drive mode and
// integrator, with the CoP difference against the same run at 100 times tighter accuracy.
// An experiment that times itself (not a timed test). Usage:
//   ./build/opt/benchmarks/ground_truth_benchmark [accuracy=1e-5] [duration=1.5]
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>

#include "dynamics/simulate.h"
#include "model/model_loader.h"

namespace {

tiplab::SimulationResult RunOnce(const tiplab::ExcavatorModel& m, tiplab::Scenario sc,
                                 tiplab::DriveMode drive, tiplab::IntegratorMethod method,
                                 double accuracy) {
  sc.drive = drive;
  sc.integrator.method = method;
  sc.integrator.accuracy = accuracy;
  const tiplab::ExcavatorSystem sys(m, sc);
  return tiplab::Simulate(sys);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace tiplab;
  const double accuracy = argc > 1 ? std::atof(argv[1]) : 1e-5;
  const double duration = argc > 2 ? std::atof(argv[2]) : 1.5;
  const std::string src = TIPLAB_SOURCE_DIR;
  const ExcavatorModel m = LoadModel(src + "/models/paper_scale.yaml");
  Scenario sc = LoadScenarioFile(src + "/experiments/scenarios/paper_table3_stable.yaml", m);
  sc.duration = duration;  // before the tip-over at 2.06 s
  sc.settle_time = 0.0;
  std::cout << fmt::format("paper Table 3, {} s, output {} Hz, accuracy {:g} (reference {:g})\n",
                           sc.duration, sc.output_rate, accuracy, accuracy / 100);
  std::cout << "| drive | integrator | wall [s] | real-time factor | steps | max CoP diff vs 100x tighter [mm] |\n"
               "|---|---|---|---|---|---|\n";
  for (DriveMode d : {DriveMode::kKinematic, DriveMode::kServo, DriveMode::kHydraulic}) {
    for (IntegratorMethod im : {IntegratorMethod::kRungeKuttaMerson, IntegratorMethod::kCPodes}) {
      const SimulationResult r = RunOnce(m, sc, d, im, accuracy);
      const SimulationResult ref = RunOnce(m, sc, d, im, accuracy / 100);
      double diff = 0;
      for (std::size_t k = 0; k < std::min(r.records.size(), ref.records.size()); ++k) {
        diff = std::max(diff, (r.records[k].cop_W - ref.records[k].cop_W).norm());
      }
      std::cout << fmt::format("| {} | {} | {:.3f} | {:.2f} | {} | {:.4f} |{}\n", DriveModeName(d),
                               IntegratorName(im), r.stats.wall_seconds,
                               r.stats.simulated_seconds / r.stats.wall_seconds,
                               r.stats.steps_taken, 1e3 * diff, r.ok ? "" : " failed: " + r.failure);
    }
  }
  return 0;
}

// The excavator's integrator cross-check (`tiplab validate integrators`): the paper's Table 3
// inputs (experiments/scenarios/paper_table3_stable.yaml, shortened) in each drive mode, run
// by RK-Merson, CPodes and the isolated CVODE at several accuracies and compared with a
// reference run (RK-Merson at a tight accuracy) by the CoP trajectory.
#pragma once

#include <string>
#include <vector>

#include "dynamics/scenario.h"
#include "dynamics/simulate.h"

namespace tiplab::validation {

// The paper's Table 3 scenario on `model`, with the drive, integrator and recorded duration
// replaced; settle_time and output_rate as given.
Scenario PaperTable3Scenario(const ExcavatorModel& model, DriveMode drive,
                             IntegratorMethod method, double accuracy, double duration,
                             double settle_time = 0.2, double output_rate = 200);

// Largest |CoP_a - CoP_b| (2-D, in G) over the records both runs have [m]; the runs share
// output times. Infinity when either has no records.
double MaxCopDifference(const std::vector<TruthRecord>& a, const std::vector<TruthRecord>& b);

struct IntegratorCheckOptions {
  std::vector<DriveMode> drives{DriveMode::kKinematic, DriveMode::kServo, DriveMode::kHydraulic};
  std::vector<IntegratorMethod> methods{IntegratorMethod::kRungeKuttaMerson,
                                        IntegratorMethod::kCPodes, IntegratorMethod::kCvode};
  std::vector<double> accuracies{1e-3, 1e-4, 1e-5, 1e-6, 1e-7};
  double reference_accuracy = 1e-9;  // RK-Merson
  double duration = 1.5;             // recorded [s] (the paper case tips at 2.06 s)
  double settle_time = 0.2;          // [s]
  double output_rate = 200;          // [Hz]
};

struct IntegratorCheckRow {
  DriveMode drive = DriveMode::kKinematic;
  IntegratorMethod method = IntegratorMethod::kRungeKuttaMerson;
  double accuracy = 0;
  bool reference = false;      // the reference run itself
  double max_cop_difference = 0;  // against the reference [m]
  SimulationStats stats;
  double cpu_seconds = 0;
  bool ok = true;
  std::string failure;
};

std::vector<IntegratorCheckRow> RunIntegratorCheck(const ExcavatorModel& model,
                                                   const IntegratorCheckOptions& options);

// Writes DIR/integrators.csv, DIR/integrators.md and (with /usr/bin/python3 and
// tools/plot_work_precision.py) DIR/work_precision.png and DIR/convergence_order.md; returns
// the Markdown table.
std::string WriteIntegratorCheck(const std::vector<IntegratorCheckRow>& rows,
                                 const IntegratorCheckOptions& options, const std::string& dir);

}  // namespace tiplab::validation

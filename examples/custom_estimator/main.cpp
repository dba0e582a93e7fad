// Registers "lowpass_cog", runs an experiment file that names it beside the built-in ones, and
// writes the report (summary.csv/.md, metrics, claims) of the results folder.
//   custom_estimator EXPERIMENT.yaml OUT_DIR
// Exit codes as tiplab's: 0 done, 1 a case failed, 2 bad input.
#include <iostream>
#include <stdexcept>

#include "common/input_error.h"
#include "estimation/estimator_factory.h"
#include "experiments/experiment.h"
#include "experiments/report.h"
#include "experiments/runner.h"
#include "lowpass_cog_estimator.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: custom_estimator EXPERIMENT.yaml OUT_DIR\n";
    return 2;
  }
  try {
    tiplab::RegisterEstimator(custom::LowpassCogEntry());  // before loading the experiment
    const tiplab::ExperimentSpec e = tiplab::LoadExperiment(argv[1]);
    tiplab::RunOptions run;
    run.out_dir = argv[2];
    run.threads = 1;
    run.progress = false;
    const tiplab::RunSummary s = tiplab::RunExperiment(e, run);
    tiplab::ReportOptions report;
    report.plots = false;
    const tiplab::ReportSummary r = tiplab::WriteReport(argv[2], report);
    std::cout << "custom_estimator: " << s.cases_run << " cases run, " << r.cases_present << " of "
              << r.cases_expected << " reported -> " << argv[2] << "/summary.md\n";
    return s.cases_failed == 0 ? 0 : 1;
  } catch (const tiplab::InputError& err) {
    std::cerr << "error: " << err.what() << "\n";
    return 2;
  } catch (const std::exception& err) {
    std::cerr << "error: " << err.what() << "\n";
    return 1;
  }
}

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "validation/andrews_report.h"
#include "validation/andrews_validation.h"

namespace tiplab::cli {

Action AddValidateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("validate", "Validate the dynamics engine on published problems");
  cmd->require_subcommand(1);
  auto* andrews = cmd->add_subcommand(
      "andrews", "Andrews' squeezing mechanism: Simbody model against the published DAE (IDA)");
  struct Args {
    std::string out;
    std::vector<double> accuracies{1e-10};
    int intervals = 300;
    bool no_cpodes = false;
    bool no_cvode = false;
    double projection_threshold = 0.0;
  };
  auto args = std::make_shared<Args>();
  andrews->add_option("--out", args->out, "output directory")->required();
  andrews->add_option("--accuracy", args->accuracies,
                      "integrator accuracies (Simbody accuracy = IDA rtol = atol), e.g. "
                      "--accuracy 1e-8 1e-10 1e-12")
      ->check(CLI::Range(1e-14, 1e-2));
  andrews->add_option("--intervals", args->intervals, "output intervals over [0, 0.03] s")
      ->check(CLI::Range(1, 100000));
  andrews->add_flag("--no-cpodes", args->no_cpodes, "skip the Simbody CPodes run");
  andrews->add_flag("--no-cvode", args->no_cvode, "skip the CVODE run of the equations");
  andrews->add_option("--projection-threshold", args->projection_threshold,
                      "IDA run: project onto the constraints at outputs where |g| exceeds "
                      "this (m); 0: the accuracy")
      ->check(CLI::NonNegativeNumber);
  return [andrews, args]() -> int {
    if (!andrews->parsed()) return -1;
    validation::AndrewsValidationOptions options;
    options.accuracies = args->accuracies;
    options.output_intervals = args->intervals;
    options.run_cpodes = !args->no_cpodes;
    options.run_cvode = !args->no_cvode;
    options.projection_threshold = args->projection_threshold;
    const validation::AndrewsValidationResult result =
        validation::RunAndrewsValidation(validation::AndrewsParameters{}, options);
    std::cout << validation::WriteAndrewsReport(result, args->out);
    return 0;
  };
}

}  // namespace tiplab::cli

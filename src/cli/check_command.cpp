#include <iostream>

#include "cli/commands.h"
#include "common/input_error.h"
#include "common/yaml_reader.h"
#include "experiments/experiment.h"
#include "model/excavator_model.h"
#include "model/model_loader.h"
#include "model/model_summary.h"

namespace tiplab::cli {

Action AddCheckCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("check", "Validate model or experiment files and print a summary of each");
  auto files = std::make_shared<std::vector<std::string>>();
  cmd->add_option("files", *files, "model or experiment files (YAML)")->required();
  return [cmd, files]() -> int {
    if (!cmd->parsed()) return -1;
    int status = 0;
    for (const auto& f : *files) {
      try {
        // Dispatch on the file's kind: a model or an experiment.
        const std::string kind = LoadYamlFile(f).asMap().getString("kind");
        if (kind == "experiment") {
          const ExperimentSpec e = LoadExperiment(f);
          const std::size_t pairs = e.scenarios.size() * e.points.size();
          std::cout << "experiment '" << e.name << "' (" << f << "): " << e.scenarios.size()
                    << " scenarios x "
                    << (e.conditions.size() > 1
                            ? std::to_string(e.conditions.size()) + " conditions x " +
                                  std::to_string(e.sweep_points) + " sweep points"
                            : std::to_string(e.points.size()) + " sweep points")
                    << " x " << e.seed_count
                    << " seeds = " << e.caseCount() << " cases, " << e.estimators.size()
                    << " estimators; "
                    << (e.checked_inputs == pairs
                            ? std::string("every case resolves")
                            : std::to_string(e.checked_inputs) + " of " + std::to_string(pairs) +
                                  " (scenario, sweep point) pairs resolve, every axis value "
                                  "among them; the rest resolve when their cases run")
                    << "\n";
          for (const std::string& w : ModelWarnings(LoadModel(e.model_file))) {
            std::cerr << "warning: " << w << "\n";
          }
          continue;
        }
        const ExcavatorModel m = LoadModel(f);
        std::cout << SummariseModel(m);
        for (const std::string& w : ModelWarnings(m)) std::cerr << "warning: " << w << "\n";
      } catch (const InputError& e) {
        std::cerr << "error: " << e.what() << "\n";
        status = 2;
      }
    }
    return status;
  };
}

}  // namespace tiplab::cli

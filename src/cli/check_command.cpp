#include <iostream>

#include "cli/commands.h"
#include "common/input_error.h"
#include "common/yaml_reader.h"
#include "experiments/experiment.h"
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
          std::cout << "experiment '" << e.name << "' (" << f << "): " << e.scenarios.size()
                    << " scenarios x " << e.points.size() << " sweep points x " << e.seed_count
                    << " seeds = " << e.caseCount() << " cases, " << e.estimators.size()
                    << " estimators; every case resolves\n";
          continue;
        }
        std::cout << SummariseModel(LoadModel(f));
      } catch (const InputError& e) {
        std::cerr << "error: " << e.what() << "\n";
        status = 2;
      }
    }
    return status;
  };
}

}  // namespace tiplab::cli

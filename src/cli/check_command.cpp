#include <iostream>

#include "cli/commands.h"
#include "common/input_error.h"
#include "common/yaml_reader.h"
#include "model/model_loader.h"
#include "model/model_summary.h"

namespace tiplab::cli {

Action AddCheckCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("check", "Validate model files and print a summary of each");
  auto files = std::make_shared<std::vector<std::string>>();
  cmd->add_option("files", *files, "model files (YAML)")->required();
  return [cmd, files]() -> int {
    if (!cmd->parsed()) return -1;
    int status = 0;
    for (const auto& f : *files) {
      try {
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

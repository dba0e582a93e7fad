#include <filesystem>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "common/build_info.h"
#include "common/input_error.h"
#include "dynamics/simulate.h"
#include "model/model_loader.h"
#include "model/support.h"

namespace tiplab::cli {

Action AddSimulateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("simulate", "Simulate a scenario and write its ground truth");
  struct Opts {
    std::string model, scenario, out;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("model", o->model, "model file (YAML)")->required();
  cmd->add_option("scenario", o->scenario, "scenario file (YAML)")->required();
  cmd->add_option("--out", o->out, "output folder")->required();
  return [cmd, o]() -> int {
    if (!cmd->parsed()) return -1;
    ExcavatorModel model;
    Scenario scenario;
    try {
      model = LoadModel(o->model);
      scenario = LoadScenarioFile(o->scenario, model);
    } catch (const InputError& e) {
      std::cerr << "error: " << e.what() << "\n";
      return 2;
    }
    std::filesystem::create_directories(o->out);
    std::filesystem::copy_file(o->model, o->out + "/model.yaml",
                               std::filesystem::copy_options::overwrite_existing);
    std::filesystem::copy_file(o->scenario, o->out + "/scenario.yaml",
                               std::filesystem::copy_options::overwrite_existing);
    const std::string csv_path = o->out + "/truth.csv";
    std::ofstream csv(csv_path + ".part");
    csv << TruthCsvHeader() << "\n";
    std::unique_ptr<ExcavatorSystem> sys;
    SimulationResult res;
    try {
      sys = std::make_unique<ExcavatorSystem>(model, scenario);
      res = Simulate(*sys, [&csv](const TruthRecord& r) { csv << TruthCsvRow(r) << "\n"; });
    } catch (const InputError& e) {
      std::cerr << "error: " << e.what() << "\n";
      return 2;
    }
    csv.close();
    std::filesystem::rename(csv_path + ".part", csv_path);
    nlohmann::ordered_json meta;
    meta["model"] = model.name;
    meta["model_file"] = o->model;
    meta["scenario"] = scenario.name;
    meta["scenario_file"] = o->scenario;
    meta["drive"] = DriveModeName(scenario.drive);
    meta["integrator"] = {{"method", IntegratorName(scenario.integrator.method)},
                          {"accuracy", scenario.integrator.accuracy},
                          {"steps_taken", res.stats.steps_taken},
                          {"steps_attempted", res.stats.steps_attempted},
                          {"error_test_failures", res.stats.error_test_failures},
                          {"projections", res.stats.projections},
                          {"realizations", res.stats.realizations}};
    meta["wall_seconds"] = res.stats.wall_seconds;
    meta["simulated_seconds"] = res.stats.simulated_seconds;
    meta["records"] = res.records.size();
    meta["ok"] = res.ok;
    meta["failure"] = res.failure;
    meta["first_front_liftoff"] = res.first_front_liftoff;
    meta["first_rear_liftoff"] = res.first_rear_liftoff;
    meta["tipover_time"] = res.tipover_time;
    const SupportRectangle support = SupportOf(model);
    const double hx = support.half_length, hy = support.half_width;
    // Corners counter-clockwise seen from above, in U [m]; the loaded part of it per record is
    // first_loaded_row .. last_loaded_row in truth.csv.
    meta["support_polygon_U"] = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
    meta["contact_rows_per_track"] = model.undercarriage.contact_points_along;
    meta["git_revision"] = GitRevision();
    std::ofstream(o->out + "/metadata.json") << meta.dump(2) << "\n";
    std::cout << "simulated " << res.stats.simulated_seconds << " s in " << res.stats.wall_seconds
              << " s wall (" << res.stats.steps_taken << " steps); " << res.records.size()
              << " records in " << csv_path << "\n";
    if (!res.ok) {
      std::cerr << "error: simulation failed " << res.failure << " (records so far kept)\n";
      return 1;
    }
    return 0;
  };
}

}  // namespace tiplab::cli

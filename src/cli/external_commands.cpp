// tiplab sensors / tiplab score: the door for estimators in any language (docs/sensor-csv.md).
// `sensors` writes the sensor streams of one case of a run as CSV, seeded as in the run;
// `score` reads an estimate series computed elsewhere and scores it against that case's truth
// with the metrics of the built-in estimators (EvaluateEstimator), beside theirs.
#include <fmt/format.h>

#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "common/files.h"
#include "common/input_error.h"
#include "estimation/estimator_factory.h"
#include "experiments/case_replay.h"
#include "experiments/case_result.h"
#include "experiments/external_estimates.h"
#include "experiments/metrics.h"
#include "experiments/runner.h"
#include "sensors/sensor_csv.h"

namespace tiplab::cli {
namespace {

// One line of the comparison table: label, interior samples, RMSE and p95 of x and y [m], lead
// time [s], missed, false alarms.
std::string TableRow(const EstimatorMetrics& m) {
  return fmt::format("{:<16} {:>7} {:>9.4f} {:>9.4f} {:>9.4f} {:>9.4f} {:>7.3f} {:>6} {:>6}",
                     m.label, m.samples, m.x.rmse, m.y.rmse, m.x.p95, m.y.p95,
                     m.warnings.lead_time, m.warnings.missed ? "yes" : "no",
                     m.warnings.false_alarms);
}

}  // namespace

Action AddSensorsCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "sensors", "Write the sensor streams of one case of a run as CSV (seeded as in the run)");
  struct Opts {
    std::string dir, out;
    long case_id = 0;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("dir", o->dir, "results folder of `tiplab run`")->required();
  cmd->add_option("--case", o->case_id, "case index (default 0)");
  cmd->add_option("--out", o->out, "CSV file to write")->required();
  return [cmd, o]() -> int {
    if (!cmd->parsed()) return -1;
    const ReplayedCase r = ReplayCase(o->dir, o->case_id);
    WriteFileAtomically(o->out, SensorCsv(r.prepared.samples));
    std::cout << fmt::format(
        "sensors: case {} ({}, seed {}): {} samples at {} Hz -> {}\n"
        "  estimator model: {}/estimator_model.yaml\n",
        o->case_id, r.prepared.inputs.scenario.name, r.prepared.inputs.seed,
        r.prepared.samples.size(), r.prepared.inputs.sensors.sample_rate, o->out, o->dir);
    return 0;
  };
}

Action AddScoreCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "score", "Score an estimate series (CSV: t, x, y[, warning][, valid]) against a run's truth");
  struct Opts {
    std::string dir, csv, label, out;
    long case_id = 0;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("dir", o->dir, "results folder of `tiplab run`")->required();
  cmd->add_option("estimate", o->csv, "estimate CSV, one row per sensor sample")->required();
  cmd->add_option("--label", o->label, "name of the estimator in the scores")->required();
  cmd->add_option("--case", o->case_id, "case index (default 0)");
  cmd->add_option("--out", o->out, "also write the metrics as JSON (the case file's form)");
  return [cmd, o]() -> int {
    if (!cmd->parsed()) return -1;
    if (o->label.empty()) throw InputError(SourceLocation{}, "--label", "must not be empty");
    const ReplayedCase r = ReplayCase(o->dir, o->case_id);
    const PreparedCase& c = r.prepared;
    std::vector<double> times;
    for (const SensorSample& s : c.samples) times.push_back(s.time);
    const std::vector<Estimate> est = ParseEstimateCsv(
        ReadWholeFile(o->csv), o->csv, times, SupportOf(c.inputs.estimator_model));
    const EstimatorMetrics m = EvaluateEstimator(o->label, *c.truth, c.stride, est,
                                                 c.inputs.model, c.inputs.metrics, c.event_time);
    std::cout << fmt::format("score: case {} ({}), event {}\n", o->case_id,
                             c.inputs.scenario.name,
                             c.event_time >= 0 ? fmt::format("at {:.3f} s", c.event_time)
                                               : std::string("none"));
    std::cout << fmt::format("{:<16} {:>7} {:>9} {:>9} {:>9} {:>9} {:>7} {:>6} {:>6}\n", "estimator",
                             "samples", "rmse_x", "rmse_y", "p95_x", "p95_y", "lead", "missed",
                             "false");
    std::cout << TableRow(m) << "\n";
    // The run's own estimators on the same case, scored the same way.
    for (const ResolvedEstimator& re : c.inputs.estimators) {
      std::cout << TableRow(EvaluateEstimator(re.label, *c.truth, c.stride,
                                              RunEstimatorOn(c, re.name, re.params),
                                              c.inputs.model, c.inputs.metrics, c.event_time))
                << "\n";
    }
    if (!o->out.empty()) WriteFileAtomically(o->out, EstimatorMetricsJson(m).dump(1) + "\n");
    return 0;
  };
}

}  // namespace tiplab::cli

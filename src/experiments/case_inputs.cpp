#include "experiments/case_inputs.h"

#include <algorithm>
#include <stdexcept>

#include "estimation/estimator_factory.h"
#include "estimation/noise.h"
#include "experiments/yaml_edit.h"
#include "model/model_loader.h"

namespace tiplab {
namespace {

// Applies the sweep settings under `root.` to a copy of `node`.
YAML::Node Apply(const YAML::Node& node, const SweepPoint& p, const std::string& root,
                 const std::string& where) {
  YAML::Node out = YAML::Clone(node);
  const std::string prefix = root + ".";
  for (const auto& [path, value] : p.settings) {
    if (path.compare(0, prefix.size(), prefix) != 0) continue;
    try {
      SetYamlPath(out, path.substr(prefix.size()), value);
    } catch (const std::invalid_argument& e) {
      throw InputError(SourceLocation{where, 0, 0}, path, std::string("sweep path: ") + e.what());
    }
  }
  return out;
}

YamlMap MapOf(const YAML::Node& node, const std::string& name, const std::string& path) {
  return YamlValue(node, std::make_shared<const std::string>(name), path).asMap();
}

}  // namespace

MetricsConfig ReadMetricsConfig(const YamlMap& mm) {
  MetricsConfig m;
  m.event = TipEventFromName(mm.getChoice("event", TipEventNames()));
  m.warning_horizon = mm.getPositive("warning_horizon");
  m.startup_time = mm.getNonNegative("startup_time");
  mm.finish();
  return m;
}

std::uint64_t CaseSeed(const ExperimentSpec& e, const CaseId& id) {
  return DeriveSeed(e.seed_base, static_cast<std::uint64_t>(id.seed));
}

CaseInputs ResolveCase(const ExperimentSpec& e, const CaseId& id) {
  CaseInputs c;
  c.id = id;
  const SweepPoint& p = e.points[id.point];
  c.point_label = p.label;
  const std::string tag = e.file + " (case " + std::to_string(id.index) + ": " + p.label + ")";
  const auto parse = [&](const YAML::Node& m, const std::string& file) {
    YAML::Emitter out;
    out << m;
    return ParseModel(out.c_str(), p.settings.empty() ? file : file + " as swept in " + tag);
  };
  const YAML::Node model = Apply(e.model, p, "model", tag);
  c.model = parse(model, e.model_file);
  c.estimator_model =
      parse(Apply(e.estimator_model, p, "estimator_model", tag), e.estimator_model_file);
  const YAML::Node scen = Apply(e.scenarios[id.scenario], p, "scenario", tag);
  c.scenario = ReadScenario(MapOf(scen, e.scenario_sources[id.scenario], "scenario"), c.model);
  const YAML::Node sens = Apply(e.sensors, p, "sensors", tag);
  c.sensors = ReadSensorConfig(MapOf(sens, e.file, "sensors"));
  try {
    TruthStride(c.scenario.output_rate, c.sensors);
  } catch (const std::invalid_argument& ex) {
    throw InputError(SourceLocation{e.file, 0, 0}, "sensors.sample_rate", ex.what());
  }
  const YAML::Node met = Apply(e.metrics, p, "metrics", tag);
  c.metrics = ReadMetricsConfig(MapOf(met, e.file, "metrics"));
  for (const EstimatorSpec& es : e.estimators) {
    const YAML::Node params = Apply(es.params, p, "estimators." + es.label, tag);
    const auto& names = EstimatorNames();
    if (std::find(names.begin(), names.end(), es.name) == names.end()) {
      std::string known;
      for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
      throw InputError(SourceLocation{e.file, 0, 0}, "estimators." + es.label + ".name",
                       "unknown estimator '" + es.name + "' (known: " + known + ")");
    }
    ResolvedEstimator r;
    r.label = es.label;
    r.name = es.name;
    r.params = ReadEstimatorParams(MapOf(params, e.file, "estimators." + es.label + ".params"));
    // The sensors' sample period is the estimators' sample period.
    r.params.sample_period = 1.0 / c.sensors.sample_rate;
    c.estimators.push_back(r);
  }
  c.seed = CaseSeed(e, id);
  c.physical_key = CanonicalYaml(model) + "|" + CanonicalYaml(scen);
  return c;
}

}  // namespace tiplab

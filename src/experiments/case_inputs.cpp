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
  if (c.sensors.set == SensorSet::kRealistic) {
    SensorConfig stroke_clock = c.sensors;
    stroke_clock.sample_rate = c.sensors.realistic.stroke_rate;
    try {
      TruthStride(c.scenario.output_rate, stroke_clock);
    } catch (const std::invalid_argument& ex) {
      throw InputError(SourceLocation{e.file, 0, 0}, "sensors.strokes.sample_rate", ex.what());
    }
  }
  // Pressure transducers on a drive without hydraulics read the force through the areas.
  c.sensors.areas.hydraulic = c.scenario.drive == DriveMode::kHydraulic;
  for (int i = 0; i < 3; ++i) {
    c.sensors.areas.cap[i] = c.model.cylinders[i].area_cap();
    c.sensors.areas.rod[i] = c.model.cylinders[i].area_rod();
  }
  const YAML::Node met = Apply(e.metrics, p, "metrics", tag);
  const YamlMap mm = MapOf(met, e.file, "metrics");
  c.metrics.event_margin = mm.getInRange("event_margin", 0.0, 1.0);
  c.metrics.warning_horizon = mm.getPositive("warning_horizon");
  mm.finish();
  for (const EstimatorSpec& es : e.estimators) {
    const YAML::Node params = Apply(es.params, p, "estimators." + es.label, tag);
    const auto& names = EstimatorNames();
    const std::string where = "estimators." + es.label;
    if (std::find(names.begin(), names.end(), es.name) == names.end()) {
      std::string known;
      for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
      throw InputError(SourceLocation{e.file, 0, 0}, "estimators." + es.label + ".name",
                       "unknown estimator '" + es.name + "' (known: " + known + ")");
    }
    ResolvedEstimator r;
    r.label = es.label;
    r.name = es.name;
    // The sensors' sample period is the estimators' (given before reading, so that the
    // parameters' own checks, e.g. a cut-off below Nyquist, use it).
    r.params = ReadParamsFor(es.name, MapOf(params, e.file, where + ".params"),
                             1.0 / c.sensors.sample_rate);
    if (c.sensors.set == SensorSet::kRealistic && r.params.accel_source == AccelSource::kMeasured) {
      throw InputError(SourceLocation{e.file, 0, 0}, where + ".params.accel_source",
                       "'measured' joint accelerations do not exist in the realistic sensor set "
                       "(a machine has no joint-acceleration sensor): use differentiate");
    }
    c.estimators.push_back(r);
  }
  c.seed = CaseSeed(e, id);
  c.physical_key = CanonicalYaml(model) + "|" + CanonicalYaml(scen);
  return c;
}

}  // namespace tiplab

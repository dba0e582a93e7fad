#include "experiments/experiment.h"

#include <set>
#include <sstream>

#include "common/yaml_reader.h"
#include "experiments/case_inputs.h"
#include "experiments/protocol.h"
#include "experiments/yaml_edit.h"

namespace tiplab {
namespace {

std::string DirOf(const std::string& file) {
  const auto slash = file.rfind('/');
  return slash == std::string::npos ? std::string() : file.substr(0, slash + 1);
}

// A value as it reads in a label: plain scalars as written, anything else in flow style.
std::string LabelText(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << n;
  return out.c_str();
}

std::string Resolve(const std::string& dir, const std::string& path) {
  return (!path.empty() && path[0] == '/') ? path : dir + path;
}

// Caps the product of the sweep axes: a typo of one extra axis should not queue a billion cases.
constexpr std::size_t kDefaultMaxCases = 100000;

const std::set<std::string> kSweepRoots = {"model", "estimator_model", "scenario", "sensors",
                                           "estimators", "metrics"};

void CheckSweepPath(const YamlValue& where, const std::string& path) {
  const std::string root = path.substr(0, path.find('.'));
  if (kSweepRoots.count(root) == 0 || path.find('.') == std::string::npos) {
    where.fail("sweep path '" + path + "' must start with one of model., estimator_model., "
               "scenario., sensors., estimators.<label>., metrics.");
  }
}

}  // namespace

CaseId CaseOf(const ExperimentSpec& e, std::size_t index) {
  CaseId id;
  id.index = index;
  id.seed = static_cast<int>(index % static_cast<std::size_t>(e.seed_count));
  const std::size_t rest = index / static_cast<std::size_t>(e.seed_count);
  id.point = static_cast<int>(rest % e.points.size());
  id.scenario = static_cast<int>(rest / e.points.size());
  return id;
}

void ReadScenarioList(const YamlSeq& scenarios, const std::string& dir, const std::string& where,
                      std::vector<YAML::Node>* out, std::vector<std::string>* sources) {
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const YamlMap s = scenarios.at(i).asMap();
    if (s.has("file")) {
      const std::string f = Resolve(dir, s.getString("file"));
      s.finish();
      const YamlMap sf = LoadYamlFile(f).asMap();
      if (sf.getChoice("kind", {"scenario"}) != "scenario") sf.fail("not a scenario file");
      out->push_back(YAML::Clone(sf.getMap("scenario").value().node()));
      sf.finish();
      sources->push_back(f);
    } else {
      out->push_back(YAML::Clone(s.value().node()));
      sources->push_back(where + "[" + std::to_string(i) + "]");
    }
  }
}

ExperimentSpec LoadExperiment(const std::string& path, bool apply_tuned) {
  ExperimentSpec e;
  e.file = path;
  const std::string dir = DirOf(path);
  const YamlValue root = LoadYamlFile(path);
  const YamlMap top = root.asMap();
  if (top.getChoice("kind", {"experiment"}) != "experiment") top.fail("not an experiment file");
  e.name = top.getString("name");
  e.description = top.getString("description");
  const YamlValue model_v = top.get("model");
  e.model_file = Resolve(dir, model_v.asString());
  e.model = LoadYamlFile(e.model_file).node();
  if (const auto em = top.find("estimator_model")) {
    e.estimator_model_file = Resolve(dir, em->asString());
  } else {
    e.estimator_model_file = e.model_file;
  }
  e.estimator_model = LoadYamlFile(e.estimator_model_file).node();

  const YamlSeq scenarios = top.getSeq("scenarios");
  if (scenarios.size() == 0) scenarios.fail("needs at least one scenario");
  ReadScenarioList(scenarios, dir, path + " scenarios", &e.scenarios, &e.scenario_sources);
  e.sensors = YAML::Clone(top.getMap("sensors").value().node());
  e.metrics = YAML::Clone(top.getMap("metrics").value().node());

  const YamlSeq ests = top.getSeq("estimators");
  if (ests.size() == 0) ests.fail("needs at least one estimator");
  std::set<std::string> labels;
  for (std::size_t i = 0; i < ests.size(); ++i) {
    const YamlMap m = ests.at(i).asMap();
    EstimatorSpec spec;
    spec.name = m.getString("name");
    spec.label = m.has("label") ? m.getString("label") : spec.name;
    spec.params = m.has("params") ? YAML::Clone(m.getMap("params").value().node())
                                  : YAML::Node(YAML::NodeType::Map);
    if (!labels.insert(spec.label).second) {
      m.fail("estimator label '" + spec.label + "' used twice (give each a distinct label)");
    }
    m.finish();
    e.estimators.push_back(spec);
  }

  const YamlMap seeds = top.getMap("seeds");
  e.seed_base = static_cast<std::uint64_t>(seeds.getIntInRange("base", 0, (1LL << 62)));
  e.seed_count = static_cast<int>(seeds.getIntInRange("count", 1, 1000000));
  seeds.finish();

  const std::vector<EstimatorSpec> own_estimators = e.estimators;  // before a tuned file
  ReadProtocol(top, dir, apply_tuned, &e);

  const YamlMap out = top.getMap("outputs");
  e.time_series = out.getBool("time_series");
  e.truth_series = out.getBool("truth_series");
  e.paper_claims = out.getBool("paper_claims");
  out.finish();

  // Sweep: a cross product of axes, or an explicit list of cases.
  e.points.push_back(SweepPoint{{}, "base"});
  if (const auto sw = top.find("sweep")) {
    const YamlMap sm = sw->asMap();
    const std::string mode = sm.getChoice("mode", {"product", "list"});
    const std::size_t max_cases =
        sm.has("max_cases") ? static_cast<std::size_t>(sm.getIntInRange("max_cases", 1, 100000000))
                            : kDefaultMaxCases;
    std::vector<SweepPoint> points;
    if (mode == "product") {
      points.push_back(SweepPoint{{}, ""});
      const YamlSeq axes = sm.getSeq("axes");
      if (axes.size() == 0) axes.fail("a product sweep needs at least one axis");
      for (std::size_t a = 0; a < axes.size(); ++a) {
        const YamlMap ax = axes.at(a).asMap();
        const std::string p = ax.getString("path");
        CheckSweepPath(ax.get("path"), p);
        const YamlSeq values = ax.getSeq("values");
        if (values.size() == 0) values.fail("a sweep axis needs at least one value");
        ax.finish();
        if (points.size() * values.size() * scenarios.size() * e.seed_count > max_cases) {
          sm.fail("the sweep has more than max_cases = " + std::to_string(max_cases) +
                  " cases; raise max_cases if that is meant");
        }
        std::vector<SweepPoint> next;
        for (const SweepPoint& sp : points) {
          for (std::size_t v = 0; v < values.size(); ++v) {
            SweepPoint n = sp;
            n.settings.emplace_back(p, YAML::Clone(values.at(v).node()));
            n.label += (n.label.empty() ? "" : ", ") + p + "=" + LabelText(values.at(v).node());
            next.push_back(n);
          }
        }
        points = std::move(next);
      }
    } else {
      const YamlSeq cases = sm.getSeq("cases");
      if (cases.size() == 0) cases.fail("a list sweep needs at least one case");
      if (cases.size() * scenarios.size() * e.seed_count > max_cases) {
        sm.fail("the sweep has more than max_cases = " + std::to_string(max_cases) + " cases");
      }
      for (std::size_t c = 0; c < cases.size(); ++c) {
        const YamlMap cm = cases.at(c).asMap();
        SweepPoint sp;
        for (const std::string& k : cm.keys()) {
          CheckSweepPath(cm.get(k), k);
          sp.settings.emplace_back(k, YAML::Clone(cm.get(k).node()));
          sp.label += (sp.label.empty() ? "" : ", ") + k + "=" + LabelText(cm.get(k).node());
        }
        cm.finish();
        points.push_back(sp);
      }
    }
    sm.finish();
    e.points = points;
  } else if (scenarios.size() * e.seed_count > kDefaultMaxCases) {
    seeds.fail("more than " + std::to_string(kDefaultMaxCases) + " cases");
  }
  top.finish();

  // Identity of the results: everything that can change a number.
  std::ostringstream id;
  id << "name=" << e.name << "\nmodel=" << CanonicalYaml(e.model)
     << "\nestimator_model=" << CanonicalYaml(e.estimator_model);
  for (const auto& s : e.scenarios) id << "\nscenario=" << CanonicalYaml(s);
  id << "\nsensors=" << CanonicalYaml(e.sensors) << "\nmetrics=" << CanonicalYaml(e.metrics);
  for (const auto& es : e.estimators) {
    id << "\nestimator=" << es.label << ":" << es.name << ":" << CanonicalYaml(es.params);
  }
  id << "\nseeds=" << e.seed_base << "x" << e.seed_count;
  for (const auto& p : e.points) id << "\npoint=" << p.label;
  e.canonical = id.str();

  // Resolve every case once now, so a bad combination fails before anything runs. Seeds do not
  // change inputs: one per (scenario, point) suffices.
  for (std::size_t s = 0; s < e.scenarios.size(); ++s) {
    for (std::size_t p = 0; p < e.points.size(); ++p) {
      CaseId id_c;
      id_c.scenario = static_cast<int>(s);
      id_c.point = static_cast<int>(p);
      id_c.index = (s * e.points.size() + p) * static_cast<std::size_t>(e.seed_count);
      ResolveCase(e, id_c);
    }
  }
  // The experiment's own estimator parameters (the tuning's start) must be valid too, also
  // when a tuned file replaced them. Refilled, not assigned: assigning YAML nodes rewrites them.
  if (!e.tuned_file.empty() && apply_tuned) {
    ExperimentSpec own = e;
    own.estimators.clear();
    for (const EstimatorSpec& es : own_estimators) own.estimators.push_back(es);
    for (std::size_t s = 0; s < own.scenarios.size(); ++s) {
      for (std::size_t p = 0; p < own.points.size(); ++p) {
        CaseId id_c;
        id_c.scenario = static_cast<int>(s);
        id_c.point = static_cast<int>(p);
        ResolveCase(own, id_c);
      }
    }
  }
  if (!e.train_scenarios.empty()) {
    const ExperimentSpec train = TrainSpec(e);
    for (std::size_t s = 0; s < train.scenarios.size(); ++s) {
      for (std::size_t p = 0; p < train.points.size(); ++p) {
        CaseId id_c;
        id_c.scenario = static_cast<int>(s);
        id_c.point = static_cast<int>(p);
        ResolveCase(train, id_c);
      }
    }
  }
  return e;
}

}  // namespace tiplab

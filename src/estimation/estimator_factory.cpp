#include "estimation/estimator_factory.h"

#include <stdexcept>

#include "estimation/cog_estimator.h"
#include "estimation/kalman_zmp_estimator.h"
#include "estimation/load_sensing_estimator.h"
#include "estimation/sczmp_estimator.h"
#include "estimation/zmp_estimator.h"

namespace tiplab {
namespace {

template <class E>
EstimatorEntry Entry(const char* name) {
  EstimatorEntry e;
  e.name = name;
  e.param_sections = E::kParamSections;
  e.make = [](const ExcavatorKinematics& kin, const EstimatorParams& p) {
    return std::unique_ptr<Estimator>(new E(kin, p));
  };
  e.tunables = E::Tunables();
  return e;
}

}  // namespace

std::vector<TunableParam> WarningTunables() {
  return {{"warning.threshold", {"0.05", "0.1", "0.15", "0.2", "0.3"}},
          {"warning.hysteresis", {"0.0", "0.05"}},
          {"warning.debounce", {"0.0", "0.03", "0.1"}}};
}

TunableParam DifferentiationTunable() {
  return {"differentiation",
          {"{method: one_sided2}", "{method: savitzky_golay, window: 7, order: 2}",
           "{method: savitzky_golay, window: 11, order: 2}",
           "{method: savitzky_golay, window: 17, order: 2}",
           "{method: savitzky_golay, window: 25, order: 2}"}};
}

const std::vector<EstimatorEntry>& EstimatorRegistry() {
  // One line per estimator.
  static const std::vector<EstimatorEntry> registry = {
      Entry<CogEstimator>("cog"),
      Entry<ZmpEstimator>("zmp"),
      Entry<SczmpEstimator>("sczmp"),
      Entry<KalmanZmpEstimator>("kalman_zmp"),
      Entry<LoadSensingEstimator>("load_sensing"),
  };
  return registry;
}

const std::vector<std::string>& EstimatorNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& e : EstimatorRegistry()) n.push_back(e.name);
    return n;
  }();
  return names;
}

const EstimatorEntry& FindEstimator(const std::string& name) {
  for (const auto& e : EstimatorRegistry()) {
    if (e.name == name) return e;
  }
  std::string known;
  for (const auto& n : EstimatorNames()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown estimator '" + name + "' (known: " + known + ")");
}

EstimatorParams ReadParamsFor(const std::string& name, const YamlMap& map, double sample_period) {
  return ReadEstimatorParams(map, sample_period, name, FindEstimator(name).param_sections);
}

std::unique_ptr<Estimator> MakeEstimator(const std::string& name, const EstimatorParams& params,
                                         const ExcavatorKinematics& kin) {
  return FindEstimator(name).make(kin, params);
}

}  // namespace tiplab

#include "estimation/estimator_factory.h"

#include <stdexcept>

#include "estimation/cog_estimator.h"
#include "estimation/kalman_zmp_estimator.h"
#include "estimation/sczmp_estimator.h"
#include "estimation/zmp_estimator.h"

namespace tiplab {

const std::vector<std::string>& EstimatorNames() {
  static const std::vector<std::string> names = {"cog", "zmp", "sczmp", "kalman_zmp"};
  return names;
}

std::unique_ptr<Estimator> MakeEstimator(const std::string& name, const EstimatorParams& params,
                                         const ExcavatorKinematics& kin) {
  if (name == "cog") return std::make_unique<CogEstimator>(kin, params);
  if (name == "zmp") return std::make_unique<ZmpEstimator>(kin, params);
  if (name == "sczmp") return std::make_unique<SczmpEstimator>(kin, params);
  if (name == "kalman_zmp") return std::make_unique<KalmanZmpEstimator>(kin, params);
  std::string known;
  for (const auto& n : EstimatorNames()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown estimator '" + name + "' (known: " + known + ")");
}

}  // namespace tiplab

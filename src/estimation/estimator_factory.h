// Estimators by name: "cog", "zmp", "sczmp", "kalman_zmp".
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "estimation/estimator.h"
#include "estimation/estimator_params.h"
#include "kinematics/excavator_kinematics.h"

namespace tiplab {

// The estimator copies `kin` (give it the estimator's own model). Throws std::invalid_argument
// for an unknown name, listing the known ones.
std::unique_ptr<Estimator> MakeEstimator(const std::string& name, const EstimatorParams& params,
                                         const ExcavatorKinematics& kin);
const std::vector<std::string>& EstimatorNames();

}  // namespace tiplab

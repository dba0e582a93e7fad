// The Simbody side of dynamics/point_load.h: the force element, and the loads' forces and
// points in G for the truth records.
#pragma once

#include <vector>

#include "dynamics/point_load.h"
#include "dynamics/simbody.h"

namespace tiplab {

class ExcavatorSystem;

// One force element applying every load of the scenario (none: nothing is added).
void AddPointLoadForce(const ExcavatorSystem& sys, SimTK::GeneralForceSubsystem& forces);

// A load's force (along gravity) and its point of application, both in G, at a state realized
// to Stage::Position.
struct AppliedLoad {
  Eigen::Vector3d force_G = Eigen::Vector3d::Zero();  // [N]
  Eigen::Vector3d point_G = Eigen::Vector3d::Zero();  // [m]
};
std::vector<AppliedLoad> CalcPointLoads(const ExcavatorSystem& sys, const SimTK::State& s);

}  // namespace tiplab

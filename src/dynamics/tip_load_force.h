// The Simbody side of dynamics/external_loads.h: one force element applying the payload
// schedule's weights and the bucket tip's forces (prescribed series, digging law, bucket-ground
// contact), and their values at a state for the truth records. Frames: G (Simbody's Ground,
// the ground plane z_G = 0); forces on the machine [N], points [m].
#pragma once

#include <vector>

#include "dynamics/point_load_force.h"
#include "dynamics/simbody.h"

namespace tiplab {

class ExcavatorSystem;

struct TipLoads {
  std::vector<AppliedLoad> payload;  // the scheduled payload's weights at their points
  std::vector<int> payload_step;     // the schedule's step of each
  double payload_mass = 0;           // carried by the schedule now [kg]
  Eigen::Vector3d tip_G = Eigen::Vector3d::Zero();           // bucket tip D2 [m]
  double penetration = 0;                                    // -z_G of the tip [m]
  Eigen::Vector3d prescribed_G = Eigen::Vector3d::Zero();    // tip_force series, in G [N]
  Eigen::Vector3d digging_G = Eigen::Vector3d::Zero();       // digging law [N]
  Eigen::Vector3d contact_G = Eigen::Vector3d::Zero();       // bucket-ground contact [N]
  double contact_normal = 0;                                 // its normal part [N]
  // Everything the ground (or a user's measurement of it) applies at the tip [N].
  Eigen::Vector3d groundAtTip() const { return prescribed_G + digging_G + contact_G; }
};

// Nothing is added when the scenario has no `loads` besides point loads.
void AddTipLoadForce(const ExcavatorSystem& sys, SimTK::GeneralForceSubsystem& forces);
// The loads at a state realized to Stage::Velocity.
TipLoads CalcTipLoads(const ExcavatorSystem& sys, const SimTK::State& s);

}  // namespace tiplab

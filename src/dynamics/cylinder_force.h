// The cylinders of a force drive (CylinderDrive::Action::kForce) as one Simbody force element:
// for each cylinder the drive's force along the line from the base pin to the rod pin
// (extension positive: pushes the pins apart), and the drive's continuous states as z.
#pragma once

#include <array>

#include "dynamics/cylinder_drive.h"
#include "dynamics/simbody.h"

namespace tiplab {

// Where a cylinder is pinned: base and rod pins as stations of their bodies.
struct CylinderPins {
  SimTK::MobilizedBody base_body, rod_body;
  SimTK::Vec3 base_station, rod_station;  // in the bodies' frames [m]
};

class CylinderForceElement final : public SimTK::Force::Custom::Implementation {
 public:
  CylinderForceElement(const CylinderDrive& drive, const ExcavatorModel& model,
                       const SimTK::GeneralForceSubsystem& forces,
                       std::array<CylinderPins, kNumCylinders> pins);

  // Length [m] and rate [m/s] of cylinder i, with the unit vector from base to rod pin in G.
  void calcGeometry(const SimTK::State& s, int i, double* length, double* rate,
                    SimTK::Vec3* unit) const;
  // Fills length, rate (pin to pin), force and the drive's own readings of cylinder i.
  void read(const SimTK::State& s, int i, CylinderReading* r) const;

  void realizeTopology(SimTK::State& s) const override;
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces,
                 SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
  void realizeAcceleration(const SimTK::State& s) const override;
  bool dependsOnlyOnPositions() const override { return false; }

 private:
  static constexpr int kMaxStates = 8;  // per cylinder
  CylinderMotion motion(const SimTK::State& s, int i, double length, double rate) const;
  // The states of cylinder i, copied out of the state's z.
  std::array<double, kMaxStates> states(const SimTK::State& s, int i) const;

  const CylinderDrive& drive_;
  const ExcavatorModel& model_;
  const SimTK::GeneralForceSubsystem& forces_;
  std::array<CylinderPins, kNumCylinders> pins_;
  int n_;  // states per cylinder
  mutable SimTK::ZIndex z0_;
};

}  // namespace tiplab

// Tangential (friction) force of one track on the ground, in the plane z_G = 0 (no Simbody).
// The capacity of a track is mu N + cohesion * loaded area [N]; `slip` is the velocity in G's
// (x, y) of U's point at the track's centre of pressure [m/s]; the force acts on U there.
//
// bristle (default): a LuGre bristle per track, deflection z [m] in G's (x, y) (two continuous
//   states per track):  z' = v - |v| z / s0,  F = -capacity (z + tau z') / s0
//   with s0 the stiction length (deflection at which friction saturates) and tau the bristle
//   damping time. Below the capacity the track sticks (v -> 0): true stiction, no creep; at
//   steady sliding z = s0 v / |v| and |F| = capacity.
// regularised: F = -capacity v / sqrt(|v|^2 + v_s^2) (no state): creeps under any load and,
//   below v_s, acts as a damper of capacity / v_s [N s/m].
#pragma once

#include <Eigen/Dense>

#include "model/ground_params.h"

namespace tiplab {

class TrackFriction {
 public:
  explicit TrackFriction(const FrictionParams& f) : f_(f) {}
  double stictionLength() const { return f_.stiction_length; }
  int statesPerTrack() const { return f_.model == FrictionModel::kBristle ? 2 : 0; }
  // Friction capacity [N] for a normal load [N] on a loaded area [m^2].
  double capacity(double normal, double area) const {
    return f_.coefficient * normal + f_.cohesion * area;
  }
  // Force on U [N] in G's (x, y); z: the track's bristle state (bristle model only).
  Eigen::Vector2d force(double capacity, const Eigen::Vector2d& slip, const double* z) const;
  // Bristle state rate z' [m/s] (bristle model only).
  Eigen::Vector2d rate(const Eigen::Vector2d& slip, const double* z) const;

 private:
  FrictionParams f_;
};

}  // namespace tiplab

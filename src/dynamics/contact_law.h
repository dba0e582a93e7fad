// The track-ground contact law of one grid point (no Simbody types: tested on its own).
// Frame W: the ground plane is z = 0, z up out of the ground. A point at height z < 0 has sunk
// d = -z; its tributary area A carries the pressure
//   p = k d^e (1 - 1.5 c v_z)   (Hunt-Crossley form; v_z < 0 while sinking)
// never negative (no adhesion: lift-off), and friction opposes the slip velocity
//   f_t = -mu f_n v_t / sqrt(|v_t|^2 + v_s^2)   (regularised Coulomb).
#pragma once

#include <Eigen/Dense>

#include "model/excavator_model.h"

namespace tiplab {

struct ContactSwitches {
  bool friction = true;
  bool damping = true;
};

// Force on the body at the point, in W [N]; zero when the point is above the plane.
Eigen::Vector3d ContactForce(const GroundParams& g, const ContactSwitches& sw, double area,
                             const Eigen::Vector3d& p_W, const Eigen::Vector3d& v_W);
// Elastic energy stored at the point: k A d^(e+1) / (e+1) [J].
double ContactEnergy(const GroundParams& g, double area, double height);

}  // namespace tiplab

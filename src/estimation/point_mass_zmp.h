// The zero-moment point of the machine's bodies (the paper's eqs. 15-18) on the ground plane of
// U (z_U = 0), with no external force:
//   F_i = m_i (a_i - g_U)                       (gravito-inertial force of body i, in U [N])
//   x = [sum (x_i F_iz - z_i F_ix) - Hdot_y] / sum F_iz
//   y = [sum (y_i F_iz - z_i F_iy) + Hdot_x] / sum F_iz
// With g_U = (0, 0, -g) this is eq. 17, x = [sum m (z'' + g) x - sum m x'' z] / sum m (z'' + g),
// and eq. 18 with its typo fixed (denominator sum m (z'' + g)). Hdot is the rate of angular
// momentum of the links about their own mass centres (zero for the paper's point masses).
#pragma once

#include <Eigen/Dense>

#include <array>

#include "kinematics/excavator_kinematics.h"

namespace tiplab {

constexpr double kStandardGravity = 9.80665;  // [m/s^2]

// Everything the ZMP needs about the machine's motion at one instant, in U.
struct MassMotion {
  BodyMotions bodies;                               // mass centres, motion relative to U
  Eigen::Vector2d hdot_xy = Eigen::Vector2d::Zero();  // (Hdot_x, Hdot_y) [N m]
};

// Body motions for a mechanism state and swing; with `rotational_inertia` also the planar
// I alpha term of the five links: each link turns about -y of S (counter-clockwise in the side
// plane (x, z)) with acceleration alpha_link, so Hdot = I_yy alpha (sin psi, -cos psi, 0) in U
// (psi the swing angle; I_yy about the link's mass centre, from the model; gyroscopic terms of
// the swing neglected).
MassMotion CalcMassMotion(const ExcavatorKinematics& kin, const MechanismState& s,
                          const SwingState& swing, bool rotational_inertia);

struct ZmpResult {
  bool ok = false;                                   // sum F_iz > 0 (the machine is pressed down)
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero();     // (x, y) in U [m]
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // f_r = sum m (g_U - a) [N] in U
  Eigen::Vector3d com = Eigen::Vector3d::Zero();     // centre of mass in U [m]
};

ZmpResult PointMassZmp(const std::array<double, kNumBodies>& masses, const MassMotion& motion,
                       const Eigen::Vector3d& g_U);

// The three sums of the ZMP, x = mx / fz, y = my / fz:
//   fz = sum F_iz,  mx = sum (x_i F_iz - z_i F_ix) - Hdot_y,
//   my = sum (y_i F_iz - z_i F_iy) + Hdot_x.
// They are linear in (a_i - g_U, Hdot) at fixed positions, which the error scope exploits.
struct ZmpSums {
  double fz = 0, mx = 0, my = 0;
  ZmpSums& operator+=(const ZmpSums& o) { fz += o.fz, mx += o.mx, my += o.my; return *this; }
  ZmpSums scaled(double k) const { return ZmpSums{k * fz, k * mx, k * my}; }
};
ZmpSums ZmpMomentSums(const std::array<double, kNumBodies>& masses, const MassMotion& motion,
                      const Eigen::Vector3d& g_U);

// Gravity in U for an undercarriage attitude (sensor_sample.h convention): R_WU^T (0, 0, -g).
Eigen::Vector3d GravityInU(double pitch, double roll);

}  // namespace tiplab

// Fast mass-centre kinematics for the estimators' inner loop: the same quantities as
// ExcavatorKinematics::calcBodyMotions (mass centres of the seven bodies in U with velocity and
// acceleration relative to U), split in two stages so that several motions at one posture cost
// one set of trigonometric functions:
//   setPosture(s, psi)   angles only: the rotation of each link (one sin/cos per link and swing)
//   motion(s, ...)       rates and accelerations at that posture: arithmetic only
// Motion is linear in the accelerations (alpha J r) and quadratic in the rates (-omega^2 r), so
// SCZMP's error scope evaluates sensitivities by motion() calls at zero rates.
// Equal to ExcavatorKinematics::calcBodyMotions to round-off (tests/estimation/mass_kinematics_test).
#pragma once

#include <Eigen/Dense>

#include <array>

#include "estimation/point_mass_zmp.h"
#include "kinematics/excavator_kinematics.h"

namespace tiplab {

class MassKinematics {
 public:
  explicit MassKinematics(const ExcavatorKinematics& kin);

  // Caches the posture: joint angles q, rocker and link angles of s, swing angle [rad].
  void setPosture(const MechanismState& s, double swing_angle);
  // Motion at the cached posture for the rates and accelerations of s (the angles of s are not
  // read) and the swing rate and acceleration [rad/s, rad/s^2]; with rotational_inertia also
  // the links' planar Hdot (point_mass_zmp.h).
  void motion(const MechanismState& s, double swing_rate, double swing_accel,
              bool rotational_inertia, MassMotion* out) const;
  // The part of the motion linear in the accelerations: the same as motion(s, 0, 0, ...) with all
  // rates of s taken as zero, i.e. a_i = R_US sum alpha J r, v_i = 0 (cheaper).
  void accelerationPart(const MechanismState& s, bool rotational_inertia, MassMotion* out) const;
  // ZmpMomentSums(masses, accelerationPart(s), g_U = 0) without building the motions.
  ZmpSums calcAccelerationSums(const MechanismState& s, bool rotational_inertia) const;
  // Centre of mass in U at the cached posture [m].
  Eigen::Vector3d calcCentreOfMass() const;
  const std::array<double, kNumBodies>& masses() const { return masses_; }

 private:
  // Absolute angular accelerations al of the five links and accelerations oa of their origins
  // in the side plane, at zero rates (the parts linear in the joint accelerations).
  void linkAccelerations(const MechanismState& s, double al[kNumLinks],
                         Eigen::Vector2d oa[kNumLinks]) const;

  // Reference geometry (side plane of S, reference pose).
  Eigen::Vector2d a1_;                       // boom foot, fixed in S
  Eigen::Vector2d d_arm_, d_bucket_, d_rocker_, d_link_;  // origin offsets in the parent
  std::array<Eigen::Vector2d, kNumLinks> d_com_;  // mass centre - link origin, reference pose
  std::array<double, kNumLinks> com_y_, iyy_;
  Eigen::Vector3d upper_com_, under_com_, swing_origin_;
  std::array<double, kNumBodies> masses_;
  double total_mass_ = 0;

  // Cached posture: rotated offsets, positions in U, swing rotation.
  Eigen::Vector2d r_arm_, r_bucket_, r_rocker_, r_link_;
  std::array<Eigen::Vector2d, kNumLinks> r_com_;
  std::array<Eigen::Vector3d, kNumBodies> com_U_;         // mass centres p_UoXcm_U
  std::array<Eigen::Vector3d, kNumBodies> p_SoXcm_U_;     // R_US p_SoXcm_S (from the swing origin)
  double c_psi_ = 1, s_psi_ = 0;
};

}  // namespace tiplab

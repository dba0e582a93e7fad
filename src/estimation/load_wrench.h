// Load sensing from cylinder pressures (docs/estimators.md, "Load sensing"): the cylinder forces,
// the external wrench on the bucket that the kinematics cannot see, and its contribution to the
// ZMP sums. No Simbody; the estimator's own model (areas, seal friction, masses, pins).
//
// Frames and signs (docs/notation.md): side-plane quantities are in S's side plane, (x, z)
// relative to S's origin, moments counter-clockwise (about -y_S). Cylinder forces are along the
// cylinder, extension positive [N]. The external wrench is the one the environment exerts on
// the attachment (a payload's weight: Fz < 0).
#pragma once

#include <Eigen/Dense>

#include "estimation/estimator_params.h"
#include "estimation/mass_kinematics.h"
#include "estimation/point_mass_zmp.h"
#include "kinematics/excavator_kinematics.h"

namespace tiplab {

// Seal friction assumed by the estimator, opposing the stroke rate v [m/s]:
//   F_f(v) = F_c tanh(v / v_t) + c_v v   (the model file's friction_coulomb, _viscous, _velocity)
struct SealFrictionModel {
  double coulomb = 0, viscous = 0, velocity = 1;  // [N], [N s/m], [m/s]
  double at(double v) const;
};

// F = p_cap A_cap - p_rod A_rod - F_f(v): the force the cylinder applies to the mechanism [N].
double CylinderForceFromPressures(double p_cap, double p_rod, double area_cap, double area_rod,
                                  const SealFrictionModel& friction, double rate);

// A planar wrench on the attachment in S's side plane: force (fx, fz) [N], moment m0 about
// S's side-plane origin, counter-clockwise [N m]. Its moment about a point p is m0 - p x F.
struct PlanarWrench {
  double fx = 0, fz = 0, m0 = 0;
};

// The generalized forces of the joints (boom, arm, bucket) and the external wrench on the
// bucket that balances them (d'Alembert: Q_cyl + Q_ext = Q_model).
class AttachmentLoad {
 public:
  explicit AttachmentLoad(const ExcavatorKinematics& kin);

  // Q_cyl,j = F_j dL_j/dq_j (the bucket's through the rocker: dL/drho * drho/dq_bucket) [N m].
  Eigen::Vector3d cylinderGeneralizedForces(const MechanismState& s,
                                            const Eigen::Vector3d& force) const;
  // Q_model,j = sum_links m_i (dp_i/dq_j) . (a_i - g_U) + [rotational_inertia]
  // sum I_i alpha_i dtheta_i/dq_j, over the five links, at mk's cached posture (setPosture(s))
  // with the motion `mm` (mk.motion) [N m].
  Eigen::Vector3d modelGeneralizedForces(const MassKinematics& mk, const MechanismState& s,
                                         const MassMotion& mm, const Eigen::Vector3d& g_U,
                                         bool rotational_inertia) const;
  // The wrench on the bucket with generalized forces q_ext = Q_model - Q_cyl:
  //   Q_ext,j = (p - p_j) x F = m0 + z_j fx - x_j fz,  p_j = A1, B3, C4 (the joint pivots).
  // kGeneral solves the three rows exactly (det = (B3 - A1) x (C4 - B3)); when
  // |sin(angle A1B3, B3C4)| < min_sine it falls back to kVertical: fx = 0, (fz, m0) by least
  // squares with row weights 1 / (|dL_j/dq_j| sqrt(A_cap^2 + A_rod^2)) (equal pressure noise on
  // every transducer). Returns false only for a degenerate pose.
  bool solve(const MechanismState& s, const Eigen::Vector3d& q_ext, ExternalLoad model,
             double min_sine, PlanarWrench* out) const;
  // The joint pivots in S's side plane at s: A1, B3, C4.
  void pivots(const MechanismState& s, Eigen::Vector2d p[3]) const;
  // dL_j/dq_j of the three cylinders at s [m/rad].
  Eigen::Vector3d lengthPerAngle(const MechanismState& s) const;

 private:
  const ExcavatorKinematics& kin_;
  Eigen::Vector2d a1_, d_b3_, d_c4_;  // A1; B3 - A1 and C4 - B3 at the reference pose
  double iyy_[kNumLinks];
  Eigen::Vector3d area_norm_;         // sqrt(A_cap^2 + A_rod^2) per cylinder [m^2]
};

// What the external wrench adds to the ZMP sums (point_mass_zmp.h) and to f_r, in U, for the
// swing angle psi: F_U = Rz(psi) (fx, 0, fz); moment about S's origin (the wrench acts in the
// mechanism plane y_S = mechanism_y) M_S = (y_m fz, -m0, -y_m fx), about U's origin
// M_U = Rz(psi) M_S + o x F_U (o the swing origin in U). The ground carries -F_U:
//   fz -= F_U,z,  mx += M_U,y,  my -= M_U,x,  f_r += F_U.
struct WrenchInU {
  ZmpSums sums;
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
};
WrenchInU ExternalWrenchInU(const ExcavatorModel& model, const PlanarWrench& w,
                            double swing_angle);

}  // namespace tiplab

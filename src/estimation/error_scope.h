// SCZMP's "maximum error scope" (paper, Static Compensation ZMP section): the range that
// F_diff = ZMP - CoG can take when each cylinder's stroke acceleration stays within its
// specification |L''_k| <= A_k (model file: cylinders.*.max_acceleration).
//
// At a given posture and rates, every mass-centre acceleration is affine in the stroke
// accelerations: a_i = a_i0 + sum_k S_ik L''_k (a_i0 the velocity (and swing) terms, S_ik the
// exact kinematic sensitivity), and so is the links' Hdot. F_diff is then a ratio of two affine
// functions of L'' whose denominator sum m (z'' + g) stays positive over the box, so its extreme
// values over the box |L''_k| <= A_k lie at the box's 2^3 = 8 corners. The scope is the
// axis-aligned box [min, max] of F_diff over those corners (it contains F_diff = 0 only when
// the velocity terms allow it, so it is not symmetric in general).
#pragma once

#include <Eigen/Dense>

#include "estimation/mass_kinematics.h"
#include "kinematics/excavator_kinematics.h"

namespace tiplab {

struct ScopeBox {
  bool bounded = false;  // false: the bound does not exist (machine lifts at some corner)
  Eigen::Vector2d lo = Eigen::Vector2d::Zero();  // per-axis lower bound of F_diff in U [m]
  Eigen::Vector2d hi = Eigen::Vector2d::Zero();  // upper bound [m]
  Eigen::Vector2d clamp(const Eigen::Vector2d& v) const;  // identity when !bounded
};

// Scope at the posture and rates of s (mk's posture set to s and the swing angle), given the
// motion `motion` = mk.motion(s, swing rate, swing accel) and the stroke accelerations that go with
// s (cyl.accel; cyl.length the lengths of s): a_i0 = a_i(s) - sum_k S_ik L''_k. max_accel the
// bound A_k per cylinder [m/s^2]; g_U gravity in U; d1 = dq/dL per cylinder at s
// (StrokeToAngleRates). `external` (optional): the ZMP sums of a sensed external load (sczmp's
// load_correction; load_wrench.h), added to every corner's sums and to the CoG's static sums
// (fz0, fz0 x_G, fz0 y_G), fz0 = -g_U,z M, so that the scope bounds the corrected
// F_diff = ZMP' - CoG'. Arithmetic only.
ScopeBox KinematicErrorScope(const MassKinematics& mk, const MechanismState& s,
                             const MassMotion& motion, const CylinderState& cyl,
                             const Eigen::Vector3d& d1, const Eigen::Vector3d& max_accel,
                             bool rotational_inertia, const Eigen::Vector3d& g_U,
                             const ZmpSums* external = nullptr);

// The CoG corrected by a sensed external load: the static ZMP sums of the model's bodies at
// centre of mass `com` (U [m]) with total mass `mass` [kg] under g_U, plus `external`:
//   x = (fz0 x_G + e.mx) / (fz0 + e.fz), y = (fz0 y_G + e.my) / (fz0 + e.fz), fz0 = -g_U,z M.
// The CoG itself when external is zero. ok = false when the denominator is not positive.
struct CorrectedCog {
  bool ok = false;
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
};
CorrectedCog LoadCorrectedCog(const Eigen::Vector3d& com, double mass, const Eigen::Vector3d& g_U,
                              const ZmpSums& external);

// Convenience form (tests, tools): from lengths, rates and stroke accelerations and the swing.
ScopeBox KinematicErrorScope(const ExcavatorKinematics& kin, const CylinderState& cyl,
                             const SwingState& swing, const Eigen::Vector3d& max_accel,
                             bool rotational_inertia, const Eigen::Vector3d& g_U);

// A symmetric scope |F_diff,x|, |F_diff,y| <= half_width.
ScopeBox FixedErrorScope(double half_width);

}  // namespace tiplab

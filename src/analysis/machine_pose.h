// The machine's drawing points at a recorded state: every pin of the side-plane mechanism, the
// bucket tip and the swing axis, in U [m] (kinematics only; for pictures and animations).
#pragma once

#include <Eigen/Dense>
#include <array>
#include <string>

#include "kinematics/excavator_kinematics.h"

namespace tiplab {

// Points in drawing order; names as docs/notation.md's pin letters.
enum class PosePoint {
  kSwingBase = 0,  // the swing axis on the track bottoms
  kSwingTop,       // S's origin (the swing bearing)
  kA1,
  kA2,
  kB1,
  kB2,
  kB3,
  kC1,
  kC2,
  kC3,
  kC4,
  kE1,
  kD1,
  kD2,
};
constexpr int kNumPosePoints = 14;
const char* PosePointName(PosePoint p);

struct MachinePose {
  std::array<Eigen::Vector3d, kNumPosePoints> p_U;  // [m]
  const Eigen::Vector3d& operator[](PosePoint p) const { return p_U[static_cast<int>(p)]; }
};

// q = (boom, arm, bucket) as recorded (joint angles relative to the reference pose); the
// linkage is completed from the bucket angle. Throws InputError where it cannot close.
MachinePose CalcMachinePose(const ExcavatorKinematics& kin, const Eigen::Vector3d& q, double swing);

}  // namespace tiplab

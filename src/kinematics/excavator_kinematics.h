// Kinematics of the whole excavator from its model file (Eigen only, no Simbody):
// cylinder lengths <-> joint angles with exact first and second derivatives (the paper's
// eqs. 3-11), planar forward kinematics of every link frame and mass centre with Jacobians
// (eqs. 1, 2, 12), and the machine's centre of gravity (eq. 13) with swing, in U.
//
// Joint angles q = (boom, arm, bucket) are rotations relative to the reference pose of the
// model file, counter-clockwise in the side plane (x forward, z up): boom about the boom foot
// relative to S, arm about the arm pivot relative to the boom, bucket about the bucket pivot
// relative to the arm. Positive boom angle raises the boom.
#pragma once

#include <Eigen/Dense>

#include <array>

#include "kinematics/bucket_linkage.h"
#include "kinematics/cylinder_joint.h"
#include "kinematics/kin_result.h"
#include "model/excavator_model.h"

namespace tiplab {

// The moving bodies of the side-plane mechanism.
enum class Link { kBoom = 0, kArm = 1, kBucket = 2, kRocker = 3, kConnectingLink = 4 };
constexpr int kNumLinks = 5;
const char* LinkName(Link link);

// Joint angles with rates and accelerations, plus the dependent bucket-linkage angles.
struct MechanismState {
  Eigen::Vector3d q = Eigen::Vector3d::Zero();    // boom, arm, bucket [rad]
  Eigen::Vector3d qd = Eigen::Vector3d::Zero();   // [rad/s]
  Eigen::Vector3d qdd = Eigen::Vector3d::Zero();  // [rad/s^2]
  double rocker = 0, rocker_d = 0, rocker_dd = 0; // rocker about C3, relative to the arm
  double link = 0, link_d = 0, link_dd = 0;       // connecting-link orientation in the arm frame
  // d(rocker)/d(bucket) and d(link)/d(bucket): the linkage's transmission at this pose.
  double rocker_per_bucket = 0, link_per_bucket = 0;
};

// Cylinder pin-to-pin lengths with rates and accelerations [m, m/s, m/s^2].
struct CylinderState {
  Eigen::Vector3d length = Eigen::Vector3d::Zero();
  Eigen::Vector3d rate = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();
};

// Planar motion of one link in S's side plane: orientation angle (relative to the reference),
// angular rate and acceleration, and its mass centre's position, velocity and acceleration.
struct LinkMotion {
  double angle = 0, omega = 0, alpha = 0;
  Eigen::Vector2d com = Eigen::Vector2d::Zero();      // (x, z) in S [m]
  Eigen::Vector2d com_vel = Eigen::Vector2d::Zero();  // [m/s]
  Eigen::Vector2d com_acc = Eigen::Vector2d::Zero();  // [m/s^2]
};

// Swing of S relative to U about the swing axis (z of U), counter-clockwise seen from above.
struct SwingState {
  double angle = 0, rate = 0, accel = 0;  // [rad, rad/s, rad/s^2]
};

// A body's mass centre Xcm with its velocity and acceleration, in the frame F its container
// names (BodyMotions: F = U): p_FoXcm_F, v_FXcm_F, a_FXcm_F [m, m/s, m/s^2].
struct PointMotion {
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_vel = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_acc = Eigen::Vector3d::Zero();
};

// Index of every body of the machine in BodyMotions.
enum class BodyIndex { kUndercarriage = 0, kUpper = 1, kBoom = 2, kArm = 3, kBucket = 4,
                       kRocker = 5, kConnectingLink = 6 };
constexpr int kNumBodies = 7;
// The body of a link: the links follow U and S in BodyIndex order.
constexpr BodyIndex BodyOf(Link link) {
  return static_cast<BodyIndex>(static_cast<int>(link) + static_cast<int>(BodyIndex::kBoom));
}
// BodyOf(link) as an index into arrays in BodyIndex order (masses(), BodyMotions).
constexpr int BodySlot(Link link) { return static_cast<int>(BodyOf(link)); }
static_assert(BodyOf(Link::kBoom) == BodyIndex::kBoom && BodyOf(Link::kArm) == BodyIndex::kArm &&
                  BodyOf(Link::kBucket) == BodyIndex::kBucket &&
                  BodyOf(Link::kRocker) == BodyIndex::kRocker &&
                  BodyOf(Link::kConnectingLink) == BodyIndex::kConnectingLink,
              "Link and BodyIndex list the links in the same order");
using BodyMotions = std::array<PointMotion, kNumBodies>;

class ExcavatorKinematics {
 public:
  explicit ExcavatorKinematics(const ExcavatorModel& model);

  // Cylinder lengths -> joints (the paper's route, eqs. 3-11). Unreachable when a triangle or
  // the four-bar cannot close; singular at a collinear cylinder or a four-bar toggle (link and
  // crank in line, or rocker and link in line, where d bucket / d rocker = 0).
  KinResult<MechanismState> jointsFromCylinders(const CylinderState& cyl) const;
  // Joints -> cylinder lengths (and the linkage angles, filled into the returned state).
  KinResult<CylinderState> cylindersFromJoints(const MechanismState& joints) const;
  // Completes a state given q, qd, qdd with the bucket-linkage angles, rates and accelerations.
  KinResult<MechanismState> completeLinkage(MechanismState joints) const;

  // Planar forward kinematics: every link's orientation and mass-centre motion in S.
  std::array<LinkMotion, kNumLinks> calcLinkMotions(const MechanismState& s) const;
  // Position in S's side plane of a point fixed to a link, given by its reference-pose coordinates.
  Eigen::Vector2d pointOnLink(Link link, const PlanePoint& p_ref, const MechanismState& s) const;
  // d(com)/dq of a link (2 x 3, rows x and z) and dJ/dt * qd (the eq. 12 route).
  Eigen::Matrix<double, 2, 3> comJacobian(Link link, const MechanismState& s) const;
  Eigen::Vector2d comJacobianDotTimesRate(Link link, const MechanismState& s) const;

  // Mass centres of all seven bodies in U, with motion relative to U.
  BodyMotions calcBodyMotions(const MechanismState& s, const SwingState& swing) const;
  // The machine's centre of mass in U (eq. 13).
  Eigen::Vector3d calcCentreOfMass(const MechanismState& s, const SwingState& swing) const;
  // Tip of the bucket (D2) in S's side plane.
  Eigen::Vector2d bucketTip(const MechanismState& s) const;

  const CylinderJoint& cylinderJoint(CylinderId id) const {
    return joints_[static_cast<int>(id)];
  }
  const BucketLinkage& linkage() const { return linkage_; }
  const ExcavatorModel& model() const { return model_; }
  // Mass of each body, in BodyIndex order.
  const std::array<double, kNumBodies>& masses() const { return masses_; }

 private:
  ExcavatorModel model_;
  std::array<CylinderJoint, kNumCylinders> joints_;
  BucketLinkage linkage_;
  std::array<double, kNumBodies> masses_;
  std::array<PlanePoint, kNumLinks> com_ref_;  // side-plane mass centres at the reference pose
  std::array<double, kNumLinks> com_y_;        // their lateral coordinates in S
};

}  // namespace tiplab

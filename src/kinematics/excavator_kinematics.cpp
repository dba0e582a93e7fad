#include "kinematics/excavator_kinematics.h"

#include <cmath>

namespace tiplab {
namespace {

// Rigid-body motion of a point fixed to a planar link whose frame origin O moves with (o, ov, oa)
// and whose orientation is (theta, omega, alpha): r = R(theta) r_ref,
// v = ov + omega J r, a = oa + alpha J r - omega^2 r.
struct Frame2 {
  Eigen::Vector2d o, ov, oa;  // origin position, velocity, acceleration in S
  Eigen::Vector2d o_ref;      // origin at the reference pose
  double theta = 0, omega = 0, alpha = 0;
};

void MovePoint(const Frame2& f, const Eigen::Vector2d& p_ref, Eigen::Vector2d* p,
               Eigen::Vector2d* v, Eigen::Vector2d* a) {
  const Eigen::Vector2d r = Rotate(p_ref - f.o_ref, f.theta);
  *p = f.o + r;
  *v = f.ov + f.omega * Perp(r);
  *a = f.oa + f.alpha * Perp(r) - f.omega * f.omega * r;
}

Frame2 ChildFrame(const Frame2& parent, const Eigen::Vector2d& origin_ref, double theta,
                  double omega, double alpha) {
  Frame2 f;
  MovePoint(parent, origin_ref, &f.o, &f.ov, &f.oa);
  f.o_ref = origin_ref;
  f.theta = theta, f.omega = omega, f.alpha = alpha;
  return f;
}

// Link frames in the order of Link: origin at the proximal pin.
std::array<Frame2, kNumLinks> LinkFrames(const MechanismPins& pins, const MechanismState& s) {
  Frame2 boom;
  boom.o = boom.o_ref = pins.boom_foot;
  boom.ov.setZero();
  boom.oa.setZero();
  boom.theta = s.q[0], boom.omega = s.qd[0], boom.alpha = s.qdd[0];
  const double th_arm = s.q[0] + s.q[1], w_arm = s.qd[0] + s.qd[1], a_arm = s.qdd[0] + s.qdd[1];
  const Frame2 arm = ChildFrame(boom, pins.arm_pivot, th_arm, w_arm, a_arm);
  const Frame2 bucket = ChildFrame(arm, pins.bucket_pivot, th_arm + s.q[2], w_arm + s.qd[2],
                                   a_arm + s.qdd[2]);
  const Frame2 rocker = ChildFrame(arm, pins.rocker_pivot, th_arm + s.rocker, w_arm + s.rocker_d,
                                   a_arm + s.rocker_dd);
  const Frame2 link = ChildFrame(rocker, pins.rocker_link, th_arm + s.link, w_arm + s.link_d,
                                 a_arm + s.link_dd);
  return {boom, arm, bucket, rocker, link};
}

Eigen::Vector3d Lift(const Eigen::Vector2d& xz, double y) {
  return Eigen::Vector3d(xz.x(), y, xz.y());
}

}  // namespace

const char* LinkName(Link link) {
  switch (link) {
    case Link::kBoom: return "boom";
    case Link::kArm: return "arm";
    case Link::kBucket: return "bucket";
    case Link::kRocker: return "rocker";
    case Link::kConnectingLink: return "link";
  }
  return "?";
}

ExcavatorKinematics::ExcavatorKinematics(const ExcavatorModel& model)
    : model_(model),
      joints_{CylinderJoint(model.pins.boom_foot, model.pins.boom_cylinder_base,
                            model.pins.boom_cylinder_rod),
              CylinderJoint(model.pins.arm_pivot, model.pins.arm_cylinder_base,
                            model.pins.arm_cylinder_rod),
              CylinderJoint(model.pins.rocker_pivot, model.pins.bucket_cylinder_base,
                            model.pins.rocker_link)},
      linkage_(model.pins.rocker_pivot, model.pins.bucket_pivot, model.pins.rocker_link,
               model.pins.link_bucket) {
  const Inertial* links[kNumLinks] = {&model.boom, &model.arm, &model.bucket, &model.rocker,
                                      &model.link};
  masses_[0] = model.undercarriage.inertial.mass;
  masses_[1] = model.upper_structure.mass;
  for (int i = 0; i < kNumLinks; ++i) {
    masses_[BodySlot(Link(i))] = links[i]->mass;
    com_ref_[i] = PlanePoint(links[i]->com.x(), links[i]->com.z());
    com_y_[i] = links[i]->com.y();
  }
}

KinResult<MechanismState> ExcavatorKinematics::jointsFromCylinders(const CylinderState& c) const {
  MechanismState s;
  for (int i = 0; i < kNumCylinders; ++i) {
    const auto a = joints_[i].angleAt(c.length[i]);
    if (!a.ok()) {
      return KinResult<MechanismState>::Fail(
          a.status, std::string(CylinderName(static_cast<CylinderId>(i))) + ": " + a.reason);
    }
    const double q = a.value.angle;
    // Chain rule of eq. 11: qd = q' Ld, qdd = q' Ldd + q'' Ld^2.
    const double qd = a.value.d1 * c.rate[i];
    const double qdd = a.value.d1 * c.accel[i] + a.value.d2 * c.rate[i] * c.rate[i];
    if (i < 2) {
      s.q[i] = q, s.qd[i] = qd, s.qdd[i] = qdd;
    } else {
      s.rocker = q, s.rocker_d = qd, s.rocker_dd = qdd;
    }
  }
  const auto pose = linkage_.fromRocker(s.rocker);
  if (!pose.ok()) return KinResult<MechanismState>::Fail(pose.status, "bucket: " + pose.reason);
  const LinkagePose& p = pose.value;
  // With the rocker and the connecting link in line the bucket stands still for a moving rocker
  // (d bucket / d rocker = 0): the rocker is then no function of the bucket angle, and the
  // rocker-per-bucket ratio below is unbounded. Same 1e-9 bound as CylinderJoint's collinearity.
  if (!(std::abs(p.bucket_d1) > 1e-9)) {
    return KinResult<MechanismState>::Fail(
        KinStatus::kSingular, "bucket: bucket four-bar at a toggle (rocker and connecting link in line)");
  }
  s.q[2] = p.bucket;
  s.qd[2] = p.bucket_d1 * s.rocker_d;
  s.qdd[2] = p.bucket_d1 * s.rocker_dd + p.bucket_d2 * s.rocker_d * s.rocker_d;
  s.link = p.link;
  s.link_d = p.link_d1 * s.rocker_d;
  s.link_dd = p.link_d1 * s.rocker_dd + p.link_d2 * s.rocker_d * s.rocker_d;
  s.rocker_per_bucket = 1.0 / p.bucket_d1;
  s.link_per_bucket = p.link_d1 / p.bucket_d1;
  return KinResult<MechanismState>::Ok(s);
}

KinResult<MechanismState> ExcavatorKinematics::completeLinkage(MechanismState s) const {
  const auto pose = linkage_.fromBucket(s.q[2]);
  if (!pose.ok()) return KinResult<MechanismState>::Fail(pose.status, "bucket: " + pose.reason);
  const LinkagePose& p = pose.value;
  s.rocker = p.rocker;
  s.rocker_d = p.rocker_d1 * s.qd[2];
  s.rocker_dd = p.rocker_d1 * s.qdd[2] + p.rocker_d2 * s.qd[2] * s.qd[2];
  s.link = p.link;
  s.link_d = p.link_d1 * s.qd[2];
  s.link_dd = p.link_d1 * s.qdd[2] + p.link_d2 * s.qd[2] * s.qd[2];
  s.rocker_per_bucket = p.rocker_d1;
  s.link_per_bucket = p.link_d1;
  return KinResult<MechanismState>::Ok(s);
}

KinResult<CylinderState> ExcavatorKinematics::cylindersFromJoints(
    const MechanismState& joints) const {
  const auto full = completeLinkage(joints);
  if (!full.ok()) return KinResult<CylinderState>::Fail(full.status, full.reason);
  const MechanismState& s = full.value;
  const double angle[3] = {s.q[0], s.q[1], s.rocker};
  const double rate[3] = {s.qd[0], s.qd[1], s.rocker_d};
  const double accel[3] = {s.qdd[0], s.qdd[1], s.rocker_dd};
  CylinderState c;
  for (int i = 0; i < kNumCylinders; ++i) {
    const LengthDerivatives l = joints_[i].lengthAt(angle[i]);
    c.length[i] = l.length;
    c.rate[i] = l.d1 * rate[i];
    c.accel[i] = l.d1 * accel[i] + l.d2 * rate[i] * rate[i];
  }
  return KinResult<CylinderState>::Ok(c);
}

std::array<LinkMotion, kNumLinks> ExcavatorKinematics::calcLinkMotions(const MechanismState& s) const {
  const auto frames = LinkFrames(model_.pins, s);
  std::array<LinkMotion, kNumLinks> out;
  for (int i = 0; i < kNumLinks; ++i) {
    LinkMotion& m = out[i];
    m.angle = frames[i].theta, m.omega = frames[i].omega, m.alpha = frames[i].alpha;
    MovePoint(frames[i], com_ref_[i], &m.com, &m.com_vel, &m.com_acc);
  }
  return out;
}

Eigen::Vector2d ExcavatorKinematics::pointOnLink(Link link, const PlanePoint& p_ref,
                                                 const MechanismState& s) const {
  const auto frames = LinkFrames(model_.pins, s);
  Eigen::Vector2d p, v, a;
  MovePoint(frames[static_cast<int>(link)], p_ref, &p, &v, &a);
  return p;
}

Eigen::Vector2d ExcavatorKinematics::bucketTip(const MechanismState& s) const {
  return pointOnLink(Link::kBucket, model_.pins.bucket_tip, s);
}

Eigen::Matrix<double, 2, 3> ExcavatorKinematics::comJacobian(Link link,
                                                             const MechanismState& s) const {
  // Column k: the mass-centre velocity for a unit rate of joint k (the linkage follows the
  // bucket through its transmission ratios).
  Eigen::Matrix<double, 2, 3> jac;
  for (int k = 0; k < 3; ++k) {
    MechanismState unit = s;
    unit.qd.setZero();
    unit.qdd.setZero();
    unit.qd[k] = 1.0;
    unit.rocker_d = k == 2 ? s.rocker_per_bucket : 0.0;
    unit.link_d = k == 2 ? s.link_per_bucket : 0.0;
    unit.rocker_dd = unit.link_dd = 0.0;
    jac.col(k) = calcLinkMotions(unit)[static_cast<int>(link)].com_vel;
  }
  return jac;
}

Eigen::Vector2d ExcavatorKinematics::comJacobianDotTimesRate(Link link,
                                                             const MechanismState& s) const {
  // The acceleration with qdd = 0 is Jdot qd (eq. 12); the linkage keeps its own
  // second-order terms, which completeLinkage supplies.
  MechanismState no_acc = s;
  no_acc.qdd.setZero();
  const auto full = completeLinkage(no_acc);
  const MechanismState& st = full.ok() ? full.value : no_acc;
  return calcLinkMotions(st)[static_cast<int>(link)].com_acc;
}

BodyMotions ExcavatorKinematics::calcBodyMotions(const MechanismState& s,
                                             const SwingState& swing) const {
  BodyMotions out;
  out[0].com = model_.undercarriage.inertial.com;  // fixed in U
  // Bodies of S: position, velocity and acceleration in S, then rotated into U.
  std::array<PointMotion, kNumBodies - 1> motion_S;
  motion_S[0].com = model_.upper_structure.com;
  const auto links = calcLinkMotions(s);
  for (int i = 0; i < kNumLinks; ++i) {
    motion_S[1 + i].com = Lift(links[i].com, com_y_[i]);
    motion_S[1 + i].com_vel = Lift(links[i].com_vel, 0.0);
    motion_S[1 + i].com_acc = Lift(links[i].com_acc, 0.0);
  }
  const Eigen::Matrix3d R_US = Eigen::AngleAxisd(swing.angle, Eigen::Vector3d::UnitZ()).matrix();
  const Eigen::Vector3d p_UoSo_U(model_.swing.axis_x, 0.0, model_.swing.bearing_height);
  const Eigen::Vector3d w_US_U = swing.rate * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d alpha_US_U = swing.accel * Eigen::Vector3d::UnitZ();
  for (int i = 0; i < kNumBodies - 1; ++i) {
    // p, v, a: the mass centre's position from So, velocity and acceleration relative to S, in U.
    const Eigen::Vector3d p = R_US * motion_S[i].com, v = R_US * motion_S[i].com_vel,
                          a = R_US * motion_S[i].com_acc;
    PointMotion& m = out[1 + i];
    m.com = p_UoSo_U + p;
    m.com_vel = v + w_US_U.cross(p);
    m.com_acc = a + 2.0 * w_US_U.cross(v) + alpha_US_U.cross(p) + w_US_U.cross(w_US_U.cross(p));
  }
  return out;
}

Eigen::Vector3d ExcavatorKinematics::calcCentreOfMass(const MechanismState& s,
                                                  const SwingState& swing) const {
  const BodyMotions b = calcBodyMotions(s, swing);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double m = 0;
  for (int i = 0; i < kNumBodies; ++i) {
    sum += masses_[i] * b[i].com;
    m += masses_[i];
  }
  return sum / m;
}

}  // namespace tiplab

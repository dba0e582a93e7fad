#include "kinematics/bucket_linkage.h"

#include <cmath>
#include <sstream>

#include "kinematics/cylinder_joint.h"

namespace tiplab {
namespace {

// The intersection of circle(centre p, radius rp) and circle(centre q, radius rq) on the given
// side of the line p->q. Fails when the circles do not meet; a tangency is singular.
KinResult<Eigen::Vector2d> IntersectCircles(const Eigen::Vector2d& p, double rp,
                                            const Eigen::Vector2d& q, double rq, double side,
                                            const char* what) {
  const Eigen::Vector2d pq = q - p;
  const double d = pq.norm();
  const double c = (rp * rp + d * d - rq * rq) / (2.0 * rp * d);
  if (!(d > 0) || std::abs(c) > 1.0) {
    std::ostringstream os;
    os << "bucket four-bar cannot close (" << what << ")";
    return KinResult<Eigen::Vector2d>::Fail(KinStatus::kUnreachable, os.str());
  }
  // Near |c| = 1 the two links are in line (a toggle): the output angle is not differentiable.
  if (std::abs(c) > 1.0 - 1e-12) {
    std::ostringstream os;
    os << "bucket four-bar at a toggle (" << what << ")";
    return KinResult<Eigen::Vector2d>::Fail(KinStatus::kSingular, os.str());
  }
  const double gamma = side * std::acos(c);
  return KinResult<Eigen::Vector2d>::Ok(p + rp * Rotate(pq / d, gamma));
}

}  // namespace

BucketLinkage::BucketLinkage(const Eigen::Vector2d& rocker_pivot,
                             const Eigen::Vector2d& bucket_pivot,
                             const Eigen::Vector2d& rocker_link,
                             const Eigen::Vector2d& link_bucket)
    : c3_(rocker_pivot),
      c4_(bucket_pivot),
      e1_ref_(rocker_link),
      d1_ref_(link_bucket),
      a_((rocker_link - rocker_pivot).norm()),
      b_((link_bucket - rocker_link).norm()),
      c_((link_bucket - bucket_pivot).norm()) {
  branch_from_rocker_ = Cross(e1_ref_ - c4_, d1_ref_ - c4_) >= 0 ? 1.0 : -1.0;
  branch_from_bucket_ = Cross(d1_ref_ - c3_, e1_ref_ - c3_) >= 0 ? 1.0 : -1.0;
  const Eigen::Vector2d link = d1_ref_ - e1_ref_;
  link_angle_ref_ = std::atan2(link.y(), link.x());
}

Eigen::Vector2d BucketLinkage::rockerLinkAt(double rocker) const {
  return c3_ + Rotate(e1_ref_ - c3_, rocker);
}

Eigen::Vector2d BucketLinkage::linkBucketAt(double bucket) const {
  return c4_ + Rotate(d1_ref_ - c4_, bucket);
}

KinResult<LinkagePose> BucketLinkage::fromRocker(double rocker) const {
  const Eigen::Vector2d e1 = rockerLinkAt(rocker);
  // D1 is at distance c from C4 and b from E1.
  const auto d1 = IntersectCircles(c4_, c_, e1, b_, branch_from_rocker_, "from the rocker angle");
  if (!d1.ok()) return KinResult<LinkagePose>::Fail(d1.status, d1.reason);
  LinkagePose pose;
  pose.rocker = rocker;
  pose.bucket = SignedAngle(d1_ref_ - c4_, d1.value - c4_);
  const Eigen::Vector2d link = d1.value - e1;
  pose.link = std::remainder(std::atan2(link.y(), link.x()) - link_angle_ref_, 2.0 * M_PI);
  return differentiate(pose, true);
}

KinResult<LinkagePose> BucketLinkage::fromBucket(double bucket) const {
  const Eigen::Vector2d d1 = linkBucketAt(bucket);
  const auto e1 = IntersectCircles(c3_, a_, d1, b_, branch_from_bucket_, "from the bucket angle");
  if (!e1.ok()) return KinResult<LinkagePose>::Fail(e1.status, e1.reason);
  LinkagePose pose;
  pose.bucket = bucket;
  pose.rocker = SignedAngle(e1_ref_ - c3_, e1.value - c3_);
  const Eigen::Vector2d link = d1 - e1.value;
  pose.link = std::remainder(std::atan2(link.y(), link.x()) - link_angle_ref_, 2.0 * M_PI);
  return differentiate(pose, false);
}

KinResult<LinkagePose> BucketLinkage::differentiate(LinkagePose pose, bool rocker_is_input) const {
  // Loop: C3 + ra + rb = C4 + rc with ra = E1 - C3, rb = D1 - E1, rc = D1 - C4.
  // Velocity:     wa J ra + wb J rb - wc J rc = 0
  // Acceleration: aa J ra + ab J rb - ac J rc = wa^2 ra + wb^2 rb - wc^2 rc
  // With the input rate 1 and input acceleration 0, the rates are first derivatives with respect
  // to the input angle and the accelerations second derivatives.
  const Eigen::Vector2d e1 = rockerLinkAt(pose.rocker);
  const Eigen::Vector2d d1 = linkBucketAt(pose.bucket);
  const Eigen::Vector2d ra = e1 - c3_, rb = d1 - e1, rc = d1 - c4_;
  Eigen::Matrix2d m;
  Eigen::Vector2d rhs_v;
  if (rocker_is_input) {  // unknowns (wb, wc)
    m << Perp(rb), -Perp(rc);
    rhs_v = -Perp(ra);
  } else {  // unknowns (wa, wb)
    m << Perp(ra), Perp(rb);
    rhs_v = Perp(rc);
  }
  const double det = m.determinant();
  // |det| = |rb x rc| (or |ra x rb|): zero at a toggle. Relative threshold on the link lengths.
  if (std::abs(det) < 1e-12 * (a_ + b_ + c_) * (a_ + b_ + c_)) {
    return KinResult<LinkagePose>::Fail(KinStatus::kSingular, "bucket four-bar at a toggle");
  }
  const Eigen::Vector2d w = m.inverse() * rhs_v;
  double wa, wb, wc;
  if (rocker_is_input) {
    wa = 1.0, wb = w[0], wc = w[1];
  } else {
    wa = w[0], wb = w[1], wc = 1.0;
  }
  const Eigen::Vector2d rhs_a = wa * wa * ra + wb * wb * rb - wc * wc * rc;
  const Eigen::Vector2d acc = m.inverse() * rhs_a;
  pose.link_d1 = wb;
  if (rocker_is_input) {
    pose.rocker_d1 = 1.0, pose.rocker_d2 = 0.0;
    pose.bucket_d1 = wc;
    pose.link_d2 = acc[0], pose.bucket_d2 = acc[1];
  } else {
    pose.bucket_d1 = 1.0, pose.bucket_d2 = 0.0;
    pose.rocker_d1 = wa;
    pose.rocker_d2 = acc[0], pose.link_d2 = acc[1];
  }
  return KinResult<LinkagePose>::Ok(pose);
}

}  // namespace tiplab

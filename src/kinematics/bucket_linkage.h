// The bucket four-bar (the paper's eqs. 7-10 for any pin table), in the arm's side plane.
// Ground link: rocker pivot C3 - bucket pivot C4 on the arm. Moving links: rocker C3-E1,
// connecting link E1-D1, bucket C4-D1. Angles are rotations relative to the reference pose,
// counter-clockwise, measured in the arm frame: rocker about C3, bucket about C4, and the
// connecting link's orientation.
#pragma once

#include <Eigen/Dense>

#include "kinematics/kin_result.h"

namespace tiplab {

// One configuration with the first and second derivatives of every angle with respect to the
// input angle (rocker or bucket).
struct LinkagePose {
  double rocker = 0, rocker_d1 = 0, rocker_d2 = 0;
  double bucket = 0, bucket_d1 = 0, bucket_d2 = 0;
  double link = 0, link_d1 = 0, link_d2 = 0;
};

class BucketLinkage {
 public:
  BucketLinkage(const Eigen::Vector2d& rocker_pivot, const Eigen::Vector2d& bucket_pivot,
                const Eigen::Vector2d& rocker_link, const Eigen::Vector2d& link_bucket);

  // Bucket and link angles for a rocker angle (input derivatives: d/d rocker).
  KinResult<LinkagePose> fromRocker(double rocker) const;
  // Rocker and link angles for a bucket angle (input derivatives: d/d bucket).
  KinResult<LinkagePose> fromBucket(double bucket) const;

  double rockerLength() const { return a_; }  // |C3 E1|
  double linkLength() const { return b_; }    // |E1 D1|
  double crankLength() const { return c_; }   // |C4 D1|
  const Eigen::Vector2d& rockerPivot() const { return c3_; }
  const Eigen::Vector2d& bucketPivot() const { return c4_; }
  Eigen::Vector2d rockerLinkAt(double rocker) const;  // E1 in the arm frame
  Eigen::Vector2d linkBucketAt(double bucket) const;  // D1 in the arm frame

 private:
  // Fills rates and accelerations from the loop-closure velocity and acceleration equations.
  KinResult<LinkagePose> differentiate(LinkagePose pose, bool rocker_is_input) const;

  Eigen::Vector2d c3_, c4_, e1_ref_, d1_ref_;
  double a_, b_, c_;
  double branch_from_rocker_;  // side of line C4-E1 on which D1 lies (+1 / -1)
  double branch_from_bucket_;  // side of line C3-D1 on which E1 lies
  double link_angle_ref_;      // absolute angle of E1->D1 at the reference pose
};

}  // namespace tiplab

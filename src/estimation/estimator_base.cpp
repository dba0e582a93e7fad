#include "estimation/estimator_base.h"

#include <stdexcept>

#include "estimation/point_mass_zmp.h"

namespace tiplab {

EstimatorBase::EstimatorBase(const ExcavatorKinematics& kin, const EstimatorParams& params)
    : kin_(kin),
      mk_(kin_),
      params_(params),
      support_(SupportOf(kin.model())),
      total_mass_(kin.model().totalMass()),
      warning_(params.warning, params.sample_period) {
  // FASM normaliser: the machine at rest in the reference pose (all joint angles 0, swing 0).
  const auto ref = kin_.completeLinkage(MechanismState{});
  if (!ref.ok()) throw std::invalid_argument("estimator: reference pose invalid: " + ref.reason);
  const Eigen::Vector3d com_U = kin_.calcCentreOfMass(ref.value, SwingState{});
  fasm_at_rest_ = ForceAngleMeasure(support_, com_U,
                                    total_mass_ * Eigen::Vector3d(0, 0, -kStandardGravity));
  if (!(fasm_at_rest_ > 0)) {
    throw std::invalid_argument("estimator: the model's reference pose is not statically stable");
  }
  resetBase();
}

void EstimatorBase::resetBase() {
  last_ = Estimate{};
  last_.point.setZero();
  CompleteEstimate(support_, fasm_at_rest_, params_.warning.threshold,
                   total_mass_ * Eigen::Vector3d(0, 0, -kStandardGravity), 0.0, &last_);
  warning_.reset();
}

Estimate EstimatorBase::finish(double time, const Eigen::Vector2d& point,
                               const Eigen::Vector3d& f_r, double com_height) {
  Estimate e;
  e.time = time;
  e.valid = true;
  e.point = point;
  CompleteEstimate(support_, fasm_at_rest_, params_.warning.threshold, f_r, com_height, &e);
  e.warning = warning_.step(e.normalized_margin, true);
  last_ = e;
  return e;
}

Estimate EstimatorBase::invalid(double time) {
  Estimate e = last_;
  e.time = time;
  e.valid = false;
  e.warning = warning_.step(e.normalized_margin, false);  // an invalid estimate counts as below
  return e;
}

}  // namespace tiplab

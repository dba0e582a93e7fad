#include "lowpass_cog_estimator.h"

#include <cmath>
#include <memory>

#include "estimation/estimator_base.h"
#include "estimation/point_mass_zmp.h"

namespace custom {
namespace {

constexpr double kTimeConstant = 0.05;  // [s]: smooths stroke-sensor noise, lags the motion

class LowpassCogEstimator final : public tiplab::EstimatorBase {
 public:
  LowpassCogEstimator(const tiplab::ExcavatorKinematics& kin, const tiplab::EstimatorParams& p)
      : EstimatorBase(kin, p),
        alpha_(1.0 - std::exp(-p.sample_period / kTimeConstant)) {}

  tiplab::Estimate update(const tiplab::SensorSample& sample) override {
    tiplab::CylinderState c;
    c.length = sample.length;
    const auto joints = kin_.jointsFromCylinders(c);
    if (!joints.ok()) return invalid(sample.time);
    mk_.setPosture(joints.value, sample.swing.angle);
    const Eigen::Vector3d com = mk_.calcCentreOfMass();  // in U [m]
    // First sample: start at the measurement (the machine is at rest before it).
    const Eigen::Vector2d now = com.head<2>();
    if (started_) {
      filtered_ += alpha_ * (now - filtered_);
    } else {
      filtered_ = now;
    }
    started_ = true;
    return finish(sample.time, filtered_,
                  total_mass_ * Eigen::Vector3d(0, 0, -tiplab::kStandardGravity), com.z());
  }
  void reset() override {
    started_ = false;
    resetBase();
  }
  const char* name() const override { return "lowpass_cog"; }

 private:
  const double alpha_;  // discrete low-pass gain per sample [-]
  bool started_ = false;
  Eigen::Vector2d filtered_ = Eigen::Vector2d::Zero();
};

}  // namespace

tiplab::EstimatorEntry LowpassCogEntry() {
  tiplab::EstimatorEntry e;
  e.name = "lowpass_cog";
  e.param_sections = tiplab::kParamWarning;
  e.make = [](const tiplab::ExcavatorKinematics& kin, const tiplab::EstimatorParams& p) {
    return std::unique_ptr<tiplab::Estimator>(new LowpassCogEstimator(kin, p));
  };
  e.tunables = tiplab::WarningTunables();
  return e;
}

}  // namespace custom

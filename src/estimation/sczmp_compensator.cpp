#include "estimation/sczmp_compensator.h"

namespace tiplab {

SczmpCompensator::SczmpCompensator(FilterType type, double cutoff_hz, double sample_period)
    : type_(type),
      first_{FirstOrderLowPass(cutoff_hz, 1.0 / sample_period),
             FirstOrderLowPass(cutoff_hz, 1.0 / sample_period)},
      biquad_{Biquad(DesignButterworthLowPass2(cutoff_hz, 1.0 / sample_period)),
              Biquad(DesignButterworthLowPass2(cutoff_hz, 1.0 / sample_period))} {}

void SczmpCompensator::reset() {
  for (auto& f : first_) f.reset(0.0);
  for (auto& f : biquad_) f.reset(0.0);
  filtered_.setZero();
}

Eigen::Vector2d SczmpCompensator::step(const Eigen::Vector2d& cog, const Eigen::Vector2d& zmp,
                                       const ScopeBox& scope) {
  const Eigen::Vector2d diff = scope.clamp(zmp - cog);
  for (int i = 0; i < 2; ++i) {
    filtered_[i] = type_ == FilterType::kFirstOrder ? first_[i].step(diff[i])
                                                    : biquad_[i].step(diff[i]);
  }
  return cog + filtered_;
}

}  // namespace tiplab

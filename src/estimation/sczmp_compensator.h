// The static compensation of the paper's Fig. 8, as a stage on its own:
//   F_diff = ZMP - CoG  ->  clamp to the error scope  ->  low-pass (per axis)  ->  CoG + result.
// The filter starts at F_diff = 0 (machine at rest before the first sample).
#pragma once

#include <Eigen/Dense>

#include <array>

#include "estimation/error_scope.h"
#include "estimation/estimator_params.h"
#include "estimation/filters.h"

namespace tiplab {

class SczmpCompensator {
 public:
  SczmpCompensator(FilterType type, double cutoff_hz, double sample_period);
  // Ground points in U [m]; returns SCZMP = cog + lowpass(scope.clamp(zmp - cog)).
  Eigen::Vector2d step(const Eigen::Vector2d& cog, const Eigen::Vector2d& zmp,
                       const ScopeBox& scope);
  void reset();
  const Eigen::Vector2d& filteredDiff() const { return filtered_; }

 private:
  FilterType type_;
  std::array<FirstOrderLowPass, 2> first_;
  std::array<Biquad, 2> biquad_;
  Eigen::Vector2d filtered_ = Eigen::Vector2d::Zero();
};

}  // namespace tiplab

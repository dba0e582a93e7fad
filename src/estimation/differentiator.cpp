#include "estimation/differentiator.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace tiplab {

DiffMethod ParseDiffMethod(const char* name) {
  if (std::strcmp(name, "backward") == 0) return DiffMethod::kBackward;
  if (std::strcmp(name, "one_sided2") == 0) return DiffMethod::kOneSided2;
  if (std::strcmp(name, "savitzky_golay") == 0) return DiffMethod::kSavitzkyGolay;
  throw std::invalid_argument(std::string("unknown differentiation method '") + name +
                              "' (expected backward, one_sided2 or savitzky_golay)");
}

const char* DiffMethodName(DiffMethod m) {
  switch (m) {
    case DiffMethod::kBackward: return "backward";
    case DiffMethod::kOneSided2: return "one_sided2";
    case DiffMethod::kSavitzkyGolay: return "savitzky_golay";
  }
  return "?";
}

std::array<double, kMaxDiffWindow> FitDerivativeWeights(int window, int order, int derivative,
                                                        double sample_period) {
  if (order < derivative || window <= order || window > kMaxDiffWindow || derivative < 1 ||
      derivative > 2 || !(sample_period > 0)) {
    throw std::invalid_argument("differentiator: need derivative <= order < window <= " +
                                std::to_string(kMaxDiffWindow) + " and a positive period (got "
                                "window " + std::to_string(window) + ", order " +
                                std::to_string(order) + ", derivative " +
                                std::to_string(derivative) + ")");
  }
  // Vandermonde matrix in sample units, t_j = -j: row j = (1, t_j, t_j^2, ...).
  Eigen::MatrixXd a(window, order + 1);
  for (int j = 0; j < window; ++j) {
    double p = 1.0;
    for (int k = 0; k <= order; ++k) {
      a(j, k) = p;
      p *= -static_cast<double>(j);
    }
  }
  // Coefficients c = pinv(A) f; f^(d)(0) = d! c_d / T^d.
  const Eigen::MatrixXd pinv = a.completeOrthogonalDecomposition().pseudoInverse();
  const double scale = derivative == 1 ? 1.0 / sample_period
                                       : 2.0 / (sample_period * sample_period);
  std::array<double, kMaxDiffWindow> w{};
  for (int j = 0; j < window; ++j) w[j] = scale * pinv(derivative, j);
  return w;
}

Differentiator::Differentiator(const DifferentiatorConfig& config, double sample_period) {
  int win1 = 0, ord1 = 0, win2 = 0, ord2 = 0;
  switch (config.method) {
    case DiffMethod::kBackward: win1 = 2, ord1 = 1, win2 = 3, ord2 = 2; break;
    case DiffMethod::kOneSided2: win1 = 3, ord1 = 2, win2 = 4, ord2 = 3; break;
    case DiffMethod::kSavitzkyGolay:
      win1 = win2 = config.window, ord1 = ord2 = config.order;
      if (config.order < 2) {
        throw std::invalid_argument("savitzky_golay differentiator: order must be >= 2");
      }
      break;
  }
  w1_ = FitDerivativeWeights(win1, ord1, 1, sample_period);
  w2_ = FitDerivativeWeights(win2, ord2, 2, sample_period);
  n1_ = win1, n2_ = win2;
  history_ = std::max(win1, win2);
}

Differentiator::Output Differentiator::step(double x) {
  if (count_ == 0) {
    for (int j = 0; j < history_; ++j) buf_[j] = x;
    head_ = 0;
  } else {
    head_ = head_ == 0 ? history_ - 1 : head_ - 1;
    buf_[head_] = x;
  }
  if (count_ < history_) ++count_;
  // Differences from the newest sample: the weights sum to zero, so this is the same sum, but a
  // constant signal gives exactly zero and large offsets cancel before the 1/T^2 scaling.
  Output out;
  const double f0 = buf_[head_];
  int idx = head_;
  for (int j = 0; j < history_; ++j) {
    const double f = buf_[idx] - f0;
    if (j < n1_) out.d1 += w1_[j] * f;
    if (j < n2_) out.d2 += w2_[j] * f;
    idx = idx + 1 == history_ ? 0 : idx + 1;
  }
  return out;
}

}  // namespace tiplab

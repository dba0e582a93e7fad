// Causal numerical differentiation of a uniformly sampled signal (period T): first and second
// derivative at the newest sample, from a least-squares polynomial fit over the last N samples
// (a one-sided Savitzky-Golay differentiator). With N = order + 1 the fit interpolates and the
// classic one-sided finite differences result:
//   kBackward          f'  = (f0 - f1) / T                               (N 2, order 1)
//                      f'' = (f0 - 2 f1 + f2) / T^2                      (N 3, order 2)
//   kOneSided2         f'  = (3 f0 - 4 f1 + f2) / (2 T)                  (N 3, order 2)
//                      f'' = (2 f0 - 5 f1 + 4 f2 - f3) / T^2             (N 4, order 3)
//   kSavitzkyGolay     both from one fit of `order` (>= 2) over `window` samples (> order)
// (f0 the newest sample, fk the one k periods before). Each is exact on polynomials up to its
// order. Start-up: the first sample fills the whole history, so the signal is taken to have been
// at rest before it (derivatives 0 until it moves).
#pragma once

#include <array>

namespace tiplab {

enum class DiffMethod { kBackward, kOneSided2, kSavitzkyGolay };

struct DifferentiatorConfig {
  DiffMethod method = DiffMethod::kOneSided2;
  int window = 7;  // kSavitzkyGolay only: samples in the fit, order < window <= kMaxDiffWindow
  int order = 2;   // kSavitzkyGolay only: polynomial order, >= 2
};

constexpr int kMaxDiffWindow = 64;

// Parses "backward", "one_sided2", "savitzky_golay" (throws std::invalid_argument otherwise).
DiffMethod ParseDiffMethod(const char* name);
const char* DiffMethodName(DiffMethod m);

// Weights w such that d^k f/dt^k (newest sample) = sum_j w[j] f_j, f_j j samples back, for a
// least-squares polynomial fit of `order` over `window` samples. Throws std::invalid_argument
// on an impossible (window, order, derivative) combination.
std::array<double, kMaxDiffWindow> FitDerivativeWeights(int window, int order, int derivative,
                                                        double sample_period);

class Differentiator {
 public:
  struct Output {
    double d1 = 0;  // first derivative at the newest sample [unit/s]
    double d2 = 0;  // second derivative [unit/s^2]
  };

  Differentiator(const DifferentiatorConfig& config, double sample_period);
  Output step(double x);
  void reset() { count_ = 0; }
  int delaySamples() const { return history_ - 1; }  // span of the stencil, in samples

 private:
  std::array<double, kMaxDiffWindow> w1_{}, w2_{}, buf_{};
  int n1_ = 0, n2_ = 0, history_ = 0;
  int head_ = 0;   // index of the newest sample in buf_
  int count_ = 0;  // samples seen since reset (0 = empty)
};

}  // namespace tiplab

// Streaming digital filters for uniformly sampled signals (sample period T = 1/fs).
// All filters are causal, O(1) per sample and allocate nothing after construction.
#pragma once

#include <array>
#include <complex>

namespace tiplab {

// y[n] = b0 x[n] + b1 x[n-1] + b2 x[n-2] - a1 y[n-1] - a2 y[n-2]   (a0 = 1).
struct BiquadCoefficients {
  std::array<double, 3> b{1.0, 0.0, 0.0};
  std::array<double, 2> a{0.0, 0.0};  // a1, a2
};

// Second-order Butterworth low-pass by the bilinear transform with frequency prewarping.
// Analogue prototype H(s) = Wc^2 / (s^2 + sqrt(2) Wc s + Wc^2), Wc = 2 fs tan(pi fc / fs) (the
// prewarped cut-off), mapped by s = 2 fs (1 - z^-1) / (1 + z^-1). With K = tan(pi fc / fs) and
// D = 1 + sqrt(2) K + K^2: b = K^2/D [1, 2, 1], a1 = 2 (K^2 - 1)/D, a2 = (1 - sqrt(2) K + K^2)/D.
// Requires 0 < cutoff_hz < sample_rate_hz / 2 (throws std::invalid_argument otherwise).
BiquadCoefficients DesignButterworthLowPass2(double cutoff_hz, double sample_rate_hz);

// H(e^{j 2 pi f / fs}) of a biquad.
std::complex<double> FrequencyResponse(const BiquadCoefficients& c, double f_hz,
                                       double sample_rate_hz);

// A biquad in direct form II transposed:
//   y = b0 x + s1;  s1 = b1 x - a1 y + s2;  s2 = b2 x - a2 y.
class Biquad {
 public:
  explicit Biquad(const BiquadCoefficients& c) : c_(c) {}
  double step(double x);
  // Sets the state to the steady state of a constant input x (output = DC gain * x).
  void reset(double x = 0.0);
  const BiquadCoefficients& coefficients() const { return c_; }

 private:
  BiquadCoefficients c_;
  double s1_ = 0, s2_ = 0;
};

// First-order low-pass, the exact discretisation of T_c y' + y = x for an input held constant
// over each sample period (zero-order hold): y[n] = y[n-1] + alpha (x[n] - y[n-1]),
// alpha = 1 - exp(-2 pi fc T). Its gain at the cut-off is not exactly 1/sqrt(2) (it is for the
// continuous filter), the price of exactness for steps.
class FirstOrderLowPass {
 public:
  FirstOrderLowPass(double cutoff_hz, double sample_rate_hz);
  double step(double x);
  void reset(double x = 0.0) { y_ = x; }
  double alpha() const { return alpha_; }

 private:
  double alpha_;
  double y_ = 0;
};

}  // namespace tiplab

#include "estimation/filters.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace tiplab {
namespace {
constexpr double kPi = 3.14159265358979323846;

void CheckCutoff(double cutoff_hz, double sample_rate_hz) {
  if (!(sample_rate_hz > 0) || !(cutoff_hz > 0) || !(cutoff_hz < 0.5 * sample_rate_hz)) {
    throw std::invalid_argument("filter cut-off " + std::to_string(cutoff_hz) +
                                " Hz must lie in (0, fs/2) with fs = " +
                                std::to_string(sample_rate_hz) + " Hz");
  }
}
}  // namespace

BiquadCoefficients DesignButterworthLowPass2(double cutoff_hz, double sample_rate_hz) {
  CheckCutoff(cutoff_hz, sample_rate_hz);
  // Prewarping: the analogue cut-off whose bilinear image is exactly fc.
  const double k = std::tan(kPi * cutoff_hz / sample_rate_hz);
  const double k2 = k * k;
  const double d = 1.0 + std::sqrt(2.0) * k + k2;
  BiquadCoefficients c;
  c.b = {k2 / d, 2.0 * k2 / d, k2 / d};
  c.a = {2.0 * (k2 - 1.0) / d, (1.0 - std::sqrt(2.0) * k + k2) / d};
  return c;
}

std::complex<double> FrequencyResponse(const BiquadCoefficients& c, double f_hz,
                                       double sample_rate_hz) {
  const std::complex<double> zi = std::polar(1.0, -2.0 * kPi * f_hz / sample_rate_hz);  // z^-1
  const std::complex<double> num = c.b[0] + zi * (c.b[1] + zi * c.b[2]);
  const std::complex<double> den = 1.0 + zi * (c.a[0] + zi * c.a[1]);
  return num / den;
}

double Biquad::step(double x) {
  const double y = c_.b[0] * x + s1_;
  s1_ = c_.b[1] * x - c_.a[0] * y + s2_;
  s2_ = c_.b[2] * x - c_.a[1] * y;
  return y;
}

void Biquad::reset(double x) {
  // Steady state: y = G x with G = sum(b) / (1 + a1 + a2); then s2 and s1 from the update rules.
  const double y = x * (c_.b[0] + c_.b[1] + c_.b[2]) / (1.0 + c_.a[0] + c_.a[1]);
  s2_ = c_.b[2] * x - c_.a[1] * y;
  s1_ = c_.b[1] * x - c_.a[0] * y + s2_;
}

FirstOrderLowPass::FirstOrderLowPass(double cutoff_hz, double sample_rate_hz) {
  CheckCutoff(cutoff_hz, sample_rate_hz);
  alpha_ = 1.0 - std::exp(-2.0 * kPi * cutoff_hz / sample_rate_hz);
}

double FirstOrderLowPass::step(double x) {
  y_ += alpha_ * (x - y_);
  return y_;
}

}  // namespace tiplab

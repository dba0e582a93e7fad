#include "sensors/noise.h"

#include <cmath>

namespace tiplab {
namespace {
constexpr std::uint64_t kGoldenGamma = 0x9E3779B97F4A7C15ULL;
constexpr double kTwoPi = 6.283185307179586476925286766559;
}  // namespace

std::uint64_t SplitMix64Mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

std::uint64_t SplitMix64Next(std::uint64_t* state) {
  *state += kGoldenGamma;
  return SplitMix64Mix(*state);
}

std::uint64_t DeriveSeed(std::uint64_t base, std::uint64_t index) {
  return SplitMix64Mix(base + (index + 1) * kGoldenGamma);
}

double UniformOpen01(std::uint64_t raw) {
  // 52 random bits, centred in their interval: (k + 0.5) / 2^52 for k in [0, 2^52). (With 53
  // bits the largest value, 1 - 2^-54, would round to 1.)
  return (static_cast<double>(raw >> 12) + 0.5) * 0x1.0p-52;
}

PortableRng::PortableRng(std::uint64_t seed) : engine_(seed) {}

double PortableRng::uniform() { return UniformOpen01(engine_()); }

double PortableRng::standardNormal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  const double u1 = uniform();
  const double u2 = uniform();
  const double r = std::sqrt(-2.0 * std::log(u1));
  spare_ = r * std::sin(kTwoPi * u2);
  has_spare_ = true;
  return r * std::cos(kTwoPi * u2);
}

}  // namespace tiplab

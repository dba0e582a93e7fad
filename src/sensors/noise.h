// Portable pseudo-random numbers for sensor noise: the same seed gives the same sequence on
// every standard library (std::normal_distribution does not: libstdc++ and libc++ differ).
//
//   seed derivation  DeriveSeed(base, i) = the (i+1)-th output of splitmix64 started at `base`
//   engine           std::mt19937_64 (its raw output is fixed by the C++ standard)
//   uniform (0, 1)   u = ((x >> 12) + 0.5) * 2^-52, x the raw 64-bit output: never 0 or 1
//   Gaussian         Box-Muller: r = sqrt(-2 ln u1), z0 = r cos(2 pi u2), z1 = r sin(2 pi u2);
//                    z0 is returned first, z1 on the next call
// The Gaussian values go through std::log/cos/sin, which the C++ standard does not require to be
// correctly rounded: across different libm's they may differ in the last bit; integers and
// uniforms are exact everywhere.
#pragma once

#include <cstdint>
#include <random>

namespace tiplab {

// The splitmix64 output function applied to a state word (Steele, Lea, Flood 2014).
std::uint64_t SplitMix64Mix(std::uint64_t z);
// Advances a splitmix64 state by the golden gamma 0x9E3779B97F4A7C15 and returns its output.
std::uint64_t SplitMix64Next(std::uint64_t* state);
// Per-case seed: SplitMix64Mix(base + (index + 1) * 0x9E3779B97F4A7C15) (mod 2^64).
std::uint64_t DeriveSeed(std::uint64_t base, std::uint64_t index);
// The uniform transform above, exposed for tests.
double UniformOpen01(std::uint64_t raw);

// A Gaussian noise source; one per stream (not thread-safe, cheap to copy).
class PortableRng {
 public:
  explicit PortableRng(std::uint64_t seed);

  std::uint64_t raw() { return engine_(); }  // mt19937_64 output
  double uniform();                          // in (0, 1)
  double standardNormal();                   // mean 0, variance 1
  double normal(double mean, double sigma) { return mean + sigma * standardNormal(); }

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0;
};

}  // namespace tiplab

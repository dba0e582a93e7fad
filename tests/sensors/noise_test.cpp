#include "sensors/noise.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

namespace tiplab {
namespace {

// Golden values: computed once by this implementation and, independently, by
// tools/noise_golden.py (/usr/bin/python3; its own splitmix64, mt19937_64 and transforms, with
// the standard mt19937_64 check value). Integers and uniforms must match exactly; Gaussians to
// 4 ulp (they pass through libm's log/cos/sin).
TEST(Noise, SeedDerivationGolden) {
  EXPECT_EQ(DeriveSeed(42, 0), 0xbdd732262feb6e95ULL);
  EXPECT_EQ(DeriveSeed(42, 1), 0x28efe333b266f103ULL);
  EXPECT_EQ(DeriveSeed(42, 2), 0x47526757130f9f52ULL);
  // DeriveSeed(base, i) is the (i+1)-th splitmix64 output from state `base`.
  std::uint64_t state = 42;
  for (std::uint64_t i = 0; i < 3; ++i) EXPECT_EQ(SplitMix64Next(&state), DeriveSeed(42, i));
}

TEST(Noise, EngineIsStandardMt19937_64) {
  PortableRng rng(5489);
  std::uint64_t x = 0;
  for (int i = 0; i < 10000; ++i) x = rng.raw();
  EXPECT_EQ(x, 9981545732273789042ULL);  // C++ [rand.predef]
}

TEST(Noise, RawAndUniformGolden) {
  PortableRng rng(DeriveSeed(42, 0));
  const std::uint64_t raw[4] = {0x23c18b60556ba7f9ULL, 0xf82564b8ecf0f325ULL,
                                0xf85ec2b6092ae2ccULL, 0x3fa9c11fdd202736ULL};
  const double uni[4] = {0.1396720037641176, 0.9693205787161253, 0.9701959318564765,
                         0.24868399646686667};
  for (int i = 0; i < 4; ++i) {
    const std::uint64_t r = rng.raw();
    EXPECT_EQ(r, raw[i]);
    EXPECT_EQ(UniformOpen01(r), uni[i]);
  }
}

TEST(Noise, GaussianGolden) {
  PortableRng rng(DeriveSeed(42, 0));
  const double gauss[6] = {1.9474165742871408, -0.38011255818728107, 0.0020340498901773776,
                           0.2459884859019756, -0.6014199693260946,  -0.5995159268296603};
  for (double g : gauss) EXPECT_DOUBLE_EQ(rng.standardNormal(), g);
}

TEST(Noise, UniformNeverHitsTheEnds) {
  EXPECT_GT(UniformOpen01(0), 0.0);
  EXPECT_LT(UniformOpen01(~0ULL), 1.0);
}

TEST(Noise, GaussianMomentsOverManySamples) {
  PortableRng rng(DeriveSeed(7, 3));
  const int n = 200000;
  double s = 0, s2 = 0;
  for (int i = 0; i < n; ++i) {
    const double z = rng.normal(1.0, 2.0);
    s += z, s2 += z * z;
  }
  const double mean = s / n, var = s2 / n - mean * mean;
  // 5 standard errors: sigma/sqrt(n) = 0.0045 for the mean, about 0.013 for the variance.
  EXPECT_NEAR(mean, 1.0, 0.023);
  EXPECT_NEAR(var, 4.0, 0.07);
}


}  // namespace
}  // namespace tiplab

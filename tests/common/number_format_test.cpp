// AppendG17 must print what printf("%.17g") and fmt's "{:.17g}" (with which the committed
// truth.csv files were written) print: compared on special values and on many doubles
// spread over the whole exponent range, and checked to round-trip.
#include "common/number_format.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>

namespace tiplab {
namespace {

std::string Printf17(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string G17(double v) {
  std::string s;
  AppendG17(v, &s);
  return s;
}

TEST(NumberFormat, SpecialValuesMatchPrintf) {
  const double lim_max = std::numeric_limits<double>::max();
  const double inf = std::numeric_limits<double>::infinity();
  const double denorm = std::numeric_limits<double>::denorm_min();
  for (double v : {0.0, -0.0, 1.0, -1.0, 0.1, 1e-5, 1e-4, 1e16, 1e17, 123456789012345678.0,
                   lim_max, -lim_max, denorm, std::numeric_limits<double>::min(), inf,
                   -inf, 2.5e-310, 0.001, 1000.0, 99999999999999999.0}) {
    EXPECT_EQ(G17(v), Printf17(v)) << v;
    EXPECT_EQ(G17(v), fmt::format("{:.17g}", v)) << v;
  }
  EXPECT_EQ(G17(std::nan("")), Printf17(std::nan("")));
  EXPECT_EQ(G17(-std::nan("")), Printf17(-std::nan("")));
  EXPECT_EQ(G17(std::nan("")), fmt::format("{:.17g}", std::nan("")));
  EXPECT_EQ(G17(-std::nan("")), fmt::format("{:.17g}", -std::nan("")));
}

TEST(NumberFormat, RandomDoublesMatchPrintfAndRoundTrip) {
  // Random bit patterns cover every exponent; uniform values in [-10, 10] the typical truth.
  std::mt19937_64 rng(20261218);
  std::uniform_real_distribution<double> typical(-10.0, 10.0);
  for (int i = 0; i < 200000; ++i) {
    double v;
    if (i % 2 == 0) {
      const std::uint64_t bits = rng();
      std::memcpy(&v, &bits, sizeof v);
    } else {
      v = typical(rng);
    }
    const std::string s = G17(v);
    ASSERT_EQ(s, Printf17(v)) << "bits of case " << i;
    ASSERT_EQ(s, fmt::format("{:.17g}", v)) << "bits of case " << i;
    if (std::isfinite(v)) {
      ASSERT_EQ(std::strtod(s.c_str(), nullptr), v) << s;
    }
  }
}

TEST(NumberFormat, IntegersAndAppending) {
  std::string s = "x";
  AppendInt(-1, &s);
  s += ',';
  AppendInt(0, &s);
  s += ',';
  AppendInt(1234567890123L, &s);
  EXPECT_EQ(s, "x-1,0,1234567890123");
}

}  // namespace
}  // namespace tiplab

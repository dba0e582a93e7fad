// The envelope soil memory on its own and under a track (no Simbody): the exact upper envelope
// of hand-built affine profiles, the merging tolerance's bound, and the plastic soil's
// loading-unloading hysteresis with the memory raised at each "step end".
#include "dynamics/soil_memory.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "dynamics/track_contact.h"
#include "plastic_plate.h"

namespace tiplab {
namespace {

struct Line {
  double c0, cx;
};

double Envelope(const std::vector<Line>& lines, double x) {
  double m = -1e300;
  for (const Line& l : lines) m = std::max(m, l.c0 + l.cx * x);
  return m;
}

// Profiles of a track rocking over [-0.1, 0.1] m: random depth and slope.
std::vector<Line> RockingProfiles(int n, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> depth(0.001, 0.004), slope(-0.03, 0.03);
  std::vector<Line> lines;
  for (int i = 0; i < n; ++i) lines.push_back({depth(gen), slope(gen)});
  return lines;
}

// Tolerance 0: the stored memory is the upper envelope itself, facets in order and convex, and
// it has one facet per line that is somewhere the largest (counted on a fine grid).
TEST(SoilMemory, ExactEnvelopeOfHandBuiltProfiles) {
  // Level press, then pitched forward about x = 0.03, then back about x = -0.05, then a
  // shallower level one (below everything: no change), then steeper about x = 0.07 (above the
  // second past x = 0.09).
  const std::vector<Line> lines = {{0.002, 0.0},    {0.002 - 0.01 * 0.03, 0.01},
                                   {0.002 + 0.02 * -0.05, -0.02}, {0.001, 0.0},
                                   {0.002 - 0.03 * 0.07, 0.03}};
  SoilMemory m(-0.1, 0.1, 0.0, lines[0].c0, lines[0].cx);
  for (std::size_t i = 1; i < lines.size(); ++i) m.raise(lines[i].c0, lines[i].cx);
  for (int i = 0; i <= 2000; ++i) {
    const double x = -0.1 + 0.2 * i / 2000;
    EXPECT_NEAR(m.at(x), Envelope(lines, x), 1e-15) << "x " << x;  // rounding
  }
  // Lines on the envelope: the back one, the level one, the pitched one, the front one.
  ASSERT_EQ(m.facets().size(), 4u);
  const auto& f = m.facets();
  EXPECT_EQ(f.front().a, -0.1);
  EXPECT_EQ(f.back().b, 0.1);
  for (std::size_t i = 1; i < f.size(); ++i) {
    EXPECT_EQ(f[i].a, f[i - 1].b);
    EXPECT_GT(f[i].cx, f[i - 1].cx) << "convex";
  }
  // The same for many random profiles (every one may or may not reach the envelope).
  const std::vector<Line> many = RockingProfiles(400, 7);
  SoilMemory r(-0.1, 0.1, 0.0, many[0].c0, many[0].cx);
  for (std::size_t i = 1; i < many.size(); ++i) r.raise(many[i].c0, many[i].cx);
  double worst = 0;
  for (int i = 0; i <= 20000; ++i) {
    const double x = -0.1 + 0.2 * i / 20000;
    worst = std::max(worst, std::abs(r.at(x) - Envelope(many, x)));
  }
  EXPECT_LT(worst, 1e-15);
}

// Tolerance t: the stored memory never lies above the true envelope nor more than t below it,
// and the facets are fewer. A smooth rut (profiles tangent to a parabola, one per "step")
// pressed from the middle outwards, as a track pitching further and further would.
TEST(SoilMemory, MergingStaysWithinTheTolerance) {
  std::vector<Line> lines;
  for (int i = 0; i <= 1000; ++i) {  // tangents of d = 0.003 + 0.2 (x - 0.02)^2 at x_i
    const double xi = -0.1 + 0.2 * i / 1000, s = 0.4 * (xi - 0.02);
    lines.push_back({0.003 + 0.2 * (xi - 0.02) * (xi - 0.02) - s * xi, s});
  }
  for (double tol : {1e-6, 1e-7}) {
    SoilMemory exact(-0.1, 0.1, 0.0, lines[0].c0, lines[0].cx);
    SoilMemory m(-0.1, 0.1, tol, lines[0].c0, lines[0].cx);
    // In time order as a rocking track would press them: from the middle outwards.
    std::vector<int> order(lines.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
      const int h = static_cast<int>(i + 1) / 2;
      order[i] = 500 + (i % 2 == 0 ? h : -h);
    }
    for (int i : order) {
      exact.raise(lines[i].c0, lines[i].cx);
      m.raise(lines[i].c0, lines[i].cx);
    }
    double above = -1, below = 0;
    for (int i = 0; i <= 20000; ++i) {
      const double x = -0.1 + 0.2 * i / 20000;
      const double e = Envelope(lines, x) - m.at(x);
      above = std::max(above, -e);
      below = std::max(below, e);
    }
    EXPECT_LE(above, 1e-15) << "tol " << tol << ": never above the envelope (rounding)";
    EXPECT_LE(below, tol) << "tol " << tol;
    EXPECT_GT(below, 0.1 * tol) << "tol " << tol << ": the merging is used";
    EXPECT_LT(m.facets().size(), exact.facets().size()) << "tol " << tol;
    for (const SoilMemory::Facet& f : m.facets()) EXPECT_LT(f.err, tol);
  }
}

Undercarriage ScaleTracks(int sections) {
  Undercarriage uc;
  uc.track_length = 0.2;
  uc.shoe_width = 0.04;
  uc.gauge = 0.16;
  uc.contact_points_along = 20;
  uc.contact_points_across = 2;
  uc.contact_sections = sections;
  uc.soil_memory = "envelope";
  uc.soil_memory_tolerance = 0.0;
  return uc;
}

UndercarriageMotion Level(double d) {
  UndercarriageMotion m;
  m.p_GUo = Eigen::Vector3d(0, 0, -d);
  return m;
}

// Loading, unloading, reloading a plastic soil under a level plate, the envelope raised at the
// end of each step of a sinkage path: the second loading follows the elastic line
// k d1^n - K_u (d1 - d) up to the earlier sinkage d1, then the virgin Bekker curve; unloading
// leaves the rut (p = 0) once the elastic line reaches zero. The virgin branch uses the present
// sinkage, so every pressure is exact to rounding, whatever the step.
TEST(SoilMemory, PlasticSoilReloadsOnTheElasticLine) {
  const GroundParams g = testing::PlasticPlateSoil();
  const TrackContact c(ScaleTracks(4), g, testing::PressureOnly());
  ASSERT_TRUE(c.envelopeMemory());
  ASSERT_EQ(c.stateCount(), 0);
  const double area = 2 * 0.2 * 0.04, d0 = 1e-3, d1 = 4e-3;
  TrackContact::Envelopes env = c.initialEnvelopes(Level(d0));
  const double k = g.stiffness, n = g.exponent, ku = g.unloading_stiffness;
  const auto step_to = [&](double from, double to, int steps, const auto& expected) {
    for (int i = 1; i <= steps; ++i) {
      const double d = from + (to - from) * i / steps;
      const double p = c.calcWrench(Level(d), nullptr, &env).f_G.z() / area;
      const double e = expected(d);
      EXPECT_NEAR(p, e, 1e-9 * std::max(e, 1.0)) << "at " << d;  // rounding
      c.raiseEnvelopes(Level(d), &env);  // the step's end accepted
    }
  };
  const auto bekker = [&](double d) { return k * std::pow(d, n); };
  step_to(d0, d1, 7, bekker);
  EXPECT_NEAR(env[0].at(0.05), d1, 1e-15);
  EXPECT_NEAR(env[1].at(-0.1), d1, 1e-15);
  const double p1 = bekker(d1);
  const auto elastic = [&](double d) { return std::max(0.0, p1 - ku * (d1 - d)); };
  const double leg = 5e-5;
  step_to(d1, d1 - leg, 9, elastic);                           // unloading, leaves the rut
  EXPECT_EQ(c.calcWrench(Level(d1 - 2 * p1 / ku), nullptr, &env).f_G.z(), 0.0);
  step_to(d1 - leg, d1, 9, elastic);                           // reloading on the same line
  step_to(d1, d1 + leg, 5, bekker);                            // past d1: Bekker again
  EXPECT_NEAR(env[0].at(0.0), d1 + leg, 1e-15);
  // Without memory (nullptr) the ground is virgin: Bekker below d1 as well.
  EXPECT_NEAR(c.calcWrench(Level(d1), nullptr, nullptr).f_G.z() / area, bekker(d1), 1e-9 * p1);
}

}  // namespace
}  // namespace tiplab

// The hydraulic cylinder law on its own, integrated by a fixed-step RK4 in the test.
#include "dynamics/hydraulic_cylinder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "dynamics_test_util.h"

namespace tiplab {
namespace {

TEST(HydraulicCylinder, OrificeRootIsContinuousInValueAndSlopeAtTheLaminarLimit) {
  const double pl = 2e5, h = 1.0;  // 1 Pa steps around the 2 bar limit
  const double below = OrificeRoot(pl - h, pl), above = OrificeRoot(pl + h, pl);
  EXPECT_NEAR(OrificeRoot(pl, pl), std::sqrt(pl), 1e-9);
  // Slopes from either side agree with d sqrt(p)/dp = 1 / (2 sqrt(p)) to O(h) (1e-6 relative).
  const double slope_left = (OrificeRoot(pl, pl) - below) / h;
  const double slope_right = (above - OrificeRoot(pl, pl)) / h;
  EXPECT_NEAR(slope_left * 2 * std::sqrt(pl), 1.0, 1e-5);
  EXPECT_NEAR(slope_right * 2 * std::sqrt(pl), 1.0, 1e-5);
  EXPECT_DOUBLE_EQ(OrificeRoot(-3e5, pl), -OrificeRoot(3e5, pl));  // odd
  EXPECT_EQ(OrificeRoot(0.0, pl), 0.0);
}

TEST(HydraulicCylinder, HoldingStateBalancesTheForce) {
  const ExcavatorModel m = testing::BundledModel("full_size");
  const CylinderParams& c = m.cylinders[0];
  for (double f : {6e5, -2e5, 0.0}) {
    const HydraulicState x = HoldingState(c, f, 3.5e6);
    EXPECT_NEAR(x.p1 * c.area_cap() - x.p2 * c.area_rod(), f, 1e-6 * (std::abs(f) + 1));
  }
}

// Integrates stroke s, rate v and the hydraulic states of a mass m on the rod with an
// external force f_ext(t, s), the valve command u(t, s, x).
struct RodRun {
  double s_max = -1e9, p1_max = 0, p2_max = 0;
};
RodRun Integrate(const CylinderParams& c, const HydraulicSupply& h, double mass, double s0,
              double v0, double t_end,
              const std::function<double(double, double, const HydraulicState&)>& u,
              const std::function<double(double, double)>& f_ext, bool rod_moves = true,
              double prescribed_v = 0) {
  HydraulicState x = HoldingState(c, 0.0, 1e6);
  double s = s0, v = v0;
  const double dt = 2e-7;  // well below the hydraulic time constants (microseconds at the ends)
  RodRun r;
  using Y = std::array<double, 5>;
  const auto rhs = [&](double t, const Y& y) {
    const HydraulicState xs{y[2], y[3], y[4]};
    const double vel = rod_moves ? y[1] : prescribed_v;
    const HydraulicRates d = HydraulicDerivatives(c, h, xs, y[0], vel, u(t, y[0], xs));
    const double acc = rod_moves ? (HydraulicForce(c, xs, y[0], vel) + f_ext(t, y[0])) / mass : 0.0;
    return Y{vel, acc, d.spool, d.p1, d.p2};
  };
  Y y{s, v, x.spool, x.p1, x.p2};
  for (double t = 0; t < t_end; t += dt) {
    const Y k1 = rhs(t, y);
    Y a;
    for (int i = 0; i < 5; ++i) a[i] = y[i] + 0.5 * dt * k1[i];
    const Y k2 = rhs(t + 0.5 * dt, a);
    for (int i = 0; i < 5; ++i) a[i] = y[i] + 0.5 * dt * k2[i];
    const Y k3 = rhs(t + 0.5 * dt, a);
    for (int i = 0; i < 5; ++i) a[i] = y[i] + dt * k3[i];
    const Y k4 = rhs(t + dt, a);
    for (int i = 0; i < 5; ++i) y[i] += dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    r.s_max = std::max(r.s_max, y[0]);
    r.p1_max = std::max(r.p1_max, y[3]);
    r.p2_max = std::max(r.p2_max, y[4]);
  }
  return r;
}

// The rod is pushed in at 0.1 m/s with the valve closed: the cap-side pressure rises until the
// port relief opens and then stays at relief + A1 v / K_relief (the flow the relief must pass).
TEST(HydraulicCylinder, ReliefValveCapsThePressure) {
  const ExcavatorModel m = testing::BundledModel("paper_scale");
  const CylinderParams& c = m.cylinders[0];
  const HydraulicSupply& h = m.hydraulics;
  const double v = -0.1;
  const RodRun r = Integrate(c, h, 1.0, 0.5 * c.stroke_range(), 0.0, 0.05,
                          [](double, double, const HydraulicState&) { return 0.0; },
                          [](double, double) { return 0.0; }, false, v);
  const double cap = h.relief_pressure + c.area_cap() * std::abs(v) / h.relief_flow_gain;
  EXPECT_GT(r.p1_max, h.relief_pressure);        // the relief was reached
  EXPECT_LE(r.p1_max, cap * (1.0 + 1e-3));       // and caps it (1e-3: the approach overshoot)
}

// Full valve opening drives a loaded rod into the extension end: the cushion stops it inside
// the stroke (the hard end is stroke_range).
TEST(HydraulicCylinder, EndCushionStopsTheRodInsideTheStroke) {
  const ExcavatorModel m = testing::BundledModel("paper_scale");
  const CylinderParams& c = m.cylinders[0];
  const RodRun r = Integrate(c, m.hydraulics, 50.0, c.stroke_range() - 0.02, 0.0, 0.4,
                          [](double, double, const HydraulicState&) { return 1.0; },
                          [](double, double) { return 0.0; });
  EXPECT_GT(r.s_max, c.stroke_range() - c.cushion_length);  // it reached the cushion
  EXPECT_LT(r.s_max, c.stroke_range());                      // and stopped before the end
}

}  // namespace
}  // namespace tiplab

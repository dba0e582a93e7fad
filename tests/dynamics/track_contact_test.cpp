// The track contact unit on its own (no Simbody): the laws against their closed forms, the
// patch integral against a very fine grid, Bekker plates on every soil of the table, the
// plastic soil's loading-unloading hysteresis, the bristle friction's stiction.
#include "dynamics/track_contact.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "dynamics/contact_law.h"
#include "dynamics/track_friction.h"
#include "plastic_plate.h"

namespace tiplab {
namespace {

Undercarriage ScaleTracks(const std::string& formulation, int rows, int across, int sections) {
  Undercarriage uc;
  uc.track_length = 0.2;
  uc.shoe_width = 0.04;
  uc.gauge = 0.16;
  uc.contact_points_along = rows;
  uc.contact_points_across = across;
  uc.contact_formulation = formulation;
  uc.contact_sections = sections;
  return uc;
}

// The same with the soil memory at the section ends as continuous states (the "nodes" memory).
Undercarriage NodeMemoryTracks(const std::string& formulation, int rows, int across, int sections) {
  Undercarriage uc = ScaleTracks(formulation, rows, across, sections);
  uc.soil_memory = "nodes";
  return uc;
}

GroundParams Elastic(double k, double e, double c) {
  GroundParams g;
  g.type = GroundType::kElastic;
  g.stiffness = k;
  g.exponent = e;
  g.damping = c;
  g.friction.model = FrictionModel::kRegularised;
  g.friction.coefficient = 0.6;
  g.friction.transition_velocity = 0.005;
  return g;
}

// A flat track at uniform sinkage d (U's origin at z = -d, level, at rest).
UndercarriageMotion Level(double d) {
  UndercarriageMotion m;
  m.p_GUo = Eigen::Vector3d(0, 0, -d);
  return m;
}

// U pitched and rolled, sunk, moving: a general pose for the integral checks.
UndercarriageMotion Tilted(double pitch, double roll, double z, const Eigen::Vector3d& w,
                           double vz) {
  UndercarriageMotion m;
  m.R_GU = (Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
               .toRotationMatrix();
  m.p_GUo = Eigen::Vector3d(0.01, -0.02, z);
  m.w_GU = w;
  m.v_GUo = Eigen::Vector3d(0.0, 0.0, vz);
  return m;
}

// Hunt-Crossley: p = k d^e (1 + 1.5 c d'), never negative, zero above the plane.
TEST(ContactLaw, HuntCrossleySweepMatchesClosedForm) {
  const ContactSwitches sw;
  for (double e : {1.0, 1.5, 2.3}) {
    const GroundParams g = Elastic(1.3e8, e, 20.0);
    const auto law = MakeContactLaw(g, sw);
    ASSERT_STREQ(law->name(), "hunt_crossley");
    for (double d = -1e-4; d <= 2e-3; d += 7.3e-5) {
      for (double v = -0.08; v <= 0.08; v += 0.0113) {
        const double expected = d > 0 ? std::max(0.0, 1.3e8 * std::pow(d, e) * (1 + 30.0 * v)) : 0.0;
        // Rounding of pow and the product: a few ulps of the pressure.
        EXPECT_NEAR(law->pressure(d, v, 0.0), expected, 1e-12 * std::abs(expected) + 1e-300)
            << "d " << d << " v " << v << " e " << e;
      }
      const double energy = d > 0 ? 1.3e8 * std::pow(d, e + 1) / (e + 1) : 0.0;
      EXPECT_NEAR(law->energyDensity(d), energy, 1e-12 * energy + 1e-300);
    }
  }
  // Damping off: the pressure does not depend on the rate.
  ContactSwitches off;
  off.damping = false;
  EXPECT_DOUBLE_EQ(MakeContactLaw(Elastic(1e8, 1.0, 20.0), off)->pressure(1e-3, -0.05, 0), 1e5);
}

// The patch integral against trapezoidal grids of 1001 x 101 and 2001 x 201 points per track,
// over poses that load the tracks fully, partly (rear lifted, one corner) and while moving (the
// damping clip). The grid's own error is about a third of the difference between the two grids
// (O(h^2)); the patch must lie within that difference of the finer grid (plus rounding).
TEST(TrackContact, PatchIntegralMatchesAVeryFineGrid) {
  const ContactSwitches sw;
  // Rounding of sums over 800k grid points: 1e-9 relative.
  constexpr double kRound = 1e-9;
  struct Case {
    const char* what;
    UndercarriageMotion m;
  };
  const Case cases[] = {
      {"level, fully loaded", Level(2e-4)},
      {"pitched: rear lifted", Tilted(0.004, 0.0, -1.5e-4, Eigen::Vector3d::Zero(), 0.0)},
      {"pitched and rolled: one corner", Tilted(0.01, 0.012, -2e-4, Eigen::Vector3d::Zero(), 0.0)},
      {"rising and rocking (damping clips)",
       Tilted(0.003, 0.002, -3e-4, Eigen::Vector3d(0.3, -0.5, 0.1), 0.02)},
  };
  for (double e : {1.0, 1.6}) {
    const GroundParams g = Elastic(1e8, e, 20.0);
    const TrackContact patch(ScaleTracks("patch", 20, 2, e == 1.0 ? 1 : 64), g, sw);
    const TrackContact coarse(ScaleTracks("grid", 1001, 101, 1), g, sw);
    const TrackContact fine(ScaleTracks("grid", 2001, 201, 1), g, sw);
    for (const Case& c : cases) {
      const ContactWrench a = patch.calcWrench(c.m, nullptr);
      const ContactWrench g1 = coarse.calcWrench(c.m, nullptr);
      const ContactWrench g2 = fine.calcWrench(c.m, nullptr);
      double total = 0;
      for (int k = 0; k < 2; ++k) {
        const TrackLoad &ta = a.track[k], &t1 = g1.track[k], &t2 = g2.track[k];
        total += t2.normal;
        EXPECT_GT(t2.normal, 0.0) << c.what;
        EXPECT_NEAR(ta.normal, t2.normal, std::abs(t1.normal - t2.normal) + kRound * t2.normal)
            << c.what << " e " << e << " track " << k;
        EXPECT_NEAR((ta.cop_U - t2.cop_U).norm(), 0.0, (t1.cop_U - t2.cop_U).norm() + kRound * 0.2)
            << c.what << " e " << e << " track " << k;
        // And the grid does converge to it: the finer grid is the closer one.
        EXPECT_LE(std::abs(ta.normal - t2.normal), std::abs(ta.normal - t1.normal) + kRound * t2.normal);
      }
      EXPECT_NEAR((a.m_Uo_G - g2.m_Uo_G).norm(), 0.0, (g1.m_Uo_G - g2.m_Uo_G).norm() + kRound * total)
          << c.what << " e " << e;
      // Elastic energy (no damping clip) the same way.
      const double e1 = coarse.calcEnergy(c.m), e2 = fine.calcEnergy(c.m);
      EXPECT_NEAR(patch.calcEnergy(c.m), e2, std::abs(e1 - e2) + kRound * e2) << c.what;
    }
  }
}

// The readout of the grid formulation is its contact forces: the sampled normal loads sum to
// each track's normal force, and the loaded rows are those with a positive load.
TEST(TrackContact, GridReadoutIsTheGridsNormalLoad) {
  const TrackContact grid(ScaleTracks("grid", 20, 2, 1), Elastic(1e8, 1.0, 20.0), ContactSwitches{});
  const UndercarriageMotion m = Tilted(0.004, 0.001, -1.5e-4, Eigen::Vector3d::Zero(), 0.0);
  const ContactWrench w = grid.calcWrench(m, nullptr);
  const ContactReadout r = grid.readout(m, nullptr);
  ASSERT_EQ(r.point_normal.size(), grid.readoutPoints().size());
  double sum[2] = {0, 0};
  int first = -1;
  for (std::size_t i = 0; i < r.point_normal.size(); ++i) {
    const ReadoutPoint& p = grid.readoutPoints()[i];
    sum[p.track] += r.point_normal[i];
    if (r.point_normal[i] > 0 && (first < 0 || p.row < first)) first = p.row;
  }
  for (int k = 0; k < 2; ++k) EXPECT_NEAR(sum[k], w.track[k].normal, 1e-12 * w.track[k].normal);
  EXPECT_EQ(first, r.first_loaded_row);
  EXPECT_GT(first, 0);  // the pose lifts the rear rows
}

// A linear law is integrated exactly: splitting each track into sections changes nothing but
// rounding.
TEST(TrackContact, LinearPatchIsExactWithOneSection) {
  const GroundParams g = Elastic(1.5e8, 1.0, 20.0);
  const TrackContact one(ScaleTracks("patch", 20, 2, 1), g, ContactSwitches{});
  const TrackContact many(ScaleTracks("patch", 20, 2, 37), g, ContactSwitches{});
  const UndercarriageMotion m = Tilted(0.006, 0.004, -2.5e-4, Eigen::Vector3d(0.2, 0.4, 0), 0.01);
  const ContactWrench a = one.calcWrench(m, nullptr), b = many.calcWrench(m, nullptr);
  EXPECT_NEAR((a.f_G - b.f_G).norm(), 0.0, 1e-10 * b.f_G.norm());
  EXPECT_NEAR((a.m_Uo_G - b.m_Uo_G).norm(), 0.0, 1e-10 * b.f_G.norm());
}

// A plate (one track's rectangle, both tracks level) at sinkage z on each soil of the table:
// pressure (k_c / b + k_phi) z^n from Bekker's formula with the table's values (kN units), and
// the static sinkage under a given weight its inverse.
TEST(TrackContact, BekkerPlateOnEverySoil) {
  struct Row {
    const char* name;
    double k_phi_kn, k_c_kn, n;  // as tabulated: kN/m^(n+2), kN/m^(n+1)
  };
  const Row rows[] = {{"dry_sand", 1528.43, 0.99, 1.10},    {"sandy_loam_15", 1515.04, 5.27, 0.70},
                      {"sandy_loam_11", 1127.97, 52.53, 0.90}, {"sandy_loam_23", 808.96, 11.42, 0.40},
                      {"clayey_soil", 692.15, 13.19, 0.50},  {"heavy_clay", 1555.95, 12.70, 0.13},
                      {"lean_clay", 1724.69, 16.43, 0.20},   {"lete_sand", 5301, 102, 0.79},
                      {"clayey_loam", 2471, 41.6, 0.73},     {"snow", 196.72, 4.37, 1.60}};
  ASSERT_EQ(SoilTable().size(), std::size(rows));
  const double b = 0.04, area = 2 * 0.2 * b;
  for (const Row& r : rows) {
    const SoilProperties* s = LookUpSoil(r.name);
    ASSERT_NE(s, nullptr) << r.name;
    GroundParams g;
    g.type = GroundType::kSoil;
    g.stiffness = BekkerModulus(s->k_c, s->k_phi, b);
    g.exponent = s->n;
    g.plastic = true;
    g.unloading_stiffness = kSoilUnloadingStiffness;
    g.friction.coefficient = 0.5;
    g.friction.stiction_length = s->shear_modulus;
    const TrackContact c(ScaleTracks("patch", 20, 2, 8), g, ContactSwitches{});
    const double k_bekker = (r.k_c_kn * 1e3) / b + r.k_phi_kn * 1e3;
    for (double z : {1e-3, 5e-3, 1.2e-2}) {
      std::vector<double> states(c.stateCount(), 0.0);
      c.initialStates(Level(z), states.data());  // virgin soil loaded to z
      const ContactWrench w = c.calcWrench(Level(z), states.data());
      const double expected = k_bekker * std::pow(z, r.n) * area;
      // Rounding only: a level plate is a constant integrand.
      EXPECT_NEAR(w.f_G.z(), expected, 1e-10 * expected) << r.name << " z " << z;
    }
    const double weight = 343.7;
    EXPECT_NEAR(c.calcStaticSinkage(weight), std::pow(weight / area / k_bekker, 1.0 / r.n),
                1e-12) << r.name;
  }
}

// Loading, unloading, reloading a plastic soil under a level plate, the memory integrated in
// small steps: the second loading follows the elastic line k d1^n - K_u (d1 - d) up to the
// earlier sinkage d1, then the virgin Bekker curve again; unloading leaves the rut (p = 0)
// once the elastic line reaches zero.
TEST(TrackContact, PlasticSoilReloadsOnTheElasticLine) {
  GroundParams g = testing::PlasticPlateSoil();
  g.friction.coefficient = 0.5;
  g.friction.stiction_length = 0.02;
  const TrackContact c(NodeMemoryTracks("patch", 20, 2, 4), g, testing::PressureOnly());
  ASSERT_EQ(c.stateCount(), 10);
  const double area = 2 * 0.2 * 0.04, d0 = 1e-3, d1 = 4e-3;
  // Sinkage path: d0 -> d1 (load), -> d1 - 5e-5 (unload), -> 1.5 d1 (reload past d1); each
  // step's memory rate taken at its end (implicit Euler: exact on a monotone path).
  std::vector<double> z(c.stateCount());
  c.initialStates(Level(d0), z.data());
  std::vector<double> zdot(z.size());
  const auto step_to = [&](double from, double to, int n, const auto& check) {
    for (int i = 1; i <= n; ++i) {
      const double d = from + (to - from) * i / n, rate = (to - from) / n;  // per unit "time"
      UndercarriageMotion m = Level(d);
      m.v_GUo.z() = -rate;
      const ContactWrench w = c.calcWrench(m, z.data());
      c.calcRates(m, w, z.data(), zdot.data());
      for (std::size_t j = 0; j < z.size(); ++j) z[j] += zdot[j];
      const ContactWrench after = c.calcWrench(Level(d), z.data());
      check(d, after.f_G.z() / area);
    }
  };
  const double k = g.stiffness, n = g.exponent, ku = g.unloading_stiffness;
  // Virgin loading: Bekker (rounding).
  step_to(d0, d1, 300, [&](double d, double p) { EXPECT_NEAR(p, k * std::pow(d, n), 1e-9 * p); });
  ASSERT_NEAR(z[0] * TrackContact::kMemoryScale, d1, 1e-12) << "memory after loading";
  ASSERT_NEAR(z[9] * TrackContact::kMemoryScale, d1, 1e-12);
  const double p1 = k * std::pow(d1, n);
  // Where the path turns back to loading, a step's rate may overshoot the memory by up to one
  // step (1e-8 m on these legs): K_u * 1e-8 = 4 Pa of pressure, 0.1 % of p1. The elastic line
  // and the virgin curve differ by K_u * 2.5e-5 = 1e4 Pa in the middle of the reloading leg.
  const int steps = 5000;
  const double leg = 5e-5, tol = ku * leg / steps * 1.01;
  // Unloading: the elastic line below d1, down to zero (the plate leaves its rut).
  step_to(d1, d1 - leg, steps, [&](double d, double p) {
    EXPECT_NEAR(p, std::max(0.0, p1 - ku * (d1 - d)), tol) << "unloading at " << d;
  });
  EXPECT_EQ(c.calcWrench(Level(d1 - 2 * p1 / ku), z.data()).f_G.z(), 0.0);
  // Reloading up to d1 on the same line, then Bekker again.
  step_to(d1 - leg, d1, steps, [&](double d, double p) {
    EXPECT_NEAR(p, std::max(0.0, p1 - ku * (d1 - d)), tol) << "reloading at " << d;
  });
  step_to(d1, d1 + leg, steps, [&](double d, double p) {
    EXPECT_NEAR(p, k * std::pow(d, n), tol) << "loading past d1 at " << d;
  });
}

// A rut pressed by rocking is piecewise linear with a kink at the pivot. With the kink inside a
// section (8 sections, nodes every 25 mm) and the track lying in the rut at a different pitch,
// the load is carried by the stiff elastic branch within about 8 mm of the kink. The patch
// integral of the memory's reconstruction (exact for one kink per section) matches a direct
// midpoint sum of the law over a fine grid with the exact rut; the chord between nodes, the
// earlier reconstruction, overestimates the rut by 72 um at the kink (more than the 85 um of
// elastic rebound) and is far off, so this test tells the two apart.
TEST(TrackContact, PlasticRutWithAKinkMatchesAFineSumOfTheExactRut) {
  GroundParams g;
  g.type = GroundType::kBekker;
  g.stiffness = 7.85e6;  // LETE sand under 40 mm shoes [Pa/m^n]
  g.exponent = 0.79;
  g.plastic = true;
  g.unloading_stiffness = kSoilUnloadingStiffness;
  ContactSwitches sw;
  sw.damping = false;
  sw.friction = false;
  const Undercarriage uc = NodeMemoryTracks("patch", 20, 2, 8);
  const TrackContact c(uc, g, sw);
  const auto law = MakeContactLaw("plastic_soil", g, sw);
  const int nodes = 9;
  ASSERT_EQ(c.stateCount(), 2 * nodes);
  // The rut: slopes -0.002 and +0.01 meeting at x_k = -0.015 m (in section 3 of 0..7), 1 mm deep.
  const double xk = -0.015, dk = 1e-3;
  const auto rut = [&](double x) { return dk + std::max(-0.002 * (x - xk), 0.01 * (x - xk)); };
  std::vector<double> z(c.stateCount());
  for (int k = 0; k < 2; ++k) {
    for (int i = 0; i < nodes; ++i) z[k * nodes + i] = rut(-0.1 + 0.025 * i) / TrackContact::kMemoryScale;
  }
  // The track now: slope 0.003 along x, 10 um above the rut's bottom at the kink, rolled a bit.
  const double pitch = std::asin(0.003), roll = 5e-4;
  UndercarriageMotion m;
  m.R_GU = (Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
               .toRotationMatrix();
  m.p_GUo.z() = -(dk - 1e-5) - m.R_GU(2, 0) * xk;  // d(x_k, 0) = dk - 10 um
  const auto sinkage = [&](double x, double y) {
    return -(m.p_GUo.z() + m.R_GU(2, 0) * x + m.R_GU(2, 1) * y);
  };
  const auto chord = [&](double x) {
    const int i = std::clamp(static_cast<int>(std::floor((x + 0.1) / 0.025)), 0, nodes - 2);
    const double x0 = -0.1 + 0.025 * i, f = (x - x0) / 0.025;
    return (1 - f) * rut(x0) + f * rut(x0 + 0.025);
  };
  // Midpoint sum over nx x ny cells per track: normal force and CoP x of track k.
  const auto fine = [&](int k, int nx, int ny, const auto& memory) {
    const double yc = (k == 0 ? -0.08 : 0.08), hx = 0.2 / nx, hy = 0.04 / ny;
    double f = 0, fx = 0;
    for (int i = 0; i < nx; ++i) {
      const double x = -0.1 + (i + 0.5) * hx;
      const double mem = memory(x);
      for (int j = 0; j < ny; ++j) {
        const double y = yc - 0.02 + (j + 0.5) * hy;
        const double p = law->pressure(sinkage(x, y), 0.0, mem) * hx * hy;
        f += p;
        fx += p * x;
      }
    }
    return Eigen::Vector2d(f, fx / f);
  };
  // Integration error of the piece-wise patch (the rebound depth p(d_max) / K_u taken linear
  // on each piece; Gauss on d^n): measured 2e-6 relative; bound 1e-4 of the load and 1 um.
  constexpr double kForceTol = 1e-4, kCopTol = 1e-6;
  const ContactWrench w = c.calcWrench(m, z.data());
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector2d f1 = fine(k, 20000, 20, rut), f2 = fine(k, 40000, 40, rut);
    const Eigen::Vector2d fc = fine(k, 40000, 40, chord);
    ASSERT_GT(f2.x(), 0.0);
    const double grid_f = std::abs(f1.x() - f2.x()), grid_x = std::abs(f1.y() - f2.y());
    EXPECT_NEAR(w.track[k].normal, f2.x(), kForceTol * f2.x() + grid_f) << "track " << k;
    EXPECT_NEAR(w.track[k].cop_U.x(), f2.y(), kCopTol + grid_x) << "track " << k;
    // The chord's error is many times the bound (the test can tell them apart).
    EXPECT_GT(std::abs(fc.x() - f2.x()), 100 * kForceTol * f2.x()) << "track " << k;
  }
}

// Bristle friction: below the capacity a constant tangential force is held by a deflection
// F / capacity * s0 and the slip decays to zero (no creep); the regularised law creeps at
// v = v_s F / sqrt(cap^2 - F^2). A point mass m on the bristle, integrated with small steps.
TEST(TrackFriction, BristleHoldsALoadBelowCapacityRegularisedCreeps) {
  FrictionParams f;
  f.coefficient = 0.6;
  f.stiction_length = 1e-4;
  f.damping_time = 0.005;
  const double mass = 35.0, cap = 0.6 * 343.0, load = 0.176 * 343.0;  // tan 10 deg of the weight
  const TrackFriction bristle(f);
  double v = 0, x = 0, z[2] = {0, 0};
  const double dt = 1e-5;
  for (int i = 0; i < 200000; ++i) {  // 2 s
    const Eigen::Vector2d slip(v, 0);
    const Eigen::Vector2d fr = bristle.force(cap, slip, z);
    const Eigen::Vector2d zr = bristle.rate(slip, z);
    z[0] += dt * zr.x();
    z[1] += dt * zr.y();
    v += dt * (load + fr.x()) / mass;
    x += dt * v;
  }
  EXPECT_LT(std::abs(v), 1e-7);                               // [m/s]: stuck
  EXPECT_NEAR(z[0], load / cap * f.stiction_length, 1e-8);    // the deflection that holds it
  EXPECT_LT(x, 2 * f.stiction_length);                        // moved by the deflection only

  f.model = FrictionModel::kRegularised;
  f.transition_velocity = 0.005;
  const TrackFriction reg(f);
  v = 0;
  for (int i = 0; i < 200000; ++i) {
    v += dt * (load + reg.force(cap, Eigen::Vector2d(v, 0), nullptr).x()) / mass;
  }
  EXPECT_NEAR(v, 0.005 * load / std::sqrt(cap * cap - load * load), 1e-6);  // about 1.5 mm/s
}

}  // namespace
}  // namespace tiplab

// The load-sensed correction inside SCZMP and the Kalman ZMP (`load_correction`), on hand-built
// samples: a payload held still by the pressures that virtual work with the loaded model gives
// (a second formulation: the kinematics' mass-centre Jacobians). Exact pressures: the corrected
// estimates are the loaded machine's CoG, the uncorrected ones are off by the payload moment
// m_p (x_p - x_G) / (M + m_p) computed here. Pressure noise and seal stiction the estimators
// cannot see: the corrected estimates stay within the bound those give (derived below), the
// uncorrected ones keep the payload moment.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "common/input_error.h"
#include "estimation/estimation_test_support.h"
#include "estimation/estimator_factory.h"
#include "estimation/sczmp_estimator.h"
#include "estimation/kalman_zmp_estimator.h"
#include "sensors/noise.h"

namespace tiplab {
namespace {

using testing_support::LengthAt;

EstimatorParams Parse(const std::string& name, const std::string& text) {
  return ReadParamsFor(name, ParseYamlString(text, "params.yaml").asMap(), 0.01);
}

// The paper model, 1 kg held in the bucket at an arm-out pose, and the holding forces.
struct HeldPayload {
  ExcavatorModel model, loaded;
  MechanismState s;
  Eigen::Vector3d force;      // the cylinder forces that hold it (along the cylinder) [N]
  Eigen::Vector3d com_loaded_U;      // the loaded machine's centre of mass in U = the true CoP [m]
  double moment_shift = 0;    // m_p (x_p - x_G) / (M + m_p) [m]
  double mp = 1.0;

  HeldPayload() {
    model = LoadModel(std::string(TIPLAB_SOURCE_DIR) + "/models/paper_scale.yaml");
    const Eigen::Vector3d p_ref(0.52, 0.0, 0.07);  // payload in S at the reference pose
    loaded = model;
    loaded.bucket.mass = model.bucket.mass + mp;
    loaded.bucket.com = (model.bucket.mass * model.bucket.com + mp * p_ref) / loaded.bucket.mass;
    const ExcavatorKinematics kin(model), kin_p(loaded);
    CylinderState c;
    const double fr[3] = {0.6, 0.7, 0.4};
    for (int k = 0; k < 3; ++k) c.length[k] = LengthAt(loaded, k, fr[k]);
    s = kin_p.jointsFromCylinders(c).value;
    // Holding forces: F_j dL_j/dq_j + sum_i m_i g . dp_i/dq_j = 0 (the comJacobian route).
    Eigen::Vector3d gen = Eigen::Vector3d::Zero();
    for (Link l : {Link::kBoom, Link::kArm, Link::kBucket, Link::kRocker, Link::kConnectingLink}) {
      gen += kin_p.masses()[BodySlot(l)] * kin_p.comJacobian(l, s).transpose() *
             Eigen::Vector2d(0, -kStandardGravity);
    }
    for (int k = 0; k < 3; ++k) force[k] = -gen[k] / lengthPerAngle(kin_p, k);
    com_loaded_U = kin_p.calcCentreOfMass(s, SwingState{});
    const Eigen::Vector3d com = kin.calcCentreOfMass(s, SwingState{});
    const Eigen::Vector2d pp = kin.pointOnLink(Link::kBucket, PlanePoint(p_ref.x(), p_ref.z()), s);
    moment_shift = mp * (model.swing.axis_x + pp.x() - com.x()) / (model.totalMass() + mp);
    EXPECT_NEAR(com_loaded_U.x() - com.x(), moment_shift, 1e-12);
  }
  double lengthPerAngle(const ExcavatorKinematics& kin, int k) const {
    const double angle[3] = {s.q[0], s.q[1], s.rocker};
    const double dl = kin.cylinderJoint(static_cast<CylinderId>(k)).lengthAt(angle[k]).d1;
    return k == 2 ? dl * s.rocker_per_bucket : dl;
  }
  // A sample at rest with the cylinder forces force + extra (one chamber loaded), plus pressure
  // noise (cap, rod) per cylinder [Pa].
  SensorSample sample(const Eigen::Vector3d& extra, const double noise[3][2] = nullptr) const {
    const ExcavatorKinematics kin_p(loaded);
    const double angle[3] = {s.q[0], s.q[1], s.rocker};
    SensorSample out;
    out.has_pressures = true;
    out.has_swing_rates = true;
    for (int k = 0; k < 3; ++k) {
      out.length[k] = kin_p.cylinderJoint(static_cast<CylinderId>(k)).lengthAt(angle[k]).length;
      const double f = force[k] + extra[k];
      const CylinderParams& c = model.cylinders[k];
      out.pressure_cap[k] = (f > 0 ? f / c.area_cap() : 0.0) + (noise ? noise[k][0] : 0.0);
      out.pressure_rod[k] = (f < 0 ? -f / c.area_rod() : 0.0) + (noise ? noise[k][1] : 0.0);
    }
    return out;
  }
};

// The estimate after n samples at rest (10 ms apart) of `sample`.
Eigen::Vector2d After(Estimator& e, SensorSample s, int n = 10) {
  Estimate out;
  for (int i = 0; i < n; ++i) {
    s.time = 0.01 * i;
    out = e.update(s);
  }
  EXPECT_TRUE(out.valid);
  return out.point;
}

const char* const kCorrected[][2] = {
    {"sczmp", "load_correction: {load: general}"},
    {"sczmp", "load_correction: {load: vertical, filter: butterworth2, cutoff_hz: 2.0}"},
    {"sczmp", "load_correction: {}\nscope: {mode: none}\nrotational_inertia: true"},
    {"kalman_zmp", "load_correction: {load: general}"},
    {"kalman_zmp", "load_correction: {load: vertical, filter: first_order, cutoff_hz: 1.0}"},
};

TEST(LoadCorrection, AStaticPayloadCorrectsSczmpAndTheKalmanZmpToTheLoadedCog) {
  const HeldPayload h;
  const ExcavatorKinematics kin(h.model);
  ASSERT_GT(h.moment_shift, 0.01);  // worth testing: 1 kg moves the CoP by > 10 mm
  const SensorSample exact = h.sample(Eigen::Vector3d::Zero());
  for (const auto& [name, text] : kCorrected) {
    auto est = MakeEstimator(name, Parse(name, text), kin);
    const Eigen::Vector2d p = After(*est, exact);
    // 1e-9 m: statics in two formulations, round-off only (the filters start at the first
    // value, SCZMP's F_diff is 0 at rest, the Kalman state stays at the constant lengths).
    EXPECT_NEAR(p.x(), h.com_loaded_U.x(), 1e-9) << name << ": " << text;
    EXPECT_NEAR(p.y(), h.com_loaded_U.y(), 1e-9) << name << ": " << text;
  }
  // Uncorrected (and with `enabled: false`): off by the payload moment.
  for (const auto& [name, text] : {std::pair<const char*, const char*>{"sczmp", "{}"},
                                   {"sczmp", "load_correction: {enabled: false}"},
                                   {"kalman_zmp", "{}"}}) {
    auto est = MakeEstimator(name, Parse(name, text), kin);
    EXPECT_NEAR(h.com_loaded_U.x() - After(*est, exact).x(), h.moment_shift, 1e-9) << name << text;
  }
}

// With pressure noise sigma_p on all six transducers and seal stiction f_j the estimators cannot
// see (at rest tanh(0) = 0: they assume none), the sensed forces are off by
// e_j = f_j + A_cap n_cap,j - A_rod n_rod,j, sigma_F,j = sigma_p sqrt(A_cap^2 + A_rod^2).
// At rest both corrected estimates are the corrected CoG, (fz0 x_G + mx(W)) / (fz0 + fz(W)),
// W linear in e: a linear-fractional function of e with a positive denominator, so over the box
// |e_j| <= F_c,j + 5 sigma_F,j its extremes lie at the box's 8 corners (evaluated below with
// the estimator on exact samples). That is the per-sample bound (5 sigma per force: exceeded with
// probability 6e-7 per force and sample). The mean over N samples is within the stiction
// corners' bound plus 5 sigma_x / sqrt(N), sigma_x^2 = sum_j (dx/dF_j sigma_F,j)^2 (central
// differences of 1 N), N = 1000, plus 0.05 mm for the second-order term of the ratio at these forces.
TEST(LoadCorrection, UnderPressureNoiseAndUnseenStictionTheCorrectedEstimatesStayInTheirBound) {
  const HeldPayload h;
  const ExcavatorKinematics kin(h.model);
  const double sigma_p = 5.0e4;  // 0.5 bar, the realistic set's transducers
  Eigen::Vector3d sigma_f, coulomb;
  for (int k = 0; k < 3; ++k) {
    const CylinderParams& c = h.model.cylinders[k];
    sigma_f[k] = sigma_p * std::hypot(c.area_cap(), c.area_rod());
    coulomb[k] = c.friction_coulomb;
    ASSERT_GT(coulomb[k], 0.0);
  }
  const Eigen::Vector3d stiction(coulomb[0], -coulomb[1], 0.5 * coulomb[2]);
  const int n = 1000;
  for (const auto& [name, text] : {std::pair<const char*, const char*>{"sczmp", "load_correction: {}"},
                                   {"kalman_zmp", "load_correction: {}"}}) {
    const EstimatorParams params = Parse(name, text);
    const auto x_at = [&](const Eigen::Vector3d& e) {
      auto est = MakeEstimator(name, params, kin);
      return After(*est, h.sample(e), 1).x();
    };
    const auto corner_bound = [&](const Eigen::Vector3d& half) {
      double b = 0;
      for (int mask = 0; mask < 8; ++mask) {
        Eigen::Vector3d e;
        for (int k = 0; k < 3; ++k) e[k] = ((mask >> k) & 1 ? 1.0 : -1.0) * half[k];
        b = std::max(b, std::abs(x_at(e) - h.com_loaded_U.x()));
      }
      return b;
    };
    const double b_stiction = corner_bound(coulomb);
    const double b_sample = corner_bound(coulomb + 5.0 * sigma_f);
    double var_x = 0;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d d = Eigen::Vector3d::Unit(k);
      const double dxdf = (x_at(d) - x_at(-d)) / 2.0;
      var_x += dxdf * dxdf * sigma_f[k] * sigma_f[k];
    }
    const double b_mean = b_stiction + 5.0 * std::sqrt(var_x / n) + 5e-5;
    auto est = MakeEstimator(name, params, kin);
    auto plain = MakeEstimator(name, EstimatorParams{}, kin);
    PortableRng rng(77);
    double worst = 0, sum = 0;
    for (int i = 0; i < n; ++i) {
      double noise[3][2];
      for (auto& c : noise) c[0] = rng.normal(0, sigma_p), c[1] = rng.normal(0, sigma_p);
      SensorSample s = h.sample(stiction, noise);
      s.time = 0.01 * i;
      const Estimate e = est->update(s);
      ASSERT_TRUE(e.valid);
      const double err = e.point.x() - h.com_loaded_U.x();
      worst = std::max(worst, std::abs(err));
      sum += err;
      // The uncorrected estimator does not read the pressures: the payload moment, exactly.
      EXPECT_NEAR(h.com_loaded_U.x() - plain->update(s).point.x(), h.moment_shift, 1e-9);
    }
    const double mean = sum / n;
    std::printf("%s: payload moment %.2f mm; worst %.2f mm (bound %.2f), mean %.3f mm "
                "(bound %.3f; stiction alone %.3f), sigma_x %.2f mm\n", name,
                1e3 * h.moment_shift, 1e3 * worst, 1e3 * b_sample, 1e3 * mean, 1e3 * b_mean,
                1e3 * b_stiction, 1e3 * std::sqrt(var_x));
    EXPECT_LE(worst, b_sample) << name;
    EXPECT_LE(std::abs(mean), b_mean) << name;
    // The bound is useful: on average the corrected estimate is far closer than the payload
    // moment the uncorrected one keeps.
    EXPECT_LT(b_mean, 0.25 * h.moment_shift) << name;
  }
}

TEST(LoadCorrection, WithoutPressuresTheCorrectedEstimateIsInvalid) {
  const HeldPayload h;
  const ExcavatorKinematics kin(h.model);
  SensorSample s = h.sample(Eigen::Vector3d::Zero());
  s.has_pressures = false;
  for (const char* name : {"sczmp", "kalman_zmp"}) {
    EXPECT_FALSE(MakeEstimator(name, Parse(name, "load_correction: {}"), kin)->update(s).valid);
    EXPECT_TRUE(MakeEstimator(name, EstimatorParams{}, kin)->update(s).valid);
  }
}

TEST(LoadCorrection, ItsKeysAreReadStrictlyPerEstimator) {
  const EstimatorParams p = Parse(
      "sczmp",
      "load_correction: {friction: none, load: vertical, filter: first_order, cutoff_hz: 3.0,\n"
      "                  min_sine: 0.2}");
  EXPECT_TRUE(p.load_correction.enabled);
  EXPECT_FALSE(p.load_correction.sensing.friction_model);
  EXPECT_EQ(p.load_correction.sensing.load, ExternalLoad::kVertical);
  EXPECT_TRUE(p.load_correction.sensing.filter_enabled);
  EXPECT_EQ(p.load_correction.sensing.filter, FilterType::kFirstOrder);
  EXPECT_EQ(p.load_correction.sensing.cutoff_hz, 3.0);
  EXPECT_EQ(p.load_correction.sensing.min_sine, 0.2);
  EXPECT_FALSE(Parse("kalman_zmp", "load_correction: {enabled: false}").load_correction.enabled);
  EXPECT_FALSE(Parse("sczmp", "{}").load_correction.enabled);
  const std::pair<const char*, const char*> errors[] = {
      {"zmp", "load_correction: {}"},          // not a corrected estimator
      {"cog", "load_correction: {}"},
      {"load_sensing", "load_correction: {}"},  // it is the load sensing itself
      {"sczmp", "load_correction: {dynamics: static}"},  // the host's motion is used
      {"sczmp", "load_correction: {enabled: 1.5}"},
      {"kalman_zmp", "load_correction: {filter: butterworth2, cutoff_hz: 60}"},
      {"kalman_zmp", "load_correction: {load: lateral}"},
      {"sczmp", "load_correction: {cutoff_hz: .nan}"},
      {"sczmp", "load_correction: {min_sine: -0.1}"}};
  for (const auto& [name, text] : errors) {
    try {
      Parse(name, text);
      FAIL() << name << ": " << text;
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), ::testing::ContainsRegex("params.yaml:1:")) << name << ": " << text;
    }
  }
  try {
    Parse("zmp", "load_correction: {}");
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr(
                              "'load_correction' is not a parameter of estimator 'zmp'"));
  }
}

}  // namespace
}  // namespace tiplab

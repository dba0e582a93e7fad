#include "sensors/sensor_model.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "sensors/noise.h"

namespace tiplab {

const char* SensorSetName(SensorSet s) { return s == SensorSet::kPaper ? "paper" : "realistic"; }

namespace {

void ReadRealistic(const YamlMap& m, RealisticSensorConfig* r) {
  const YamlMap st = m.getMap("strokes");
  r->stroke_noise = st.getNonNegative("noise");
  r->stroke_resolution = st.getNonNegative("resolution");
  r->stroke_bias_sigma = st.getNonNegative("bias_sigma");
  r->stroke_latency = st.getNonNegative("latency");
  r->stroke_rate = st.getPositive("sample_rate");
  st.finish();
  const YamlMap im = m.getMap("imus");
  const YamlSeq at = im.getSeq("at");
  for (std::size_t i = 0; i < at.size(); ++i) {
    const YamlValue v = at.at(i);
    const std::string site = v.asString();
    const char* names[4] = {"undercarriage", "upper", "boom", "arm"};
    bool found = false;
    for (int k = 0; k < 4; ++k) {
      if (site != names[k]) continue;
      if (r->imu_at[k]) v.fail("IMU site '" + site + "' listed twice");
      r->imu_at[k] = found = true;
    }
    if (!found) v.fail("unknown IMU site '" + site + "' (known: undercarriage, upper, boom, arm)");
  }
  r->accel_bias_sigma = im.getNonNegative("accel_bias_sigma");
  r->accel_scale_sigma = im.getInRange("accel_scale_sigma", 0.0, 0.1);
  r->accel_noise_density = im.getNonNegative("accel_noise_density");
  r->gyro_bias_sigma = im.getNonNegative("gyro_bias_sigma");
  r->gyro_noise_density = im.getNonNegative("gyro_noise_density");
  r->imu_bandwidth_hz = im.getPositive("bandwidth_hz");
  im.finish();
  const YamlMap sw = m.getMap("swing_encoder");
  r->swing_noise = sw.getNonNegative("noise");
  r->swing_resolution = sw.getNonNegative("resolution");
  sw.finish();
  const YamlMap pr = m.getMap("pressures");
  r->pressures = pr.getBool("enabled");
  r->pressure_noise = pr.getNonNegative("noise");
  r->pressure_range = pr.getPositive("range");
  pr.finish();
}

}  // namespace

SensorConfig ReadSensorConfig(const YamlMap& m) {
  SensorConfig c;
  c.set = m.getChoice("set", {"paper", "realistic"}) == "paper" ? SensorSet::kPaper
                                                                : SensorSet::kRealistic;
  c.sample_rate = m.getPositive("sample_rate");
  if (c.set == SensorSet::kRealistic) {
    // No oracle channel: no joint accelerations, no attitude, no swing rates.
    c.joint_accel = false;
    ReadRealistic(m, &c.realistic);
    m.finish();
    return c;
  }
  c.stroke_noise = m.getNonNegative("stroke_noise");
  c.stroke_resolution = m.getNonNegative("stroke_resolution");
  const std::vector<double> b = m.getDoubles("stroke_bias", 3);
  c.stroke_bias = Eigen::Vector3d(b[0], b[1], b[2]);
  c.joint_accel = m.getBool("joint_accel");
  c.joint_accel_noise = m.getNonNegative("joint_accel_noise");
  const YamlMap imu = m.getMap("imu");
  if (const auto enc = m.find("encoders")) {
    const YamlMap em = enc->asMap();
    c.encoders = em.getBool("enabled");
    c.encoder_noise = em.getNonNegative("noise");
    c.encoder_resolution = em.getNonNegative("resolution");
    em.finish();
  }
  if (const auto up = m.find("upper_imu")) {
    const YamlMap um = up->asMap();
    c.upper_imu = um.getBool("enabled");
    c.upper_imu_angle_noise = um.getNonNegative("angle_noise");
    c.upper_imu_rate_noise = um.getNonNegative("rate_noise");
    um.finish();
  }
  c.imu = imu.getBool("enabled");
  c.imu_angle_noise = imu.getNonNegative("angle_noise");
  c.imu_rate_noise = imu.getNonNegative("rate_noise");
  imu.finish();
  m.finish();
  return c;
}

std::size_t TruthStride(double truth_rate, const SensorConfig& c) {
  const double ratio = truth_rate / c.sample_rate;
  const long n = std::lround(ratio);
  if (n < 1 || std::abs(ratio - static_cast<double>(n)) > 1e-9 * ratio) {
    throw std::invalid_argument("sensor sample_rate " + std::to_string(c.sample_rate) +
                                " Hz does not divide the ground truth's output rate " +
                                std::to_string(truth_rate) + " Hz");
  }
  return static_cast<std::size_t>(n);
}

std::vector<SensorSample> SampleSensors(const std::vector<TruthRecord>& truth, double truth_rate,
                                        const SensorConfig& c, std::uint64_t seed,
                                        const ExcavatorKinematics* kin) {
  if (c.set == SensorSet::kRealistic) return SampleRealisticSensors(truth, truth_rate, c, seed);
  const std::size_t stride = TruthStride(truth_rate, c);
  if (c.encoders && kin == nullptr) throw std::invalid_argument("encoders need the machine's kinematics");
  // One stream per channel: lengths 0-2, joint accelerations 3-5, IMU 6-9, encoders 10-12,
  // upper IMU 13-17.
  std::vector<PortableRng> rng;
  for (std::uint64_t ch = 0; ch < 18; ++ch) rng.emplace_back(DeriveSeed(seed, ch));
  std::vector<SensorSample> out;
  out.reserve(truth.size() / stride + 1);
  for (std::size_t k = 0; k < truth.size(); k += stride) {
    const TruthRecord& r = truth[k];
    SensorSample s;
    s.time = r.t;
    if (c.encoders) {
      MechanismState joints;
      for (int i = 0; i < 3; ++i) {
        double q = r.joints.q[i] + c.encoder_noise * rng[10 + i].standardNormal();
        if (c.encoder_resolution > 0) q = std::round(q / c.encoder_resolution) * c.encoder_resolution;
        joints.q[i] = q;
      }
      const auto lengths = kin->cylindersFromJoints(joints);
      // A pose the machine's model cannot take reads as the last valid lengths (as a
      // controller would hold its last good value); the estimator then sees no change.
      if (lengths.ok()) {
        s.length = lengths.value.length;
      } else if (!out.empty()) {
        s.length = out.back().length;
      }
    } else {
      for (int i = 0; i < 3; ++i) {
        double len = r.cylinders[i].length + c.stroke_bias[i] + c.stroke_noise * rng[i].standardNormal();
        if (c.stroke_resolution > 0) len = std::round(len / c.stroke_resolution) * c.stroke_resolution;
        s.length[i] = len;
      }
    }
    if (c.joint_accel) {
      s.has_joint_accel = true;
      for (int i = 0; i < 3; ++i) {
        s.joint_accel[i] = r.joints.qdd[i] + c.joint_accel_noise * rng[3 + i].standardNormal();
      }
    }
    s.swing.angle = r.joints.swing;
    s.swing.rate = r.joints.swing_rate;
    s.swing.accel = r.joints.swing_accel;
    if (c.imu) {
      // Attitude relative to gravity (W): the ground slope included.
      const ImuTruth& u = r.imu[static_cast<int>(ImuSite::kUndercarriage)];
      s.has_imu = true;
      s.imu.pitch = u.pitch + c.imu_angle_noise * rng[6].standardNormal();
      s.imu.roll = u.roll + c.imu_angle_noise * rng[7].standardNormal();
      s.imu.pitch_rate = u.pitch_rate + c.imu_rate_noise * rng[8].standardNormal();
      s.imu.roll_rate = u.roll_rate + c.imu_rate_noise * rng[9].standardNormal();
    }
    if (c.upper_imu) {
      s.has_upper_imu = true;
      s.upper_imu.roll = r.upper_roll + c.upper_imu_angle_noise * rng[13].standardNormal();
      s.upper_imu.pitch = r.upper_pitch + c.upper_imu_angle_noise * rng[14].standardNormal();
      s.upper_imu.roll_rate = r.upper_roll_rate + c.upper_imu_rate_noise * rng[15].standardNormal();
      s.upper_imu.pitch_rate = r.upper_pitch_rate + c.upper_imu_rate_noise * rng[16].standardNormal();
      s.upper_yaw_rate = r.upper_yaw_rate + c.upper_imu_rate_noise * rng[17].standardNormal();
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace tiplab

#include "sensors/sensor_csv.h"

#include <fmt/format.h>

#include <cmath>

#include "common/csv_table.h"
#include "common/input_error.h"

namespace tiplab {
namespace {

const char* const kCyl[3] = {"boom", "arm", "bucket"};
const char* const kSlot[kNumImuSlots] = {"u", "s", "b", "a"};  // ImuSlot: U, S, boom, arm

// Column groups: a channel is written whole or left empty.
std::vector<std::string> Group(const std::string& prefix, const char* const* names, int n) {
  std::vector<std::string> g;
  for (int i = 0; i < n; ++i) g.push_back(prefix + names[i]);
  return g;
}

const char* const kXyz[3] = {"x", "y", "z"};
const char* const kImu[4] = {"pitch", "roll", "pitch_rate", "roll_rate"};

std::vector<std::string> MakeColumns() {
  std::vector<std::string> c = {"t"};
  const auto add = [&](const std::vector<std::string>& g) { c.insert(c.end(), g.begin(), g.end()); };
  add(Group("length_", kCyl, 3));
  c.push_back("has_stroke_accel");
  add(Group("stroke_accel_", kCyl, 3));
  c.push_back("has_joint_accel");
  add(Group("joint_accel_", kCyl, 3));
  c.push_back("swing_angle");
  c.push_back("has_swing_rates");
  c.push_back("swing_rate");
  c.push_back("swing_accel");
  c.push_back("has_imu");
  add(Group("imu_", kImu, 4));
  c.push_back("has_upper_imu");
  add(Group("upper_imu_", kImu, 4));
  c.push_back("upper_yaw_rate");
  for (int k = 0; k < kNumImuSlots; ++k) {
    c.push_back(std::string("has_raw_imu_") + kSlot[k]);
    add(Group(std::string("raw_imu_") + kSlot[k] + "_f", kXyz, 3));
    add(Group(std::string("raw_imu_") + kSlot[k] + "_w", kXyz, 3));
  }
  c.push_back("has_pressures");
  add(Group("pressure_cap_", kCyl, 3));
  add(Group("pressure_rod_", kCyl, 3));
  return c;
}

void Put(std::string& row, std::initializer_list<double> values) {
  for (double v : values) row += fmt::format(",{:.17g}", v);
}

void Flag(std::string& row, bool present) { row += present ? ",1" : ",0"; }

}  // namespace

const std::vector<std::string>& SensorCsvColumns() {
  static const std::vector<std::string> columns = MakeColumns();
  return columns;
}

std::string SensorCsvHeader() {
  std::string h;
  for (const auto& c : SensorCsvColumns()) h += (h.empty() ? "" : ",") + c;
  return h;
}

std::string SensorCsvRow(const SensorSample& s) {
  std::string row = fmt::format("{:.17g}", s.time);
  Put(row, {s.length[0], s.length[1], s.length[2]});
  Flag(row, s.has_stroke_accel);
  Put(row, {s.stroke_accel[0], s.stroke_accel[1], s.stroke_accel[2]});
  Flag(row, s.has_joint_accel);
  Put(row, {s.joint_accel[0], s.joint_accel[1], s.joint_accel[2]});
  Put(row, {s.swing.angle});
  Flag(row, s.has_swing_rates);
  Put(row, {s.swing.rate, s.swing.accel});
  Flag(row, s.has_imu);
  Put(row, {s.imu.pitch, s.imu.roll, s.imu.pitch_rate, s.imu.roll_rate});
  Flag(row, s.has_upper_imu);
  Put(row, {s.upper_imu.pitch, s.upper_imu.roll, s.upper_imu.pitch_rate, s.upper_imu.roll_rate,
            s.upper_yaw_rate});
  for (const RawImuSample& m : s.imus) {
    Flag(row, m.present);
    Put(row, {m.specific_force[0], m.specific_force[1], m.specific_force[2], m.angular_rate[0],
              m.angular_rate[1], m.angular_rate[2]});
  }
  Flag(row, s.has_pressures);
  Put(row, {s.pressure_cap[0], s.pressure_cap[1], s.pressure_cap[2], s.pressure_rod[0],
            s.pressure_rod[1], s.pressure_rod[2]});
  return row;
}

std::string SensorCsv(const std::vector<SensorSample>& samples) {
  std::string csv = SensorCsvHeader() + "\n";
  for (const SensorSample& s : samples) csv += SensorCsvRow(s) + "\n";
  return csv;
}

std::vector<SensorSample> ParseSensorCsv(const std::string& text, const std::string& file_name) {
  const CsvTable t = CsvTable::Parse(text, file_name);
  for (const std::string& c : SensorCsvColumns()) {
    if (!t.has(c)) throw InputError(fmt::format("{}: no column '{}' (not a sensor CSV)", file_name, c));
  }
  std::vector<SensorSample> out(t.rows());
  for (std::size_t r = 0; r < t.rows(); ++r) {
    SensorSample& s = out[r];
    const auto flag = [&](const std::string& name) {
      const double v = t.at(r, name);
      if (v != 0 && v != 1) {
        throw InputError(fmt::format("{}: line {}: {}: must be 0 or 1", file_name, r + 2, name));
      }
      return v == 1;
    };
    const auto three = [&](const std::string& prefix, const char* const* names, Eigen::Vector3d& v) {
      for (int i = 0; i < 3; ++i) v[i] = t.at(r, prefix + names[i]);
    };
    s.time = t.at(r, "t");
    three("length_", kCyl, s.length);
    s.has_stroke_accel = flag("has_stroke_accel");
    three("stroke_accel_", kCyl, s.stroke_accel);
    s.has_joint_accel = flag("has_joint_accel");
    three("joint_accel_", kCyl, s.joint_accel);
    s.swing.angle = t.at(r, "swing_angle");
    s.has_swing_rates = flag("has_swing_rates");
    s.swing.rate = t.at(r, "swing_rate");
    s.swing.accel = t.at(r, "swing_accel");
    const auto imu = [&](const std::string& p, ImuSample& m) {
      m.pitch = t.at(r, p + "pitch");
      m.roll = t.at(r, p + "roll");
      m.pitch_rate = t.at(r, p + "pitch_rate");
      m.roll_rate = t.at(r, p + "roll_rate");
    };
    s.has_imu = flag("has_imu");
    imu("imu_", s.imu);
    s.has_upper_imu = flag("has_upper_imu");
    imu("upper_imu_", s.upper_imu);
    s.upper_yaw_rate = t.at(r, "upper_yaw_rate");
    for (int k = 0; k < kNumImuSlots; ++k) {
      const std::string p = std::string("raw_imu_") + kSlot[k];
      s.imus[k].present = flag("has_" + p);
      three(p + "_f", kXyz, s.imus[k].specific_force);
      three(p + "_w", kXyz, s.imus[k].angular_rate);
    }
    s.has_pressures = flag("has_pressures");
    three("pressure_cap_", kCyl, s.pressure_cap);
    three("pressure_rod_", kCyl, s.pressure_rod);
  }
  return out;
}

}  // namespace tiplab

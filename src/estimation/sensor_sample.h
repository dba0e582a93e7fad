// What an estimator reads at each sample time, and what it returns.
// Frames (docs/notation.md): U undercarriage (origin at the centre of the track contact
// rectangle on the track bottoms, x forward, y left, z up), S upper structure. SI units.
#pragma once

#include <Eigen/Dense>

#include "kinematics/excavator_kinematics.h"

namespace tiplab {

// Undercarriage attitude from an IMU: U relative to the world W, R_WU = Rz(yaw) Ry(pitch) Rx(roll).
// Positive pitch lowers the front (x of U tilts towards -z of W); positive roll lowers the
// right side (y of U tilts towards +z of W).
struct ImuSample {
  double pitch = 0, roll = 0;            // [rad]
  double pitch_rate = 0, roll_rate = 0;  // [rad/s]
};

// A raw MEMS IMU reading (the `realistic` sensor set): specific force f = R_XW (a - g) and
// angular rate w_WX, both in the sensor's (= its body X's) axes, with the sensor's errors.
struct RawImuSample {
  bool present = false;
  Eigen::Vector3d specific_force = Eigen::Vector3d::Zero();  // [m/s^2]
  Eigen::Vector3d angular_rate = Eigen::Vector3d::Zero();    // [rad/s]
};
// Where the IMUs sit, index into SensorSample::imus (= dynamics/truth_record.h ImuSite).
enum class ImuSlot { kUndercarriage = 0, kUpper = 1, kBoom = 2, kArm = 3 };
constexpr int kNumImuSlots = 4;

struct SensorSample {
  double time = 0;  // [s]; estimators assume uniform sampling at their sample_period
  // Measured cylinder pin-to-pin lengths, boom, arm, bucket [m].
  Eigen::Vector3d length = Eigen::Vector3d::Zero();
  // Measured stroke accelerations d2L/dt2 [m/s^2], valid when has_stroke_accel.
  bool has_stroke_accel = false;
  Eigen::Vector3d stroke_accel = Eigen::Vector3d::Zero();
  // Measured joint accelerations boom, arm, bucket [rad/s^2] in ExcavatorKinematics' convention
  // (counter-clockwise in the side plane, bucket relative to the arm), valid when has_joint_accel.
  // (The paper adds its Gaussian noise here.) Stroke accelerations win when both are given.
  bool has_joint_accel = false;
  Eigen::Vector3d joint_accel = Eigen::Vector3d::Zero();
  // Swing of S relative to U: angle, rate, acceleration (as measured). Without
  // has_swing_rates only the angle is measured (a swing encoder); estimators differentiate it.
  SwingState swing;
  bool has_swing_rates = true;
  // Undercarriage IMU, valid when has_imu (used only by estimators configured to use it).
  bool has_imu = false;
  ImuSample imu;
  // IMU on the upper structure S, valid when has_upper_imu: S's attitude and rates (same
  // convention, S's axes) and its gyro yaw rate (swing rate plus the base's yaw rate) [rad/s].
  // No estimator reads it yet.
  bool has_upper_imu = false;
  ImuSample upper_imu;
  double upper_yaw_rate = 0;
  // Raw IMUs (realistic set) by ImuSlot: no attitude, only specific force and angular rate.
  RawImuSample imus[kNumImuSlots];
  // Cylinder chamber pressures, cap and rod side, boom, arm, bucket [Pa], valid when
  // has_pressures. No estimator reads them yet (payload estimation would).
  bool has_pressures = false;
  Eigen::Vector3d pressure_cap = Eigen::Vector3d::Zero(), pressure_rod = Eigen::Vector3d::Zero();
};

// Distance of a ground point to each edge of the support rectangle [m]; positive inside.
struct EdgeMargins {
  double front = 0;  // to x = +track_length/2
  double rear = 0;   // to x = -track_length/2
  double left = 0;   // to y = +(gauge + shoe_width)/2
  double right = 0;  // to y = -(gauge + shoe_width)/2
  double min() const;
};

struct Estimate {
  double time = 0;     // [s], the sample's
  bool valid = false;  // false: kinematics failed (lengths out of range) or a required input
                       // was missing; the other fields then repeat the last valid estimate
  Eigen::Vector2d point = Eigen::Vector2d::Zero();  // (x, y) on the ground plane of U [m]
  EdgeMargins margins;                              // of `point` [m]
  // min(1 - |x|/(L/2), 1 - |y|/(W/2)): 1 at the centre, 0 on an edge, < 0 outside [-].
  double normalized_margin = 0;
  // Force-Angle Stability Measure (Papadopoulos & Rey) divided by its value at rest in the
  // model's reference pose [-]; <= 0 means tip-over.
  double fasm = 0;
  bool warning = false;  // the WarningLogic state (warning_logic.h): threshold, hysteresis, debounce
};

}  // namespace tiplab

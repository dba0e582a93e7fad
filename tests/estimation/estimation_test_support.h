// Shared helpers of the estimation tests: the two model files, postures as fractions of each
// cylinder's stroke range, and a smooth sinusoidal stroke trajectory with exact derivatives.
#pragma once

#include <Eigen/Dense>

#include <cmath>
#include <string>
#include <vector>

#include "estimation/sensor_sample.h"
#include "kinematics/excavator_kinematics.h"
#include "model/model_loader.h"

namespace tiplab {
namespace testing_support {

inline std::vector<std::string> ModelPaths() {
  return {std::string(TIPLAB_SOURCE_DIR) + "/models/paper_scale.yaml",
          std::string(TIPLAB_SOURCE_DIR) + "/models/full_size.yaml"};
}

// Length at fraction f of cylinder k's range (0 retracted, 1 extended).
inline double LengthAt(const ExcavatorModel& m, int k, double f) {
  const CylinderParams& c = m.cylinders[k];
  return c.length_min + f * (c.length_max - c.length_min);
}

// Sinusoidal strokes L_k(t) = mid_k + amp_k sin(w_k t + phase_k) with exact rates and
// accelerations; swing psi(t) = swing_amp sin(w_s t).
struct StrokeTrajectory {
  Eigen::Vector3d mid, amp, w, phase;
  double swing_amp = 0, swing_w = 0;

  static StrokeTrajectory For(const ExcavatorModel& m, double amp_fraction, double freq_hz) {
    StrokeTrajectory t;
    for (int k = 0; k < 3; ++k) {
      t.mid[k] = LengthAt(m, k, 0.5);
      t.amp[k] = amp_fraction * (m.cylinders[k].length_max - m.cylinders[k].length_min);
      t.w[k] = 2.0 * M_PI * freq_hz * (1.0 + 0.15 * k);
      t.phase[k] = 0.7 * k;
    }
    return t;
  }
  CylinderState at(double time) const {
    CylinderState c;
    for (int k = 0; k < 3; ++k) {
      const double a = w[k] * time + phase[k];
      c.length[k] = mid[k] + amp[k] * std::sin(a);
      c.rate[k] = amp[k] * w[k] * std::cos(a);
      c.accel[k] = -amp[k] * w[k] * w[k] * std::sin(a);
    }
    return c;
  }
  SwingState swingAt(double time) const {
    const double a = swing_w * time;
    return SwingState{swing_amp * std::sin(a), swing_amp * swing_w * std::cos(a),
                      -swing_amp * swing_w * swing_w * std::sin(a)};
  }
};

}  // namespace testing_support
}  // namespace tiplab

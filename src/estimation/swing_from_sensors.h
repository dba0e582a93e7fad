// The swing state an estimator uses: the sample's swing rate and acceleration when it has them
// (the `paper` set), else the encoder angle's derivatives from a Differentiator (the
// `realistic` set, whose swing encoder gives the angle only).
#pragma once

#include "estimation/differentiator.h"
#include "estimation/sensor_sample.h"

namespace tiplab {

class SwingFromSensors {
 public:
  SwingFromSensors(const DifferentiatorConfig& config, double sample_period)
      : diff_(config, sample_period) {}
  SwingState step(const SensorSample& sample) {
    if (sample.has_swing_rates) return sample.swing;
    const Differentiator::Output d = diff_.step(sample.swing.angle);
    SwingState s;
    s.angle = sample.swing.angle;
    s.rate = d.d1;
    s.accel = d.d2;
    return s;
  }
  void reset() { diff_.reset(); }

 private:
  Differentiator diff_;
};

}  // namespace tiplab

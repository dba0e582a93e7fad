// The common interface of the tip-over estimators: causal and streaming. update() does O(1)
// work and never allocates (tests/estimation/estimator_alloc_test.cpp); every estimator owns a
// copy of its own kinematics (its model may differ from the truth model: mass errors).
#pragma once

#include "estimation/sensor_sample.h"

namespace tiplab {

class Estimator {
 public:
  virtual ~Estimator() = default;
  // Consumes the next sample (times increasing by the configured sample period) and returns
  // the estimate at that sample's time.
  virtual Estimate update(const SensorSample& sample) = 0;
  // Forgets all history: the next sample is treated as the first (machine at rest before it).
  virtual void reset() = 0;
  virtual const char* name() const = 0;
};

}  // namespace tiplab

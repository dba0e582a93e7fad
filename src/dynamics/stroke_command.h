// Commanded cylinder motion: a velocity profile v(t) and its exact integral, the stroke
// reference s(t) = s0 + integral of v, with the acceleration a(t) = dv/dt. Every profile is C1
// in velocity, so the stroke reference is C2 (kinematic drive needs that). Before t = 0 (the
// settling phase) the velocity is zero.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "common/yaml_reader.h"

namespace tiplab {

struct StrokeSample {
  double stroke = 0;  // [m], from the cylinder's fully retracted length
  double rate = 0;    // [m/s]
  double accel = 0;   // [m/s^2]
};

class StrokeCommand {
 public:
  virtual ~StrokeCommand() = default;
  // Displacement since t = 0, velocity and acceleration at time t.
  virtual StrokeSample at(double t) const = 0;
  virtual std::string describe() const = 0;
};

// v(t) = amplitude sin(2 pi f t + phase): the paper's Tables 3-4 inputs. With fade_in T > 0
// the velocity is multiplied by a quintic smoothstep S(t/T) over the first T seconds, so that
// the acceleration starts from zero (a C2 stroke also at t = 0; without it, it jumps there).
std::unique_ptr<StrokeCommand> MakeSinusoidCommand(double amplitude, double frequency_hz,
                                                   double phase, double fade_in = 0.0);
// Velocity knots (t_i, v_i), joined by quintic smoothstep segments (zero acceleration at each
// knot); held at the last value after the last knot, zero before the first.
std::unique_ptr<StrokeCommand> MakeRampCommand(std::vector<double> t, std::vector<double> v);
// Velocity samples (t_i, v_i) joined by cubic Hermite segments with Catmull-Rom slopes.
std::unique_ptr<StrokeCommand> MakeSeriesCommand(std::vector<double> t, std::vector<double> v);
std::unique_ptr<StrokeCommand> MakeHoldCommand();

// Reads one command from a YAML map:
//   {type: sinusoid, amplitude: m/s, frequency: Hz, phase_deg: deg, fade_in: s (optional)}
//   {type: ramp, knots: [[t, v], ...]}
//   {type: timeseries, file: path.csv}   (columns t, v; relative paths from the YAML's folder)
//   {type: hold}
std::unique_ptr<StrokeCommand> ReadStrokeCommand(const YamlMap& map);

}  // namespace tiplab

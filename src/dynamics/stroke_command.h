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

// The least and greatest displacement a command reaches over [0, t_end], and when (exact up to
// rounding: found at the velocity's zeros and the interval's ends, not on a sampling grid).
struct StrokeExtent {
  double min = 0, t_min = 0;  // [m], [s]
  double max = 0, t_max = 0;
};

class StrokeCommand {
 public:
  virtual ~StrokeCommand() = default;
  // Displacement since t = 0, velocity and acceleration at time t.
  virtual StrokeSample at(double t) const = 0;
  virtual std::string describe() const = 0;
  // Extremes of at(t).stroke over 0 <= t <= t_end: the stroke's extremes lie at the interval's
  // ends or where the velocity changes sign, so the check costs nothing per second of run time.
  StrokeExtent extentOver(double t_end) const;

 protected:
  // Times in (0, t_end) where the velocity may change sign (every one of them, or for a
  // periodic tail, enough of them to reach both of its extremes).
  virtual std::vector<double> velocityZeros(double t_end) const = 0;
};

// The largest number of periods a sinusoid's fade-in may span: the fade's stroke is integrated
// by Gauss-Legendre on 32 panels per period, and a fade-in is a start-up ramp, not a signal.
constexpr double kMaxFadePeriods = 10.0;
// The largest number of samples in a time-series command file.
constexpr std::size_t kMaxSeriesSamples = 1000000;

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
// `files_read`, when given, receives the path and the content of every file the command read
// (a time series), so that callers can put them into the identity of their results.
struct InputFile {
  std::string path, content;
};
std::unique_ptr<StrokeCommand> ReadStrokeCommand(const YamlMap& map,
                                                 std::vector<InputFile>* files_read = nullptr);
// The path of a time-series file as written in `yaml_file`: relative paths from its folder.
std::string ResolveBesides(const std::string& yaml_file, const std::string& path);

}  // namespace tiplab

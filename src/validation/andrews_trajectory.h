// A solution of Andrews' squeezing mechanism sampled at output times, with the cost of the run.
#pragma once

#include <chrono>
#include <ctime>
#include <string>
#include <vector>

#include "validation/andrews_reference.h"

namespace tiplab::validation {

struct AndrewsTrajectory {
  std::string method;              // e.g. "simbody-rk-merson", "ida-index1-projected"
  double accuracy = 0.0;           // requested integrator accuracy (relative tolerance)
  std::vector<double> time;        // output times, s (first 0, last the end time)
  std::vector<Angles> q;           // angles at each output time, rad
  std::vector<Angles> v;           // angular rates at each output time, rad/s
  long steps = 0;                  // integrator steps taken
  long rhs_evaluations = 0;        // right-hand side / residual evaluations (incl. Jacobians)
  long projections = 0;            // state projections onto the constraints (IDA only)
  double max_constraint_error = 0.0;  // max over outputs of |g(q)|_inf, m
  double wall_time = 0.0;          // s, integration only (model building excluded)
  double cpu_time = 0.0;           // s, process CPU time of the same span (robust to load)
};

// Output times 0, T/n, ..., T.
std::vector<double> MakeOutputTimes(double end_time, int intervals);

// Measures wall and CPU time from construction to Stop().
class RunTimer {
 public:
  RunTimer();
  // Writes the elapsed times into run.wall_time and run.cpu_time.
  void Stop(AndrewsTrajectory& run) const;

 private:
  std::chrono::steady_clock::time_point wall_start_;
  std::clock_t cpu_start_;
};

}  // namespace tiplab::validation

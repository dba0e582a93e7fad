#include "validation/andrews_trajectory.h"

namespace tiplab::validation {

std::vector<double> MakeOutputTimes(double end_time, int intervals) {
  std::vector<double> times;
  times.reserve(static_cast<std::size_t>(intervals) + 1);
  for (int k = 0; k <= intervals; ++k) times.push_back(end_time * k / intervals);
  times.back() = end_time;
  return times;
}

RunTimer::RunTimer() : wall_start_(std::chrono::steady_clock::now()), cpu_start_(std::clock()) {}

void RunTimer::Stop(AndrewsTrajectory& run) const {
  run.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  run.cpu_time = static_cast<double>(std::clock() - cpu_start_) / CLOCKS_PER_SEC;
}

}  // namespace tiplab::validation

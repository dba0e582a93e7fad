#include "validation/andrews_trajectory.h"

namespace tiplab::validation {

std::vector<double> MakeOutputTimes(double end_time, int intervals) {
  std::vector<double> times;
  times.reserve(static_cast<std::size_t>(intervals) + 1);
  for (int k = 0; k <= intervals; ++k) times.push_back(end_time * k / intervals);
  times.back() = end_time;
  return times;
}

}  // namespace tiplab::validation

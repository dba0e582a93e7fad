// Result type of kinematic computations that can fail: an unreachable configuration (a law of
// cosines out of range, a cylinder length the mechanism cannot take) or a singular one (the
// mechanism at a toggle, where the angle is not a differentiable function of the input).
// Never NaN: callers check ok() and report why().
#pragma once

#include <string>
#include <utility>

namespace tiplab {

enum class KinStatus { kOk, kUnreachable, kSingular };

template <class T>
struct KinResult {
  KinStatus status = KinStatus::kOk;
  T value{};
  std::string reason;  // empty when ok

  bool ok() const { return status == KinStatus::kOk; }
  static KinResult Ok(T v) { return KinResult{KinStatus::kOk, std::move(v), {}}; }
  static KinResult Fail(KinStatus s, std::string why) { return KinResult{s, T{}, std::move(why)}; }
};

}  // namespace tiplab

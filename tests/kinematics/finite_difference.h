// Central finite differences and their steps, for checking analytic derivatives.
//
// Steps and tolerances (double precision, eps = 2.2e-16), for a function f of an input x with
// natural scale X (metres of stroke, radians, seconds):
//   first derivative  (f(x+h) - f(x-h)) / 2h: truncation h^2 f'''/6, rounding eps f / h; the
//     sum is smallest near h = eps^(1/3) X = 6e-6 X, where both are about eps^(2/3) = 4e-11
//     relative. kFirstDerivativeTol = 1e-7 allows the third derivative to be 1000 times larger
//     than f' / X^2 (steep ends of a stroke) before the check fails spuriously.
//   second derivative (f(x+h) - 2 f(x) + f(x-h)) / h^2: truncation h^2 f''''/12, rounding
//     4 eps f / h^2; best near h = eps^(1/4) X = 1.2e-4 X, both about eps^(1/2) = 1.5e-8
//     relative. kSecondDerivativeTol = 1e-5 leaves the same factor of several hundred.
// Errors are measured normwise: against the largest magnitude of the derivative over the whole
// sweep, since a derivative that crosses zero has no meaningful relative error there.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace tiplab::testing {

constexpr double kFirstDerivativeStep = 6e-6;   // times the input's natural scale
constexpr double kSecondDerivativeStep = 1.2e-4;
constexpr double kFirstDerivativeTol = 1e-7;    // normwise relative
constexpr double kSecondDerivativeTol = 1e-5;

template <class F>
auto CentralFirst(const F& f, double x, double h) {
  return ((f(x + h) - f(x - h)) / (2.0 * h)).eval();
}
template <class F>
auto CentralSecond(const F& f, double x, double h) {
  return ((f(x + h) - 2.0 * f(x) + f(x - h)) / (h * h)).eval();
}
// Scalar versions (a double has no .eval()).
template <class F>
double CentralFirstScalar(const F& f, double x, double h) {
  return (f(x + h) - f(x - h)) / (2.0 * h);
}
template <class F>
double CentralSecondScalar(const F& f, double x, double h) {
  return (f(x + h) - 2.0 * f(x) + f(x - h)) / (h * h);
}

// Collects (analytic, finite-difference) pairs over a sweep and compares them normwise at the end.
class SweepComparison {
 public:
  SweepComparison(std::string what, double tol) : what_(std::move(what)), tol_(tol) {}
  void add(double analytic, double fd, const std::string& where) {
    pairs_.push_back({analytic, fd, where});
  }
  ::testing::AssertionResult check() const {
    double scale = 0;
    for (const auto& p : pairs_) scale = std::max(scale, std::abs(p.fd));
    if (pairs_.empty()) return ::testing::AssertionFailure() << what_ << ": no samples";
    if (!std::isfinite(scale)) return ::testing::AssertionFailure() << what_ << ": non-finite FD";
    for (const auto& p : pairs_) {
      const double err = std::abs(p.analytic - p.fd);
      if (!(err <= tol_ * scale)) {
        std::ostringstream os;
        os.precision(17);
        os << what_ << " at " << p.where << ": analytic " << p.analytic << ", finite difference "
           << p.fd << ", difference " << err << " > " << tol_ << " x " << scale;
        return ::testing::AssertionFailure() << os.str();
      }
    }
    return ::testing::AssertionSuccess();
  }

 private:
  struct Pair {
    double analytic, fd;
    std::string where;
  };
  std::string what_;
  double tol_;
  std::vector<Pair> pairs_;
};

}  // namespace tiplab::testing

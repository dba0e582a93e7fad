#include "dynamics/soil_memory.h"

#include <algorithm>
#include <cmath>

namespace tiplab {

SoilMemory::SoilMemory(double x0, double x1, double tolerance, double c0, double cx)
    : x0_(x0), x1_(x1), tol_(tolerance), facets_{Facet{x0, x1, c0, cx, 0.0}} {}

// g = line - d_max is concave and piecewise linear (affine on each facet), so the set where the
// new line is above the memory is one interval (p, q), found from g's values at the facets'
// ends. There the line becomes a facet; the facets it covered go, those it cuts are clipped.
void SoilMemory::raise(double c0, double cx) {
  const std::size_t n = facets_.size();
  if (n == 0) return;
  std::vector<double> x(n + 1), g(n + 1);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = facets_[i].a;
    g[i] = c0 + cx * x[i] - facets_[i].at(x[i]);
  }
  x[n] = facets_[n - 1].b;
  g[n] = c0 + cx * x[n] - facets_[n - 1].at(x[n]);
  std::size_t first = n + 1, last = 0;
  for (std::size_t i = 0; i <= n; ++i) {
    if (!(g[i] > 0)) continue;
    if (first > n) first = i;
    last = i;
  }
  if (first > n) return;  // nowhere above the memory
  // g is affine between consecutive ends: the crossings by interpolation (g <= 0 < g, exact
  // enough and never outside the interval).
  const double p = first == 0 ? x0_ : x[first - 1] + (x[first] - x[first - 1]) * g[first - 1] /
                                                         (g[first - 1] - g[first]);
  const double q = last == n ? x1_ : x[last] + (x[last + 1] - x[last]) * g[last] /
                                                   (g[last] - g[last + 1]);
  std::vector<Facet> out;
  out.reserve(n + 2);
  // The new facet's deficit bound: what the covered facets may lack, less how far the line
  // rises above them (its least rise on each overlap is at an end: affine there).
  double err = 0;
  for (const Facet& f : facets_) {
    if (f.b <= p || f.a >= q) continue;
    const double lo = std::max(f.a, p), hi = std::min(f.b, q);
    const double rise = std::min(c0 + cx * lo - f.at(lo), c0 + cx * hi - f.at(hi));
    err = std::max(err, f.err - std::max(rise, 0.0));
  }
  bool placed = false;
  for (const Facet& f : facets_) {
    if (f.a < p) {
      Facet left = f;
      left.b = std::min(f.b, p);
      if (left.b > left.a) out.push_back(left);
    }
    if (!placed && f.b > p) {
      if (q > p) out.push_back(Facet{p, q, c0, cx, err});
      placed = true;
    }
    if (f.b > q) {
      Facet right = f;
      right.a = std::max(f.a, q);
      if (right.b > right.a) out.push_back(right);
    }
  }
  if (!placed && q > p) out.push_back(Facet{p, q, c0, cx, err});
  facets_.swap(out);
  merge();
}

// One pass over the facets: each is dropped when the envelope of the others lies below it by
// less than the tolerance minus what earlier drops there may already have cost (its `err`);
// its neighbours then extend over its interval and take the larger bound.
void SoilMemory::merge() {
  if (!(tol_ > 0)) return;
  std::size_t i = 0;
  while (i < facets_.size() && facets_.size() > 1) {
    const std::size_t n = facets_.size();
    Facet& f = facets_[i];
    double drop = 0, xs = 0;
    if (i == 0) {
      drop = f.at(x0_) - facets_[1].at(x0_);
    } else if (i == n - 1) {
      drop = f.at(x1_) - facets_[n - 2].at(x1_);
    } else {
      const Facet &l = facets_[i - 1], &r = facets_[i + 1];
      const double ds = r.cx - l.cx;
      if (!(ds > 0)) {
        ++i;
        continue;
      }
      xs = std::clamp((l.c0 - r.c0) / ds, f.a, f.b);
      drop = std::max(f.at(xs) - l.at(xs), f.at(xs) - r.at(xs));
    }
    const double cost = f.err + std::max(drop, 0.0);
    if (!(cost < tol_)) {
      ++i;
      continue;
    }
    if (i == 0) {
      facets_[1].a = x0_;
      facets_[1].err = std::max(facets_[1].err, cost);
    } else if (i == n - 1) {
      facets_[n - 2].b = x1_;
      facets_[n - 2].err = std::max(facets_[n - 2].err, cost);
    } else {
      facets_[i - 1].b = xs;
      facets_[i + 1].a = xs;
      facets_[i - 1].err = std::max(facets_[i - 1].err, cost);
      facets_[i + 1].err = std::max(facets_[i + 1].err, cost);
    }
    facets_.erase(facets_.begin() + static_cast<std::ptrdiff_t>(i));
  }
}

double SoilMemory::at(double x) const {
  if (facets_.empty()) return 0.0;
  const auto it = std::lower_bound(facets_.begin(), facets_.end(), x,
                                   [](const Facet& f, double v) { return f.b < v; });
  return (it == facets_.end() ? facets_.back() : *it).at(x);
}

}  // namespace tiplab

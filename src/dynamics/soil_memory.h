// The memory of a plastic soil under one rigid track (no Simbody types): the largest sinkage
// d_max(x) the track has pressed into the ground along its centre line, x in U's track plane
// [m], over the track's extent [x0, x1]. A rigid track's sinkage profile is affine in x, so the
// memory is the upper envelope of the profiles pressed in: convex and piecewise linear. It is
// stored exactly as that envelope (facets: one line each on an interval, in order of x, with
// increasing slopes), raised by max(d_max, d) with each new profile.
//
// Merging (tolerance > 0; 0, the default, keeps the envelope exact): a facet is dropped when
// dropping it lowers the envelope by less than `tolerance` [m], counting what earlier drops in
// that place may already have cost: each facet carries a bound `err` on how far the stored
// envelope may lie below the true one on its interval, and a drop is made only while that bound
// stays below the tolerance. So the stored memory is never above the true envelope and never
// more than `tolerance` below it. The bound is conservative (a facet takes the larger bound of
// the facets it covers or absorbs), so a rut swept in one direction merges little.
#pragma once

#include <vector>

namespace tiplab {

class SoilMemory {
 public:
  struct Facet {
    double a, b;     // interval [a, b] along x [m]
    double c0, cx;   // d_max = c0 + cx x on it [m]
    double err = 0;  // bound on (true envelope - stored) on [a, b] [m], < tolerance
    double at(double x) const { return c0 + cx * x; }
  };

  SoilMemory() = default;
  // Memory over [x0, x1] equal to the profile c0 + cx x.
  SoilMemory(double x0, double x1, double tolerance, double c0, double cx);

  // d_max = max(d_max, c0 + cx x) on [x0, x1], then merging below the tolerance.
  void raise(double c0, double cx);
  double at(double x) const;
  const std::vector<Facet>& facets() const { return facets_; }
  double tolerance() const { return tol_; }

 private:
  void merge();

  double x0_ = 0, x1_ = 0, tol_ = 0;
  std::vector<Facet> facets_;
};

}  // namespace tiplab

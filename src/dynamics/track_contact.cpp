#include "dynamics/track_contact.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <stdexcept>
#include <string>

namespace tiplab {
namespace {

using Point = Eigen::Vector2d;

// A convex polygon in U's track plane, on the stack: the patch integral runs in every force
// evaluation, and a heap vector per clip was a quarter of a soil run (callgrind,
// docs/performance.md). A rectangle clipped by a half-plane gains at most one vertex, and the
// integral clips one at most four times (8 vertices); the capacity leaves room for rounding
// on nearly degenerate polygons, and running out is an error, never a truncation.
class Polygon {
 public:
  Polygon() = default;
  Polygon(std::initializer_list<Point> points) {
    for (const Point& p : points) push_back(p);
  }
  void push_back(const Point& p) {
    if (n_ == kCapacity) ThrowFull();
    v_[n_++] = p;
  }
  std::size_t size() const { return n_; }
  const Point& operator[](std::size_t i) const { return v_[i]; }
  const Point* begin() const { return v_.data(); }
  const Point* end() const { return v_.data() + n_; }

 private:
  static constexpr std::size_t kCapacity = 16;
  // Out of line: the hot push_back stays small.
  [[noreturn]] static void ThrowFull() {
    throw std::logic_error("track contact: a clipped polygon exceeds " +
                           std::to_string(kCapacity) + " vertices");
  }
  std::array<Point, kCapacity> v_;
  std::size_t n_ = 0;
};

// Gauss-Legendre rules on [0, 1]: m = 3 (exact to degree 5) and m = 5 (degree 9).
struct Rule {
  int m;
  double x[5], w[5];
};
const Rule kGauss3{3,
                   {0.5 - 0.5 * 0.7745966692414834, 0.5, 0.5 + 0.5 * 0.7745966692414834},
                   {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0}};
const Rule kGauss5{5,
                   {0.5 - 0.5 * 0.9061798459386640, 0.5 - 0.5 * 0.5384693101056831, 0.5,
                    0.5 + 0.5 * 0.5384693101056831, 0.5 + 0.5 * 0.9061798459386640},
                   {0.5 * 0.2369268850561891, 0.5 * 0.4786286704993665, 0.5 * 0.5688888888888889,
                    0.5 * 0.4786286704993665, 0.5 * 0.2369268850561891}};

// Keeps the part of a convex polygon where c0 + cx x + cy y > 0, or >= 0 when `closed` (so that
// of two complementary clips one keeps a polygon lying on the line) (Sutherland-Hodgman).
Polygon Clip(const Polygon& in, double c0, double cx, double cy, bool closed = false) {
  Polygon out;
  const std::size_t n = in.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point& a = in[i];
    const Point& b = in[(i + 1) % n];
    const double fa = c0 + cx * a.x() + cy * a.y();
    const double fb = c0 + cx * b.x() + cy * b.y();
    const bool ina = closed ? fa >= 0 : fa > 0, inb = closed ? fb >= 0 : fb > 0;
    if (ina) out.push_back(a);
    if (ina != inb) out.push_back(a + fa / (fa - fb) * (b - a));
  }
  return out;
}

double PolygonArea(const Polygon& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point& u = p[i];
    const Point& v = p[(i + 1) % p.size()];
    a += u.x() * v.y() - v.x() * u.y();
  }
  return 0.5 * std::abs(a);
}

// Integrates f(x, y) over a convex polygon: a fan of triangles from vertex 0, each mapped from
// the unit square by the collapsed (Duffy) map P = A + s (B - A) + s t (C - B), |J| = 2 A_T s.
template <class F>
void IntegratePolygon(const Polygon& p, const Rule& r, F&& f) {
  for (std::size_t i = 1; i + 1 < p.size(); ++i) {
    const Point& a = p[0];
    const Point ab = p[i] - a, bc = p[i + 1] - p[i];
    const double two_area = std::abs(ab.x() * bc.y() - ab.y() * bc.x());
    if (two_area == 0) continue;
    for (int is = 0; is < r.m; ++is) {
      const double s = r.x[is];
      for (int it = 0; it < r.m; ++it) {
        const double t = r.x[it];
        const Point q = a + s * ab + s * t * bc;
        f(q.x(), q.y(), r.w[is] * r.w[it] * two_area * s);
      }
    }
  }
}

}  // namespace

TrackContact::TrackContact(const Undercarriage& uc, const GroundParams& g,
                           const ContactSwitches& sw)
    : length_(uc.track_length), width_(uc.shoe_width), gauge_(uc.gauge),
      rows_(uc.contact_points_along), across_(uc.contact_points_across),
      sections_(uc.contact_sections), patch_(uc.contact_formulation != "grid"),
      envelope_(uc.soil_memory != "nodes"), memory_tol_(uc.soil_memory_tolerance), sw_(sw),
      law_(MakeContactLaw(g, sw)), friction_(g.friction) {
  // Trapezoidal grid (also the readout points of the patch): points on the rectangle's edges
  // carry half (corners a quarter) of an interior point's area.
  const int nx = rows_, ny = across_;
  for (int track = 0; track < 2; ++track) {
    const double yc = (track == 0 ? -0.5 : 0.5) * gauge_;
    for (int i = 0; i < nx; ++i) {
      const double x = -0.5 * length_ + length_ * i / (nx - 1);
      const double wx = length_ / (nx - 1) * (i == 0 || i == nx - 1 ? 0.5 : 1.0);
      for (int k = 0; k < ny; ++k) {
        double yk = yc, wy = width_;
        if (ny > 1) {
          yk = yc - 0.5 * width_ + width_ * k / (ny - 1);
          wy = width_ / (ny - 1) * (k == 0 || k == ny - 1 ? 0.5 : 1.0);
        }
        grid_[track].push_back(GridPoint{x, yk, wx * wy});
        readout_points_.push_back(ReadoutPoint{x, yk, wx * wy, track, i});
      }
    }
  }
  const int nodes = patch_ ? sections_ + 1 : rows_;
  for (int i = 0; i < nodes; ++i) node_x_.push_back(-0.5 * length_ + length_ * i / (nodes - 1));
}

void TrackContact::sinkageFields(const UndercarriageMotion& m, Affine* d, Affine* dr) const {
  // A point (x, y) of U's track plane is at r = R_GU (x, y, 0) from U's origin; d = -z_G and
  // d' = -(v_o + w x r)_z, with (w x r)_z = w_x r_y - w_y r_x.
  const Eigen::Matrix3d& R_GU = m.R_GU;
  d->c0 = -m.p_GUo.z();
  d->cx = -R_GU(2, 0);
  d->cy = -R_GU(2, 1);
  const Eigen::Vector3d& w_GU = m.w_GU;
  dr->c0 = -m.v_GUo.z();
  dr->cx = -w_GU.x() * R_GU(1, 0) + w_GU.y() * R_GU(0, 0);
  dr->cy = -w_GU.x() * R_GU(1, 1) + w_GU.y() * R_GU(0, 1);
}

// The memory d_max(x) along a track's centre line is the largest of the affine sinkage profiles
// the track has pressed into the ground, so it is convex in x, and a rut pressed by rocking is
// piecewise linear with a kink at each pivot. Between nodes i and i + 1 it is reconstructed as
// the larger of the neighbouring segments' secants extended into the segment (exact for a
// piecewise-linear memory with at most one kink per segment: the chord would overestimate
// such a kink by up to h times the change of slope / 4, which the stiff elastic branch turns
// into a pressure error of order one over the segment), and never above the chord (which bounds
// a convex function). The two end segments have one neighbour only and use the chord.
int TrackContact::memoryPieces(int track, int seg, const double* mem, MemoryPiece* out) const {
  const int n = static_cast<int>(node_x_.size());
  const double* z = mem + track * n;
  const double h = node_x_[1] - node_x_[0];
  const double xa = node_x_[seg], xb = node_x_[seg + 1];
  struct Line {
    double c0, cx;  // value c0 + cx x [m]
    double at(double x) const { return c0 + cx * x; }
  };
  const auto through = [&](int i) {  // the secant of segment i, i.e. of nodes i and i + 1
    const double s = kMemoryScale * (z[i + 1] - z[i]) / h;
    return Line{kMemoryScale * z[i] - s * node_x_[i], s};
  };
  const Line chord = through(seg);
  Line lines[3] = {chord, chord, chord};
  int count = 1;
  if (seg >= 1 && seg + 2 <= n - 1) {
    lines[count++] = through(seg - 1);
    lines[count++] = through(seg + 1);
  }
  const auto value = [&](double x) {
    if (count == 1) return chord.at(x);
    return std::min(chord.at(x), std::max(lines[1].at(x), lines[2].at(x)));
  };
  // Breakpoints: where any two lines cross inside the segment.
  std::array<double, 5> cut = {xa, xb, xb, xb, xb};  // 2 ends + at most 3 crossings
  int cuts = 2;
  for (int i = 0; i < count; ++i) {
    for (int j = i + 1; j < count; ++j) {
      const double ds = lines[i].cx - lines[j].cx;
      if (ds == 0) continue;
      const double x = (lines[j].c0 - lines[i].c0) / ds;
      if (x > xa && x < xb && cuts < static_cast<int>(cut.size())) cut[cuts++] = x;
    }
  }
  // Insertion sort (a handful of values; std::sort on a short std::array trips GCC 12's
  // -Warray-bounds).
  for (int i = 1; i < cuts; ++i) {
    for (int j = i; j > 0 && cut[j - 1] > cut[j]; --j) std::swap(cut[j - 1], cut[j]);
  }
  int pieces = 0;
  for (int i = 0; i + 1 < cuts; ++i) {
    const double a = cut[i], b = cut[i + 1];
    if (!(b > a)) continue;
    const double fa = value(a), fb = value(b);
    const double slope = (fb - fa) / (b - a);
    out[pieces++] = MemoryPiece{a, b, fa - slope * a, slope};
  }
  return pieces;
}

double TrackContact::memoryAt(int track, double x, const double* mem, const Envelopes* env) const {
  if (env != nullptr) return (*env)[track].at(x);
  if (mem == nullptr) return 0.0;
  const int n = static_cast<int>(node_x_.size());
  const double u = (x - node_x_[0]) / (node_x_[n - 1] - node_x_[0]) * (n - 1);
  const int seg = std::clamp(static_cast<int>(std::floor(u)), 0, n - 2);
  MemoryPiece piece[kMaxPieces];
  const int pieces = memoryPieces(track, seg, mem, piece);
  const double xc = std::clamp(x, node_x_[seg], node_x_[seg + 1]);
  for (int i = 0; i < pieces; ++i) {
    if (xc <= piece[i].b || i == pieces - 1) return piece[i].c0 + piece[i].cx * xc;
  }
  return 0.0;
}

TrackContact::Moments TrackContact::integratePatch(int track, const Affine& d, const Affine& dr,
                                                   const double* mem, const Envelopes* env) const {
  Moments mo;
  const double yc = (track == 0 ? -0.5 : 0.5) * gauge_;
  const double y0 = yc - 0.5 * width_, y1 = yc + 0.5 * width_;
  const double c = law_->damping();
  const Rule& rule = law_->isLinear() ? kGauss3 : kGauss5;
  // Adds the integral over a polygon on which the memory is d_max = m0 + mx x.
  const auto add = [&](const Polygon& p, double m0, double mx) {
    if (p.size() < 3) return;
    mo.area += PolygonArea(p);
    for (const Point& v : p) {
      mo.x_min = std::min(mo.x_min, v.x());
      mo.x_max = std::max(mo.x_max, v.x());
    }
    IntegratePolygon(p, rule, [&](double x, double y, double w) {
      const double pr = w * law_->pressure(d.at(x, y), dr.at(x, y), m0 + mx * x);
      mo.p += pr;
      mo.px += pr * x;
      mo.py += pr * y;
    });
  };
  // The loaded part of the rectangle [x0, x1] x [y0, y1]: d > 0 and the Hunt-Crossley factor > 0.
  const auto loaded = [&](double x0, double x1) {
    Polygon p = Clip({Point(x0, y0), Point(x1, y0), Point(x1, y1), Point(x0, y1)}, d.c0, d.cx, d.cy);
    if (c > 0 && p.size() >= 3) {
      p = Clip(p, 1.0 + 1.5 * c * dr.c0, 1.5 * c * dr.cx, 1.5 * c * dr.cy);
    }
    return p;
  };
  const double ku = law_->unloadingStiffness();
  // A plastic law's pressure has a kink where loading turns into reloading (d = d_max) and
  // where the elastic branch reaches zero: each piece of affine memory is split along both
  // lines, so that every polygon integrated has a smooth integrand.
  const auto add_piece = [&](const MemoryPiece& q) {
    const Polygon p = loaded(q.a, q.b);
    if (p.size() < 3) return;
    // Virgin loading where d - d_max > 0 (both affine on the piece).
    add(Clip(p, d.c0 - q.c0, d.cx - q.cx, d.cy, true), q.c0, q.cx);
    // Elastic branch where d_max - d > 0, loaded while d - d_max + p(d_max) / K_u > 0; the
    // last term is linear between the piece's ends (the error: its curvature over the piece).
    const Polygon e = Clip(p, q.c0 - d.c0, q.cx - d.cx, -d.cy);
    if (e.size() < 3) return;
    const double ma = q.c0 + q.cx * q.a, mb = q.c0 + q.cx * q.b;
    const double la = law_->pressure(ma, 0.0, ma) / ku, lb = law_->pressure(mb, 0.0, mb) / ku;
    const double ls = (lb - la) / (q.b - q.a);
    add(Clip(e, d.c0 - q.c0 + la - ls * q.a, d.cx - q.cx + ls, d.cy), q.c0, q.cx);
  };
  const bool plastic = (mem != nullptr || env != nullptr) && ku > 0;
  for (int j = 0; j < sections_; ++j) {
    const double x0 = -0.5 * length_ + length_ * j / sections_;
    const double x1 = -0.5 * length_ + length_ * (j + 1) / sections_;
    if (!plastic) {
      add(loaded(x0, x1), 0.0, 0.0);
    } else if (env != nullptr) {
      // The envelope's facets within the section, each one affine piece.
      for (const SoilMemory::Facet& f : (*env)[track].facets()) {
        const double a = std::max(f.a, x0), b = std::min(f.b, x1);
        if (b > a) add_piece(MemoryPiece{a, b, f.c0, f.cx});
      }
    } else {
      MemoryPiece piece[kMaxPieces];
      const int pieces = memoryPieces(track, j, mem, piece);
      for (int i = 0; i < pieces; ++i) add_piece(piece[i]);
    }
  }
  return mo;
}

TrackContact::Moments TrackContact::sumGrid(int track, const Affine& d, const Affine& dr,
                                            const double* mem, const Envelopes* env) const {
  Moments mo;
  for (const GridPoint& g : grid_[track]) {
    const double pr = law_->pressure(d.at(g.x, g.y), dr.at(g.x, g.y), memoryAt(track, g.x, mem, env));
    if (!(pr > 0)) continue;
    mo.p += pr * g.area;
    mo.px += pr * g.area * g.x;
    mo.py += pr * g.area * g.y;
    mo.area += g.area;
    mo.x_min = std::min(mo.x_min, g.x);
    mo.x_max = std::max(mo.x_max, g.x);
  }
  return mo;
}

ContactWrench TrackContact::calcWrench(const UndercarriageMotion& m, const double* z,
                                       const Envelopes* envelopes) const {
  Affine d, dr;
  sinkageFields(m, &d, &dr);
  const double* mem = memoryCount() > 0 ? z : nullptr;
  const Envelopes* env = envelopeMemory() ? envelopes : nullptr;
  const double* bristle = frictionCount() > 0 ? z + memoryCount() : nullptr;
  ContactWrench w;
  for (int k = 0; k < 2; ++k) {
    const Moments mo = patch_ ? integratePatch(k, d, dr, mem, env) : sumGrid(k, d, dr, mem, env);
    TrackLoad& t = w.track[k];
    t.normal = mo.p;
    t.cop_U = mo.p > 0 ? Eigen::Vector2d(mo.px / mo.p, mo.py / mo.p)
                       : Eigen::Vector2d(0.0, (k == 0 ? -0.5 : 0.5) * gauge_);
    t.loaded_area = mo.p > 0 ? mo.area : 0.0;
    t.x_min = mo.p > 0 ? mo.x_min : 0.0;
    t.x_max = mo.p > 0 ? mo.x_max : 0.0;
    // The normal load and the friction act at U's point C under the track's centre of pressure.
    const Eigen::Vector3d p_UoC_G = m.R_GU * Eigen::Vector3d(t.cop_U.x(), t.cop_U.y(), 0.0);
    const Eigen::Vector3d v_GC = m.v_GUo + m.w_GU.cross(p_UoC_G);
    t.slip_G = v_GC.head<2>();
    if (sw_.friction) {
      const double cap = friction_.capacity(t.normal, t.loaded_area);
      t.friction_G = friction_.force(cap, t.slip_G, bristle ? bristle + 2 * k : nullptr);
    }
    const Eigen::Vector3d f(t.friction_G.x(), t.friction_G.y(), t.normal);
    w.f_G += f;
    w.m_Uo_G += p_UoC_G.cross(f);
  }
  return w;
}

void TrackContact::calcRates(const UndercarriageMotion& m, const ContactWrench& w,
                             const double* z, double* zdot) const {
  const int nm = memoryCount();
  if (nm > 0) {
    Affine d, dr;
    sinkageFields(m, &d, &dr);
    const int n = static_cast<int>(node_x_.size());
    for (int k = 0; k < 2; ++k) {
      const double yc = (k == 0 ? -0.5 : 0.5) * gauge_;
      for (int i = 0; i < n; ++i) {
        const double dd = d.at(node_x_[i], yc), rate = dr.at(node_x_[i], yc);
        // Plastic loading moves the largest sinkage with the track; elastic states keep it.
        zdot[k * n + i] = dd >= kMemoryScale * z[k * n + i] && rate > 0 ? rate / kMemoryScale : 0.0;
      }
    }
  }
  if (frictionCount() > 0) {
    for (int k = 0; k < 2; ++k) {
      const Eigen::Vector2d r = friction_.rate(w.track[k].slip_G, z + nm + 2 * k);
      zdot[nm + 2 * k] = r.x();
      zdot[nm + 2 * k + 1] = r.y();
    }
  }
}

void TrackContact::initialStates(const UndercarriageMotion& m, double* z) const {
  Affine d, dr;
  sinkageFields(m, &d, &dr);
  const int n = static_cast<int>(node_x_.size());
  for (int k = 0; k < 2 && memoryCount() > 0; ++k) {
    const double yc = (k == 0 ? -0.5 : 0.5) * gauge_;
    for (int i = 0; i < n; ++i) z[k * n + i] = std::max(0.0, d.at(node_x_[i], yc)) / kMemoryScale;
  }
  for (int i = 0; i < frictionCount(); ++i) z[memoryCount() + i] = 0.0;
}

TrackContact::Envelopes TrackContact::initialEnvelopes(const UndercarriageMotion& m) const {
  Affine d, dr;
  sinkageFields(m, &d, &dr);
  Envelopes env;
  for (int k = 0; k < 2; ++k) {
    const double yc = (k == 0 ? -0.5 : 0.5) * gauge_;
    env[k] = SoilMemory(-0.5 * length_, 0.5 * length_, memory_tol_, d.c0 + d.cy * yc, d.cx);
  }
  return env;
}

void TrackContact::raiseEnvelopes(const UndercarriageMotion& m, Envelopes* env) const {
  Affine d, dr;
  sinkageFields(m, &d, &dr);
  for (int k = 0; k < 2; ++k) {
    const double yc = (k == 0 ? -0.5 : 0.5) * gauge_;
    (*env)[k].raise(d.c0 + d.cy * yc, d.cx);  // the centre line's profile d(x, yc)
  }
}

double TrackContact::calcEnergy(const UndercarriageMotion& m, const double* z,
                                const Envelopes* env) const {
  double e = 0;
  if (z != nullptr && frictionCount() > 0) {
    const ContactWrench w = calcWrench(m, z, env);
    for (int k = 0; k < 2; ++k) {
      const double* b = z + memoryCount() + 2 * k;
      e += friction_.capacity(w.track[k].normal, w.track[k].loaded_area) *
           (b[0] * b[0] + b[1] * b[1]) / (2.0 * friction_.stictionLength());
    }
  }
  if (law_->hasMemory()) return e;
  Affine d, dr;
  sinkageFields(m, &d, &dr);
  for (int k = 0; k < 2; ++k) {
    if (!patch_) {
      for (const GridPoint& g : grid_[k]) e += g.area * law_->energyDensity(d.at(g.x, g.y));
      continue;
    }
    const double yc = (k == 0 ? -0.5 : 0.5) * gauge_;
    const double y0 = yc - 0.5 * width_, y1 = yc + 0.5 * width_;
    for (int j = 0; j < sections_; ++j) {
      const double x0 = -0.5 * length_ + length_ * j / sections_;
      const double x1 = -0.5 * length_ + length_ * (j + 1) / sections_;
      const Polygon p =
          Clip({Point(x0, y0), Point(x1, y0), Point(x1, y1), Point(x0, y1)}, d.c0, d.cx, d.cy);
      if (p.size() < 3) continue;
      IntegratePolygon(p, law_->isLinear() ? kGauss3 : kGauss5, [&](double x, double y, double w) {
        e += w * law_->energyDensity(d.at(x, y));
      });
    }
  }
  return e;
}

ContactReadout TrackContact::readout(const UndercarriageMotion& m, const double* z,
                                     const Envelopes* envelopes) const {
  Affine d, dr;
  sinkageFields(m, &d, &dr);
  const double* mem = memoryCount() > 0 ? z : nullptr;
  const Envelopes* env = envelopeMemory() ? envelopes : nullptr;
  ContactReadout out;
  for (int k = 0; k < 2; ++k) {
    for (std::size_t i = 0; i < grid_[k].size(); ++i) {
      const GridPoint& g = grid_[k][i];
      const double p = law_->pressure(d.at(g.x, g.y), dr.at(g.x, g.y), memoryAt(k, g.x, mem, env));
      out.point_normal.push_back(p * g.area);
      if (!(p > 0)) continue;
      ++out.points_in_contact;
      const int row = static_cast<int>(i) / across_;
      if (out.first_loaded_row < 0 || row < out.first_loaded_row) out.first_loaded_row = row;
      out.last_loaded_row = std::max(out.last_loaded_row, row);
    }
  }
  return out;
}

double TrackContact::calcStaticSinkage(double weight) const {
  return law_->calcStaticSinkage(weight / (2.0 * length_ * width_));
}

}  // namespace tiplab

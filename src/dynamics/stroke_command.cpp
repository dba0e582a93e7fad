#include "dynamics/stroke_command.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace tiplab {
namespace {

// Quintic smoothstep S(u) = 10u^3 - 15u^4 + 6u^5 on [0, 1] and its derivative.
double Smoothstep(double u) { return u * u * u * (10 + u * (-15 + 6 * u)); }
double SmoothstepSlope(double u) { return 30 * u * u * (1 - u) * (1 - u); }

class Sinusoid final : public StrokeCommand {
 public:
  Sinusoid(double a, double f, double phase, double fade)
      : a_(a), w_(2 * M_PI * f), phase_(phase), fade_(fade) {
    fade_stroke_ = fade_ > 0 ? FadeIntegral(fade_) : 0.0;
  }
  StrokeSample at(double t) const override {
    if (t <= 0) return {};
    const double arg = w_ * t + phase_;
    const double v = a_ * std::sin(arg), dv = a_ * w_ * std::cos(arg);
    if (t < fade_) {
      // Faded in: v S(t/T); its acceleration is continuous at t = 0 (the stroke is C2).
      const double u = t / fade_;
      return {FadeIntegral(t), v * Smoothstep(u), dv * Smoothstep(u) + v * SmoothstepSlope(u) / fade_};
    }
    // After the fade: s = s(T) + a / w (cos(w T + phase) - cos(w t + phase)).
    const double start = w_ * fade_ + phase_;
    return {fade_stroke_ + a_ / w_ * (std::cos(start) - std::cos(arg)), v, dv};
  }
  std::string describe() const override {
    std::ostringstream os;
    os << "sinusoid " << a_ << " m/s at " << w_ / (2 * M_PI) << " Hz, phase " << phase_
       << " rad, fade-in " << fade_ << " s";
    return os.str();
  }

 private:
  // integral_0^t a sin(w u + phase) S(u / T) du by 8-point Gauss-Legendre on 32 panels: the
  // integrand is smooth (a polynomial times a sine), so this is exact to rounding.
  double FadeIntegral(double t) const {
    static const double x[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                0.9602898564975363};
    static const double wgt[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                  0.1012285362903763};
    const int panels = 32;
    const double h = t / panels;
    double sum = 0;
    for (int p = 0; p < panels; ++p) {
      const double mid = (p + 0.5) * h;
      for (int k = 0; k < 4; ++k) {
        for (double sgn : {-1.0, 1.0}) {
          const double u = mid + sgn * x[k] * 0.5 * h;
          sum += wgt[k] * a_ * std::sin(w_ * u + phase_) * Smoothstep(u / fade_);
        }
      }
    }
    return sum * 0.5 * h;
  }
  double a_, w_, phase_, fade_, fade_stroke_ = 0;
};

class Hold final : public StrokeCommand {
 public:
  StrokeSample at(double) const override { return {}; }
  std::string describe() const override { return "hold"; }
};

// Piecewise velocity segments v(t) on [t_i, t_{i+1}] with exact integrals; subclasses give the
// shape on one segment as a function of the normalised time u in [0, 1].
class Piecewise : public StrokeCommand {
 public:
  Piecewise(std::vector<double> t, std::vector<double> v) : t_(std::move(t)), v_(std::move(v)) {
    cumulative_.assign(t_.size(), 0.0);
  }
  StrokeSample at(double t) const override {
    if (t <= 0 || t <= t_.front()) return {};
    if (t >= t_.back()) {
      const double s_end = cumulative_.back();
      return {s_end + v_.back() * (t - t_.back()), v_.back(), 0.0};
    }
    std::size_t i = 0;
    while (t >= t_[i + 1]) ++i;  // few knots; a linear scan is fine
    const double h = t_[i + 1] - t_[i];
    const double u = (t - t_[i]) / h;
    double v, dv_du, integral_u;
    segment(i, u, &v, &dv_du, &integral_u);
    return {cumulative_[i] + h * integral_u, v, dv_du / h};
  }

 protected:
  // v(u), dv/du and integral_0^u v du' on segment i.
  virtual void segment(std::size_t i, double u, double* v, double* dv_du, double* iv) const = 0;
  void accumulate() {
    for (std::size_t i = 0; i + 1 < t_.size(); ++i) {
      double v, dv, iv;
      segment(i, 1.0, &v, &dv, &iv);
      cumulative_[i + 1] = cumulative_[i] + (t_[i + 1] - t_[i]) * iv;
    }
  }
  std::vector<double> t_, v_, cumulative_;
};

class Ramp final : public Piecewise {
 public:
  Ramp(std::vector<double> t, std::vector<double> v) : Piecewise(std::move(t), std::move(v)) {
    accumulate();
  }
  std::string describe() const override { return "ramp with " + std::to_string(t_.size()) + " knots"; }

 protected:
  void segment(std::size_t i, double u, double* v, double* dv, double* iv) const override {
    // Quintic smoothstep S(u) = 6u^5 - 15u^4 + 10u^3; integral = u^6 - 3u^5 + 2.5u^4.
    const double dvk = v_[i + 1] - v_[i];
    const double s = Smoothstep(u);
    const double ds = SmoothstepSlope(u);
    const double is = u * u * u * u * (2.5 + u * (-3 + u));
    *v = v_[i] + dvk * s;
    *dv = dvk * ds;
    *iv = v_[i] * u + dvk * is;
  }
};

class Series final : public Piecewise {
 public:
  Series(std::vector<double> t, std::vector<double> v) : Piecewise(std::move(t), std::move(v)) {
    // Catmull-Rom slopes dv/dt (one-sided at the ends).
    const std::size_t n = t_.size();
    slope_.assign(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 == n ? n - 1 : i + 1;
      slope_[i] = (v_[b] - v_[a]) / (t_[b] - t_[a]);
    }
    accumulate();
  }
  std::string describe() const override {
    return "time series of " + std::to_string(t_.size()) + " samples";
  }

 protected:
  void segment(std::size_t i, double u, double* v, double* dv, double* iv) const override {
    const double h = t_[i + 1] - t_[i];
    const double p0 = v_[i], p1 = v_[i + 1], m0 = slope_[i] * h, m1 = slope_[i + 1] * h;
    // Hermite basis and their integrals from 0 to u.
    const double u2 = u * u, u3 = u2 * u, u4 = u3 * u;
    const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2,
                 h11 = u3 - u2;
    const double d00 = 6 * u2 - 6 * u, d10 = 3 * u2 - 4 * u + 1, d01 = -6 * u2 + 6 * u,
                 d11 = 3 * u2 - 2 * u;
    const double i00 = 0.5 * u4 - u3 + u, i10 = 0.25 * u4 - 2.0 / 3.0 * u3 + 0.5 * u2,
                 i01 = -0.5 * u4 + u3, i11 = 0.25 * u4 - u3 / 3.0;
    *v = h00 * p0 + h10 * m0 + h01 * p1 + h11 * m1;
    *dv = d00 * p0 + d10 * m0 + d01 * p1 + d11 * m1;
    *iv = i00 * p0 + i10 * m0 + i01 * p1 + i11 * m1;
  }

 private:
  std::vector<double> slope_;
};

void CheckKnots(const YamlValue& where, const std::vector<double>& t) {
  if (t.size() < 2) where.fail("needs at least two samples");
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (!(t[i] > t[i - 1])) where.fail("times must increase strictly");
  }
  if (t.front() < 0) where.fail("times must not be negative");
}

}  // namespace

std::unique_ptr<StrokeCommand> MakeSinusoidCommand(double amplitude, double frequency_hz,
                                                   double phase, double fade_in) {
  return std::make_unique<Sinusoid>(amplitude, frequency_hz, phase, fade_in);
}
std::unique_ptr<StrokeCommand> MakeRampCommand(std::vector<double> t, std::vector<double> v) {
  return std::make_unique<Ramp>(std::move(t), std::move(v));
}
std::unique_ptr<StrokeCommand> MakeSeriesCommand(std::vector<double> t, std::vector<double> v) {
  return std::make_unique<Series>(std::move(t), std::move(v));
}
std::unique_ptr<StrokeCommand> MakeHoldCommand() { return std::make_unique<Hold>(); }

std::unique_ptr<StrokeCommand> ReadStrokeCommand(const YamlMap& m) {
  const std::string type = m.getChoice("type", {"sinusoid", "ramp", "timeseries", "hold"});
  std::unique_ptr<StrokeCommand> out;
  if (type == "sinusoid") {
    const double a = m.getDouble("amplitude");
    const double f = m.getPositive("frequency");
    const double ph = m.getAngleDeg("phase_deg");
    const double fade = m.has("fade_in") ? m.getNonNegative("fade_in") : 0.0;
    out = MakeSinusoidCommand(a, f, ph, fade);
  } else if (type == "ramp") {
    const YamlSeq knots = m.getSeq("knots");
    std::vector<double> t, v;
    for (std::size_t i = 0; i < knots.size(); ++i) {
      const YamlSeq kv = knots.at(i).asSeq();
      if (kv.size() != 2) kv.fail("each knot is [time, velocity]");
      t.push_back(kv.at(0).asDouble());
      v.push_back(kv.at(1).asDouble());
    }
    CheckKnots(m.get("knots"), t);
    out = MakeRampCommand(std::move(t), std::move(v));
  } else if (type == "timeseries") {
    const YamlValue fv = m.get("file");
    std::string path = fv.asString();
    const std::string& yaml_file = fv.location().file;
    if (!path.empty() && path[0] != '/' && yaml_file.find('/') != std::string::npos) {
      path = yaml_file.substr(0, yaml_file.rfind('/') + 1) + path;
    }
    std::ifstream in(path);
    if (!in) fv.fail("cannot open " + path);
    std::vector<double> t, v;
    std::string line;
    int line_no = 0;
    while (std::getline(in, line)) {
      ++line_no;
      if (line.empty() || line[0] == '#' || (line_no == 1 && line.find_first_of("tT") == 0)) continue;
      std::istringstream ls(line);
      double a, b;
      char comma;
      if (!(ls >> a >> comma >> b) || comma != ',' || !std::isfinite(a) || !std::isfinite(b)) {
        throw InputError(SourceLocation{path, line_no, 1}, "", "expected 't, v' with finite numbers");
      }
      t.push_back(a);
      v.push_back(b);
    }
    CheckKnots(fv, t);
    out = MakeSeriesCommand(std::move(t), std::move(v));
  } else {
    out = MakeHoldCommand();
  }
  m.finish();
  return out;
}

}  // namespace tiplab

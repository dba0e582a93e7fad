// A plastic soil as Chrono's SCM models it: virgin loading follows Bekker, p = k d^n with
// k = k_c / b + k_phi, and is permanent; below the largest sinkage d_max reached at a place the
// soil unloads and reloads elastically, p = k d_max^n - K_u (d_max - d), down to zero (the
// track then leaves its rut). Both branches carry the Hunt-Crossley factor (1 + 1.5 c d').
#include <cmath>

#include "dynamics/contact_law.h"

namespace tiplab {
namespace {

class PlasticSoilLaw final : public ContactLaw {
 public:
  PlasticSoilLaw(const GroundParams& g, const ContactSwitches& sw)
      : k_(g.stiffness), n_(g.exponent), ku_(g.unloading_stiffness),
        c_(sw.damping ? g.damping : 0.0) {}
  const char* name() const override { return "plastic_soil"; }
  double pressure(double d, double d_rate, double d_max) const override {
    if (!(d > 0)) return 0.0;
    const double elastic = d >= d_max ? k_ * std::pow(d, n_)
                                      : k_ * std::pow(d_max, n_) - ku_ * (d_max - d);
    const double p = elastic * (1.0 + 1.5 * c_ * d_rate);
    return p > 0 ? p : 0.0;
  }
  // The work of plastic loading is dissipated; the elastic rebound energy is not tracked.
  double energyDensity(double) const override { return 0.0; }
  double damping() const override { return c_; }
  bool isLinear() const override { return false; }
  bool hasMemory() const override { return true; }
  double unloadingStiffness() const override { return ku_; }
  double calcStaticSinkage(double pressure) const override { return std::pow(pressure / k_, 1.0 / n_); }

 private:
  double k_, n_, ku_, c_;
};

}  // namespace

std::unique_ptr<ContactLaw> MakePlasticSoilLaw(const GroundParams& g, const ContactSwitches& sw) {
  return std::make_unique<PlasticSoilLaw>(g, sw);
}

}  // namespace tiplab

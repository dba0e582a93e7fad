// Hunt-Crossley power law, p = k d^e (1 + 1.5 c d'): the rigid and elastic grounds (e = 1 for
// both bundled models), and Bekker's loading law without plasticity.
#include <cmath>

#include "dynamics/contact_law.h"

namespace tiplab {
namespace {

class HuntCrossleyLaw final : public ContactLaw {
 public:
  HuntCrossleyLaw(const GroundParams& g, const ContactSwitches& sw)
      : k_(g.stiffness), e_(g.exponent), c_(sw.damping ? g.damping : 0.0) {}
  const char* name() const override { return "hunt_crossley"; }
  double pressure(double d, double d_rate, double) const override {
    if (!(d > 0)) return 0.0;
    const double p = k_ * (e_ == 1.0 ? d : std::pow(d, e_)) * (1.0 + 1.5 * c_ * d_rate);
    return p > 0 ? p : 0.0;
  }
  double energyDensity(double d) const override {
    return d > 0 ? k_ * std::pow(d, e_ + 1.0) / (e_ + 1.0) : 0.0;
  }
  double damping() const override { return c_; }
  bool isLinear() const override { return e_ == 1.0; }
  bool hasMemory() const override { return false; }
  double calcStaticSinkage(double pressure) const override { return std::pow(pressure / k_, 1.0 / e_); }

 private:
  double k_, e_, c_;
};

}  // namespace

std::unique_ptr<ContactLaw> MakeHuntCrossleyLaw(const GroundParams& g, const ContactSwitches& sw) {
  return std::make_unique<HuntCrossleyLaw>(g, sw);
}

}  // namespace tiplab

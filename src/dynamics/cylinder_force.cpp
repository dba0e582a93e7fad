#include "dynamics/cylinder_force.h"

#include <stdexcept>

namespace tiplab {

using SimTK::State;
using SimTK::Vec3;

CylinderForceElement::CylinderForceElement(const CylinderDrive& drive, const ExcavatorModel& model,
                                           const SimTK::GeneralForceSubsystem& forces,
                                           std::array<CylinderPins, kNumCylinders> pins)
    : drive_(drive), model_(model), forces_(forces), pins_(pins), n_(drive.statesPerCylinder()) {
  if (n_ < 0 || n_ > kMaxStates) {
    throw std::logic_error("a cylinder drive has " + std::to_string(n_) +
                           " states per cylinder; the force element holds 0.." +
                           std::to_string(kMaxStates));
  }
}

void CylinderForceElement::realizeTopology(State& s) const {
  if (n_ == 0) return;
  SimTK::Vector z(kNumCylinders * n_);
  for (int i = 0; i < kNumCylinders; ++i) {
    std::array<double, kMaxStates> zi{};
    drive_.initialStates(i, zi.data());
    for (int k = 0; k < n_; ++k) z[n_ * i + k] = zi[k];
  }
  z0_ = forces_.allocateZ(s, z);
}

void CylinderForceElement::calcGeometry(const State& s, int i, double* len, double* rate,
                                        Vec3* unit) const {
  const CylinderPins& p = pins_[i];
  const SimTK::MobilizedBody& b = p.base_body;
  const SimTK::MobilizedBody& r = p.rod_body;
  const Vec3 d = r.findStationLocationInGround(s, p.rod_station) -
                 b.findStationLocationInGround(s, p.base_station);
  *len = d.norm();
  *unit = d / *len;
  *rate = ~(*unit) * (r.findStationVelocityInGround(s, p.rod_station) -
                      b.findStationVelocityInGround(s, p.base_station));
}

CylinderMotion CylinderForceElement::motion(const State& s, int i, double len, double rate) const {
  CylinderMotion m;
  m.t = s.getTime();
  m.stroke = len - model_.cylinders[i].length_min;
  m.rate = rate;
  return m;
}

std::array<double, CylinderForceElement::kMaxStates> CylinderForceElement::states(const State& s,
                                                                                   int i) const {
  std::array<double, kMaxStates> z{};
  if (n_ == 0) return z;
  const SimTK::Vector& all = forces_.getZ(s);
  for (int k = 0; k < n_; ++k) z[k] = all[z0_ + n_ * i + k];
  return z;
}

void CylinderForceElement::read(const State& s, int i, CylinderReading* r) const {
  Vec3 unit;
  calcGeometry(s, i, &r->length, &r->rate, &unit);
  const std::array<double, kMaxStates> z = states(s, i);
  r->force = drive_.force(i, motion(s, i, r->length, r->rate), z.data());
  drive_.readStates(i, z.data(), r);
}

void CylinderForceElement::calcForce(const State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                                     SimTK::Vector_<Vec3>&, SimTK::Vector&) const {
  for (int i = 0; i < kNumCylinders; ++i) {
    double len, rate;
    Vec3 u;
    calcGeometry(s, i, &len, &rate, &u);
    const double f = drive_.force(i, motion(s, i, len, rate), states(s, i).data());
    const CylinderPins& p = pins_[i];
    p.rod_body.applyForceToBodyPoint(s, p.rod_station, f * u, body_forces);
    p.base_body.applyForceToBodyPoint(s, p.base_station, -f * u, body_forces);
  }
}

void CylinderForceElement::realizeAcceleration(const State& s) const {
  if (n_ == 0) return;
  SimTK::Vector& zdot = forces_.updZDot(s);
  for (int i = 0; i < kNumCylinders; ++i) {
    double len, rate;
    Vec3 u;
    calcGeometry(s, i, &len, &rate, &u);
    std::array<double, kMaxStates> rates{};
    drive_.stateRates(i, motion(s, i, len, rate), states(s, i).data(), rates.data());
    for (int k = 0; k < n_; ++k) zdot[z0_ + n_ * i + k] = rates[k];
  }
}

}  // namespace tiplab

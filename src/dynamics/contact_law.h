// The ground's pressure law at one point of a track, behind a small interface, and the registry
// that picks a law for a ground (no Simbody types: tested on its own). The track contact
// (dynamics/track_contact.h) integrates these pressures over each track.
//
// Sinkage d > 0 [m] is the depth of the track surface below the ground plane z_G = 0; d_rate
// its rate [m/s] (positive while sinking); d_max the largest sinkage reached at that place of
// the ground (laws with memory; the others ignore it). Every law has the Hunt-Crossley
// dissipation factor (1 + 1.5 c d_rate): the pressure is zero where that factor is <= 0 (a
// track leaving the ground fast does not pull on it), and never negative.
//
// Adding a law: one file that defines a ContactLaw and its factory, plus one line in the
// registry in contact_law.cpp.
#pragma once

#include <memory>
#include <string>

#include "model/ground_params.h"

namespace tiplab {

struct ContactSwitches {
  bool friction = true;
  bool damping = true;
};

class ContactLaw {
 public:
  virtual ~ContactLaw() = default;
  virtual const char* name() const = 0;
  // Pressure [Pa], >= 0; zero for d <= 0.
  virtual double pressure(double d, double d_rate, double d_max) const = 0;
  // Elastic energy per unit area stored at sinkage d [J/m^2] (0 for d <= 0).
  virtual double energyDensity(double d) const = 0;
  // Hunt-Crossley factor c [s/m] (0 when damping is switched off).
  virtual double damping() const = 0;
  // True when the undamped pressure is linear in d without memory: the integrand of a patch is
  // then a polynomial and a low-order rule integrates it exactly.
  virtual bool isLinear() const = 0;
  // True when the pressure depends on d_max (plastic soils).
  virtual bool hasMemory() const = 0;
  // Laws with memory: the slope dp/dd of the elastic (unloading and reloading) branch below
  // d_max [Pa/m], so that the branch's pressure is pressure(d_max, 0, d_max) - K_u (d_max - d)
  // and the track leaves its rut at d = d_max - pressure(d_max, 0, d_max) / K_u; 0 otherwise.
  virtual double unloadingStiffness() const { return 0.0; }
  // Sinkage under a uniform static pressure on virgin ground [m].
  virtual double calcStaticSinkage(double pressure) const = 0;
};

// The law for a ground: plastic soils get "plastic_soil", every other ground "hunt_crossley".
std::unique_ptr<ContactLaw> MakeContactLaw(const GroundParams& g, const ContactSwitches& sw);
// The law registered under `name` (for tests); throws std::invalid_argument when unknown.
std::unique_ptr<ContactLaw> MakeContactLaw(const std::string& name, const GroundParams& g,
                                           const ContactSwitches& sw);

}  // namespace tiplab

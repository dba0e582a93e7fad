#include "dynamics/contact_law.h"

#include <stdexcept>

namespace tiplab {

// Factories, each defined in its own file.
std::unique_ptr<ContactLaw> MakeHuntCrossleyLaw(const GroundParams& g, const ContactSwitches& sw);
std::unique_ptr<ContactLaw> MakePlasticSoilLaw(const GroundParams& g, const ContactSwitches& sw);

namespace {

struct Entry {
  const char* name;
  std::unique_ptr<ContactLaw> (*make)(const GroundParams&, const ContactSwitches&);
};

// The registry: one line per law.
const Entry kLaws[] = {
    {"hunt_crossley", &MakeHuntCrossleyLaw},  // dynamics/hunt_crossley_law.cpp
    {"plastic_soil", &MakePlasticSoilLaw},    // dynamics/plastic_soil_law.cpp
};

}  // namespace

std::unique_ptr<ContactLaw> MakeContactLaw(const std::string& name, const GroundParams& g,
                                           const ContactSwitches& sw) {
  for (const Entry& e : kLaws) {
    if (name == e.name) return e.make(g, sw);
  }
  throw std::invalid_argument("no contact law named '" + name + "'");
}

std::unique_ptr<ContactLaw> MakeContactLaw(const GroundParams& g, const ContactSwitches& sw) {
  return MakeContactLaw(g.plastic ? "plastic_soil" : "hunt_crossley", g, sw);
}

}  // namespace tiplab

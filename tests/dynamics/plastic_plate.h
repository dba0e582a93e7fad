// The plastic soil of the level-plate tests (track_contact_test: node memory; soil_memory_test:
// the envelope): one Bekker soil, loaded, unloaded and reloaded in both memory forms, without
// damping and friction so that the pressure is the law's alone.
#pragma once

#include "dynamics/track_contact.h"

namespace tiplab::testing {

inline GroundParams PlasticPlateSoil() {
  GroundParams g;
  g.type = GroundType::kBekker;
  g.stiffness = 1.5e6;
  g.exponent = 1.1;
  g.plastic = true;
  g.unloading_stiffness = 4e8;
  return g;
}

inline ContactSwitches PressureOnly() {
  ContactSwitches sw;
  sw.damping = false;
  sw.friction = false;
  return sw;
}

}  // namespace tiplab::testing

// An estimator of our own: the static CoG (lengths -> joint angles -> mass centre, projected
// onto the ground plane of U) followed by a first-order low-pass of the point, time constant
// `kTimeConstant`. Only the public headers of the installed tiplab are used.
#pragma once

#include "estimation/estimator_factory.h"

namespace custom {

// The registry entry of "lowpass_cog": it accepts the `warning` keys of every estimator.
tiplab::EstimatorEntry LowpassCogEntry();

}  // namespace custom

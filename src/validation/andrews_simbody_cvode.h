// Internal to tiplab_validation: the Simbody model of Andrews' squeezing mechanism integrated by
// the isolated CVODE (SimbodyIntegratorKind::kIsolatedCvodeBdf). The pattern for integrating
// any Simbody system with tiplab_sundials::CvodeBdf:
//   y = (q, u);  y' = (qdot, udot) from realize(Stage::Acceleration) (constraint multipliers
//   included);  projection: System::projectQ then projectU, which also remove the
//   constraint-normal part of CVODE's error estimate.
#pragma once

#include "validation/andrews_simbody.h"

namespace tiplab::validation::detail {

AndrewsTrajectory RunAndrewsSimbodyWithCvode(const AndrewsParameters& p,
                                             const SimbodyRunOptions& options);

}  // namespace tiplab::validation::detail

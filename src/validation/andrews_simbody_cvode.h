// Internal to tiplab_validation: the Simbody model of Andrews' squeezing mechanism integrated by
// the isolated CVODE (SimbodyIntegratorKind::kIsolatedCvodeBdf) through the shared adapter
// tiplab::SimbodyCvode (dynamics/cvode_adapter.h: y = (q, u, z), Simbody's projection as
// CVODE's projection; outputs projected). Andrews' system has no z.
#pragma once

#include "validation/andrews_simbody.h"

namespace tiplab::validation::detail {

AndrewsTrajectory RunAndrewsSimbodyWithCvode(const AndrewsParameters& p,
                                             const SimbodyRunOptions& options);

}  // namespace tiplab::validation::detail

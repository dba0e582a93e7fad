// Internal to tiplab_validation: the Simbody model of Andrews' squeezing mechanism (see
// andrews_simbody.h for what it contains), shared by the runs with Simbody's integrators and
// with the isolated CVODE. Includes Simbody; keep it out of public headers.
#pragma once

#include <Simbody.h>

#include <array>

#include "validation/andrews_parameters.h"
#include "validation/andrews_reference.h"

namespace tiplab::validation::detail {

// The multibody model; body[i] is mobilized by benchmark coordinate q[i].
struct AndrewsSimbodyModel {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  std::array<SimTK::MobilizedBody, 7> body;

  explicit AndrewsSimbodyModel(const AndrewsParameters& p);
  // The published initial state, assembled (projected onto the constraints) to 1e-14.
  SimTK::State MakeInitialState();
  Angles getQ(const SimTK::State& s) const;  // rad
  Angles getU(const SimTK::State& s) const;  // rad/s
};

}  // namespace tiplab::validation::detail

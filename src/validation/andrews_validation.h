// The Andrews validation study: the Simbody model (RK-Merson and CPodes) against the published
// equations integrated by the isolated IDA, at one or more accuracies, plus the consistent
// initial accelerations from both.
#pragma once

#include <vector>

#include "validation/andrews_parameters.h"
#include "validation/andrews_trajectory.h"

namespace tiplab::validation {

struct AndrewsValidationOptions {
  std::vector<double> accuracies = {1e-10};  // Simbody accuracy = IDA rtol = IDA atol
  int output_intervals = 300;                // samples of each time series over [0, 0.03]
  bool run_cpodes = true;                    // also integrate the Simbody model with CPodes
  bool run_cvode = true;                     // also run the isolated CVODE (model, equations)
  // IDA run: |g|_inf (m) above which the state is projected at an output; 0: the accuracy.
  double projection_threshold = 0.0;
};

struct AndrewsCase {
  double accuracy = 0.0;
  // simbody-rk-merson, [simbody-cpodes-bdf], [simbody-isolated-cvode], [cvode-bdf-projected],
  // ida-index1-projected, ida-ggl-index2 (last: the reference of the pairwise comparisons)
  std::vector<AndrewsTrajectory> runs;
};

struct AndrewsValidationResult {
  std::vector<AndrewsCase> cases;
  Angles qdd0_simbody{};    // q''(0) from Simbody's forward dynamics
  Angles qdd0_equations{};  // q''(0) from the published equations (andrews_equations.h)
};

AndrewsValidationResult RunAndrewsValidation(const AndrewsParameters& p,
                                             const AndrewsValidationOptions& options);

}  // namespace tiplab::validation

// Runs a scenario on the Simbody excavator and records the ground truth at the output rate.
// Reports come from the integrator's interpolation at the output times (stepTo with
// interpolation allowed; CVODE's AdvanceTo), so the output rate does not change the step
// sequence. Every report is projected onto the constraints before it is measured (Simbody's
// setProjectInterpolatedStates; for CVODE, whose interpolant is not projected, the adapter in
// dynamics/cvode_adapter.h projects a copy).
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "dynamics/excavator_system.h"
#include "truth/tip_events.h"
#include "dynamics/truth_record.h"

namespace tiplab {

struct SimulationStats {
  long steps_taken = 0, steps_attempted = 0, error_test_failures = 0, projections = 0;
  // Simbody: getNumRealizations(); CVODE: right-hand-side evaluations (one realization to
  // Stage::Acceleration each), those of difference-quotient Jacobians included.
  long realizations = 0;
  double wall_seconds = 0;
  double simulated_seconds = 0;  // recorded time reached (from t = 0)
};

struct SimulationResult {
  std::vector<TruthRecord> records;  // empty when SimulateControl::keep_records is false
  std::size_t record_count = 0;      // records made (kept or not)
  bool interrupted = false;          // stopped by SimulateControl::stop (ok is false then)
  SimulationStats stats;
  bool ok = true;
  std::string failure;   // reason when !ok ("at t = ... s: ...")
  double tipover_time = -1;  // time the tilt passed the scenario's stop_tilt [s]; -1 never
  TipEvents events;          // found over the records (truth/tip_events.h)
};

// How a caller steers a run: whether records are kept in memory (a streaming caller needs
// none), and a flag that, once non-zero, ends the run after the record in hand (a signal
// handler sets it; the value names the signal in the failure text).
struct SimulateControl {
  bool keep_records = true;
  const std::atomic<int>* stop = nullptr;
  // RK-Merson's outputs from Simbody's own interpolation (a copy of the whole advanced State per
  // output) instead of the stepper's equivalent one: the reference the tests hold it to.
  bool simbody_interpolation = false;
};

// `on_record` (optional) sees every record as it is made (for streaming output); an exception
// it throws (a failed write) ends the run as a failure.
SimulationResult Simulate(const ExcavatorSystem& sys,
                          const std::function<void(const TruthRecord&)>& on_record = {},
                          const SimulateControl& control = {});

}  // namespace tiplab

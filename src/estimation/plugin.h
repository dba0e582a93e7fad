// The C entry points of an estimator plug-in (`tiplab run EXP.yaml --plugin libmyest.so`,
// docs/tutorial.md). A plug-in is a shared module that defines, with C linkage,
//   int  tiplab_plugin_api_version(void);  // TIPLAB_PLUGIN_API_VERSION it was compiled with
//   void tiplab_plugin_register(void);     // calls tiplab::RegisterEstimator for each estimator
// TIPLAB_PLUGIN(function) defines both from a C++ function that registers. The host checks the
// version before it calls tiplab_plugin_register; a name already registered makes
// RegisterEstimator throw std::invalid_argument, which the host reports (exit 2).
//
// The plug-in calls into the tiplab program (RegisterEstimator, EstimatorBase, the kinematics):
// it is built against these headers without linking the tiplab libraries (CMake target
// tiplab::plugin), and the program exports its symbols. Build it with the same compiler and
// tiplab version as the program: the C++ types cross the boundary.
#pragma once

// Raised whenever a type a plug-in sees (Estimator, SensorSample, Estimate, EstimatorEntry,
// EstimatorParams, ExcavatorKinematics) changes layout or meaning.
#define TIPLAB_PLUGIN_API_VERSION 1

#define TIPLAB_PLUGIN(register_function)                                          \
  extern "C" int tiplab_plugin_api_version(void) { return TIPLAB_PLUGIN_API_VERSION; } \
  extern "C" void tiplab_plugin_register(void) { register_function(); }

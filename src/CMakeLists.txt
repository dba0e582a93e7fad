# The tiplab library: one library, split by concern into folders; each folder lists its own
# sources in sources.cmake.
#   common/      input errors, strict YAML reading, build provenance
#   model/       excavator model files: data, strict loader, physical checks
#   kinematics/  cylinder <-> joint, bucket four-bar, forward kinematics, CoG (Eigen only)
#   dynamics/    the Simbody ground truth: system, contact, cylinders, records, simulation
#   estimation/  on-board estimators (CoG, ZMP, SCZMP, Kalman ZMP), filters, noise (no Simbody)
#   sensors/     what the machine measures, sampled from a recorded ground truth
#   experiments/ experiment files, sweeps, the case runner, metrics, reports
#   analysis/    the ISO 10567 lift-capacity chart (kinematics only) and its check on the ground truth
#   cli/         the tiplab command-line program (thin)
#   sundials/    tiplab_sundials: CVODE/IDA in a symbol-isolated shared library (own CMakeLists)
#   validation/  tiplab_validation: Andrews' squeezer, Simbody vs the published DAE (own CMakeLists)
add_library(tiplab STATIC)
target_include_directories(tiplab PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tiplab PUBLIC Eigen3::Eigen yaml-cpp fmt::fmt nlohmann_json::nlohmann_json
  Threads::Threads PRIVATE tiplab_warnings)

include(common/sources.cmake)
include(model/sources.cmake)
include(kinematics/sources.cmake)
include(dynamics/sources.cmake)
include(estimation/sources.cmake)
include(sensors/sources.cmake)
include(experiments/sources.cmake)
include(analysis/sources.cmake)

# Provenance: the git revision is read at configure time; committing re-runs the configuration.
execute_process(COMMAND git describe --always --dirty --abbrev=12
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE TIPLAB_GIT_REVISION
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT TIPLAB_GIT_REVISION)
  set(TIPLAB_GIT_REVISION unknown)
endif()
if(EXISTS ${PROJECT_SOURCE_DIR}/.git/index)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/.git/index)
endif()
# Only this generated unit changes with the revision, so a commit rebuilds one file.
configure_file(common/build_info.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp @ONLY)
target_sources(tiplab PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp)

add_subdirectory(sundials)
add_subdirectory(validation)

add_executable(tiplab_cli)
include(cli/sources.cmake)
set_target_properties(tiplab_cli PROPERTIES OUTPUT_NAME tiplab
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(tiplab_cli PRIVATE tiplab tiplab_validation CLI11::CLI11 tiplab_warnings)

# The tiplab library: one library, split by concern into folders; each folder lists its own
# sources in sources.cmake.
#   common/      input errors, strict YAML, portable random numbers, CSV/JSON output, provenance
#   model/       excavator model files: data, strict loader, physical checks
#   kinematics/  cylinder <-> joint, bucket four-bar, forward kinematics, CoG (Eigen only)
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

add_subdirectory(sundials)
add_subdirectory(validation)

add_executable(tiplab_cli)
include(cli/sources.cmake)
set_target_properties(tiplab_cli PROPERTIES OUTPUT_NAME tiplab
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(tiplab_cli PRIVATE tiplab tiplab_validation CLI11::CLI11 tiplab_warnings)

# The tiplab library: one library, split by concern into folders.
#   common/      input errors, strict YAML, portable random numbers, CSV/JSON output, provenance
#   model/       excavator model files: data, strict loader, physical checks
#   kinematics/  cylinder <-> joint, bucket four-bar, forward kinematics, CoG (Eigen only)
#   cli/         the tiplab command-line program (thin)
add_library(tiplab STATIC
  common/input_error.cpp
  common/yaml_reader.cpp
  model/excavator_model.cpp
  model/model_checks.cpp
  model/model_loader.cpp
  model/model_summary.cpp
  kinematics/bucket_linkage.cpp
  kinematics/cylinder_joint.cpp
  kinematics/excavator_kinematics.cpp
)
target_include_directories(tiplab PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tiplab PUBLIC Eigen3::Eigen yaml-cpp fmt::fmt PRIVATE tiplab_warnings)

add_executable(tiplab_cli cli/main.cpp cli/check_command.cpp)
set_target_properties(tiplab_cli PROPERTIES OUTPUT_NAME tiplab RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(tiplab_cli PRIVATE tiplab CLI11::CLI11 tiplab_warnings)

# The tiplab library: one static library per layer (src/layers.cmake says which layer may use
# which); each folder lists its own sources in sources.cmake.
#   common/      input errors, strict YAML reading, build provenance
#   model/       excavator model files: data, strict loader, physical checks
#   kinematics/  cylinder <-> joint, bucket four-bar, forward kinematics, CoG (Eigen only)
#   truth/       the ground truth as plain data: records, tip-over events (no Simbody)
#   dynamics/    the Simbody ground truth: system, contact, cylinders, measuring, simulation
#   estimation/  on-board estimators (CoG, ZMP, SCZMP, Kalman ZMP), filters (no Simbody)
#   sensors/     what the machine measures, sampled from a recorded ground truth; noise
#   experiments/ experiment files, sweeps, the case runner, metrics, reports
#   analysis/    the ISO 10567 lift-capacity chart (kinematics only) and its check on the ground truth
#   cli/         the tiplab command-line program (thin)
#   sundials/    tiplab_sundials: CVODE/IDA in a symbol-isolated shared library (own CMakeLists)
#   validation/  tiplab_validation: Andrews' squeezer, Simbody vs the published DAE
include(${CMAKE_CURRENT_SOURCE_DIR}/layers.cmake)
foreach(layer IN LISTS TIPLAB_SIMBODY_FREE)
  tiplab_layer_closure(${layer} reach)
  if("simbody" IN_LIST reach)
    message(FATAL_ERROR "src/layers.cmake: layer ${layer} must not reach Simbody (${reach})")
  endif()
endforeach()

# One static library per layer, linked to the layers its row of layers.cmake names and nothing
# else: a layer below dynamics cannot link Simbody, so a Simbody call there fails to link (and
# tests/layering/ fails on the include). Third-party libraries every layer may use come with
# common. Headers are included from src/ as "<layer folder>/<file>.h".
foreach(layer IN LISTS TIPLAB_LAYERS)
  add_library(tiplab_${layer} STATIC)
  set_target_properties(tiplab_${layer} PROPERTIES EXPORT_NAME ${layer}
    OUTPUT_NAME tiplab_${layer})
  target_link_libraries(tiplab_${layer} PRIVATE $<BUILD_INTERFACE:tiplab_warnings>)
  add_library(tiplab::${layer} ALIAS tiplab_${layer})
endforeach()
target_include_directories(tiplab_common PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/tiplab>)
target_link_libraries(tiplab_common PUBLIC Eigen3::Eigen yaml-cpp fmt::fmt
  nlohmann_json::nlohmann_json Threads::Threads)
foreach(layer IN LISTS TIPLAB_LAYERS)
  foreach(use IN LISTS TIPLAB_LAYER_${layer}_USES)
    if(use STREQUAL "simbody")
      target_link_libraries(tiplab_${layer} PUBLIC tiplab_simbody)
    else()
      target_link_libraries(tiplab_${layer} PUBLIC tiplab_${use})
    endif()
  endforeach()
endforeach()

include(common/sources.cmake)
include(model/sources.cmake)
include(kinematics/sources.cmake)
include(truth/sources.cmake)
include(dynamics/sources.cmake)
include(estimation/sources.cmake)
include(sensors/sources.cmake)
include(experiments/sources.cmake)
include(analysis/sources.cmake)

# `tiplab`: all the layers, for the program, the tests and the benchmarks.
add_library(tiplab INTERFACE)
set_target_properties(tiplab PROPERTIES EXPORT_NAME tiplab)
foreach(layer IN LISTS TIPLAB_LAYERS)
  target_link_libraries(tiplab INTERFACE tiplab_${layer})
endforeach()
add_library(tiplab::tiplab ALIAS tiplab)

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
target_sources(tiplab_common PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp)

add_subdirectory(sundials)
include(validation/sources.cmake)

add_executable(tiplab_cli)
include(cli/sources.cmake)
set_target_properties(tiplab_cli PROPERTIES OUTPUT_NAME tiplab
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(tiplab_cli PRIVATE tiplab tiplab_validation CLI11::CLI11 tiplab_warnings
  ${CMAKE_DL_LIBS})
# Estimator plug-ins (tiplab run --plugin) call into the program: it exports its symbols.
set_target_properties(tiplab_cli PROPERTIES ENABLE_EXPORTS ON)

# tiplab::plugin: what an estimator plug-in (a MODULE library, estimation/plugin.h) builds
# with: the headers, no libraries (their code is the program's).
add_library(tiplab_plugin INTERFACE)
set_target_properties(tiplab_plugin PROPERTIES EXPORT_NAME plugin)
target_include_directories(tiplab_plugin INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/tiplab>)
target_link_libraries(tiplab_plugin INTERFACE Eigen3::Eigen)

# cmake --install: libraries, headers, the program and the CMake package.
include(${PROJECT_SOURCE_DIR}/cmake/Install.cmake)

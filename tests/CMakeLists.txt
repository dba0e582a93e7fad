# GoogleTest suite, mirroring src/. Every test is registered with CTest one by one
# (gtest_discover_tests) and labelled "quick" (seconds, run on every change) or "full".
find_package(GTest REQUIRED)
include(GoogleTest)

# tiplab_add_test(NAME LABEL SOURCES...)
function(tiplab_add_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE tiplab GTest::gtest_main GTest::gmock tiplab_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    TIPLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TIPLAB_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

tiplab_add_test(common_tests quick
  common/yaml_reader_test.cpp)
tiplab_add_test(model_tests quick
  model/model_loader_test.cpp)
tiplab_add_test(kinematics_tests quick
  kinematics/cylinder_joint_test.cpp)

# tiplab_sundials: solver unit tests, the one-process isolation test (built with either library
# first on the link line) and the exported-symbol check.
tiplab_add_test(sundials_tests quick
  sundials/cvode_bdf_test.cpp
  sundials/ida_dae_test.cpp)
target_link_libraries(sundials_tests PRIVATE tiplab_sundials)
tiplab_add_test(sundials_isolation_sundials_first quick sundials/isolation_test.cpp)
target_link_libraries(sundials_isolation_sundials_first PRIVATE tiplab_sundials tiplab_simbody)
tiplab_add_test(sundials_isolation_simbody_first quick sundials/isolation_test.cpp)
target_link_libraries(sundials_isolation_simbody_first PRIVATE tiplab_simbody tiplab_sundials)
add_test(NAME sundials_exports
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/sundials/check_exports.sh $<TARGET_FILE:tiplab_sundials>)
set_tests_properties(sundials_exports PROPERTIES LABELS quick)

# Andrews' squeezing mechanism: the published equations, and the Simbody model against them.
tiplab_add_test(validation_tests quick
  validation/andrews_agreement_test.cpp
  validation/andrews_equations_test.cpp
  validation/andrews_report_test.cpp)
target_link_libraries(validation_tests PRIVATE tiplab_validation)

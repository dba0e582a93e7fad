# Google Benchmark programs. Run from the build tree, e.g.
#   ./build/opt/benchmarks/estimator_benchmark --benchmark_min_time=0.5
find_package(benchmark REQUIRED)

add_executable(estimator_benchmark estimator_benchmark.cpp)
target_link_libraries(estimator_benchmark PRIVATE tiplab benchmark::benchmark tiplab_warnings)
target_compile_definitions(estimator_benchmark PRIVATE TIPLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Self-timing experiment: real-time factor of the ground truth per drive mode and integrator.
add_executable(ground_truth_benchmark ground_truth_benchmark.cpp)
target_link_libraries(ground_truth_benchmark PRIVATE tiplab tiplab_warnings)
target_compile_definitions(ground_truth_benchmark PRIVATE TIPLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Self-timing experiment: convergence of the contact (rigid ground stiffness, soil sections).
add_executable(contact_convergence contact_convergence.cpp)
target_link_libraries(contact_convergence PRIVATE tiplab tiplab_warnings)
target_compile_definitions(contact_convergence PRIVATE TIPLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Measurement: eigenvalues of the ODE Jacobian at a few times (which states limit the step).
add_executable(step_limit_probe step_limit_probe.cpp)
target_link_libraries(step_limit_probe PRIVATE tiplab tiplab_warnings)
target_compile_definitions(step_limit_probe PRIVATE TIPLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

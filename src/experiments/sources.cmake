target_sources(tiplab PRIVATE
  experiments/case_inputs.cpp
  experiments/experiment.cpp
  experiments/metrics.cpp
  experiments/output_files.cpp
  experiments/runner.cpp
  experiments/yaml_edit.cpp
)

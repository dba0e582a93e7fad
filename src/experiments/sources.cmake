target_sources(tiplab PRIVATE
  experiments/case_inputs.cpp
  experiments/case_file.cpp
  experiments/claims.cpp
  experiments/experiment.cpp
  experiments/metrics.cpp
  experiments/output_files.cpp
  experiments/report.cpp
  experiments/runner.cpp
  experiments/summary_table.cpp
  experiments/yaml_edit.cpp
)

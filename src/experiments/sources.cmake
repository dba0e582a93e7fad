target_sources(tiplab PRIVATE
  experiments/case_data.cpp
  experiments/case_inputs.cpp
  experiments/case_file.cpp
  experiments/claims.cpp
  experiments/comparison_claims.cpp
  experiments/experiment.cpp
  experiments/metrics.cpp
  experiments/output_files.cpp
  experiments/protocol.cpp
  experiments/report.cpp
  experiments/runner.cpp
  experiments/summary_table.cpp
  experiments/tuning.cpp
  experiments/warning_tradeoff.cpp
  experiments/yaml_edit.cpp
)

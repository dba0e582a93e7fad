target_sources(tiplab_experiments PRIVATE
  experiments/case_data.cpp
  experiments/case_replay.cpp
  experiments/case_inputs.cpp
  experiments/case_file.cpp
  experiments/claims.cpp
  experiments/experiment.cpp
  experiments/external_estimates.cpp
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

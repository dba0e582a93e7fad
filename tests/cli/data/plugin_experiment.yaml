# The --plugin tests: the plug-in's estimator beside the built-in CoG on the short runner scenario.
kind: experiment
name: plugin
description: plug-in test
model: ../../../models/paper_scale.yaml
scenarios:
  - file: ../../experiments/data/tiny_scenario.yaml
sensors:
  set: paper
  sample_rate: 100
  stroke_noise: 1.0e-5
  stroke_resolution: 0.0
  stroke_bias: [0, 0, 0]
  joint_accel: true
  joint_accel_noise: 1.0
  imu: {enabled: false, angle_noise: 0.0, rate_noise: 0.0}
estimators:
  - {name: cog}
  - {name: plugin_cog}
metrics: {event: no_return, warning_horizon: 1.0, startup_time: 0.2}
seeds: {base: 7, count: 1}
outputs: {time_series: true, truth_series: false, paper_claims: false}

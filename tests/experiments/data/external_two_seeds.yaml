# tiplab score --case all --add and the Python CoG example: the CoG and SCZMP on the short
# runner scenario, two seeds (two cases).
kind: experiment
name: external_two_seeds
description: score --add test
model: ../../../models/paper_scale.yaml
scenarios:
  - file: tiny_scenario.yaml
sensors:
  set: paper
  sample_rate: 100
  stroke_noise: 1.0e-4
  stroke_resolution: 0.0
  stroke_bias: [0, 0, 0]
  joint_accel: true
  joint_accel_noise: 1.0
  imu: {enabled: true, angle_noise: 0.001, rate_noise: 0.001}
estimators:
  - {name: cog}
  - {name: sczmp}
metrics: {event: no_return, warning_horizon: 1.0, startup_time: 0.2}
seeds: {base: 23, count: 2}
outputs: {time_series: false, truth_series: false, paper_claims: false}

# Runner tests: 2 scenario variants (a swept amplitude) x 2 noise levels x 3 seeds = 12 cases,
# 2 ground truths.
kind: experiment
name: tiny
description: runner test
model: ../../../models/paper_scale.yaml
scenarios:
  - file: tiny_scenario.yaml
sensors:
  set: paper                  # the paper's idealisation (docs/estimators.md, "Sensor sets")
  sample_rate: 100
  stroke_noise: 1.0e-5
  stroke_resolution: 0.0
  stroke_bias: [0, 0, 0]
  joint_accel: true
  joint_accel_noise: 1.0
  imu: {enabled: false, angle_noise: 0.0, rate_noise: 0.0}
estimators:
  - {name: cog}
  - name: sczmp
    params: {accel_source: measured}
  - {name: kalman_zmp}
metrics: {event: no_return, warning_horizon: 1.0, startup_time: 0.2}
seeds: {base: 7, count: 3}
outputs: {time_series: true, truth_series: true, paper_claims: false}
sweep:
  mode: product
  axes:
    - {path: scenario.commands.boom.amplitude, values: [0.05, 0.08]}
    - {path: sensors.joint_accel_noise, values: [0.5, 2.0]}

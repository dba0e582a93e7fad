# lowpass_cog (this folder's estimator, registered by main.cpp) against the built-in CoG and
# SCZMP on a short boom and arm motion. 2 seeds; a few seconds.
kind: experiment
name: custom_estimator
description: an estimator built outside tiplab against the installed package
model: ../../models/paper_scale.yaml
scenarios:
  - file: scenario.yaml
sensors:
  set: paper
  sample_rate: 100
  stroke_noise: 1.0e-4
  stroke_resolution: 0.0
  stroke_bias: [0, 0, 0]
  joint_accel: true
  joint_accel_noise: 1.0
  imu: {enabled: false, angle_noise: 0.0, rate_noise: 0.0}
estimators:
  - {name: cog}
  - {name: sczmp}
  - name: lowpass_cog
    params: {warning: {threshold: 0.2}}
metrics: {event: no_return, warning_horizon: 1.0, startup_time: 0.2}
seeds: {base: 1, count: 2}
outputs: {time_series: true, truth_series: false, paper_claims: false}

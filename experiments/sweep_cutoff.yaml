# SCZMP filter cut-off sweep, 1 to 20 Hz, on the gentle case with 2 rad/s^2 noise.
kind: experiment
name: sweep_cutoff
description: >
  SCZMP filter cut-off sweep, 1 to 20 Hz, on the gentle case with 2 rad/s^2 noise.
model: ../models/paper_scale.yaml
scenarios:
  - file: scenarios/paper_gentle.yaml
sensors:
  set: paper                  # the paper's idealisation (docs/estimators.md, "Sensor sets")
  sample_rate: 100
  stroke_noise: 0.0
  stroke_resolution: 0.0
  stroke_bias: [0, 0, 0]
  joint_accel: true
  joint_accel_noise: 2.0
  imu: {enabled: false, angle_noise: 0.0, rate_noise: 0.0}
estimators:
  - {name: cog}
  - name: zmp
    params: {accel_source: measured}
  - name: sczmp
    params: {accel_source: measured, scope: {mode: kinematic}, filter: {type: butterworth2, cutoff_hz: 5.0}}
  - name: kalman_zmp
    params: {kalman: {joint_accel_sigma: 2.0, length_sigma: 1.0e-6}}   # the sensors' noise levels
metrics: {event: no_return, warning_horizon: 1.0, startup_time: 0.2}
seeds: {base: 101, count: 10}
outputs: {time_series: false, truth_series: false, paper_claims: false}
sweep:
  mode: product
  axes:
    - {path: estimators.sczmp.filter.cutoff_hz, values: [1.0, 2.0, 5.0, 10.0, 20.0]}

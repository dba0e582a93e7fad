# One case on the full-size model: a swinging work cycle in hydraulic drive, with a payload
# sweep (0 and 3 t) so that the lateral (y) estimates matter. Noise 0.2 rad/s^2 [assumption].
kind: experiment
name: full_size
description: >
  Full-size machine, hydraulic drive, 20 deg swing, boom-arm-bucket at 0.25 Hz; payload 0 and 3 t.
model: ../models/full_size.yaml
scenarios:
  - file: scenarios/full_size_swing_dig.yaml
sensors:
  set: paper                  # the paper's idealisation (docs/estimators.md, "Sensor sets")
  sample_rate: 100
  stroke_noise: 0.0
  stroke_resolution: 0.0
  stroke_bias: [0, 0, 0]
  joint_accel: true
  joint_accel_noise: 0.2
  imu: {enabled: false, angle_noise: 0.0, rate_noise: 0.0}
estimators:
  - {name: cog}
  - name: zmp
    params: {accel_source: measured}
  - name: sczmp
    params: {accel_source: measured, scope: {mode: kinematic}, filter: {type: butterworth2, cutoff_hz: 5.0}}
  - name: kalman_zmp
    params: {kalman: {joint_accel_sigma: 0.2, length_sigma: 1.0e-6}}   # the sensors' noise levels
metrics: {event: no_return, warning_horizon: 1.0, startup_time: 0.2}
seeds: {base: 202, count: 5}
outputs: {time_series: true, truth_series: false, paper_claims: false}
sweep:
  mode: product
  axes:
    - {path: scenario.payload.mass, values: [0.0, 3000.0]}

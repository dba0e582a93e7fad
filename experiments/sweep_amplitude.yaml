# Input amplitude sweep: the paper's Table 3 velocity amplitudes scaled by 0.25 ... 1.0 at 1 Hz.
# Shows where the scale machine stops standing and how each estimator degrades on the way.
kind: experiment
name: sweep_amplitude
description: >
  Table 3 inputs scaled by 0.25, 0.5, 0.75, 1.0; joint-acceleration noise 2 rad/s^2; 5 seeds.
model: ../models/paper_scale.yaml
scenarios:
  - file: scenarios/paper_table3_stable.yaml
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
seeds: {base: 11, count: 5}
outputs: {time_series: true, truth_series: false, paper_claims: false}
sweep:
  mode: list
  cases:
    - {scenario.commands.boom.amplitude: 0.0375, scenario.commands.arm.amplitude: 0.030, scenario.commands.bucket.amplitude: 0.00625}
    - {scenario.commands.boom.amplitude: 0.075, scenario.commands.arm.amplitude: 0.060, scenario.commands.bucket.amplitude: 0.0125}
    - {scenario.commands.boom.amplitude: 0.1125, scenario.commands.arm.amplitude: 0.090, scenario.commands.bucket.amplitude: 0.01875}
    - {scenario.commands.boom.amplitude: 0.150, scenario.commands.arm.amplitude: 0.120, scenario.commands.bucket.amplitude: 0.025}

# Grounds by name under the scale machine: elastic mats from soft to hard, the rigid floor, and
# two soils of the Bekker-Wong table (plastic; soil memory as the exact envelope, the default).
kind: experiment
name: sweep_ground
description: >
  Grounds by name under the scale machine: elastic mats 2e7 ... 3e8 Pa/m, the rigid floor,
  LETE sand and North Gower clayey loam.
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
seeds: {base: 101, count: 5}
outputs: {time_series: false, truth_series: false, paper_claims: false}
sweep:
  mode: list
  cases:
    - {model.ground: {type: elastic, stiffness: 2.0e7, exponent: 1.0, damping: 20.0, friction: {model: bristle, coefficient: 0.6, stiction_length: 1.0e-4, damping_time: 0.005}}}
    - {model.ground: {type: elastic, stiffness: 5.0e7, exponent: 1.0, damping: 20.0, friction: {model: bristle, coefficient: 0.6, stiction_length: 1.0e-4, damping_time: 0.005}}}
    - {model.ground: {type: elastic, stiffness: 1.0e8, exponent: 1.0, damping: 20.0, friction: {model: bristle, coefficient: 0.6, stiction_length: 1.0e-4, damping_time: 0.005}}}
    - {model.ground: {type: elastic, stiffness: 3.0e8, exponent: 1.0, damping: 20.0, friction: {model: bristle, coefficient: 0.6, stiction_length: 1.0e-4, damping_time: 0.005}}}
    - {model.ground: {type: rigid, friction: {model: bristle, coefficient: 0.6, stiction_length: 1.0e-4, damping_time: 0.005}}}
    - {model.ground: {type: soil, name: lete_sand, damping: 20.0, friction: {model: bristle, damping_time: 0.005}}}
    - {model.ground: {type: soil, name: clayey_loam, damping: 20.0, friction: {model: bristle, damping_time: 0.005}}}

# tiplab score --case all --add and the Python CoG example: the CoG and SCZMP on the short
# runner scenario, two seeds (two cases); a train set, so that claims.md is written.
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
train:                   # a train set makes the report write the comparison claims (claims.md)
  seeds: {base: 71, count: 1}
  scenarios:
    - name: tiny_train
      duration: 0.3
      settle_time: 0.2
      output_rate: 200
      drive: kinematic
      integrator: {method: rk_merson, accuracy: 1.0e-5}
      posture: {strokes: [0.020, 0.025, 0.020], swing_deg: 0}
      commands:
        boom: {type: sinusoid, amplitude: 0.04, frequency: 0.8, phase_deg: 0}
        arm: {type: hold}
        bucket: {type: hold}
      swing: {amplitude_deg: 0, frequency: 0}
      ground: {slope_pitch_deg: 0, slope_roll_deg: 0, friction: true, damping: true}
      payload: {mass: 0, com: [0, 0, 0]}

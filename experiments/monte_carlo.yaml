# Monte Carlo over 1000 noise seeds on both paper cases: one ground truth per case, simulated
# once and reused by every seed (docs/performance.md gives its cost).
kind: experiment
name: monte_carlo
description: >
  SCZMP paper, Tables 3 and 4, on models/paper_scale.yaml; joint-acceleration noise of
  2 rad/s^2 (1 sigma) on each joint, 1000 seeds; sensors at 100 Hz.
model: ../models/paper_scale.yaml
scenarios:
  - file: scenarios/paper_table3_stable.yaml
  - file: scenarios/paper_table4_unstable.yaml
sensors:
  set: paper                  # the paper's idealisation (docs/estimators.md, "Sensor sets")
  sample_rate: 100            # [assumption] a typical machine-controller rate
  stroke_noise: 0.0           # the paper's noise is on the accelerations only
  stroke_resolution: 0.0
  stroke_bias: [0, 0, 0]
  joint_accel: true           # the paper's ZMP uses joint accelerations ...
  joint_accel_noise: 2.0      # ... with Gaussian noise [assumption: 2 rad/s^2, 1 sigma]
  imu: {enabled: true, angle_noise: 0.002, rate_noise: 0.01}   # [assumption] a MEMS IMU on U;
                              # only the *_imu / *_rocking estimators read it
estimators:
  - {name: cog}
  - name: zmp
    params: {accel_source: measured}
  - name: sczmp               # Fig. 8: clamp to the kinematic error scope, 5 Hz Butterworth
    params: {accel_source: measured, scope: {mode: kinematic}, filter: {type: butterworth2, cutoff_hz: 5.0}}
  - name: kalman_zmp
    params: {kalman: {joint_accel_sigma: 2.0, length_sigma: 1.0e-6}}   # the sensors' noise levels
  - label: kalman_zmp_imu     # ours, with gravity tilted by the undercarriage IMU
    name: kalman_zmp
    params: {kalman: {joint_accel_sigma: 2.0, length_sigma: 1.0e-6, use_imu: true}}
  - label: kalman_zmp_rocking # ours, also with the base's rotation from the IMU rates
    name: kalman_zmp
    params: {kalman: {joint_accel_sigma: 2.0, length_sigma: 1.0e-6, use_imu: true, base_rocking: true}}
metrics:
  event: no_return            # the mass centre past the vertical plane through the tipping edge
  startup_time: 0.2           # warning episodes begun earlier are start-up warnings, reported apart
  warning_horizon: 1.0        # an episode ended over 1 s before the event is a false alarm
seeds: {base: 1, count: 1000}
outputs: {time_series: false, truth_series: false, paper_claims: false}

# Written by tiplab tune from the train set of experiments/fair_paper_sensors.yaml (never its test set).
# The experiment's `tuned_parameters:` key reads it back.
kind: tuned_parameters
experiment: fair_paper_sensors
estimator_model: bf902c226d202227
estimators:
  # cog: objective on train 1.20482 -> 1.20482
  - {label: cog, name: cog, params: {}}
  # zmp: objective on train 1.16792 -> 0.122895
  - {label: zmp, name: zmp, params: {accel_source: measured, differentiation: {method: savitzky_golay, window: 25, order: 2}, warning: {threshold: 0.15}}}
  # sczmp: objective on train 1.16146 -> 0.117126
  - {label: sczmp, name: sczmp, params: {accel_source: measured, scope: {mode: kinematic}, filter: {type: butterworth2, cutoff_hz: 10.0}, differentiation: {method: savitzky_golay, window: 25, order: 2}, warning: {threshold: 0.2}}}
  # kalman_zmp: objective on train 1.16419 -> 0.123642
  - {label: kalman_zmp, name: kalman_zmp, params: {kalman: {jerk_psd: 10.0, length_sigma: 1.0e-3}}}
  # kalman_zmp_imu: objective on train 0.0831046 -> 0.0762945
  - {label: kalman_zmp_imu, name: kalman_zmp, params: {kalman: {use_imu: true, jerk_psd: 0.1, length_sigma: 1.0e-6, joint_accel_sigma: 4.0}, warning: {threshold: 0.15}}}
  # kalman_zmp_rocking: objective on train 2.83683 -> 0.0796212
  - {label: kalman_zmp_rocking, name: kalman_zmp, params: {kalman: {use_imu: true, base_rocking: true, jerk_psd: 0.01, length_sigma: 1.0e-4, joint_accel_sigma: 2.0}, warning: {threshold: 0.1, debounce: 0.03}}}

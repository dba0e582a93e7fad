# Written by tiplab tune from the train set of experiments/fair_paper_sensors.yaml (never its test set).
# The experiment's `tuned_parameters:` key reads it back.
kind: tuned_parameters
experiment: fair_paper_sensors
estimator_model: 7c51b0d043119741
estimators:
  # cog: objective on train 0.181463 -> 0.181463
  - {label: cog, name: cog, params: {}}
  # zmp: objective on train 1.64817 -> 0.186278
  - {label: zmp, name: zmp, params: {accel_source: measured, differentiation: {method: savitzky_golay, window: 17, order: 2}, warning: {debounce: 0.03}}}
  # sczmp: objective on train 0.250312 -> 0.109323
  - {label: sczmp, name: sczmp, params: {accel_source: measured, scope: {mode: kinematic}, filter: {type: butterworth2, cutoff_hz: 15.0}, differentiation: {method: savitzky_golay, window: 25, order: 2}, warning: {debounce: 0.03}}}
  # kalman_zmp: objective on train 1.67158 -> 0.113616
  - {label: kalman_zmp, name: kalman_zmp, params: {kalman: {jerk_psd: 0.1, length_sigma: 1.0e-6}}}
  # kalman_zmp_imu: objective on train 2.58909 -> 0.616669
  - {label: kalman_zmp_imu, name: kalman_zmp, params: {kalman: {use_imu: true, jerk_psd: 0.1, length_sigma: 1.0e-6, joint_accel_sigma: 4.0}}}
  # kalman_zmp_rocking: objective on train 7.60671 -> 0.112234
  - {label: kalman_zmp_rocking, name: kalman_zmp, params: {kalman: {use_imu: true, base_rocking: true, jerk_psd: 1.0, joint_accel_sigma: 4.0, length_sigma: 1.0e-6}, warning: {threshold: 0.05, hysteresis: 0.05, debounce: 0.1}}}

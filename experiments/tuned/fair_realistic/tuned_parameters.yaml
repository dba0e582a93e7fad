# Written by tiplab tune from the train set of experiments/fair_realistic.yaml (never its test set).
# The experiment's `tuned_parameters:` key reads it back.
kind: tuned_parameters
experiment: fair_realistic
estimator_model: 7c51b0d043119741
estimators:
  # cog: objective on train 0.181293 -> 0.181293
  - {label: cog, name: cog, params: {}}
  # zmp: objective on train 19.9538 -> 0.121991
  - {label: zmp, name: zmp, params: {accel_source: differentiate, differentiation: {method: savitzky_golay, window: 7, order: 2}}}
  # sczmp: objective on train 0.149747 -> 0.1231
  - {label: sczmp, name: sczmp, params: {accel_source: differentiate, scope: {mode: fixed}, filter: {type: butterworth2, cutoff_hz: 30.0}, differentiation: {method: savitzky_golay, window: 7, order: 2}}}
  # kalman_zmp: objective on train 0.119025 -> 0.112996
  - {label: kalman_zmp, name: kalman_zmp, params: {kalman: {use_gyro_rates: true, length_sigma: 1.0e-3}, differentiation: {method: savitzky_golay, window: 11, order: 2}}}
  # kalman_zmp_imu: objective on train 0.621828 -> 0.615275
  - {label: kalman_zmp_imu, name: kalman_zmp, params: {kalman: {use_gyro_rates: true, use_imu: true, length_sigma: 1.0e-3, attitude_time_constant: 0.3}, differentiation: {method: savitzky_golay, window: 11, order: 2}}}
  # kalman_zmp_rocking: objective on train 1.628 -> 0.0662528
  - {label: kalman_zmp_rocking, name: kalman_zmp, params: {kalman: {use_gyro_rates: true, use_imu: true, base_rocking: true, jerk_psd: 100.0, length_sigma: 1.0e-3, attitude_time_constant: 3.0, gyro_rate_sigma: 0.003}, differentiation: {method: savitzky_golay, window: 11, order: 2}, warning: {hysteresis: 0.05, debounce: 0.1, threshold: 0.05}}}

# Written by tiplab tune from the train set of experiments/fair_realistic.yaml (never its test set).
# The experiment's `tuned_parameters:` key reads it back.
kind: tuned_parameters
experiment: fair_realistic
estimator_model: bf902c226d202227
estimators:
  # cog: objective on train 1.20467 -> 1.20467
  - {label: cog, name: cog, params: {}}
  # zmp: objective on train 16.7011 -> 0.1191
  - {label: zmp, name: zmp, params: {accel_source: differentiate, differentiation: {method: savitzky_golay, window: 7, order: 2}, warning: {threshold: 0.2}}}
  # sczmp: objective on train 1.18028 -> 0.119758
  - {label: sczmp, name: sczmp, params: {accel_source: differentiate, scope: {mode: fixed}, filter: {type: butterworth2, cutoff_hz: 30.0}, differentiation: {method: savitzky_golay, window: 7, order: 2}, warning: {threshold: 0.2}}}
  # kalman_zmp: objective on train 1.16328 -> 0.122391
  - {label: kalman_zmp, name: kalman_zmp, params: {kalman: {use_gyro_rates: true, jerk_psd: 0.1, length_sigma: 1.0e-6, gyro_rate_sigma: 0.003}, differentiation: {method: savitzky_golay, window: 7, order: 2}}}
  # kalman_zmp_imu: objective on train 0.0786274 -> 0.0750367
  - {label: kalman_zmp_imu, name: kalman_zmp, params: {kalman: {use_gyro_rates: true, use_imu: true, length_sigma: 1.0e-3, attitude_time_constant: 0.3}, differentiation: {method: savitzky_golay, window: 7, order: 2}}}
  # kalman_zmp_rocking: objective on train 0.0191584 -> 0.0111892
  - {label: kalman_zmp_rocking, name: kalman_zmp, params: {kalman: {use_gyro_rates: true, use_imu: true, base_rocking: true, jerk_psd: 0.1, length_sigma: 1.0e-3, attitude_time_constant: 0.3}, differentiation: {method: savitzky_golay, window: 11, order: 2}}}

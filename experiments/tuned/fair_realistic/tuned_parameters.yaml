# Written by tiplab tune from the train set of experiments/fair_realistic.yaml (never its test set).
# The experiment's `tuned_parameters:` key reads it back.
kind: tuned_parameters
experiment: fair_realistic
estimator_model: 8bb0debe1d19ed62
estimators:
  # cog: objective on train 1.20731 -> 1.20731
  - {label: cog, name: cog, params: {}}
  # zmp: objective on train 15.0538 -> 0.170013
  - {label: zmp, name: zmp, params: {accel_source: differentiate, differentiation: {method: savitzky_golay, window: 7, order: 2}, warning: {threshold: 0.2, hysteresis: 0.05}}}
  # sczmp: objective on train 1.19234 -> 0.172252
  - {label: sczmp, name: sczmp, params: {accel_source: differentiate, scope: {mode: fixed}, filter: {type: butterworth2, cutoff_hz: 15.0}, differentiation: {method: savitzky_golay, window: 7, order: 2}, warning: {threshold: 0.2}}}
  # kalman_zmp: objective on train 1.18015 -> 0.363099
  - {label: kalman_zmp, name: kalman_zmp, params: {kalman: {use_gyro_rates: true, jerk_psd: 0.1, length_sigma: 1.0e-6}, differentiation: {method: savitzky_golay, window: 7, order: 2}, warning: {threshold: 0.05}}}
  # kalman_zmp_imu: objective on train 0.109549 -> 0.103903
  - {label: kalman_zmp_imu, name: kalman_zmp, params: {kalman: {use_gyro_rates: true, use_imu: true, length_sigma: 1.0e-3, attitude_time_constant: 0.3}, differentiation: {method: savitzky_golay, window: 7, order: 2}, warning: {threshold: 0.15, hysteresis: 0.05}}}
  # kalman_zmp_rocking: objective on train 0.242669 -> 0.0355788
  - {label: kalman_zmp_rocking, name: kalman_zmp, params: {kalman: {use_gyro_rates: true, use_imu: true, base_rocking: true, jerk_psd: 10.0, length_sigma: 1.0e-3, attitude_time_constant: 0.3}, differentiation: {method: savitzky_golay, window: 7, order: 2}, warning: {hysteresis: 0.05, debounce: 0.1}}}

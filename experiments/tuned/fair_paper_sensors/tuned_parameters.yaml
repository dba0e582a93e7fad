# Written by tiplab tune from the train set of experiments/fair_paper_sensors.yaml (never its test set).
# The experiment's `tuned_parameters:` key reads it back.
kind: tuned_parameters
experiment: fair_paper_sensors
estimator_model: 8bb0debe1d19ed62
estimators:
  # cog: objective on train 1.20742 -> 1.20742
  - {label: cog, name: cog, params: {}}
  # zmp: objective on train 0.331898 -> 0.249985
  - {label: zmp, name: zmp, params: {accel_source: measured, differentiation: {method: savitzky_golay, window: 25, order: 2}, warning: {threshold: 0.05}}}
  # sczmp: objective on train 1.17534 -> 0.16516
  - {label: sczmp, name: sczmp, params: {accel_source: measured, scope: {mode: fixed}, filter: {type: butterworth2, cutoff_hz: 10.0}, differentiation: {method: savitzky_golay, window: 25, order: 2}, warning: {threshold: 0.2}}}
  # kalman_zmp: objective on train 1.26024 -> 0.251545
  - {label: kalman_zmp, name: kalman_zmp, params: {kalman: {jerk_psd: 10.0, length_sigma: 1.0e-6}, warning: {threshold: 0.05}}}
  # kalman_zmp_imu: objective on train 0.190299 -> 0.105321
  - {label: kalman_zmp_imu, name: kalman_zmp, params: {kalman: {use_imu: true, jerk_psd: 0.1, length_sigma: 1.0e-6, joint_accel_sigma: 1.0}, warning: {threshold: 0.15, hysteresis: 0.05}}}
  # kalman_zmp_rocking: objective on train 2.31972 -> 0.10903
  - {label: kalman_zmp_rocking, name: kalman_zmp, params: {kalman: {use_imu: true, base_rocking: true, jerk_psd: 0.1, length_sigma: 1.0e-5}, warning: {threshold: 0.05, hysteresis: 0.05, debounce: 0.03}}}

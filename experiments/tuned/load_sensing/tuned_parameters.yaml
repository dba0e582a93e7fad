# Written by tiplab tune from the train set of experiments/load_sensing.yaml (never its test set).
# The experiment's `tuned_parameters:` key reads it back.
kind: tuned_parameters
experiment: load_sensing
estimator_model: 7c51b0d043119741
estimators:
  # cog: objective on train 1.17937 -> 1.17937
  - {label: cog, name: cog, params: {}}
  # zmp: objective on train 21.2548 -> 0.884224
  - {label: zmp, name: zmp, params: {accel_source: differentiate, differentiation: {method: savitzky_golay, window: 7, order: 2}, warning: {threshold: 0.3, hysteresis: 0.05}}}
  # sczmp: objective on train 1.19714 -> 1.17526
  - {label: sczmp, name: sczmp, params: {accel_source: differentiate, scope: {mode: kinematic}, filter: {type: butterworth2, cutoff_hz: 2.0}}}
  # kalman_zmp: objective on train 1.27887 -> 0.666161
  - {label: kalman_zmp, name: kalman_zmp, params: {kalman: {use_gyro_rates: true, jerk_psd: 10.0, length_sigma: 1.0e-3}, differentiation: {method: savitzky_golay, window: 25, order: 2}, warning: {threshold: 0.05}}}
  # load_sensing: objective on train 0.129136 -> 0.101812
  - {label: load_sensing, name: load_sensing, params: {load_sensing: {dynamics: static, load: vertical}, differentiation: {method: savitzky_golay, window: 11, order: 2}}}
  # load_sensing_zmp: objective on train 24.1669 -> 0.119352
  - {label: load_sensing_zmp, name: load_sensing, params: {load_sensing: {dynamics: static, cutoff_hz: 0.5, filter: none, load: vertical, friction: model}, warning: {threshold: 0.05, hysteresis: 0.05, debounce: 0.03}, differentiation: {method: savitzky_golay, window: 11, order: 2}}}

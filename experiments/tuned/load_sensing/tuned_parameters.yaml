# Written by tiplab tune from the train set of experiments/load_sensing.yaml (never its test set).
# The experiment's `tuned_parameters:` key reads it back.
kind: tuned_parameters
experiment: load_sensing
estimator_model: 8bb0debe1d19ed62
estimators:
  # cog: objective on train 1.1828 -> 1.1828
  - {label: cog, name: cog, params: {}}
  # zmp: objective on train 22.0156 -> 0.47917
  - {label: zmp, name: zmp, params: {accel_source: differentiate, differentiation: {method: savitzky_golay, window: 11, order: 2}, warning: {threshold: 0.2, debounce: 0.03}}}
  # sczmp: objective on train 1.17232 -> 0.495899
  - {label: sczmp, name: sczmp, params: {accel_source: differentiate, scope: {mode: none}, filter: {type: butterworth2, cutoff_hz: 2.0}, warning: {threshold: 0.3, hysteresis: 0.05, debounce: 0.1}, differentiation: {method: savitzky_golay, window: 11, order: 2}}}
  # kalman_zmp: objective on train 0.218534 -> 0.217455
  - {label: kalman_zmp, name: kalman_zmp, params: {kalman: {use_gyro_rates: true, jerk_psd: 0.1, length_sigma: 1.0e-3}, differentiation: {method: savitzky_golay, window: 25, order: 2}}}
  # load_sensing: objective on train 7.20952 -> 0.216102
  - {label: load_sensing, name: load_sensing, params: {load_sensing: {dynamics: static, filter: first_order, load: vertical}, warning: {threshold: 0.05, hysteresis: 0.05, debounce: 0.03}, differentiation: {method: savitzky_golay, window: 25, order: 2}}}
  # load_sensing_zmp: objective on train 7.94526 -> 0.117223
  - {label: load_sensing_zmp, name: load_sensing, params: {load_sensing: {dynamics: static, load: general, friction: none}, warning: {threshold: 0.05, hysteresis: 0.05, debounce: 0.1}}}
  # sczmp_load: objective on train 29.6144 -> 0.226282
  - {label: sczmp_load, name: sczmp, params: {accel_source: differentiate, scope: {mode: fixed}, filter: {type: butterworth2, cutoff_hz: 30.0}, load_correction: {load: vertical, filter: butterworth2, cutoff_hz: 0.5}, differentiation: {method: savitzky_golay, window: 11, order: 2}, warning: {debounce: 0.1}}}
  # kalman_zmp_load: objective on train 7.27257 -> 0.180184
  - {label: kalman_zmp_load, name: kalman_zmp, params: {kalman: {use_gyro_rates: true, jerk_psd: 10.0, length_sigma: 1.0e-3}, load_correction: {load: vertical, filter: butterworth2, cutoff_hz: 1.0}, differentiation: {method: savitzky_golay, window: 7, order: 2}, warning: {threshold: 0.05, hysteresis: 0.05, debounce: 0.03}}}

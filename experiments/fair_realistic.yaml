# The fair benchmark (issue 11; docs/experiments.md, "Fair protocol"), realistic sensor set:
# every estimator gets only what a machine carries (stroke sensors, MEMS IMUs, a swing encoder,
# pressure transducers; no joint acceleration, no attitude, no swing rate), is tuned by
# `tiplab tune` on the train set below (never the test set) with one objective for all, and is
# scored on the test set (`scenarios` x `seeds`) only.
#   ./build/opt/tiplab tune experiments/fair_realistic.yaml --out experiments/tuned/fair_realistic
#   ./build/opt/tiplab run experiments/fair_realistic.yaml --out results/fair_realistic
kind: experiment
name: fair_realistic
description: >
  Fair protocol, realistic sensors: the paper's Tables 3 and 4, the gentle case and the gentle
  case facing 10 deg uphill on a stiff and a soft mat (test: standing and tipping cells), tuned
  on other motions, postures, payloads and mats (train).
model: ../models/paper_scale.yaml
scenarios:                    # the test set: the only cases tiplab run scores
  - file: scenarios/paper_table3_stable.yaml
  - file: scenarios/paper_table4_unstable.yaml
  - file: scenarios/paper_gentle.yaml
  - name: gentle_uphill_10deg
    duration: 3.0
    settle_time: 1.0
    output_rate: 1000
    drive: hydraulic
    integrator: {method: rk_merson, accuracy: 1.0e-6}
    posture: {strokes: [0.020, 0.025, 0.020], swing_deg: 0}
    commands:
      boom: {type: sinusoid, amplitude: 0.075, frequency: 1.0, phase_deg: 0}
      arm: {type: sinusoid, amplitude: 0.060, frequency: 1.0, phase_deg: 0}
      bucket: {type: sinusoid, amplitude: 0.0125, frequency: 1.0, phase_deg: 0}
    swing: {amplitude_deg: 0, frequency: 0}
    ground: {slope_pitch_deg: -10.0, slope_roll_deg: 0, friction: true, damping: true}
    payload: {mass: 0, com: [0, 0, 0]}
seeds: {base: 20261213, count: 10}
train:                        # the tuning set: other motions, postures, payloads, grounds, seeds
  seeds: {base: 4242, count: 3}
  conditions:                 # the train grounds: others than the test's
    axes:
      - name: ground
        values:
          - {label: mat 1.5e8, set: {model.ground: {type: elastic, stiffness: 1.5e8, exponent: 1.0, damping: 20.0, friction: {model: bristle, coefficient: 0.6, stiction_length: 1.0e-4, damping_time: 0.005}}}}
          - {label: mat 1.25e8, set: {model.ground: {type: elastic, stiffness: 1.25e8, exponent: 1.0, damping: 20.0, friction: {model: bristle, coefficient: 0.6, stiction_length: 1.0e-4, damping_time: 0.005}}}}
  scenarios:
    - name: train_slow_large        # 0.8 Hz, phase-shifted arm, near the tipping amplitude
      duration: 3.0
      settle_time: 1.0
      output_rate: 1000
      drive: hydraulic
      integrator: {method: rk_merson, accuracy: 1.0e-6}
      posture: {strokes: [0.025, 0.020, 0.025], swing_deg: 0}
      commands:
        boom: {type: sinusoid, amplitude: 0.110, frequency: 0.8, phase_deg: 0}
        arm: {type: sinusoid, amplitude: 0.090, frequency: 0.8, phase_deg: 30}
        bucket: {type: sinusoid, amplitude: 0.020, frequency: 0.8, phase_deg: 0}
      swing: {amplitude_deg: 0, frequency: 0}
      ground: {slope_pitch_deg: 0, slope_roll_deg: 0, friction: true, damping: true}
      payload: {mass: 0, com: [0, 0, 0]}
    - name: train_payload_swing     # with a payload and a swing, side slope
      duration: 3.0
      settle_time: 1.0
      output_rate: 1000
      drive: hydraulic
      integrator: {method: rk_merson, accuracy: 1.0e-6}
      posture: {strokes: [0.020, 0.030, 0.015], swing_deg: 0}
      commands:
        boom: {type: sinusoid, amplitude: 0.060, frequency: 1.2, phase_deg: 0}
        arm: {type: sinusoid, amplitude: 0.050, frequency: 1.2, phase_deg: 0}
        bucket: {type: sinusoid, amplitude: 0.015, frequency: 1.2, phase_deg: 0}
      swing: {amplitude_deg: 20, frequency: 0.4}
      ground: {slope_pitch_deg: 0, slope_roll_deg: 5.0, friction: true, damping: true}
      payload: {mass: 0.3, com: [0, 0, 0]}
    - name: train_fast_downhill     # 1.4 Hz facing 6 deg downhill
      duration: 3.0
      settle_time: 1.0
      output_rate: 1000
      drive: hydraulic
      integrator: {method: rk_merson, accuracy: 1.0e-6}
      posture: {strokes: [0.015, 0.030, 0.020], swing_deg: 0}
      commands:
        boom: {type: sinusoid, amplitude: 0.090, frequency: 1.4, phase_deg: 0}
        arm: {type: sinusoid, amplitude: 0.080, frequency: 1.4, phase_deg: 0}
        bucket: {type: sinusoid, amplitude: 0.020, frequency: 1.4, phase_deg: 0}
      swing: {amplitude_deg: 0, frequency: 0}
      ground: {slope_pitch_deg: 6.0, slope_roll_deg: 0, friction: true, damping: true}
      payload: {mass: 0, com: [0, 0, 0]}
# The test grounds: the paper's scale machine tips on soft mats (docs/ground-truth.md), so the
# test set holds standing and tipping cells (Table 3 stands on the stiff mat and tips on the mat,
# Table 4 tips on both, the gentle cases stand): 4 scenarios x 2 grounds x 10 seeds.
conditions:
  axes:
    - name: ground
      values:
        - {label: stiff mat 2e8, set: {model.ground: {type: elastic, stiffness: 2.0e8, exponent: 1.0, damping: 20.0, friction: {model: bristle, coefficient: 0.6, stiction_length: 1.0e-4, damping_time: 0.005}}}}
        - {label: mat 1e8, set: {model.ground: {type: elastic, stiffness: 1.0e8, exponent: 1.0, damping: 20.0, friction: {model: bristle, coefficient: 0.6, stiction_length: 1.0e-4, damping_time: 0.005}}}}
tuning:                       # J = margin RMSE + 0.02 FA/min + 1.0 missed/events - 0.05 lead [s]
  false_alarm_penalty: 0.02
  missed_penalty: 1.0
  lead_reward: 0.05
  passes: 2
tuned_parameters: tuned/fair_realistic/tuned_parameters.yaml
sensors:
  set: realistic              # docs/estimators.md, "Sensor sets"; [assumption] values of an
  sample_rate: 100            # industrial MEMS IMU and magnetostrictive stroke sensor class
  strokes: {noise: 2.0e-5, resolution: 1.0e-5, bias_sigma: 1.0e-4, latency: 0.005, sample_rate: 100}
  imus:
    at: [undercarriage, upper, boom, arm]
    accel_bias_sigma: 0.02        # [m/s^2] ~2 mg turn-on residual
    accel_scale_sigma: 0.002      # 0.2 %
    accel_noise_density: 6.0e-4   # [m/s^2/sqrt(Hz)] ~60 ug/sqrt(Hz)
    gyro_bias_sigma: 5.0e-4       # [rad/s] ~0.03 deg/s
    gyro_noise_density: 1.5e-4    # [rad/s/sqrt(Hz)] ~0.009 deg/s/sqrt(Hz)
    bandwidth_hz: 40
  swing_encoder: {noise: 1.0e-4, resolution: 1.5e-4}   # [rad] ~15-bit absolute encoder
  pressures: {enabled: true, noise: 5.0e4, range: 4.0e7}  # [Pa] 0.5 bar noise, 400 bar range
estimators:
  - {name: cog}
  - name: zmp
    params: {accel_source: differentiate}
  - name: sczmp
    params: {accel_source: differentiate, scope: {mode: kinematic}, filter: {type: butterworth2, cutoff_hz: 5.0}}
  - name: kalman_zmp
    params: {kalman: {use_gyro_rates: true}}
  - label: kalman_zmp_imu
    name: kalman_zmp
    params: {kalman: {use_gyro_rates: true, use_imu: true}}
  - label: kalman_zmp_rocking
    name: kalman_zmp
    params: {kalman: {use_gyro_rates: true, use_imu: true, base_rocking: true}}
metrics: {event: no_return, warning_horizon: 1.0, startup_time: 0.2}
outputs: {time_series: false, truth_series: false, paper_claims: false}

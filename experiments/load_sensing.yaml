# Load sensing (issue 12, items 2-3): the load-sensing estimator (docs/estimators.md, "Load
# sensing") and SCZMP and the Kalman ZMP with the load-sensed correction against the kinematic
# estimators on held-out cases with a payload in the bucket that no estimator's model has, the
# bucket digging through soil and pressing on the ground (forces no kinematics can see), free
# motion (no payload: where pressure noise and seal friction only cost), a payload the
# estimators believe in but the bucket does not carry, and noisier pressure transducers. Fair
# protocol (docs/experiments.md): realistic sensors, hydraulic drive, every estimator tuned by
# `tiplab tune` on the train set below only, whose payloads (train.sweep) are none of the test
# set's.
#   ./build/opt/tiplab tune experiments/load_sensing.yaml --out experiments/tuned/load_sensing
#   ./build/opt/tiplab run experiments/load_sensing.yaml --out out/load_sensing --threads 2
kind: experiment
name: load_sensing
description: >
  Load sensing from cylinder pressures, alone and as a correction inside SCZMP and the Kalman
  ZMP, against CoG, ZMP, SCZMP and the Kalman ZMP: a payload held at reach and carried through
  the gentle motion (0 to 2 kg, unknown to every model), the bucket digging and pressing on the
  ground, a believed payload that is not there, and 2 bar pressure noise; tuned on other
  postures, motions, soils and payloads.
model: ../models/paper_scale.yaml
estimator_model: ../models/paper_scale.yaml
scenarios:                    # the test set
  - name: hold_at_reach         # the attachment held still, arm out: the payload's static moment
    duration: 2.0
    settle_time: 1.0
    output_rate: 1000
    drive: hydraulic
    integrator: {method: rk_merson, accuracy: 1.0e-6}
    posture: {strokes: [0.025, 0.035, 0.020], swing_deg: 0}
    commands:
      boom: {type: hold}
      arm: {type: hold}
      bucket: {type: hold}
    swing: {amplitude_deg: 0, frequency: 0}
    ground: {slope_pitch_deg: 0, slope_roll_deg: 0, friction: true, damping: true}
    payload: {mass: 0, com: [0.52, 0.0, 0.07]}
  - name: gentle_carry          # Table 3 at half amplitude with the payload in the bucket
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
    ground: {slope_pitch_deg: 0, slope_roll_deg: 0, friction: true, damping: true}
    payload: {mass: 0, com: [0.52, 0.0, 0.07]}
  - name: dig_drag              # the boom lowers the tip 8 mm into the soil, the arm drags it
    duration: 2.0               # (McKyes-Reece digging and the bucket-ground contact)
    settle_time: 1.0
    output_rate: 1000
    drive: hydraulic
    integrator: {method: rk_merson, accuracy: 1.0e-6}
    posture: {strokes: [0.025, 0.010, 0.020], swing_deg: 0}
    commands:
      boom: {type: ramp, knots: [[0, 0], [0.4, -0.008], [0.8, 0]]}
      arm: {type: ramp, knots: [[0.8, 0], [0.9, 0.004], [1.3, 0.004], [1.4, 0]]}
      bucket: {type: hold}
    swing: {amplitude_deg: 0, frequency: 0}
    ground: {slope_pitch_deg: 0, slope_roll_deg: 0, friction: true, damping: true}
    payload: {mass: 0, com: [0.52, 0.0, 0.07]}
    loads:                      # soil and contact of experiments/scenarios/paper_dig_and_swing.yaml
      digging: {width: 0.08, unit_weight: 15000, cohesion: 1500, n_gamma: 2.0, n_c: 4.0,
                normal_ratio: 0.3, soil_metal_friction: 0.5, transition_velocity: 0.005}
      bucket_ground: {stiffness: 3000, damping: 2.0, friction: 0.5, transition_velocity: 0.005}
  - name: bucket_press          # the boom presses the bucket tip on the ground and holds it
    duration: 2.0
    settle_time: 1.0
    output_rate: 1000
    drive: hydraulic
    integrator: {method: rk_merson, accuracy: 1.0e-6}
    posture: {strokes: [0.025, 0.010, 0.020], swing_deg: 0}
    commands:
      boom: {type: ramp, knots: [[0, 0], [0.4, -0.0075], [0.8, 0]]}
      arm: {type: hold}
      bucket: {type: hold}
    swing: {amplitude_deg: 0, frequency: 0}
    ground: {slope_pitch_deg: 0, slope_roll_deg: 0, friction: true, damping: true}
    payload: {mass: 0, com: [0.52, 0.0, 0.07]}
    loads:
      bucket_ground: {stiffness: 3000, damping: 2.0, friction: 0.5, transition_velocity: 0.005}
seeds: {base: 20261218, count: 5}
sweep:                        # the payload mismatch: truth payload vs the estimators' model
  mode: list
  cases:
    - {scenario.payload.mass: 0.0}      # free motion / empty bucket
    - {scenario.payload.mass: 0.5}
    - {scenario.payload.mass: 1.0}
    - {scenario.payload.mass: 2.0}
    - {scenario.payload.mass: 0.0, estimator_model.bodies.bucket.mass: 1.19}   # believed 1 kg
    - {scenario.payload.mass: 1.0, sensors.pressures.noise: 2.0e5}             # 2 bar noise
train:                        # other postures, motions, soils, payloads and seeds
  seeds: {base: 4343, count: 3}
  sweep:                      # its own payloads: tuning sees none of the test sweep's masses
    mode: list
    cases:
      - {scenario.payload.mass: 0.25}
      - {scenario.payload.mass: 0.75}
      - {scenario.payload.mass: 1.5}
      - {scenario.payload.mass: 0.25, estimator_model.bodies.bucket.mass: 0.94}  # believed 0.75 kg
      - {scenario.payload.mass: 0.75, sensors.pressures.noise: 1.5e5}             # 1.5 bar noise
  scenarios:
    - name: train_hold_payload
      duration: 2.0
      settle_time: 1.0
      output_rate: 1000
      drive: hydraulic
      integrator: {method: rk_merson, accuracy: 1.0e-6}
      posture: {strokes: [0.020, 0.020, 0.025], swing_deg: 0}
      commands:
        boom: {type: hold}
        arm: {type: hold}
        bucket: {type: hold}
      swing: {amplitude_deg: 0, frequency: 0}
      ground: {slope_pitch_deg: 0, slope_roll_deg: 0, friction: true, damping: true}
      payload: {mass: 1.5, com: [0.52, 0.0, 0.07]}
    - name: train_slow_payload
      duration: 3.0
      settle_time: 1.0
      output_rate: 1000
      drive: hydraulic
      integrator: {method: rk_merson, accuracy: 1.0e-6}
      posture: {strokes: [0.025, 0.020, 0.025], swing_deg: 0}
      commands:
        boom: {type: sinusoid, amplitude: 0.080, frequency: 0.8, phase_deg: 0}
        arm: {type: sinusoid, amplitude: 0.070, frequency: 0.8, phase_deg: 30}
        bucket: {type: sinusoid, amplitude: 0.015, frequency: 0.8, phase_deg: 0}
      swing: {amplitude_deg: 0, frequency: 0}
      ground: {slope_pitch_deg: 0, slope_roll_deg: 0, friction: true, damping: true}
      payload: {mass: 0.8, com: [0.52, 0.0, 0.07]}
    - name: train_swing_payload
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
      ground: {slope_pitch_deg: 0, slope_roll_deg: 0, friction: true, damping: true}
      payload: {mass: 0.3, com: [0.52, 0.0, 0.07]}
    - name: train_fast_empty
      duration: 3.0
      settle_time: 1.0
      output_rate: 1000
      drive: hydraulic
      integrator: {method: rk_merson, accuracy: 1.0e-6}
      posture: {strokes: [0.020, 0.025, 0.020], swing_deg: 0}
      commands:
        boom: {type: sinusoid, amplitude: 0.090, frequency: 1.4, phase_deg: 0}
        arm: {type: sinusoid, amplitude: 0.080, frequency: 1.4, phase_deg: 0}
        bucket: {type: sinusoid, amplitude: 0.020, frequency: 1.4, phase_deg: 0}
      swing: {amplitude_deg: 0, frequency: 0}
      ground: {slope_pitch_deg: 0, slope_roll_deg: 0, friction: true, damping: true}
      payload: {mass: 0, com: [0.52, 0.0, 0.07]}
    - name: train_dig           # another soil, posture and drag
      duration: 2.0
      settle_time: 1.0
      output_rate: 1000
      drive: hydraulic
      integrator: {method: rk_merson, accuracy: 1.0e-6}
      posture: {strokes: [0.025, 0.012, 0.020], swing_deg: 0}
      commands:
        boom: {type: ramp, knots: [[0, 0], [0.4, -0.009], [0.8, 0]]}
        arm: {type: ramp, knots: [[0.9, 0], [1.0, 0.003], [1.4, 0.003], [1.5, 0]]}
        bucket: {type: hold}
      swing: {amplitude_deg: 0, frequency: 0}
      ground: {slope_pitch_deg: 0, slope_roll_deg: 0, friction: true, damping: true}
      payload: {mass: 0, com: [0.52, 0.0, 0.07]}
      loads:
        digging: {width: 0.08, unit_weight: 16000, cohesion: 2500, n_gamma: 2.5, n_c: 5.0,
                  normal_ratio: 0.25, soil_metal_friction: 0.4, transition_velocity: 0.005}
        bucket_ground: {stiffness: 4000, damping: 2.0, friction: 0.4, transition_velocity: 0.005}
tuning:                       # as experiments/fair_realistic.yaml
  false_alarm_penalty: 0.02
  missed_penalty: 1.0
  lead_reward: 0.05
  passes: 2
tuned_parameters: tuned/load_sensing/tuned_parameters.yaml
sensors:                      # as experiments/fair_realistic.yaml
  set: realistic
  sample_rate: 100
  strokes: {noise: 2.0e-5, resolution: 1.0e-5, bias_sigma: 1.0e-4, latency: 0.005, sample_rate: 100}
  imus:
    at: [undercarriage, upper, boom, arm]
    accel_bias_sigma: 0.02
    accel_scale_sigma: 0.002
    accel_noise_density: 6.0e-4
    gyro_bias_sigma: 5.0e-4
    gyro_noise_density: 1.5e-4
    bandwidth_hz: 40
  swing_encoder: {noise: 1.0e-4, resolution: 1.5e-4}
  pressures: {enabled: true, noise: 5.0e4, range: 4.0e7}  # [Pa] 0.5 bar noise, 400 bar range
estimators:
  - {name: cog}
  - name: zmp
    params: {accel_source: differentiate}
  - name: sczmp
    params: {accel_source: differentiate, scope: {mode: kinematic}, filter: {type: butterworth2, cutoff_hz: 5.0}}
  - name: kalman_zmp
    params: {kalman: {use_gyro_rates: true}}
  - name: load_sensing            # starts static: CoG of the model + the sensed attachment load
    params: {load_sensing: {dynamics: static}}
  - label: load_sensing_zmp       # starts dynamic: the ZMP + the sensed load
    name: load_sensing
    params: {load_sensing: {dynamics: motion}}
  - label: sczmp_load             # SCZMP with the load-sensed correction (its clamp and filter kept)
    name: sczmp
    params: {accel_source: differentiate, scope: {mode: kinematic}, filter: {type: butterworth2, cutoff_hz: 5.0},
             load_correction: {load: general, filter: none}}
  - label: kalman_zmp_load        # the Kalman ZMP with the load-sensed correction
    name: kalman_zmp
    params: {kalman: {use_gyro_rates: true}, load_correction: {load: general, filter: none}}
metrics: {event: no_return, warning_horizon: 1.0, startup_time: 0.2}
outputs: {time_series: false, truth_series: false, paper_claims: false}

# The paper reproduction (the main job): the SCZMP paper's stable (Table 3) and unstable
# (Table 4) inputs on its scale machine, with its Gaussian joint-acceleration noise, through the
# CoG, ZMP, SCZMP and our Kalman ZMP, scored against the ground-truth centre of pressure.
# Values the paper does not give are assumptions, marked here and in docs/experiments.md.
kind: experiment
name: paper_reproduction
description: >
  SCZMP paper, Tables 3 and 4, on models/paper_scale.yaml; joint-acceleration noise of
  2 rad/s^2 (1 sigma) on each joint, 3 seeds; sensors at 100 Hz; every claim judged over a
  condition matrix of grounds, input frequencies and contact refinements, with the paper's
  idealised sensors (its claims) and the realistic sensor set beside them.
model: ../models/paper_scale.yaml
scenarios:
  - file: scenarios/paper_table3_stable.yaml
  - file: scenarios/paper_table4_unstable.yaml
sensors:
  set: paper                  # the paper's idealisation (docs/estimators.md, "Sensor sets")
  sample_rate: 100            # [assumption] a typical machine-controller rate
  stroke_noise: 0.0           # the paper's noise is on the accelerations only
  stroke_resolution: 0.0
  stroke_bias: [0, 0, 0]
  joint_accel: true           # the paper's ZMP uses joint accelerations ...
  joint_accel_noise: 2.0      # ... with Gaussian noise [assumption: 2 rad/s^2, 1 sigma]
  imu: {enabled: true, angle_noise: 0.002, rate_noise: 0.01}   # [assumption] a MEMS IMU on U;
                              # only the *_imu / *_rocking estimators read it
estimators:
  - {name: cog}
  - name: zmp
    params: {accel_source: measured}
  - name: sczmp               # Fig. 8: clamp to the kinematic error scope, 5 Hz Butterworth
    params: {accel_source: measured, scope: {mode: kinematic}, filter: {type: butterworth2, cutoff_hz: 5.0}}
  - name: kalman_zmp
    params: {kalman: {joint_accel_sigma: 2.0, length_sigma: 1.0e-6}}   # the sensors' noise levels
  - label: kalman_zmp_imu     # ours, with gravity tilted by the undercarriage IMU
    name: kalman_zmp
    params: {kalman: {joint_accel_sigma: 2.0, length_sigma: 1.0e-6, use_imu: true}}
  - label: kalman_zmp_rocking # ours, also with the base's rotation from the IMU rates
    name: kalman_zmp
    params: {kalman: {joint_accel_sigma: 2.0, length_sigma: 1.0e-6, use_imu: true, base_rocking: true}}
metrics:
  event: no_return            # the mass centre past the vertical plane through the tipping edge
  startup_time: 0.2           # warning episodes begun earlier are start-up warnings, reported apart
  warning_horizon: 1.0        # an episode ended over 1 s before the event is a false alarm
seeds: {base: 20261213, count: 3}     # few seeds: the matrix, not the noise, is what varies
# The parameters the paper leaves open, as a condition matrix (docs/experiments.md, "Condition
# matrix"): every claim is judged in each of the 5 x 2 x 2 = 20 conditions of each sensor set
# (C0-C19 the paper's, C20-C39 the realistic set beside it; the ground truths are shared). The
# first value of the ground and frequency axes is the model's and scenarios' own, so condition C0
# is the unmodified case (the one plotted).
conditions:
  axes:
    - name: sensors            # the paper's idealisation (its claims are judged on it) and, beside
      values:                  # it, the realistic set of the fair benchmark (docs/estimators.md)
        - {label: paper, set: {}}
        - label: realistic     # what a machine carries; values as experiments/fair_realistic.yaml
          set:
            sensors:
              set: realistic
              sample_rate: 100
              strokes: {noise: 2.0e-5, resolution: 1.0e-5, bias_sigma: 1.0e-4, latency: 0.005, sample_rate: 100}
              imus: {at: [undercarriage, upper, boom, arm], accel_bias_sigma: 0.02, accel_scale_sigma: 0.002,
                     accel_noise_density: 6.0e-4, gyro_bias_sigma: 5.0e-4, gyro_noise_density: 1.5e-4,
                     bandwidth_hz: 40}
              swing_encoder: {noise: 1.0e-4, resolution: 1.5e-4}
              pressures: {enabled: true, noise: 5.0e4, range: 4.0e7}
            # no measured accelerations: differentiated strokes, and the link gyros for ours
            estimators.zmp.accel_source: differentiate
            estimators.sczmp.accel_source: differentiate
            estimators.kalman_zmp.kalman: {length_sigma: 2.0e-5, use_gyro_rates: true}
            estimators.kalman_zmp_imu.kalman: {length_sigma: 2.0e-5, use_gyro_rates: true, use_imu: true}
            estimators.kalman_zmp_rocking.kalman: {length_sigma: 2.0e-5, use_gyro_rates: true, use_imu: true, base_rocking: true}
    - name: ground             # grounds by name (docs/model.md, "Grounds")
      values:
        - {label: rigid, set: {}}                                          # the model's own: the lab floor
        - {label: stiff mat, set: {model.ground: {type: elastic, stiffness: 2.0e8, exponent: 1.0, damping: 20.0, friction: {model: bristle, coefficient: 0.6, stiction_length: 1.0e-4, damping_time: 0.005}}}}
        - {label: mat, set: {model.ground: {type: elastic, stiffness: 1.0e8, exponent: 1.0, damping: 20.0, friction: {model: bristle, coefficient: 0.6, stiction_length: 1.0e-4, damping_time: 0.005}}}}
        - {label: lete_sand, set: {model.ground: {type: soil, name: lete_sand, damping: 20.0, friction: {model: bristle, damping_time: 0.005}}}}
        - {label: clayey_loam, set: {model.ground: {type: soil, name: clayey_loam, damping: 20.0, friction: {model: bristle, damping_time: 0.005}}}}
    - name: frequency          # of the sinusoidal cylinder velocities (not in the paper)
      values:
        - label: 1 Hz          # the scenarios' own
          set: {scenario.commands.boom.frequency: 1.0, scenario.commands.arm.frequency: 1.0,
                scenario.commands.bucket.frequency: 1.0}
        - label: 0.7 Hz        # the strokes A / (pi f) fit only from near the retracted ends
          set: {scenario.commands.boom.frequency: 0.7, scenario.commands.arm.frequency: 0.7,
                scenario.commands.bucket.frequency: 0.7,
                scenario.posture.strokes: [0.002, 0.005, 0.020]}
    - name: contact            # contact refinement of the soils: quadrature sections and the
      values:                  # step cap of the soil memory (no effect on the elastic grounds)
        - {label: default, set: {}}
        - {label: finer, set: {model.undercarriage.contact_sections: 4, model.undercarriage.soil_memory_max_step: 5.0e-4}}
outputs: {time_series: true, truth_series: true, paper_claims: true}

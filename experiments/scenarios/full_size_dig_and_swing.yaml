# Dig and swing (issue 12), the 50 t machine in the hydraulic drive: the boom lowers the tip
# from 0.19 m above the ground to about 0.2 m deep, the arm drags it through a firm cohesive soil
# (digging law) while the swing starts (0.1 Hz, up to 40 deg), the filled bucket (4 t, 2.5 m^3
# at 1.6 t/m^3, picked up at 3 s) is raised and swung and dumped at 7 s. Bucket-ground contact
# 1 MN/m. [assumption] soil: cohesion 30 kPa, unit weight 18 kN/m^3, N_gamma 2, N_c 4; width
# 1.5 m (docs/loads.md).
kind: scenario
scenario:
  name: full_size_dig_and_swing
  duration: 9.0
  settle_time: 1.5
  output_rate: 100
  drive: hydraulic
  integrator: {method: rk_merson, accuracy: 1.0e-6}
  posture: {strokes: [0.625, 0.7, 0.5], swing_deg: 0}
  commands:
    boom: {type: ramp, knots: [[0, 0], [0.5, -0.1], [1.0, 0], [3.0, 0], [3.5, 0.2], [4.0, 0]]}
    arm: {type: ramp, knots: [[1.0, 0], [1.4, 0.1], [2.6, 0.1], [3.0, 0]]}
    bucket: {type: hold}
  swing: {amplitude_deg: 20, frequency: 0.1}
  ground: {slope_pitch_deg: 0, slope_roll_deg: 0, friction: true, damping: true}
  payload: {mass: 0, com: [0, 0, 0]}
  loads:
    payload_schedule:
      transition: 0.5
      steps:
        - {t: 3.0, mass: 4000, com: [8.0, 0, 0.0]}
        - {t: 7.0, mass: 0, com: [8.0, 0, 0.0]}
    digging: {width: 1.5, unit_weight: 18000, cohesion: 30000, n_gamma: 2.0, n_c: 4.0,
              normal_ratio: 0.3, soil_metal_friction: 0.5, transition_velocity: 0.02}
    bucket_ground: {stiffness: 1.0e6, damping: 1.0, friction: 0.5, transition_velocity: 0.02}

# Dig and swing (issue 12), the scale machine in the hydraulic drive: the boom lowers the bucket
# tip 24 mm above the ground into the soil (about 20 mm deep), the arm drags it in through the
# soil (digging law) while the swing starts turning (0.1 Hz, up to 40 deg), the filled bucket
# (1 kg, picked up at 2.2 s) is raised and swung, and dumped at 6 s. The tip rests on the
# ground through the bucket-ground contact, a soft one (3 kN/m: a loose soil's bearing under
# the edge). [assumption] soil: a loose lab sand, N_gamma and N_c for a steep edge (McKyes'
# charts give 1-5 and 2-10); docs/loads.md.
kind: scenario
scenario:
  name: paper_dig_and_swing
  duration: 8.0
  settle_time: 1.0
  output_rate: 200
  drive: hydraulic
  integrator: {method: rk_merson, accuracy: 1.0e-6}
  posture: {strokes: [0.025, 0.010, 0.020], swing_deg: 0}
  commands:
    boom: {type: ramp, knots: [[0, 0], [0.4, -0.014], [0.8, 0], [2.5, 0], [2.9, 0.05], [3.3, 0]]}
    arm: {type: ramp, knots: [[0.8, 0], [1.1, 0.015], [2.2, 0.015], [2.5, 0]]}
    bucket: {type: hold}
  swing: {amplitude_deg: 20, frequency: 0.1}
  ground: {slope_pitch_deg: 0, slope_roll_deg: 0, friction: true, damping: true}
  payload: {mass: 0, com: [0, 0, 0]}
  loads:
    payload_schedule:
      transition: 0.3
      steps:
        - {t: 2.2, mass: 1.0, com: [0.519364, 0, 0.062159]}   # the bucket's mass centre
        - {t: 6.0, mass: 0, com: [0.519364, 0, 0.062159]}
    digging: {width: 0.08, unit_weight: 15000, cohesion: 1500, n_gamma: 2.0, n_c: 4.0,
              normal_ratio: 0.3, soil_metal_friction: 0.5, transition_velocity: 0.005}
    bucket_ground: {stiffness: 3000, damping: 2.0, friction: 0.5, transition_velocity: 0.005}

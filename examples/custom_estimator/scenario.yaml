# A short boom and arm motion (1 s) for the custom-estimator example.
kind: scenario
scenario:
  name: boom_arm_1s
  duration: 1.0
  settle_time: 0.2
  output_rate: 200
  drive: kinematic
  integrator: {method: rk_merson, accuracy: 1.0e-5}
  posture: {strokes: [0.020, 0.025, 0.020], swing_deg: 0}
  commands:
    boom: {type: sinusoid, amplitude: 0.05, frequency: 1.0, phase_deg: 0}
    arm: {type: sinusoid, amplitude: 0.04, frequency: 1.0, phase_deg: 0}
    bucket: {type: hold}
  swing: {amplitude_deg: 0, frequency: 0}
  ground: {slope_pitch_deg: 0, slope_roll_deg: 0, friction: true, damping: true}
  payload: {mass: 0, com: [0, 0, 0]}

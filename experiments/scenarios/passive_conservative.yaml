# Conservation checks of the ground truth (docs/validation.md: energy and constraint drift):
# the paper-scale machine with cylinder forces off (drive: passive), ground friction and
# contact damping off, released at t = 0 from a mid-stroke posture: the front falls and rocks
# on the ground; mechanical energy (kinetic + gravity + ground elastic) is conserved.
kind: scenario
scenario:
  name: passive_conservative
  duration: 0.5
  settle_time: 0.0
  output_rate: 100
  drive: passive
  integrator: {method: rk_merson, accuracy: 1.0e-9}
  posture: {strokes: [0.020, 0.025, 0.020], swing_deg: 0}
  commands:
    boom: {type: hold}
    arm: {type: hold}
    bucket: {type: hold}
  swing: {amplitude_deg: 0, frequency: 0}
  ground: {slope_pitch_deg: 0, slope_roll_deg: 0, friction: false, damping: false}
  payload: {mass: 0, com: [0, 0, 0]}

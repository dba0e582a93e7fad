# The paper's stable case (Table 3): sinusoidal cylinder velocities over 0-3 s with amplitudes
# boom 150, arm 120, bucket 25 mm/s. Frequency and phase are not in the paper: [assumption]
# 1 Hz, all in phase, from a mid-stroke posture. 1 Hz is about the slowest frequency at which
# the commanded strokes (2 A / omega) fit the scale cylinders' strokes (docs/ground-truth.md).
kind: scenario
scenario:
  name: paper_table3_stable
  duration: 3.0
  settle_time: 1.0
  output_rate: 1000
  drive: hydraulic
  integrator: {method: rk_merson, accuracy: 1.0e-6}
  posture: {strokes: [0.020, 0.025, 0.020], swing_deg: 0}
  commands:
    boom: {type: sinusoid, amplitude: 0.150, frequency: 1.0, phase_deg: 0}
    arm: {type: sinusoid, amplitude: 0.120, frequency: 1.0, phase_deg: 0}
    bucket: {type: sinusoid, amplitude: 0.025, frequency: 1.0, phase_deg: 0}
  swing: {amplitude_deg: 0, frequency: 0}
  ground: {slope_pitch_deg: 0, slope_roll_deg: 0, friction: true, damping: true}
  payload: {mass: 0, com: [0, 0, 0]}

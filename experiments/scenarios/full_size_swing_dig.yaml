# A full-size work cycle: boom, arm and bucket sinusoids at 0.25 Hz with a 20 deg swing
# sinusoid, from mid-stroke. [assumption] amplitudes within the cylinders' rated speeds
# (700 L/min on a 220 mm bore is about 0.3 m/s).
kind: scenario
scenario:
  name: full_size_swing_dig
  duration: 4.0
  settle_time: 1.5
  output_rate: 500
  drive: hydraulic
  integrator: {method: rk_merson, accuracy: 1.0e-6}
  posture: {strokes: [0.6, 0.7, 0.5], swing_deg: 0}
  commands:
    boom: {type: sinusoid, amplitude: 0.10, frequency: 0.25, phase_deg: 0}
    arm: {type: sinusoid, amplitude: 0.15, frequency: 0.25, phase_deg: 0}
    bucket: {type: sinusoid, amplitude: 0.10, frequency: 0.25, phase_deg: 0}
  swing: {amplitude_deg: 20, frequency: 0.25}
  ground: {slope_pitch_deg: 0, slope_roll_deg: 0, friction: true, damping: true}
  payload: {mass: 0, com: [8.0, 0, 0.5]}

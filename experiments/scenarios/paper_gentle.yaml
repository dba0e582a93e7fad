# The base case of the sweeps: the paper's Table 3 inputs at half amplitude (1 Hz), where the
# scale machine rocks but stays standing (experiments/sweep_amplitude.yaml shows the full
# amplitudes tip it). [assumption] as in paper_table3_stable.yaml otherwise.
kind: scenario
scenario:
  name: paper_gentle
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
  payload: {mass: 0, com: [0, 0, 0]}

# Slew on a slope with a load (issue 12), the 50 t machine in the hydraulic drive on a 10 deg
# cross slope (right side, -y, downhill): the attachment at reach picks up 6 t at 0.5 s and
# slews 90 deg to the right, downhill (reaching -90 deg at 5 s). [assumption] docs/loads.md.
kind: scenario
scenario:
  name: full_size_slope_slew_load
  duration: 7.0
  settle_time: 1.5
  output_rate: 100
  drive: hydraulic
  integrator: {method: rk_merson, accuracy: 1.0e-6}
  posture: {strokes: [0.6, 0.3, 0.5], swing_deg: 0}
  commands: {boom: {type: hold}, arm: {type: hold}, bucket: {type: hold}}
  swing: {amplitude_deg: -45, frequency: 0.1}
  ground: {slope_pitch_deg: 0, slope_roll_deg: 10, friction: true, damping: true}
  payload: {mass: 0, com: [0, 0, 0]}
  loads:
    payload_schedule:
      transition: 0.5
      steps:
        - {t: 0.5, mass: 6000, com: [8.0, 0, 0.0]}

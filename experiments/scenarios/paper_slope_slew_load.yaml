# Slew on a slope with a load (issue 12), the scale machine in the hydraulic drive on a 10 deg
# cross slope (the plane rolled about x: its right side, -y, is downhill): the attachment at
# reach picks up 2 kg at 0.5 s and slews 90 deg to the right, towards the downhill side
# (psi = -45 (1 - cos 2 pi 0.1 t) deg, reaching -90 deg at 5 s). [assumption] docs/loads.md.
kind: scenario
scenario:
  name: paper_slope_slew_load
  duration: 7.0
  settle_time: 1.0
  output_rate: 200
  drive: hydraulic
  integrator: {method: rk_merson, accuracy: 1.0e-6}
  posture: {strokes: [0.035, 0.010, 0.020], swing_deg: 0}
  commands: {boom: {type: hold}, arm: {type: hold}, bucket: {type: hold}}
  swing: {amplitude_deg: -45, frequency: 0.1}
  ground: {slope_pitch_deg: 0, slope_roll_deg: 10, friction: true, damping: true}
  payload: {mass: 0, com: [0, 0, 0]}
  loads:
    payload_schedule:
      transition: 0.5
      steps:
        - {t: 0.5, mass: 2.0, com: [0.519364, 0, 0.062159]}

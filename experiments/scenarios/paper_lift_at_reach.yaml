# Lift at reach until tip (issue 12): the scale machine holds its attachment at full reach (arm
# extended, C4 about 0.52 m from the swing axis) in the hydraulic drive while a vertical load on
# C4 grows by 8 N/s (docs/loads.md, point loads). The static lift chart (tiplab liftchart,
# bucket removed) puts the tipping load there near 45 N: the machine should tip forward after
# about 5 s. [assumption] posture and rate chosen for a quasi-static ramp.
kind: scenario
scenario:
  name: paper_lift_at_reach
  duration: 10.0
  settle_time: 1.0
  output_rate: 200
  drive: hydraulic
  integrator: {method: rk_merson, accuracy: 1.0e-6}
  posture: {strokes: [0.035, 0.002, 0.020], swing_deg: 0}
  commands: {boom: {type: hold}, arm: {type: hold}, bucket: {type: hold}}
  swing: {amplitude_deg: 0, frequency: 0}
  ground: {slope_pitch_deg: 0, slope_roll_deg: 0, friction: true, damping: true}
  payload: {mass: 0, com: [0, 0, 0]}
  loads:
    point_loads:
      - {body: arm, point: [0.475614, 0, 0.103931], initial: 0, rate: 8.0}   # at C4

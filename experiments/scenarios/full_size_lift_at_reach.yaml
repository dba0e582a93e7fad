# Lift at reach until tip (issue 12), the 50 t machine: attachment at reach (arm extended) in
# the hydraulic drive, a vertical load on C4 growing by 15 kN/s (docs/loads.md). The lift chart
# puts the tipping load at 9 m radius near 110 kN (bucket removed): the machine should tip after
# about 6-8 s. [assumption] posture and rate.
kind: scenario
scenario:
  name: full_size_lift_at_reach
  duration: 12.0
  settle_time: 1.5
  output_rate: 100
  drive: hydraulic
  integrator: {method: rk_merson, accuracy: 1.0e-6}
  posture: {strokes: [0.6, 0.05, 0.5], swing_deg: 0}
  commands: {boom: {type: hold}, arm: {type: hold}, bucket: {type: hold}}
  swing: {amplitude_deg: 0, frequency: 0}
  ground: {slope_pitch_deg: 0, slope_roll_deg: 0, friction: true, damping: true}
  payload: {mass: 0, com: [0, 0, 0]}
  loads:
    point_loads:
      - {body: arm, point: [7.5958, 0, 0.9339], initial: 0, rate: 15000.0}   # at C4

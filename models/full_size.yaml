# A full-size crawler excavator (about 50 t), built on the pin table of the MathWorks
# "Excavator-Simscape" example, Design A (BSD-3-Clause; ../shared/notes/reference-data.md s. 2).
# SI units throughout. Side-plane points are (x forward, z up) in the upper-structure frame S at
# the reference pose; S has its origin on the swing axis at the swing bearing.
# "[source]" marks a value taken from the source; "[assumption]" a value we chose, with the
# reason. docs/model.md lists every assumption in one table.
kind: excavator_model
name: full_size
description: >
  Full-size crawler excavator on the MathWorks Excavator-Simscape Design A pin table; masses of
  boom and stick and all cylinder bores, rods, strokes, relief pressures and flows from the same
  source; undercarriage, upper structure, bucket mass and ground are assumptions (docs/model.md).

mechanism:
  plane_y: 0.0             # [assumption] boom on the machine's centre line
  pins:                    # [source] Design A, verbatim; the source frame is taken as S
    boom_foot:            [0.0000, 0.7000]   # A1
    boom_cylinder_base:   [0.9000, 0.4750]   # A2
    boom_cylinder_rod:    [1.6825, 3.6050]   # B1
    arm_cylinder_base:    [1.8050, 4.1269]   # B2
    arm_pivot:            [5.7012, 3.2253]   # B3
    arm_cylinder_rod:     [5.6642, 4.2641]   # C1
    bucket_cylinder_base: [6.4528, 3.6418]   # C2
    rocker_pivot:         [7.2375, 1.5979]   # C3
    bucket_pivot:         [7.5958, 0.9339]   # C4
    rocker_link:          [8.0225, 2.0441]   # E1
    link_bucket:          [8.1467, 1.3393]   # D1
    bucket_tip:           [8.3501, -0.8885]  # D2

undercarriage:
  body:
    mass: 20000.0          # [assumption] 40 % of a 50 t machine (typical crawler share)
    com: [0.0, 0.0, 0.55]  # [assumption] centred, at half the track frame height (U frame)
    inertia_box: [4.5, 3.35, 1.1]  # [assumption] uniform box of the track frame's envelope
  track_length: 4.5        # [assumption] idler-sprocket contact length of the 50 t class
  shoe_width: 0.6          # [assumption] standard shoe of that class
  gauge: 2.75              # [assumption] track centre distance of that class
  contact_points_along: 20 # readout rows per track (grid formulation: the grid, 20 x 2 points)
  contact_points_across: 2
  contact_formulation: patch  # pressure integrated over each track's loaded patch (converged)
  contact_sections: 1      # exact for a linear ground; soils: sections along x (docs/model.md)

swing:
  axis_x: 0.0              # [assumption] swing axis over the centre of the tracks
  bearing_height: 1.10     # [assumption] puts the boom foot 1.8 m above ground (50 t class)

bodies:
  upper_structure:
    mass: 18000.0          # [assumption] revolving frame, engine, cab and counterweight
    com: [-0.80, 0.0, 0.90]  # [assumption] behind the swing axis: the counterweight dominates
    inertia_box: [5.0, 3.0, 1.8]
  boom:
    mass: 7226.51          # [source]
    com: [2.2972, 0.0, 2.9143]  # [assumption] centroid of the pins A1, B1, B2, B3
    inertia_box: [6.2, 0.8, 0.9]  # [assumption] box along the boom (source gives no inertias)
  arm:
    mass: 3327.88          # [source]
    com: [6.5303, 0.0, 2.7326]  # [assumption] centroid of the pins B3, C1, C2, C3, C4
    inertia_box: [1.2, 0.6, 3.2]
  bucket:
    mass: 2000.0           # [assumption] empty 2.5 m^3 bucket; the source's 5119.51 kg looks like
                           # bucket plus payload, so the payload is an experiment parameter
    com: [8.0309, 0.0, 0.4616]  # [assumption] centroid of the pins C4, D1, D2
    inertia_box: [1.5, 1.6, 1.8]
  rocker:
    mass: 150.0            # [assumption] forged side links
    com: [7.6300, 0.0, 1.8210]  # [assumption] midpoint of C3-E1
    inertia_box: [0.3, 0.4, 1.2]
  link:
    mass: 200.0            # [assumption] connecting (H-) link
    com: [8.0846, 0.0, 1.6917]  # [assumption] midpoint of E1-D1
    inertia_box: [0.3, 0.6, 0.8]

cylinders:
  boom:
    bore: 0.220            # [source]
    rod_diameter: 0.150    # [source]
    length_min: 2.60       # [assumption] closed length; with the source stroke 1.3 m the reference
    length_max: 3.90       #   pose (3.226 m) lies mid-stroke
    dead_volume: 2.0e-3    # [assumption] 2 L of hose and end volume per chamber
    max_acceleration: 1.5  # [assumption] stroke acceleration spec (SCZMP error scope)
    valve: {rated_flow: 0.011667, rated_pressure_drop: 3.5e6, laminar_pressure: 2.0e5, bandwidth_hz: 35.0}
                           # rated flow [source] 700 L/min; drop, laminar limit, bandwidth from
                           # reference-data s. 3 (Chrono ChHydraulicActuator defaults)
    friction: {coulomb: 5000.0, viscous: 5000.0, transition_velocity: 0.005}
                           # viscous [source] 5e3 N s/m; Coulomb [assumption] 0.4 % of max force
    cushion: {length: 0.03, stiffness: 1.0e8, damping: 2.0}   # [assumption]
    servo: {stiffness: 4.0e8, damping: 1.8e7, bandwidth_hz: 20.0}  # [assumption] ~5 Hz loop
    stroke_gain: 5.0       # [assumption] full valve opening at 0.2 m stroke error (50 1/m made
                           # the pressure-flow loop oscillate: docs/model.md)
  arm:
    bore: 0.250            # [source]
    rod_diameter: 0.170    # [source]
    length_min: 3.10       # [assumption] source stroke 1.5 m around the reference 3.862 m
    length_max: 4.60
    dead_volume: 2.0e-3
    max_acceleration: 1.5
    valve: {rated_flow: 0.010, rated_pressure_drop: 3.5e6, laminar_pressure: 2.0e5, bandwidth_hz: 35.0}
                           # rated flow [source] 600 L/min
    friction: {coulomb: 5000.0, viscous: 5000.0, transition_velocity: 0.005}
    cushion: {length: 0.03, stiffness: 1.0e8, damping: 2.0}
    servo: {stiffness: 2.0e8, damping: 8.0e6, bandwidth_hz: 20.0}
    stroke_gain: 5.0
  bucket:
    bore: 0.220            # [source]
    rod_diameter: 0.160    # [source]
    length_min: 1.90       # [assumption] source stroke 1.0 m; the four-bar closes from 1.873 m
    length_max: 2.90
    dead_volume: 1.5e-3
    max_acceleration: 1.5
    valve: {rated_flow: 0.006667, rated_pressure_drop: 3.5e6, laminar_pressure: 2.0e5, bandwidth_hz: 35.0}
                           # [assumption] 400 L/min (source gives boom and stick flows only)
    friction: {coulomb: 4000.0, viscous: 5000.0, transition_velocity: 0.005}
    cushion: {length: 0.03, stiffness: 1.0e8, damping: 2.0}
    servo: {stiffness: 1.0e8, damping: 2.0e6, bandwidth_hz: 20.0}
    stroke_gain: 5.0

hydraulics:
  supply_pressure: 3.5e7   # [source] pump relief 350 bar, taken as a constant supply
  tank_pressure: 1.0e5     # [source-class] reference-data s. 3
  bulk_modulus: 1.4e9      # [source-class] reference-data s. 3, "1.4e9 common"
  relief_pressure: 4.0e7   # [source] function relief 400 bar
  relief_flow_gain: 5.0e-9 # [assumption] 0.01 m^3/s at 20 bar above the setting

ground:                    # [assumption] firm soil: the secant stiffness of North Gower clayey loam
  type: elastic            # (Bekker, docs/model.md) at this machine's 92 kPa: 10 mm static sinkage
  stiffness: 9.0e6         # pressure per metre of sinkage [Pa/m]
  exponent: 1.0            # Winkler foundation (linear)
  damping: 20.0            # Hunt-Crossley [s/m]; well damped, as a soil is
  friction: {model: bristle, coefficient: 0.6, stiction_length: 0.02, damping_time: 0.05}  # Janosi K of that loam

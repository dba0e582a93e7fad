# The scale excavator of the SCZMP paper (../shared/seed/000_d29c1f3a585ec2ab.txt, Table 2;
# ../shared/notes/reference-data.md s. 1). SI units throughout. Side-plane points are
# (x forward, z up) in the upper-structure frame S at the reference pose; S has its origin on the
# swing axis at the swing bearing.
# "[paper]" marks a Table 2 value (verbatim, converted to SI); "[assumption]" a value we chose,
# with the reason. docs/model.md lists every assumption in one table.
kind: excavator_model
name: paper_scale
description: >
  Scale excavator of Yu et al. (SCZMP paper), Table 2: masses, link lengths L1-L3, mass-centre
  distances l1-l3 and offsets alpha1-3, x_joint and support length verbatim. The pin table keeps
  the shape of models/full_size.yaml, each link scaled about its proximal joint to the paper's
  lengths (tools/derive_paper_geometry.py). Tracks, inertias, cylinders, hydraulics and ground are
  assumptions (docs/model.md).

mechanism:
  plane_y: 0.0             # [assumption]
  pins:                    # derived by tools/derive_paper_geometry.py:
    boom_foot:            [0.051740, 0.060000]   # A1: x = x_joint [paper]; height [assumption]
    boom_cylinder_base:   [0.104913, 0.046707]   # A2
    boom_cylinder_rod:    [0.151145, 0.231632]   # B1
    arm_cylinder_base:    [0.158382, 0.262467]   # B2
    arm_pivot:            [0.388576, 0.209199]   # B3: |A1 B3| = L1 = 368.40 mm [paper]
    arm_cylinder_rod:     [0.386876, 0.256921]   # C1
    bucket_cylinder_base: [0.423104, 0.228333]   # C2
    rocker_pivot:         [0.459154, 0.134436]   # C3
    bucket_pivot:         [0.475614, 0.103931]   # C4: |B3 C4| = L2 = 136.59 mm [paper]
    rocker_link:          [0.495217, 0.154934]   # E1
    link_bucket:          [0.507953, 0.127729]   # D1
    bucket_tip:           [0.519893, -0.003047]  # D2: |C4 D2| = L3 = 115.78 mm [paper]

undercarriage:
  body:
    mass: 9.11             # [paper] driving unit
    com: [0.021, 0.0, 0.035]  # [paper] x_d = 21 mm, height 35 mm (Table 2's garbled "x_y")
    inertia_box: [0.22, 0.20, 0.05]  # [assumption] uniform box of the track envelope
  track_length: 0.200      # [paper] support length Lsp
  shoe_width: 0.040        # [assumption] about 1:15 of a 20 t machine's shoe
  gauge: 0.160             # [assumption] same scale
  contact_points_along: 20 # readout rows per track (grid formulation: the grid, 20 x 2 points)
  contact_points_across: 2
  contact_formulation: patch  # pressure integrated over each track's loaded patch (converged)
  contact_sections: 1      # exact for a linear ground; soils: sections along x (docs/model.md)
  soil_memory_max_step: 0.0  # soils: the memory's step cap [s], 0 none (docs/model.md)

swing:
  axis_x: 0.0              # [assumption] swing axis over the centre of the support length
  bearing_height: 0.060    # [assumption]

bodies:
  upper_structure:
    mass: 16.94            # [paper] cabin
    com: [-0.0225, 0.0, 0.050] # [paper] |x_c| = 22.5 mm, height 110 mm above ground (garbled
                               # "x_y"); [assumption] behind the swing axis (counterweight side)
    inertia_box: [0.25, 0.18, 0.10]  # [assumption]
  boom:
    mass: 7.07             # [paper]
    com: [0.176956, 0.0, 0.159925]  # [paper] l1 = 160.20 mm at alpha1 = 14.70 deg from A1-B3
                                    # (counter-clockwise: [assumption] on the side)
    inertia_box: [0.37, 0.04, 0.05]  # [assumption] slender box
  arm:
    mass: 1.69             # [paper]
    com: [0.427704, 0.0, 0.176800]  # [paper] l2 = 50.80 mm at alpha2 = 10.79 deg from B3-C4
    inertia_box: [0.04, 0.03, 0.14]
  bucket:
    mass: 0.19             # [paper]
    com: [0.519364, 0.0, 0.062159]  # [paper] l3 = 60.49 mm at alpha3 = 23.84 deg from C4-D2
    inertia_box: [0.06, 0.07, 0.08]
  rocker:
    mass: 0.02             # [assumption] not in Table 2: light, so Table 2's masses dominate
    com: [0.477186, 0.0, 0.144685]  # midpoint of C3-E1
    inertia_box: [0.02, 0.01, 0.03]
  link:
    mass: 0.02             # [assumption]
    com: [0.501585, 0.0, 0.141332]  # midpoint of E1-D1
    inertia_box: [0.015, 0.01, 0.03]

cylinders:                 # [assumption] all: hobby-scale hydraulics (bores 16-25 mm)
  boom:
    bore: 0.025
    rod_diameter: 0.012
    length_min: 0.153612   # the full-size machine's boom-angle range (derive_paper_geometry.py)
    length_max: 0.230418
    dead_volume: 2.0e-6
    max_acceleration: 1.0  # [assumption] stroke acceleration spec (SCZMP error scope)
    valve: {rated_flow: 1.5e-4, rated_pressure_drop: 3.5e6, laminar_pressure: 2.0e5, bandwidth_hz: 35.0}
    friction: {coulomb: 5.0, viscous: 20.0, transition_velocity: 0.005}
    cushion: {length: 0.003, stiffness: 5.0e6, damping: 2.0}
    servo: {stiffness: 8.0e5, damping: 1.7e4, bandwidth_hz: 20.0}  # ~10 Hz loop on ~190 kg
    stroke_gain: 200.0     # full opening at 5 mm stroke error
  arm:
    bore: 0.020
    rod_diameter: 0.010
    length_min: 0.194547
    length_max: 0.263055
    dead_volume: 1.5e-6
    max_acceleration: 1.0
    valve: {rated_flow: 8.0e-5, rated_pressure_drop: 3.5e6, laminar_pressure: 2.0e5, bandwidth_hz: 35.0}
    friction: {coulomb: 4.0, viscous: 20.0, transition_velocity: 0.005}
    cushion: {length: 0.003, stiffness: 5.0e6, damping: 2.0}
    servo: {stiffness: 4.0e5, damping: 6.0e3, bandwidth_hz: 20.0}
    stroke_gain: 200.0
  bucket:
    bore: 0.016
    rod_diameter: 0.008
    length_min: 0.087286
    length_max: 0.133226
    dead_volume: 1.0e-6
    max_acceleration: 1.0
    valve: {rated_flow: 2.0e-5, rated_pressure_drop: 3.5e6, laminar_pressure: 2.0e5, bandwidth_hz: 35.0}
    friction: {coulomb: 2.0, viscous: 10.0, transition_velocity: 0.005}
    cushion: {length: 0.003, stiffness: 5.0e6, damping: 2.0}
    servo: {stiffness: 1.0e5, damping: 8.0e2, bandwidth_hz: 20.0}
    stroke_gain: 200.0

hydraulics:                # [assumption] reference-data s. 3 values at a scale model's pressure
  supply_pressure: 7.0e6
  tank_pressure: 1.0e5
  bulk_modulus: 1.4e9
  relief_pressure: 9.0e6
  relief_flow_gain: 1.0e-10  # 1e-4 m^3/s at 10 bar above the setting

ground:                    # [assumption] the lab floor the paper's scale machine stood on
  type: rigid              # concrete: 1 um static sinkage, damping ratio 0.7 (docs/model.md)
  friction: {model: bristle, coefficient: 0.6, stiction_length: 1.0e-4, damping_time: 0.005}

// Parameters of one excavator: geometry, mass properties, tracks, cylinders, hydraulics, ground.
// Immutable data (the "model" of a model/data split); loaded from models/*.yaml by LoadModel().
//
// Frames (docs/notation.md): U undercarriage (origin at the centre of the track contact
// rectangle on the track bottoms, x forward, y left, z up); S upper structure (origin on the
// swing axis at the swing bearing, axes equal to U's at swing angle 0). The boom/arm/bucket
// mechanism moves in the plane y_S = mechanism_y; its pins are given at the reference pose as
// side-plane coordinates (x, z) of S. All values SI.
#pragma once

#include <Eigen/Dense>

#include <array>
#include <map>
#include <string>

#include "common/input_error.h"
#include "model/ground_params.h"

namespace tiplab {

// A point of the side plane: x forward, z up, in S at the reference pose [m].
using PlanePoint = Eigen::Vector2d;

// Mass properties of one rigid body.
struct Inertial {
  double mass = 0;                 // [kg]
  Eigen::Vector3d com;             // mass centre at the reference pose, in the body's frame [m]
  Eigen::Matrix3d inertia_com;     // inertia about the mass centre, axes of that frame [kg m^2]
};

// The pins of the boom-arm-bucket mechanism at the reference pose (letters as in the MathWorks
// excavator example; docs/notation.md).
struct MechanismPins {
  PlanePoint boom_foot;             // A1: upper structure - boom
  PlanePoint boom_cylinder_base;    // A2: upper structure - boom cylinder
  PlanePoint boom_cylinder_rod;     // B1: boom - boom cylinder rod
  PlanePoint arm_cylinder_base;     // B2: boom - arm cylinder
  PlanePoint arm_pivot;             // B3: boom - arm
  PlanePoint arm_cylinder_rod;      // C1: arm - arm cylinder rod
  PlanePoint bucket_cylinder_base;  // C2: arm - bucket cylinder
  PlanePoint rocker_pivot;          // C3: arm - rocker
  PlanePoint bucket_pivot;          // C4: arm - bucket
  PlanePoint rocker_link;           // E1: rocker - bucket cylinder rod - connecting link
  PlanePoint link_bucket;           // D1: connecting link - bucket
  PlanePoint bucket_tip;            // D2: bucket cutting edge
};

enum class CylinderId { kBoom = 0, kArm = 1, kBucket = 2 };
constexpr int kNumCylinders = 3;
const char* CylinderName(CylinderId id);

// A proportional valve feeding one cylinder (4/3 critical centre, normalised command in [-1, 1]).
struct ValveParams {
  double rated_flow = 0;           // flow at full opening and rated_pressure_drop [m^3/s]
  double rated_pressure_drop = 0;  // pressure drop per metering edge at rated flow [Pa]
  double laminar_pressure = 0;     // below this drop the orifice flow is laminar [Pa]
  double bandwidth_hz = 0;         // first-order spool bandwidth [Hz]
};

struct CylinderParams {
  double bore = 0;            // piston diameter [m]
  double rod_diameter = 0;    // [m], < bore
  double length_min = 0;      // pin-to-pin length fully retracted [m]; stroke = length - length_min
  double length_max = 0;      // pin-to-pin length fully extended [m]
  double dead_volume = 0;     // oil volume of each chamber at its end of stroke, hoses included [m^3]
  double max_acceleration = 0;  // stroke acceleration specification [m/s^2] (SCZMP error scope)
  ValveParams valve;
  double friction_coulomb = 0;  // seal friction at sliding [N]
  double friction_viscous = 0;  // [N s/m]
  double friction_velocity = 0; // tanh regularisation velocity of the Coulomb part [m/s]
  double cushion_length = 0;    // end-of-stroke cushion acts over this length at each end [m]
  double cushion_stiffness = 0; // [N/m]
  double cushion_damping = 0;   // Hunt-Crossley factor of the cushion [s/m]
  double servo_stiffness = 0;   // servo drive: stroke-error gain [N/m]
  double servo_damping = 0;     // servo drive: rate-error gain [N s/m]
  double servo_bandwidth_hz = 0;// servo drive: first-order bandwidth of the reference [Hz]
  double stroke_gain = 0;       // hydraulic drive: valve command per metre of stroke error [1/m]

  double stroke_range() const { return length_max - length_min; }
  double area_cap() const;  // piston area [m^2]
  double area_rod() const;  // annulus area [m^2]
};

struct HydraulicSupply {
  double supply_pressure = 0;   // pump pressure at the valves [Pa]
  double tank_pressure = 0;     // [Pa]
  double bulk_modulus = 0;      // effective oil bulk modulus [Pa]
  double relief_pressure = 0;   // chamber (port) relief setting [Pa]
  double relief_flow_gain = 0;  // relief flow per Pa above the setting [m^3/(s Pa)]
};

struct Undercarriage {
  Inertial inertial;           // com and inertia in U
  double track_length = 0;     // contact length of each track [m] (support length)
  double shoe_width = 0;       // [m]
  double gauge = 0;            // distance between the track centre lines [m]
  int contact_points_along = 0;   // grid per track, along x (patch: rows of the readout)
  int contact_points_across = 0;  // grid per track, along y (patch: points of the readout)
  // How the contact pressure becomes a wrench (src/dynamics/track_contact.h): "patch" integrates
  // it over each track's loaded patch; "grid" samples it at the grid points above.
  std::string contact_formulation = "patch";
  int contact_sections = 1;  // patch: sections per track along x (quadrature; "nodes" memory)
  // Plastic soils' memory (src/dynamics/track_contact.h): "envelope" keeps the exact envelope
  // of the pressed sinkage profiles, updated at the integrator's accepted steps, its facets
  // merged below soil_memory_tolerance [m]; "nodes" keeps d_max at the section ends as
  // continuous states (the earlier model).
  std::string soil_memory = "envelope";
  double soil_memory_tolerance = 0.0;
  // envelope: the integrator's steps are capped at this [s] (the memory is raised at step ends,
  // so a peak of the sinkage between two ends is missed); 0: no cap.
  double soil_memory_max_step = 0.0;
};

struct Swing {
  double axis_x = 0;          // swing axis position in U (y = 0) [m]
  double bearing_height = 0;  // S origin above the track bottoms [m]
};

// How the ground truth closes the bucket four-bar (rocker, connecting link, bucket on the arm).
// kConstraints: three pins and two PointInPlane constraints at D1 (any drive; the reference).
// kClosedForm: the bucket's and link's angles follow the rocker's by the four-bar's closed form
// (kinematics/bucket_linkage.h) as prescribed motions: no constraint, the same bodies and mass
// properties; only a drive that prescribes the rocker's angle (kinematic) can use it.
enum class BucketLinkageForm { kConstraints, kClosedForm };

struct ExcavatorModel {
  std::string name;
  std::string source_file;
  MechanismPins pins;
  double mechanism_y = 0;  // lateral offset of the mechanism plane in S [m]
  BucketLinkageForm bucket_linkage = BucketLinkageForm::kConstraints;  // optional model key
  Undercarriage undercarriage;
  Swing swing;
  Inertial upper_structure;  // in S
  // Boom, arm, bucket, rocker, connecting link: com in S at the reference pose, inertia in S axes.
  Inertial boom, arm, bucket, rocker, link;
  std::array<CylinderParams, kNumCylinders> cylinders;
  HydraulicSupply hydraulics;
  GroundParams ground;

  // Where each loaded key stood in the file, so later checks can name the line.
  std::map<std::string, SourceLocation> locations;

  const CylinderParams& cylinder(CylinderId id) const { return cylinders[static_cast<int>(id)]; }
  double totalMass() const;
  SourceLocation locationOf(const std::string& key_path) const;
};

}  // namespace tiplab

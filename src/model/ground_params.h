// The ground under the tracks, as a model file gives it (docs/model.md, "ground"): a type, the
// pressure-sinkage law it resolves to, its dissipation and its friction. Data and closed-form
// helpers only (no Simbody); the contact laws that use them are in src/dynamics/contact_law.h.
//
// Sinkage d [m] is positive into the ground; pressure p [Pa] is the normal traction on the
// track per unit area of the track's contact rectangle.
#pragma once

#include <string>
#include <vector>

namespace tiplab {

enum class GroundType {
  kRigid,    // concrete: a Winkler ground stiff enough to stand for a rigid floor (derived)
  kElastic,  // an elastic mat: p = stiffness d^exponent (Hunt-Crossley damping)
  kSoil,     // a named soil of the Bekker-Wong table (SoilTable), plastic
  kBekker,   // a soil given by its Bekker-Wong parameters, plastic
};
const char* GroundTypeName(GroundType t);

enum class FrictionModel {
  kBristle,      // LuGre-type bristle per track: true stiction (default)
  kRegularised,  // mu N v / sqrt(v^2 + v_s^2): creeps under any tangential load
};
const char* FrictionModelName(FrictionModel m);

// Tangential traction of one track: capacity = coefficient * N + cohesion * loaded area.
struct FrictionParams {
  FrictionModel model = FrictionModel::kBristle;
  double coefficient = 0;          // Coulomb mu [-] (soils: tan of the friction angle)
  double cohesion = 0;             // shear strength at zero pressure [Pa] (soils: c)
  double stiction_length = 0;      // bristle: tangential deflection at which friction saturates [m]
  double damping_time = 0;         // bristle: sigma1 / sigma0 [s]
  double transition_velocity = 0;  // regularised: slip speed at mu N / sqrt(2) [m/s]
};

// One row of the Bekker-Wong soil table (J. Y. Wong, Theory of Ground Vehicles, as tabulated in
// Project Chrono's SCM demos; ../shared/notes/reference-data.md s. 7), in SI.
struct SoilProperties {
  const char* name;     // snake_case key, e.g. "dry_sand"
  const char* label;    // as the table gives it
  double k_phi;         // [Pa / m^n]   (table: kN/m^(n+2))
  double k_c;           // [Pa m / m^n] (table: kN/m^(n+1))
  double n;             // [-]
  double cohesion;      // [Pa]
  double phi_deg;       // internal friction angle [deg]
  double shear_modulus; // Janosi-Hanamoto shear deformation modulus K [m]
};
const std::vector<SoilProperties>& SoilTable();
const SoilProperties* LookUpSoil(const std::string& name);  // nullptr when unknown
std::string SoilNames();                                   // "dry_sand, sandy_loam_15, ..."

// Elastic unloading/reloading stiffness of the plastic soils (SCM's value; reference-data s. 7).
constexpr double kSoilUnloadingStiffness = 4.0e8;  // [Pa/m]
// Static sinkage the `rigid` ground is given under the machine's own weight [m]: stiff enough
// that, on the paper cases, the CoP is the rigid-base ZMP to 0.1 mm while every contact row is
// loaded (10 um gave 107 mm: the base rocked on its front rows), at 2.4 times the steps of
// 10 um (docs/ground-truth.md, "The rigid ground").
constexpr double kRigidStaticSinkage = 1.0e-6;
// Damping ratio of the vertical bounce on the rigid ground at its static sinkage [-].
constexpr double kRigidDampingRatio = 0.7;

struct GroundParams {
  GroundType type = GroundType::kElastic;
  std::string soil;  // soil table key (kSoil), else empty
  // Loading law p = stiffness d^exponent. Bekker: stiffness = k_c / b + k_phi, b the shoe width.
  double stiffness = 0;  // [Pa / m^exponent]
  double exponent = 0;   // [-]
  double damping = 0;    // Hunt-Crossley factor: p (1 + 1.5 damping d') [s/m]
  // Plastic soils: loading follows the law above and is permanent; below the largest sinkage
  // reached the soil unloads and reloads elastically with this stiffness.
  bool plastic = false;
  double unloading_stiffness = 0;  // [Pa/m]
  double k_c = 0, k_phi = 0;       // Bekker parameters as given (kSoil, kBekker) [SI]
  FrictionParams friction;
};

// Bekker's modulus for a plate of width b: k_c / b + k_phi [Pa/m^n].
double BekkerModulus(double k_c, double k_phi, double width);
// Static sinkage under a uniform pressure [Pa] on virgin loading: (p / stiffness)^(1/exponent).
double StaticSinkage(const GroundParams& g, double pressure);
// Rigid ground for a machine whose weight gives `mean_pressure` on its tracks: the stiffness
// that sinks it by kRigidStaticSinkage and the damping that gives kRigidDampingRatio.
void ResolveRigidGround(GroundParams& g, double mean_pressure);

}  // namespace tiplab

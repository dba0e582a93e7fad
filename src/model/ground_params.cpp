#include "model/ground_params.h"

#include <cmath>

namespace tiplab {

const char* GroundTypeName(GroundType t) {
  switch (t) {
    case GroundType::kRigid: return "rigid";
    case GroundType::kElastic: return "elastic";
    case GroundType::kSoil: return "soil";
    case GroundType::kBekker: return "bekker";
  }
  return "?";
}

const char* FrictionModelName(FrictionModel m) {
  return m == FrictionModel::kBristle ? "bristle" : "regularised";
}

const std::vector<SoilProperties>& SoilTable() {
  // Table units: k_phi kN/m^(n+2), k_c kN/m^(n+1), c kPa, phi deg, K m; stored in SI.
  static const std::vector<SoilProperties> table = [] {
    struct Row {
      const char *name, *label;
      double k_phi, k_c, n, c, phi, k;
    };
    const Row rows[] = {
        {"dry_sand", "dry sand (LLL)", 1528.43, 0.99, 1.10, 1.04, 28.0, 0.02},
        {"sandy_loam_15", "sandy loam, 15 % moisture (LLL)", 1515.04, 5.27, 0.70, 1.72, 29.0, 0.02},
        {"sandy_loam_11", "sandy loam, 11 % (Michigan)", 1127.97, 52.53, 0.90, 4.83, 20.0, 0.02},
        {"sandy_loam_23", "sandy loam, 23 % (Michigan)", 808.96, 11.42, 0.40, 9.65, 35.0, 0.02},
        {"clayey_soil", "clayey soil, 38 % (Thailand)", 692.15, 13.19, 0.50, 4.14, 13.0, 0.02},
        {"heavy_clay", "heavy clay, 25 %", 1555.95, 12.70, 0.13, 68.95, 34.0, 0.006},
        {"lean_clay", "lean clay, 22 % (WES)", 1724.69, 16.43, 0.20, 68.95, 20.0, 0.006},
        {"lete_sand", "LETE sand (Wong)", 5301, 102, 0.79, 1.3, 31.1, 0.012},
        {"clayey_loam", "North Gower clayey loam, 46 %", 2471, 41.6, 0.73, 6.1, 26.6, 0.02},
        {"snow", "snow (U.S.)", 196.72, 4.37, 1.60, 1.03, 19.7, 0.03},
    };
    std::vector<SoilProperties> out;
    for (const Row& r : rows) {
      out.push_back(SoilProperties{r.name, r.label, r.k_phi * 1e3, r.k_c * 1e3, r.n, r.c * 1e3,
                                   r.phi, r.k});
    }
    return out;
  }();
  return table;
}

const SoilProperties* LookUpSoil(const std::string& name) {
  for (const SoilProperties& s : SoilTable()) {
    if (name == s.name) return &s;
  }
  return nullptr;
}

std::string SoilNames() {
  std::string out;
  for (const SoilProperties& s : SoilTable()) out += (out.empty() ? "" : ", ") + std::string(s.name);
  return out;
}

double BekkerModulus(double k_c, double k_phi, double width) { return k_c / width + k_phi; }

double StaticSinkage(const GroundParams& g, double pressure) {
  return std::pow(pressure / g.stiffness, 1.0 / g.exponent);
}

void ResolveRigidGround(GroundParams& g, double mean_pressure) {
  constexpr double kG = 9.80665;
  g.exponent = 1.0;
  g.stiffness = mean_pressure / kRigidStaticSinkage;
  // Vertical bounce at the static sinkage d_s: omega^2 = g / d_s; the Hunt-Crossley factor
  // gives a viscous coefficient 1.5 c W, so zeta = 1.5 c g / (2 omega).
  g.damping = (4.0 * kRigidDampingRatio / 3.0) / std::sqrt(kG * kRigidStaticSinkage);
  g.plastic = false;
}

}  // namespace tiplab

#include "model/excavator_model.h"

#include <cmath>

namespace tiplab {

const char* CylinderName(CylinderId id) {
  switch (id) {
    case CylinderId::kBoom: return "boom";
    case CylinderId::kArm: return "arm";
    case CylinderId::kBucket: return "bucket";
  }
  return "?";
}

double CylinderParams::area_cap() const { return M_PI / 4.0 * bore * bore; }
double CylinderParams::area_rod() const {
  return M_PI / 4.0 * (bore * bore - rod_diameter * rod_diameter);
}

double ExcavatorModel::totalMass() const {
  return undercarriage.inertial.mass + upper_structure.mass + boom.mass + arm.mass + bucket.mass +
         rocker.mass + link.mass;
}

SourceLocation ExcavatorModel::locationOf(const std::string& key_path) const {
  // The key itself, else its nearest recorded parent, else the file.
  std::string k = key_path;
  while (true) {
    const auto it = locations.find(k);
    if (it != locations.end()) return it->second;
    const auto dot = k.rfind('.');
    if (dot == std::string::npos) break;
    k = k.substr(0, dot);
  }
  return SourceLocation{source_file, 0, 0};
}

}  // namespace tiplab

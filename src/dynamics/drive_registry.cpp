#include "dynamics/drive_registry.h"

#include <cstring>
#include <stdexcept>

namespace tiplab {

// Each drive's factory, defined in its own file.
std::unique_ptr<CylinderDrive> MakeKinematicDrive(const DriveSetup&);
std::unique_ptr<CylinderDrive> MakeServoDrive(const DriveSetup&);
std::unique_ptr<CylinderDrive> MakeHydraulicDrive(const DriveSetup&);
std::unique_ptr<CylinderDrive> MakePassiveDrive(const DriveSetup&);

const std::vector<DriveEntry>& RegisteredDrives() {
  static const std::vector<DriveEntry> drives = {
      {"kinematic", MakeKinematicDrive},
      {"servo", MakeServoDrive},
      {"hydraulic", MakeHydraulicDrive},
      {"passive", MakePassiveDrive},
  };
  return drives;
}

namespace {

const DriveEntry& Find(const std::string& name) {
  for (const DriveEntry& d : RegisteredDrives()) {
    if (name == d.name) return d;
  }
  throw std::invalid_argument("no drive named '" + name + "' is registered");
}

}  // namespace

std::vector<std::string> DriveNames() {
  std::vector<std::string> out;
  for (const DriveEntry& d : RegisteredDrives()) out.emplace_back(d.name);
  return out;
}

DriveMode DriveMode::Named(const std::string& name) { return DriveMode(Find(name).name); }

bool DriveMode::operator==(const DriveMode& o) const { return std::strcmp(name_, o.name_) == 0; }

std::unique_ptr<CylinderDrive> MakeDrive(DriveMode mode, const DriveSetup& setup) {
  return Find(mode.name()).make(setup);
}

}  // namespace tiplab

// The registry of cylinder drives: name (the scenario's `drive:` key) -> factory. Adding a
// drive is one file implementing CylinderDrive (dynamics/cylinder_drive.h) with a factory,
// plus its factory's declaration and one line in the table of drive_registry.cpp
// (docs/architecture.md, "Where to add a drive").
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "dynamics/cylinder_drive.h"

namespace tiplab {

using DriveFactory = std::unique_ptr<CylinderDrive> (*)(const DriveSetup&);

struct DriveEntry {
  const char* name;      // the scenario's `drive:` value
  DriveFactory make;
};

// Every registered drive, in registry order.
const std::vector<DriveEntry>& RegisteredDrives();
// The drive of the scenario; std::invalid_argument for a name not registered.
std::unique_ptr<CylinderDrive> MakeDrive(DriveMode mode, const DriveSetup& setup);

}  // namespace tiplab

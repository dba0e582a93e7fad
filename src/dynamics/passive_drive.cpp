// The passive drive: no cylinder forces, the mechanism moves freely under gravity and the
// ground (energy-conservation tests).
#include "dynamics/cylinder_drive.h"

namespace tiplab {
namespace {

class PassiveDrive final : public CylinderDrive {
 public:
  Action action() const override { return Action::kNone; }
};

}  // namespace

std::unique_ptr<CylinderDrive> MakePassiveDrive(const DriveSetup&) {
  return std::make_unique<PassiveDrive>();
}

}  // namespace tiplab

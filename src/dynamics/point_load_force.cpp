#include "dynamics/point_load_force.h"

#include "dynamics/excavator_system.h"

namespace tiplab {
namespace {

using SimTK::Vec3;

class PointLoadImpl final : public SimTK::Force::Custom::Implementation {
 public:
  explicit PointLoadImpl(const ExcavatorSystem& sys) : sys_(sys) {}
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<Vec3>&, SimTK::Vector&) const override {
    const Vec3 down = sys_.gravity() / sys_.gravity().norm();  // in G
    for (const PointLoad& l : sys_.scenario().point_loads) {
      const SimTK::MobilizedBody& b = sys_.body(l.body);
      b.applyForceToBodyPoint(s, sys_.stationOnBody(l.body, l.point_S),
                              l.forceAt(s.getTime()) * down, body_forces);
    }
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
  bool dependsOnlyOnPositions() const override { return false; }  // depends on time

 private:
  const ExcavatorSystem& sys_;
};

}  // namespace

void AddPointLoadForce(const ExcavatorSystem& sys, SimTK::GeneralForceSubsystem& forces) {
  if (sys.scenario().point_loads.empty()) return;
  SimTK::Force::Custom(forces, new PointLoadImpl(sys));
}

std::vector<AppliedLoad> CalcPointLoads(const ExcavatorSystem& sys, const SimTK::State& s) {
  std::vector<AppliedLoad> out;
  const Vec3 down = sys.gravity() / sys.gravity().norm();
  for (const PointLoad& l : sys.scenario().point_loads) {
    const Vec3 p =
        sys.body(l.body).findStationLocationInGround(s, sys.stationOnBody(l.body, l.point_S));
    const Vec3 f = l.forceAt(s.getTime()) * down;
    AppliedLoad a;
    a.force_G = Eigen::Vector3d(f[0], f[1], f[2]);
    a.point_G = Eigen::Vector3d(p[0], p[1], p[2]);
    out.push_back(a);
  }
  return out;
}

}  // namespace tiplab

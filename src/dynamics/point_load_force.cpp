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
    const Vec3 down_G = sys_.gravity() / sys_.gravity().norm();
    for (const PointLoad& l : sys_.scenario().point_loads) {
      const SimTK::MobilizedBody& b = sys_.body(l.body);
      b.applyForceToBodyPoint(s, sys_.stationOnBody(l.body, l.point_S),
                              l.forceAt(s.getTime()) * down_G, body_forces);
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
  const Vec3 down_G = sys.gravity() / sys.gravity().norm();
  for (const PointLoad& l : sys.scenario().point_loads) {
    const Vec3 p_GP =
        sys.body(l.body).findStationLocationInGround(s, sys.stationOnBody(l.body, l.point_S));
    const Vec3 f_G = l.forceAt(s.getTime()) * down_G;
    AppliedLoad a;
    a.force_G = Eigen::Vector3d(f_G[0], f_G[1], f_G[2]);
    a.point_G = Eigen::Vector3d(p_GP[0], p_GP[1], p_GP[2]);
    out.push_back(a);
  }
  return out;
}

}  // namespace tiplab

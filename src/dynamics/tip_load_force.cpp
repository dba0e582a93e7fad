#include "dynamics/tip_load_force.h"

#include "dynamics/excavator_system.h"

namespace tiplab {
namespace {

using SimTK::Vec3;

Vec3 ToVec3(const Eigen::Vector3d& v) { return Vec3(v.x(), v.y(), v.z()); }
Eigen::Vector3d ToEigen(const Vec3& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

class TipLoadImpl final : public SimTK::Force::Custom::Implementation {
 public:
  explicit TipLoadImpl(const ExcavatorSystem& sys) : sys_(sys) {}
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<Vec3>&, SimTK::Vector&) const override {
    const TipLoads l = CalcTipLoads(sys_, s);
    const SimTK::MobilizedBody& bucket = sys_.body(BodyIndex::kBucket);
    for (std::size_t i = 0; i < l.payload.size(); ++i) {
      const PayloadStep& st = sys_.scenario().loads.payload.steps[l.payload_step[i]];
      bucket.applyForceToBodyPoint(s, sys_.stationOnBody(BodyIndex::kBucket, st.com_S),
                                   ToVec3(l.payload[i].force_G), body_forces);
    }
    const Eigen::Vector3d f = l.groundAtTip();
    if (f.squaredNorm() > 0) {
      bucket.applyForceToBodyPoint(s, tipStation(), ToVec3(f), body_forces);
    }
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
  bool dependsOnlyOnPositions() const override { return false; }  // time and velocity

 private:
  Vec3 tipStation() const {
    const ExcavatorModel& m = sys_.model();
    return sys_.stationOnBody(BodyIndex::kBucket, Eigen::Vector3d(m.pins.bucket_tip.x(),
                                                                  m.mechanism_y,
                                                                  m.pins.bucket_tip.y()));
  }
  const ExcavatorSystem& sys_;
};

}  // namespace

void AddTipLoadForce(const ExcavatorSystem& sys, SimTK::GeneralForceSubsystem& forces) {
  if (!sys.scenario().loads.any()) return;
  SimTK::Force::Custom(forces, new TipLoadImpl(sys));
}

TipLoads CalcTipLoads(const ExcavatorSystem& sys, const SimTK::State& s) {
  TipLoads out;
  const ScenarioLoads& loads = sys.scenario().loads;
  if (!loads.any()) return out;
  const double t = s.getTime();
  const SimTK::MobilizedBody& bucket = sys.body(BodyIndex::kBucket);
  for (const PayloadSchedule::Share& sh : loads.payload.sharesAt(t)) {
    const PayloadStep& st = loads.payload.steps[sh.step];
    AppliedLoad a;
    a.force_G = sh.mass * ToEigen(sys.gravity());
    a.point_G = ToEigen(bucket.findStationLocationInGround(
        s, sys.stationOnBody(BodyIndex::kBucket, st.com_S)));
    out.payload.push_back(a);
    out.payload_step.push_back(sh.step);
    out.payload_mass += sh.mass;
  }
  const ExcavatorModel& m = sys.model();
  const Vec3 p_KoD2_K = sys.stationOnBody(
      BodyIndex::kBucket, Eigen::Vector3d(m.pins.bucket_tip.x(), m.mechanism_y, m.pins.bucket_tip.y()));
  const Vec3 p_GD2 = bucket.findStationLocationInGround(s, p_KoD2_K);
  const Vec3 v_GD2 = bucket.findStationVelocityInGround(s, p_KoD2_K);
  out.tip_G = ToEigen(p_GD2);
  out.penetration = -p_GD2[2];
  if (loads.tip_force) {
    Eigen::Vector3d f = loads.tip_force->at(t);
    if (loads.tip_force->frame == TipForceSeries::Frame::kUpper) {
      f = ToEigen(sys.body(BodyIndex::kUpper).getBodyRotation(s) * ToVec3(f));
    }
    out.prescribed_G = f;
  }
  if (loads.digging) out.digging_G = loads.digging->force(out.penetration, ToEigen(v_GD2));
  if (loads.bucket_ground) {
    out.contact_G = loads.bucket_ground->force(out.penetration, -v_GD2[2], ToEigen(v_GD2),
                                               sys.contactSwitches(), &out.contact_normal);
  }
  return out;
}

}  // namespace tiplab

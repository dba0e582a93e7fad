#include "model/model_checks.h"

#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

#include "common/physical_bounds.h"
#include "kinematics/excavator_kinematics.h"

namespace tiplab {
namespace {

[[noreturn]] void Fail(const ExcavatorModel& m, const std::string& key, const std::string& what) {
  throw InputError(m.locationOf(key), key, what);
}

std::string Num(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

void CheckInertia(const ExcavatorModel& m, const std::string& body, const Inertial& b) {
  const std::string key =
      m.locations.count(body + ".inertia") ? body + ".inertia" : body + ".inertia_box";
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(b.inertia_com);
  const Eigen::Vector3d p = eig.eigenvalues();  // ascending
  if (!(p[0] > 0)) {
    Fail(m, key, "inertia is not positive definite (principal moments " + Num(p[0]) + ", " +
                     Num(p[1]) + ", " + Num(p[2]) + " kg m^2)");
  }
  // Triangle inequality of a rigid body: the largest principal moment cannot exceed the sum of
  // the other two. Allow 1e-9 relative for rounding in the file's numbers.
  if (p[2] > (p[0] + p[1]) * (1.0 + 1e-9)) {
    Fail(m, key, "principal moments " + Num(p[0]) + ", " + Num(p[1]) + ", " + Num(p[2]) +
                     " kg m^2 violate the triangle inequality (no rigid body has them)");
  }
}

// The model's scale (common/physical_bounds.h): lengths within 1 km, masses from 1 mg to 1e7 kg,
// radii of gyration within 1 km. Checked before anything is computed from them.
void CheckScale(const ExcavatorModel& m) {
  const auto length = [&](const std::string& key, double v) {
    if (!(std::abs(v) <= kMaxGeometry)) {
      Fail(m, key, "length or position " + Num(v) + " m outside [-" + Num(kMaxGeometry) + ", " +
                       Num(kMaxGeometry) + "] m (the model's geometry must lie within 1 km)");
    }
  };
  const MechanismPins& p = m.pins;
  const std::vector<std::pair<const char*, PlanePoint>> pins = {
      {"boom_foot", p.boom_foot},       {"boom_cylinder_base", p.boom_cylinder_base},
      {"boom_cylinder_rod", p.boom_cylinder_rod}, {"arm_cylinder_base", p.arm_cylinder_base},
      {"arm_pivot", p.arm_pivot},       {"arm_cylinder_rod", p.arm_cylinder_rod},
      {"bucket_cylinder_base", p.bucket_cylinder_base}, {"rocker_pivot", p.rocker_pivot},
      {"bucket_pivot", p.bucket_pivot}, {"rocker_link", p.rocker_link},
      {"link_bucket", p.link_bucket},   {"bucket_tip", p.bucket_tip}};
  for (const auto& [name, pt] : pins) {
    length(std::string("mechanism.pins.") + name, pt.x());
    length(std::string("mechanism.pins.") + name, pt.y());
  }
  length("mechanism.plane_y", m.mechanism_y);
  length("undercarriage.track_length", m.undercarriage.track_length);
  length("undercarriage.shoe_width", m.undercarriage.shoe_width);
  length("undercarriage.gauge", m.undercarriage.gauge);
  length("swing.axis_x", m.swing.axis_x);
  length("swing.bearing_height", m.swing.bearing_height);
  for (int i = 0; i < kNumCylinders; ++i) {
    const std::string base = std::string("cylinders.") + CylinderName(static_cast<CylinderId>(i));
    const CylinderParams& c = m.cylinders[i];
    length(base + ".bore", c.bore);
    length(base + ".rod_diameter", c.rod_diameter);
    length(base + ".length_min", c.length_min);
    length(base + ".length_max", c.length_max);
  }
  const std::vector<std::pair<std::string, const Inertial*>> bodies = {
      {"undercarriage.body", &m.undercarriage.inertial}, {"bodies.upper_structure", &m.upper_structure},
      {"bodies.boom", &m.boom}, {"bodies.arm", &m.arm}, {"bodies.bucket", &m.bucket},
      {"bodies.rocker", &m.rocker}, {"bodies.link", &m.link}};
  for (const auto& [key, b] : bodies) {
    if (!(b->mass >= kMinBodyMass && b->mass <= kMaxBodyMass)) {
      Fail(m, key + ".mass", "mass " + Num(b->mass) + " kg outside [" + Num(kMinBodyMass) +
                                 ", " + Num(kMaxBodyMass) + "] kg");
    }
    for (int k = 0; k < 3; ++k) length(key + ".com", b->com[k]);
    // Radius of gyration sqrt(I / m) of the largest moment: the body's size.
    const double largest = b->inertia_com.cwiseAbs().maxCoeff();
    const double gyration = std::sqrt(largest / b->mass);
    if (!(gyration <= kMaxGeometry)) {
      const std::string ikey = m.locations.count(key + ".inertia") ? key + ".inertia"
                                                                   : key + ".inertia_box";
      Fail(m, ikey, "radius of gyration sqrt(I / m) = " + Num(gyration) + " m outside [0, " +
                        Num(kMaxGeometry) + "] m (the body must fit within 1 km)");
    }
  }
}

void CheckPins(const ExcavatorModel& m) {
  const MechanismPins& p = m.pins;
  const std::vector<std::pair<const char*, PlanePoint>> pins = {
      {"boom_foot", p.boom_foot},
      {"boom_cylinder_base", p.boom_cylinder_base},
      {"boom_cylinder_rod", p.boom_cylinder_rod},
      {"arm_cylinder_base", p.arm_cylinder_base},
      {"arm_pivot", p.arm_pivot},
      {"arm_cylinder_rod", p.arm_cylinder_rod},
      {"bucket_cylinder_base", p.bucket_cylinder_base},
      {"rocker_pivot", p.rocker_pivot},
      {"bucket_pivot", p.bucket_pivot},
      {"rocker_link", p.rocker_link},
      {"link_bucket", p.link_bucket},
      {"bucket_tip", p.bucket_tip}};
  // Pins closer than 1 micrometre are one pin: a zero-length link or lever.
  constexpr double kCoincident = 1e-6;
  for (std::size_t i = 0; i < pins.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if ((pins[i].second - pins[j].second).norm() < kCoincident) {
        Fail(m, std::string("mechanism.pins.") + pins[i].first,
             std::string("coincides with pin ") + pins[j].first);
      }
    }
  }
}

void CheckCylinder(const ExcavatorModel& m, const ExcavatorKinematics& kin, CylinderId id) {
  const std::string base = std::string("cylinders.") + CylinderName(id);
  const CylinderParams& c = m.cylinder(id);
  if (!(c.rod_diameter < c.bore)) {
    Fail(m, base + ".rod_diameter", "must be smaller than the bore (" + Num(c.bore) + " m)");
  }
  if (!(c.length_min < c.length_max)) {
    Fail(m, base + ".length_max",
         "must exceed length_min (" + Num(c.length_min) + " m): the stroke would be empty");
  }
  if (!(2.0 * c.cushion_length < c.stroke_range())) {
    Fail(m, base + ".cushion.length", "two cushions must fit into the stroke of " +
                                          Num(c.stroke_range()) + " m");
  }
  const CylinderJoint& joint = kin.cylinderJoint(id);
  // The triangle closes for lengths strictly between |rb - rr| and rb + rr.
  if (!(c.length_min > joint.closureMin())) {
    Fail(m, base + ".length_min",
         Num(c.length_min) + " m cannot close the cylinder triangle (law of cosines out of "
         "range): the pins allow lengths between " + Num(joint.closureMin()) + " and " +
             Num(joint.closureMax()) + " m");
  }
  if (!(c.length_max < joint.closureMax())) {
    Fail(m, base + ".length_max",
         Num(c.length_max) + " m cannot close the cylinder triangle (law of cosines out of "
         "range): the pins allow lengths between " + Num(joint.closureMin()) + " and " +
             Num(joint.closureMax()) + " m");
  }
  const double l_ref = joint.lengthAt(0.0).length;
  if (l_ref < c.length_min || l_ref > c.length_max) {
    Fail(m, base + ".length_min",
         "the reference pose's pin-to-pin length " + Num(l_ref) + " m lies outside [" +
             Num(c.length_min) + ", " + Num(c.length_max) + "] m");
  }
}

// The bucket four-bar must close, off its toggles, for every rocker angle that the bucket
// cylinder's stroke produces. Sampled densely (the rocker angle is monotone in the length).
// Off the link-crank toggle means fromRocker succeeds; off the rocker-link toggle means the
// bucket angle keeps turning one way (d bucket / d rocker keeps its sign and stays away from 0),
// else the bucket angle would not determine the rocker and the cylinder length.
void CheckLinkageOverStroke(const ExcavatorModel& m, const ExcavatorKinematics& kin) {
  const CylinderParams& c = m.cylinder(CylinderId::kBucket);
  constexpr int kSamples = 2001;
  double first_d1 = 0;
  for (int i = 0; i < kSamples; ++i) {
    const double len = c.length_min + (c.length_max - c.length_min) * i / (kSamples - 1.0);
    const bool upper = len > 0.5 * (c.length_min + c.length_max);
    const std::string key = std::string("cylinders.bucket.") + (upper ? "length_max" : "length_min");
    const auto a = kin.cylinderJoint(CylinderId::kBucket).angleAt(len);
    const auto pose = a.ok() ? kin.linkage().fromRocker(a.value.angle)
                             : KinResult<LinkagePose>::Fail(a.status, a.reason);
    if (!pose.ok()) Fail(m, key, "at a bucket cylinder length of " + Num(len) + " m the " + pose.reason);
    const double d1 = pose.value.bucket_d1;
    if (i == 0) first_d1 = d1;
    if (!(std::abs(d1) > 1e-9) || (d1 > 0) != (first_d1 > 0)) {
      Fail(m, key, "at a bucket cylinder length of " + Num(len) + " m the rocker and the "
                   "connecting link are in line (a toggle of the bucket four-bar): the bucket "
                   "angle turns back and no longer determines the cylinder length");
    }
  }
}

// Finite inputs can still overflow (a mass centre at 1e308 m): every body's mass moment
// m p about U's origin at the reference pose, and their sum, must be finite, or the centre of
// mass and everything built on it would be Inf or NaN.
void CheckMassMomentsFinite(const ExcavatorModel& m, const ExcavatorKinematics& kin) {
  const auto ref = kin.completeLinkage(MechanismState{});
  if (!ref.ok()) Fail(m, "mechanism.pins", "the reference pose does not close: " + ref.reason);
  const BodyMotions bodies = kin.calcBodyMotions(ref.value, SwingState{});
  const char* const keys[kNumBodies] = {"undercarriage.body.com", "bodies.upper_structure.com",
                                        "bodies.boom.com",        "bodies.arm.com",
                                        "bodies.bucket.com",      "bodies.rocker.com",
                                        "bodies.link.com"};
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int i = 0; i < kNumBodies; ++i) {
    const Eigen::Vector3d moment = kin.masses()[i] * bodies[i].com;
    if (!moment.allFinite()) {
      Fail(m, keys[i], "mass times mass-centre position in U overflows (the mass centre, the "
                       "mass or the swing axis position is far too large)");
    }
    sum += moment;
  }
  if (!sum.allFinite() || !std::isfinite(m.totalMass())) {
    Fail(m, "bodies", "the machine's total mass or mass moment overflows");
  }
}

// The ground's static sinkage under the machine's weight must lie in the range the contact model
// is meant for: at least 1 um (stiffer needs ever smaller steps and stands for nothing the
// rigid ground does not), at most 10 % of the track length (deeper, the machine is bellied).
void CheckGround(const ExcavatorModel& m) {
  const GroundParams& g = m.ground;
  const std::string key = g.type == GroundType::kElastic ? "ground.stiffness"
                          : g.type == GroundType::kSoil  ? "ground.name"
                          : g.type == GroundType::kBekker ? "ground.k_phi"
                                                          : "ground.type";
  const double p = MeanGroundPressure(m);
  const double d = StaticSinkage(g, p);
  const double lo = 1e-6, hi = 0.1 * m.undercarriage.track_length;
  if (!(d >= lo && d <= hi)) {
    Fail(m, key, "static sinkage " + Num(d) + " m under the machine's weight (mean pressure " +
                     Num(p) + " Pa) is outside 1e-06 .. " + Num(hi) +
                     " m (1 um .. 10 % of the track length)");
  }
}

}  // namespace

double MeanGroundPressure(const ExcavatorModel& m) {
  constexpr double kG = 9.80665;
  return m.totalMass() * kG / (2.0 * m.undercarriage.track_length * m.undercarriage.shoe_width);
}

void ValidateModel(const ExcavatorModel& m) {
  CheckScale(m);
  CheckInertia(m, "undercarriage.body", m.undercarriage.inertial);
  CheckInertia(m, "bodies.upper_structure", m.upper_structure);
  CheckInertia(m, "bodies.boom", m.boom);
  CheckInertia(m, "bodies.arm", m.arm);
  CheckInertia(m, "bodies.bucket", m.bucket);
  CheckInertia(m, "bodies.rocker", m.rocker);
  CheckInertia(m, "bodies.link", m.link);
  CheckPins(m);
  if (!(m.hydraulics.tank_pressure < m.hydraulics.supply_pressure)) {
    Fail(m, "hydraulics.tank_pressure", "must be below the supply pressure");
  }
  if (!(m.hydraulics.relief_pressure > m.hydraulics.supply_pressure)) {
    Fail(m, "hydraulics.relief_pressure",
         "must exceed the supply pressure, or the port reliefs would bleed the pump flow");
  }
  if (!(m.undercarriage.shoe_width < m.undercarriage.gauge)) {
    Fail(m, "undercarriage.shoe_width", "must be smaller than the gauge: the tracks would overlap");
  }
  const ExcavatorKinematics kin(m);
  for (int i = 0; i < kNumCylinders; ++i) CheckCylinder(m, kin, static_cast<CylinderId>(i));
  CheckLinkageOverStroke(m, kin);
  CheckMassMomentsFinite(m, kin);
  CheckGround(m);
}

}  // namespace tiplab

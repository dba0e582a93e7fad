#include "dynamics/excavator_system.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace tiplab {

using SimTK::MobilizedBody;
using SimTK::Rotation;
using SimTK::State;
using SimTK::Transform;
using SimTK::Vec3;

namespace {

// Pin mobilizers rotate about their frames' z axes; the side-plane joints turn about -y_S so
// that a positive angle is counter-clockwise in (x, z). This rotation takes F/M coordinates
// (x, y, z) to S coordinates (x, -z, y): F's z is -y_S.
const Rotation& PlaneRotation() {
  static const Rotation r(SimTK::Pi / 2, SimTK::XAxis);
  return r;
}

Vec3 ToVec3(const Eigen::Vector3d& v) { return Vec3(v.x(), v.y(), v.z()); }

// Mass properties in a body frame whose origin is `origin_S` and whose axes are those of S at
// the reference pose.
SimTK::MassProperties MassPropertiesAt(const Inertial& b, const Vec3& origin_S) {
  const Vec3 com_B = ToVec3(b.com) - origin_S;
  SimTK::Mat33 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = b.inertia_com(i, j);
  const SimTK::Inertia central(m);
  return SimTK::MassProperties(b.mass, com_B, central.shiftFromMassCenter(-com_B, b.mass));
}

// Adds a point mass rigidly to a body (inertia about the combined mass centre).
Inertial MergePointMass(const Inertial& b, double m, const Eigen::Vector3d& p) {
  if (m == 0) return b;
  Inertial out;
  out.mass = b.mass + m;
  out.com = (b.mass * b.com + m * p) / out.mass;
  const auto parallel = [](double mass, const Eigen::Vector3d& d) {
    return (mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose())).eval();
  };
  out.inertia_com = b.inertia_com + parallel(b.mass, b.com - out.com) + parallel(m, p - out.com);
  return out;
}

// Prescribed angle of a joint as a function of time.
class AngleMotion final : public SimTK::Motion::Custom::Implementation {
 public:
  using Fn = std::function<void(double t, double* q, double* qd, double* qdd)>;
  explicit AngleMotion(Fn fn) : fn_(std::move(fn)) {}
  Implementation* clone() const override { return new AngleMotion(*this); }
  SimTK::Motion::Level getLevel(const State&) const override { return SimTK::Motion::Position; }
  void calcPrescribedPosition(const State& s, int, SimTK::Real* q) const override {
    double qd, qdd;
    fn_(s.getTime(), q, &qd, &qdd);
  }
  void calcPrescribedPositionDot(const State& s, int, SimTK::Real* qd) const override {
    double q, qdd;
    fn_(s.getTime(), &q, qd, &qdd);
  }
  void calcPrescribedPositionDotDot(const State& s, int, SimTK::Real* qdd) const override {
    double q, qd;
    fn_(s.getTime(), &q, &qd, qdd);
  }

 private:
  Fn fn_;
};

class TrackContactImpl final : public SimTK::Force::Custom::Implementation {
 public:
  explicit TrackContactImpl(const ExcavatorSystem& sys) : sys_(sys) {}
  void calcForce(const State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<Vec3>&, SimTK::Vector&) const override {
    // One lookup of U's pose and velocity; the points follow by rigid-body kinematics (the
    // per-point Simbody lookups cost more than the contact law itself).
    const MobilizedBody& u = sys_.body(BodyIndex::kUndercarriage);
    const Transform& x_wu = u.getBodyTransform(s);
    const SimTK::SpatialVec& v_wu = u.getBodyVelocity(s);
    const GroundParams& g = sys_.model().ground;
    const ContactSwitches sw = sys_.contactSwitches();
    Vec3 force(0), moment(0);  // about U's origin, in W
    for (const ContactPoint& c : sys_.contactPoints()) {
      const Vec3 r = x_wu.R() * c.p_U;
      const Vec3 p = x_wu.p() + r;
      if (p[2] >= 0) continue;
      const Vec3 v = v_wu[1] + v_wu[0] % r;
      const Eigen::Vector3d f = ContactForce(g, sw, c.area, Eigen::Vector3d(p[0], p[1], p[2]),
                                             Eigen::Vector3d(v[0], v[1], v[2]));
      const Vec3 fv(f.x(), f.y(), f.z());
      force += fv;
      moment += r % fv;
    }
    body_forces[u.getMobilizedBodyIndex()] += SimTK::SpatialVec(moment, force);
  }
  SimTK::Real calcPotentialEnergy(const State& s) const override {
    const Transform& x_wu = sys_.body(BodyIndex::kUndercarriage).getBodyTransform(s);
    double e = 0;
    for (const ContactPoint& c : sys_.contactPoints()) {
      e += ContactEnergy(sys_.model().ground, c.area, (x_wu * c.p_U)[2]);
    }
    return e;
  }

 private:
  const ExcavatorSystem& sys_;
};

struct CylinderPins {
  BodyIndex base_body, rod_body;
  Vec3 base_station, rod_station;  // in the bodies' frames
};

}  // namespace

// Servo and hydraulic cylinder forces, with their continuous states (z).
// z layout per cylinder: servo {filtered stroke reference [m]}; hydraulic {spool [-],
// p1 / p_supply, p2 / p_supply}: pressures are scaled by the supply pressure so that every z is
// of order one for the integrator's error control.
class ExcavatorSystem::CylinderForceImpl final : public SimTK::Force::Custom::Implementation {
 public:
  CylinderForceImpl(const ExcavatorSystem& sys, const SimTK::GeneralForceSubsystem& forces,
                    std::array<CylinderPins, 3> pins, std::array<double, 3> hold)
      : sys_(sys), forces_(forces), pins_(pins), hold_(hold) {}

  int zPerCylinder() const { return sys_.scenario().drive == DriveMode::kHydraulic ? 3 : 1; }
  double pressureScale() const { return sys_.model().hydraulics.supply_pressure; }

  void realizeTopology(State& s) const override {
    const int n = zPerCylinder();
    SimTK::Vector z(3 * n);
    for (int i = 0; i < 3; ++i) {
      if (n == 3) {
        const CylinderParams& c = sys_.model().cylinders[i];
        const double p_low = 0.1 * sys_.model().hydraulics.supply_pressure;
        const HydraulicState x = HoldingState(c, hold_[i], p_low);
        z[3 * i] = 0.0;
        z[3 * i + 1] = x.p1 / pressureScale();
        z[3 * i + 2] = x.p2 / pressureScale();
      } else {
        z[i] = sys_.scenario().initial_stroke[i];
      }
    }
    z0_ = forces_.allocateZ(s, z);
  }

  // Length and rate of cylinder i, with the unit vector from base to rod pin in W.
  void geometry(const State& s, int i, double* len, double* rate, Vec3* unit) const {
    const CylinderPins& p = pins_[i];
    const MobilizedBody& b = sys_.body(p.base_body);
    const MobilizedBody& r = sys_.body(p.rod_body);
    const Vec3 d = r.findStationLocationInGround(s, p.rod_station) -
                   b.findStationLocationInGround(s, p.base_station);
    *len = d.norm();
    *unit = d / *len;
    *rate = ~(*unit) * (r.findStationVelocityInGround(s, p.rod_station) -
                        b.findStationVelocityInGround(s, p.base_station));
  }

  HydraulicState hydraulic(const State& s, int i) const {
    const SimTK::Vector& z = forces_.getZ(s);
    const int k = z0_ + 3 * i;
    return HydraulicState{z[k], z[k + 1] * pressureScale(), z[k + 2] * pressureScale()};
  }

  StrokeSample reference(const State& s, int i) const {
    StrokeSample r = sys_.scenario().commands[i]->at(s.getTime());
    r.stroke += sys_.scenario().initial_stroke[i];
    return r;
  }

  double servoBandwidth(int i) const {
    return 2.0 * M_PI * sys_.model().cylinders[i].servo_bandwidth_hz;
  }

  // Force along cylinder i (extension positive) [N].
  double force(const State& s, int i, double len, double rate) const {
    const CylinderParams& c = sys_.model().cylinders[i];
    const double stroke = len - c.length_min;
    if (sys_.scenario().drive == DriveMode::kHydraulic) {
      return HydraulicForce(c, hydraulic(s, i), stroke, rate);
    }
    // Servo: tracks the first-order-filtered reference zf, dzf/dt = w (s_ref - zf), in stroke
    // and rate, on top of the static holding force.
    const double zf = forces_.getZ(s)[z0_ + i];
    const double zf_dot = servoBandwidth(i) * (reference(s, i).stroke - zf);
    return hold_[i] + c.servo_stiffness * (zf - stroke) + c.servo_damping * (zf_dot - rate) +
           CushionForce(c, stroke, rate);
  }

  void calcForce(const State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<Vec3>&, SimTK::Vector&) const override {
    for (int i = 0; i < 3; ++i) {
      double len, rate;
      Vec3 u;
      geometry(s, i, &len, &rate, &u);
      const double f = force(s, i, len, rate);
      const CylinderPins& p = pins_[i];
      sys_.body(p.rod_body).applyForceToBodyPoint(s, p.rod_station, f * u, body_forces);
      sys_.body(p.base_body).applyForceToBodyPoint(s, p.base_station, -f * u, body_forces);
    }
  }

  SimTK::Real calcPotentialEnergy(const State&) const override { return 0; }

  void realizeAcceleration(const State& s) const override {
    SimTK::Vector& zdot = forces_.updZDot(s);
    for (int i = 0; i < 3; ++i) {
      const CylinderParams& c = sys_.model().cylinders[i];
      const StrokeSample ref = reference(s, i);
      if (zPerCylinder() == 1) {
        zdot[z0_ + i] = servoBandwidth(i) * (ref.stroke - forces_.getZ(s)[z0_ + i]);
        continue;
      }
      double len, rate;
      Vec3 u;
      geometry(s, i, &len, &rate, &u);
      const double stroke = len - c.length_min;
      const HydraulicState x = hydraulic(s, i);
      const double cmd = ValveCommand(c, sys_.model().hydraulics, x, stroke, ref.stroke, ref.rate);
      const HydraulicRates r = HydraulicDerivatives(c, sys_.model().hydraulics, x, stroke, rate, cmd);
      const int k = z0_ + 3 * i;
      zdot[k] = r.spool;
      zdot[k + 1] = r.p1 / pressureScale();
      zdot[k + 2] = r.p2 / pressureScale();
    }
  }

  bool dependsOnlyOnPositions() const override { return false; }

 private:
  const ExcavatorSystem& sys_;
  const SimTK::GeneralForceSubsystem& forces_;
  std::array<CylinderPins, 3> pins_;
  std::array<double, 3> hold_;
  mutable SimTK::ZIndex z0_;
};

ExcavatorSystem::ExcavatorSystem(const ExcavatorModel& model, const Scenario& scenario)
    : model_(model), scenario_(scenario), matter_(system_), forces_(system_) {
  // The payload rides in the bucket: merge it into the bucket's mass properties.
  model_.bucket = MergePointMass(model_.bucket, scenario.payload_mass, scenario.payload_com);
  kin_ = std::make_unique<ExcavatorKinematics>(model_);
  CylinderState cyl;
  for (int i = 0; i < 3; ++i) {
    cyl.length[i] = model_.cylinders[i].length_min + scenario.initial_stroke[i];
  }
  const auto joints = kin_->jointsFromCylinders(cyl);
  if (!joints.ok()) {
    throw InputError(scenario.location, "posture.strokes",
                     "the initial posture does not close: " + joints.reason);
  }
  initial_joints_ = joints.value;
  // The slope R_WG = Rx(roll) Ry(pitch): positive pitch lowers the plane's +x (a machine facing
  // +x faces downhill, and its IMU reads a positive pitch); gravity in G is g_G = R_GW g_W.
  r_wg_ = Rotation(scenario.slope_roll, SimTK::XAxis) * Rotation(scenario.slope_pitch, SimTK::YAxis);
  gravity_ = ~r_wg_ * Vec3(0, 0, -scenario.gravity);
  switches_.friction = scenario.friction;
  switches_.damping = scenario.contact_damping;

  buildBodies();
  buildContact();
  buildDrives();
  assemble();
}

ExcavatorSystem::~ExcavatorSystem() = default;

void ExcavatorSystem::buildBodies() {
  const MechanismPins& p = model_.pins;
  const double y = model_.mechanism_y;
  const auto s3 = [y](const PlanePoint& q) { return Vec3(q.x(), y, q.y()); };
  const Vec3 origin_s(model_.swing.axis_x, 0, model_.swing.bearing_height);

  SimTK::Body::Rigid u_body(MassPropertiesAt(model_.undercarriage.inertial, Vec3(0)));
  MobilizedBody::Free u(matter_.Ground(), Transform(), u_body, Transform());
  SimTK::Body::Rigid s_body(MassPropertiesAt(model_.upper_structure, Vec3(0)));
  // A locked swing is a weld at the swing angle: a prescribed pin would add a motion to the
  // constrained dynamics at every step for nothing.
  MobilizedBody s;
  if (swingIsLocked()) {
    s = MobilizedBody::Weld(u, Transform(Rotation(scenario_.swing_angle, SimTK::ZAxis), origin_s),
                            s_body, Transform());
  } else {
    s = MobilizedBody::Pin(u, Transform(origin_s), s_body, Transform());
  }

  const auto pin = [&](MobilizedBody& parent, const Vec3& parent_origin_S,
                       const PlanePoint& joint, const Inertial& inertial) {
    const Vec3 j = s3(joint);
    SimTK::Body::Rigid body(MassPropertiesAt(inertial, j));
    return MobilizedBody::Pin(parent, Transform(PlaneRotation(), j - parent_origin_S), body,
                              Transform(PlaneRotation(), Vec3(0)));
  };
  MobilizedBody::Pin boom = pin(s, Vec3(0), p.boom_foot, model_.boom);
  MobilizedBody::Pin arm = pin(boom, s3(p.boom_foot), p.arm_pivot, model_.arm);
  MobilizedBody::Pin bucket = pin(arm, s3(p.arm_pivot), p.bucket_pivot, model_.bucket);
  MobilizedBody::Pin rocker = pin(arm, s3(p.arm_pivot), p.rocker_pivot, model_.rocker);
  MobilizedBody::Pin link = pin(rocker, s3(p.rocker_pivot), p.rocker_link, model_.link);
  bodies_ = {u, s, boom, arm, bucket, rocker, link};

  // Close the bucket loop at D1: the link's D1 stays on the bucket's line through D1 normal to
  // the side plane (two planes, two equations; the pins already fix the other four).
  const Vec3 d1_bucket = s3(p.link_bucket) - s3(p.bucket_pivot);
  const Vec3 d1_link = s3(p.link_bucket) - s3(p.rocker_link);
  SimTK::Constraint::PointInPlane(bucket, SimTK::UnitVec3(1, 0, 0), d1_bucket[0], link, d1_link);
  SimTK::Constraint::PointInPlane(bucket, SimTK::UnitVec3(0, 0, 1), d1_bucket[2], link, d1_link);

  SimTK::Force::UniformGravity(forces_, matter_, gravity_);
}

void ExcavatorSystem::buildContact() {
  const Undercarriage& uc = model_.undercarriage;
  const int nx = uc.contact_points_along, ny = uc.contact_points_across;
  // Trapezoidal grid: points on the rectangle's edges carry half (corners a quarter) of an
  // interior point's area, so the hull of the points is the track's contact rectangle.
  for (int track = 0; track < 2; ++track) {
    const double yc = (track == 0 ? -0.5 : 0.5) * uc.gauge;
    for (int i = 0; i < nx; ++i) {
      const double x = -0.5 * uc.track_length + uc.track_length * i / (nx - 1);
      const double wx = uc.track_length / (nx - 1) * (i == 0 || i == nx - 1 ? 0.5 : 1.0);
      for (int k = 0; k < ny; ++k) {
        double yk = yc, wy = uc.shoe_width;
        if (ny > 1) {
          yk = yc - 0.5 * uc.shoe_width + uc.shoe_width * k / (ny - 1);
          wy = uc.shoe_width / (ny - 1) * (k == 0 || k == ny - 1 ? 0.5 : 1.0);
        }
        points_.push_back(ContactPoint{Vec3(x, yk, 0), wx * wy, track, i});
      }
    }
  }
  SimTK::Force::Custom(forces_, new TrackContactImpl(*this));
}

std::array<double, 3> ExcavatorSystem::holdingForces() const {
  // Virtual work: each cylinder length depends on one joint (the bucket's through the rocker),
  // so F_j dL_j/dq_j + sum_i m_i g_S . dp_i/dq_j = 0.
  const Rotation r_swing(scenario_.swing_angle, SimTK::ZAxis);
  const Vec3 g_s = ~r_swing * gravity_;
  const Eigen::Vector2d g_plane(g_s[0], g_s[2]);
  Eigen::Vector3d generalized = Eigen::Vector3d::Zero();
  const Link links[kNumLinks] = {Link::kBoom, Link::kArm, Link::kBucket, Link::kRocker,
                                 Link::kConnectingLink};
  for (int i = 0; i < kNumLinks; ++i) {
    const Eigen::Matrix<double, 2, 3> j = kin_->comJacobian(links[i], initial_joints_);
    generalized += kin_->masses()[2 + i] * j.transpose() * g_plane;
  }
  std::array<double, 3> hold{};
  const double angle[3] = {initial_joints_.q[0], initial_joints_.q[1], initial_joints_.rocker};
  for (int i = 0; i < 3; ++i) {
    double dl_dq = kin_->cylinderJoint(static_cast<CylinderId>(i)).lengthAt(angle[i]).d1;
    if (i == 2) dl_dq *= initial_joints_.rocker_per_bucket;
    hold[i] = -generalized[i] / dl_dq;
  }
  return hold;
}

void ExcavatorSystem::buildDrives() {
  const MechanismPins& p = model_.pins;
  const double y = model_.mechanism_y;
  const auto s3 = [y](const PlanePoint& q) { return Vec3(q.x(), y, q.y()); };
  // Swing: prescribed, psi0 + A (1 - cos 2 pi f t) (a locked swing is a weld).
  if (!swingIsLocked()) {
  const double psi0 = scenario_.swing_angle, amp = scenario_.swing_amplitude;
  const double w = 2.0 * M_PI * scenario_.swing_frequency;
  SimTK::Motion::Custom(bodies_[1], new AngleMotion([psi0, amp, w](double t, double* q,
                                                                   double* qd, double* qdd) {
    const double tt = std::max(t, 0.0);
    // psi0 + A (1 - cos w t): starts at rest (a prescribed velocity may not jump), swings
    // between psi0 and psi0 + 2 A.
    *q = psi0 + amp * (1.0 - std::cos(w * tt));
    *qd = amp * w * std::sin(w * tt);
    *qdd = t > 0 ? amp * w * w * std::cos(w * tt) : 0.0;
  }));
  }

  const std::array<CylinderPins, 3> pins = {
      CylinderPins{BodyIndex::kUpper, BodyIndex::kBoom, s3(p.boom_cylinder_base),
                   s3(p.boom_cylinder_rod) - s3(p.boom_foot)},
      CylinderPins{BodyIndex::kBoom, BodyIndex::kArm, s3(p.arm_cylinder_base) - s3(p.boom_foot),
                   s3(p.arm_cylinder_rod) - s3(p.arm_pivot)},
      CylinderPins{BodyIndex::kArm, BodyIndex::kRocker,
                   s3(p.bucket_cylinder_base) - s3(p.arm_pivot),
                   s3(p.rocker_link) - s3(p.rocker_pivot)}};

  switch (scenario_.drive) {
    case DriveMode::kPassive:
      return;
    case DriveMode::kKinematic: {
      // Prescribe boom, arm and rocker angles from the commanded strokes.
      const BodyIndex driven[3] = {BodyIndex::kBoom, BodyIndex::kArm, BodyIndex::kRocker};
      for (int i = 0; i < 3; ++i) {
        const CylinderJoint joint = kin_->cylinderJoint(static_cast<CylinderId>(i));
        const double l0 = model_.cylinders[i].length_min + scenario_.initial_stroke[i];
        const std::shared_ptr<const StrokeCommand> cmd = scenario_.commands[i];
        const char* name = CylinderName(static_cast<CylinderId>(i));
        SimTK::Motion::Custom(
            bodies_[static_cast<int>(driven[i])],
            new AngleMotion([joint, l0, cmd, name](double t, double* q, double* qd, double* qdd) {
              const StrokeSample c = cmd->at(t);
              const auto a = joint.angleAt(l0 + c.stroke);
              if (!a.ok()) {
                std::ostringstream os;
                os << "kinematic drive: at t = " << t << " s the " << name << ": " << a.reason;
                throw std::runtime_error(os.str());
              }
              *q = a.value.angle;
              *qd = a.value.d1 * c.rate;
              *qdd = a.value.d1 * c.accel + a.value.d2 * c.rate * c.rate;
            }));
      }
      return;
    }
    case DriveMode::kServo:
    case DriveMode::kHydraulic: {
      auto* impl = new CylinderForceImpl(*this, forces_, pins, holdingForces());
      cylinders_ = impl;
      SimTK::Force::Custom(forces_, impl);
      return;
    }
  }
}

void ExcavatorSystem::assemble() {
  system_.realizeTopology();
  State s = system_.getDefaultState();
  s.setTime(-scenario_.settle_time);
  // Estimated static sinkage under the machine's weight (normal component of gravity).
  const Undercarriage& uc = model_.undercarriage;
  const double area = 2.0 * uc.track_length * uc.shoe_width;
  double mass = 0;
  for (double m : kin_->masses()) mass += m;
  const double load = mass * std::abs(gravity_[2]);
  const double sink = std::pow(load / (model_.ground.stiffness * area), 1.0 / model_.ground.exponent);
  bodies_[0].setQToFitTranslation(s, Vec3(0, 0, -sink));
  if (!swingIsLocked()) bodies_[1].setOneQ(s, 0, scenario_.swing_angle);
  bodies_[2].setOneQ(s, 0, initial_joints_.q[0]);
  bodies_[3].setOneQ(s, 0, initial_joints_.q[1]);
  bodies_[4].setOneQ(s, 0, initial_joints_.q[2]);
  bodies_[5].setOneQ(s, 0, initial_joints_.rocker);
  bodies_[6].setOneQ(s, 0, initial_joints_.link - initial_joints_.rocker);
  system_.realize(s, SimTK::Stage::Position);
  system_.project(s, 1e-12);
  system_.realize(s, SimTK::Stage::Acceleration);
  initial_ = s;
}

void ExcavatorSystem::calcContactForces(const State& s, std::vector<Vec3>& f_W,
                                        std::vector<Vec3>& p_W) const {
  f_W.resize(points_.size());
  p_W.resize(points_.size());
  const Transform& x_wu = bodies_[0].getBodyTransform(s);
  const SimTK::SpatialVec& v_wu = bodies_[0].getBodyVelocity(s);
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const Vec3 r = x_wu.R() * points_[i].p_U;
    const Vec3 p = x_wu.p() + r;
    const Vec3 v = v_wu[1] + v_wu[0] % r;
    const Eigen::Vector3d f = ContactForce(model_.ground, switches_, points_[i].area,
                                           Eigen::Vector3d(p[0], p[1], p[2]),
                                           Eigen::Vector3d(v[0], v[1], v[2]));
    p_W[i] = p;
    f_W[i] = Vec3(f.x(), f.y(), f.z());
  }
}

std::array<CylinderReading, 3> ExcavatorSystem::readCylinders(const State& s) const {
  std::array<CylinderReading, 3> out;
  SimTK::Vector motion_forces;
  if (scenario_.drive == DriveMode::kKinematic) matter_.findMotionForces(s, motion_forces);
  const Joints j = readJoints(s);
  for (int i = 0; i < 3; ++i) {
    const CylinderJoint& joint = kin_->cylinderJoint(static_cast<CylinderId>(i));
    const double angle = i == 2 ? j.q[3] : j.q[i];
    const double rate = i == 2 ? j.qd[3] : j.qd[i];
    const LengthDerivatives l = joint.lengthAt(angle);
    CylinderReading& r = out[i];
    r.stroke_ref = scenario_.initial_stroke[i] + scenario_.commands[i]->at(s.getTime()).stroke;
    r.length = l.length;
    r.rate = l.d1 * rate;
    if (cylinders_ != nullptr) {
      Vec3 unit;
      cylinders_->geometry(s, i, &r.length, &r.rate, &unit);
      r.force = cylinders_->force(s, i, r.length, r.rate);
      if (scenario_.drive == DriveMode::kHydraulic) {
        const HydraulicState x = cylinders_->hydraulic(s, i);
        r.p1 = x.p1, r.p2 = x.p2, r.spool = x.spool;
      }
    } else if (scenario_.drive == DriveMode::kKinematic) {
      // The motion's generalised force tau does the cylinder's virtual work: F dL = tau dq.
      const BodyIndex driven = i == 0 ? BodyIndex::kBoom : i == 1 ? BodyIndex::kArm : BodyIndex::kRocker;
      const int ui = body(driven).getFirstUIndex(s);
      r.force = -motion_forces[ui] / l.d1;  // Simbody reports the multiplier with opposite sign
    }
  }
  return out;
}

double ExcavatorSystem::constraintError(const State& s) const {
  const SimTK::Vector& qerr = s.getQErr();
  double e = 0;
  for (int i = 0; i < qerr.size(); ++i) e = std::max(e, std::abs(qerr[i]));
  return e;
}

ExcavatorSystem::Joints ExcavatorSystem::readJoints(const State& s) const {
  Joints j;
  const bool acc = s.getSystemStage() >= SimTK::Stage::Acceleration;
  for (int i = 0; i < 5; ++i) {
    const MobilizedBody& b = bodies_[2 + i];
    j.q[i] = b.getOneQ(s, 0);
    j.qd[i] = b.getOneU(s, 0);
    j.qdd[i] = acc ? b.getOneUDot(s, 0) : 0.0;
  }
  if (swingIsLocked()) {
    j.swing = scenario_.swing_angle;
  } else {
    j.swing = bodies_[1].getOneQ(s, 0);
    j.swing_rate = bodies_[1].getOneU(s, 0);
    j.swing_accel = acc ? bodies_[1].getOneUDot(s, 0) : 0.0;
  }
  return j;
}

}  // namespace tiplab

// How the three cylinders (boom, arm, bucket; index i = CylinderId) are driven. One
// implementation per file (kinematic_drive.cpp, servo_drive.cpp, hydraulic_drive.cpp,
// passive_drive.cpp), chosen by the scenario's `drive:` key through the registry
// (dynamics/drive_registry.h). No Simbody types: a drive's law is tested on hand-built states.
//
// A drive acts on the mechanism in one of three ways (action()):
//  - kForce: a force along each cylinder, extension positive, from the cylinder's stroke, its
//    rate and the drive's own continuous states z (statesPerCylinder() per cylinder). The
//    system's cylinder force element (dynamics/cylinder_force.h) owns the z, applies the force
//    at the two pins and integrates dz/dt = stateRates(...).
//  - kMotion: the driven joints (boom, arm, rocker) follow prescribedJoint(i, t); the system
//    installs it as a Simbody Motion and reads the force back from the motion's multiplier,
//    F = -tau / (dL/dq) (ExcavatorSystem::readCylinders).
//  - kNone: no cylinder force at all.
#pragma once

#include <array>
#include <memory>

#include "dynamics/scenario.h"
#include "kinematics/excavator_kinematics.h"
#include "truth/truth_record.h"

namespace tiplab {

// CylinderReading (one cylinder as the dynamics sees it) is plain data in truth/truth_record.h.

// What a drive is built from.
struct DriveSetup {
  const ExcavatorModel& model;      // with the payload merged into the bucket
  const Scenario& scenario;         // initial strokes and commands
  const ExcavatorKinematics& kin;   // of `model`
  std::array<double, kNumCylinders> hold;  // static forces that hold the initial posture [N]
};

// One cylinder at one instant, as a force drive sees it.
struct CylinderMotion {
  double t = 0;       // [s]
  double stroke = 0;  // from length_min [m]
  double rate = 0;    // ds/dt [m/s]
};

// A prescribed joint angle with its first two time derivatives [rad, rad/s, rad/s^2].
struct JointSample {
  double q = 0, qd = 0, qdd = 0;
};

// The commanded stroke of cylinder i at t, from length_min: initial stroke plus command [m].
StrokeSample CommandedStroke(const Scenario& scenario, int i, double t);

class CylinderDrive {
 public:
  enum class Action { kNone, kForce, kMotion };
  virtual ~CylinderDrive() = default;
  virtual Action action() const = 0;

  // kForce drives. States are scaled so that each is of order one (the integrator's error
  // control weighs all z alike); z points at statesPerCylinder() values of cylinder i.
  virtual int statesPerCylinder() const { return 0; }
  virtual void initialStates(int /*i*/, double* /*z*/) const {}
  // Force along cylinder i, extension positive [N].
  virtual double force(int /*i*/, const CylinderMotion& /*m*/, const double* /*z*/) const {
    return 0;
  }
  // dz/dt of cylinder i.
  virtual void stateRates(int /*i*/, const CylinderMotion& /*m*/, const double* /*z*/,
                          double* /*z_dot*/) const {}
  // The drive's own readings from its states (pressures, spool, filtered reference).
  virtual void readStates(int /*i*/, const double* /*z*/, CylinderReading* /*r*/) const {}

  // kMotion drives: the angle of the joint that cylinder i drives (boom, arm, rocker) at t.
  virtual JointSample prescribedJoint(int /*i*/, double /*t*/) const { return {}; }
};

}  // namespace tiplab

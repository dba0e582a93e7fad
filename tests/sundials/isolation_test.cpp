// Symbol isolation of tiplab_sundials: in ONE process (one TEST, since CTest runs every test in
// its own process) integrate a Simbody system with Simbody's CPodesIntegrator, which calls the
// old SUNDIALS copy inside libSimTKmath, and ODEs/DAEs with CvodeBdf and IdaDae, which call the
// SUNDIALS 6.4 copy inside tiplab_sundials. Without isolation one of the two fails (CPodes
// aborts, or CVodeInit returns -13). The test is built twice, with either library first on the
// link line.
#include <gtest/gtest.h>

#include <Simbody.h>

#include <cmath>

#include "sundials/cvode_bdf.h"
#include "sundials/ida_dae.h"

namespace tiplab::sundials {
namespace {

// Body on a pin with a torsional spring, no gravity: q(t) = q0 cos(w t), w = sqrt(k / I).
constexpr double kMass = 2.0;        // kg
constexpr double kArm = 0.5;         // m, pin to mass centre
constexpr double kCentralI = 0.01;   // kg m^2 about the mass centre
constexpr double kStiffness = 30.0;  // N m / rad
constexpr double kQ0 = 0.3;          // rad
constexpr double kEndTime = 2.0;     // s
// CPodes and CVODE run at 1e-10; their global errors stay far below this.
constexpr double kAgreement = 1e-6;

double SimbodyOscillatorAngle() {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  const SimTK::Vec3 p_BBcm(kArm, 0, 0);
  const SimTK::MassProperties props(
      kMass, p_BBcm, SimTK::Inertia(kCentralI).shiftFromMassCenter(p_BBcm, kMass));
  SimTK::MobilizedBody::Pin body(matter.Ground(), SimTK::Transform(), SimTK::Body::Rigid(props),
                                 SimTK::Transform());
  SimTK::Force::MobilityLinearSpring(forces, body, SimTK::MobilizerQIndex(0), kStiffness, 0.0);
  SimTK::State state = system.realizeTopology();
  body.setOneQ(state, 0, kQ0);
  SimTK::CPodesIntegrator integ(system, SimTK::CPodes::BDF, SimTK::CPodes::Newton);
  integ.setAccuracy(1e-10);
  integ.setInternalStepLimit(100000);  // the default (500 per call) prints mxstep errors
  integ.initialize(state);
  // The first stepTo after initialize() returns at once (start of a continuous interval).
  while (integ.getTime() < kEndTime) integ.stepTo(kEndTime);
  return body.getOneQ(integ.getState(), 0);
}

double CvodeOscillatorAngle() {
  const double inertia = kCentralI + kMass * kArm * kArm;
  CvodeBdf::Options opt;
  opt.rtol = 1e-10;
  opt.atol = 1e-12;
  CvodeBdf solver(2, [inertia](double, const double* y, double* yd) {
    yd[0] = y[1];
    yd[1] = -kStiffness / inertia * y[0];
  }, opt);
  const double y0[2] = {kQ0, 0.0};
  solver.Initialize(0.0, y0);
  double y[2];
  solver.AdvanceTo(kEndTime, y);
  return y[0];
}

double IdaDecay() {
  // y' = -y written as a DAE with an algebraic copy z = y.
  IdaDae::Options opt;
  opt.rtol = 1e-10;
  opt.atol = 1e-12;
  opt.differential_id = {1.0, 0.0};
  IdaDae solver(2, [](double, const double* y, const double* yp, double* r) {
    r[0] = yp[0] + y[0];
    r[1] = y[1] - y[0];
  }, opt);
  const double y0[2] = {1.0, 1.0};
  const double yp0[2] = {-1.0, -1.0};
  solver.Initialize(0.0, y0, yp0);
  double y[2], yp[2];
  solver.AdvanceTo(1.0, y, yp);
  return y[1];
}

TEST(SundialsIsolationTest, SimbodyCPodesAndIsolatedSundialsInOneProcess) {
  const double omega = std::sqrt(kStiffness / (kCentralI + kMass * kArm * kArm));
  const double exact = kQ0 * std::cos(omega * kEndTime);
  // Interleave the two SUNDIALS copies: each must still be bound to its own symbols.
  EXPECT_NEAR(CvodeOscillatorAngle(), exact, kAgreement);
  EXPECT_NEAR(SimbodyOscillatorAngle(), exact, kAgreement);
  EXPECT_NEAR(IdaDecay(), std::exp(-1.0), kAgreement);
  EXPECT_NEAR(SimbodyOscillatorAngle(), exact, kAgreement);
  EXPECT_NEAR(CvodeOscillatorAngle(), exact, kAgreement);
}

}  // namespace
}  // namespace tiplab::sundials

#include "validation/andrews_simbody_model.h"

namespace tiplab::validation::detail {

namespace {

using SimTK::Vec3;

// Rigid planar body: mass, central inertia izz about z, mass centre p_BBcm in body frame B.
SimTK::Body::Rigid PlanarBody(double mass, double izz, const Vec3& p_BBcm) {
  return SimTK::Body::Rigid(SimTK::MassProperties(
      mass, p_BBcm, SimTK::Inertia(izz).shiftFromMassCenter(p_BBcm, mass)));
}

// A Pin mobilizer whose angle is zero when its frame is parallel to the inboard frame, with the
// joint at p_PJ in the parent frame P and at the body origin.
SimTK::MobilizedBody::Pin PinAt(SimTK::MobilizedBody& parent, const Vec3& p_PJ,
                                const SimTK::Body::Rigid& body) {
  return SimTK::MobilizedBody::Pin(parent, SimTK::Transform(p_PJ), body, SimTK::Transform());
}

// Planar "2-D pin": the follower point must lie on the planes x = p_BE.x and y = p_BE.y of
// plane body B (two equations; a Ball would add a redundant third).
void CloseLoopAt(SimTK::MobilizedBody& plane_body, const Vec3& p_BE,
                 SimTK::MobilizedBody& follower, const Vec3& p_FE) {
  SimTK::Constraint::PointInPlane(plane_body, SimTK::UnitVec3(1, 0, 0), p_BE[0], follower, p_FE);
  SimTK::Constraint::PointInPlane(plane_body, SimTK::UnitVec3(0, 1, 0), p_BE[1], follower, p_FE);
}

}  // namespace

AndrewsSimbodyModel::AndrewsSimbodyModel(const AndrewsParameters& p) {
  SimTK::MobilizedBody& ground = matter.updGround();
  // Crank 1 about O; link 2 pinned at its tip F, reaching E at (-d, 0).
  body[0] = PinAt(ground, Vec3(0), PlanarBody(p.m1, p.i1, Vec3(p.ra, 0, 0)));
  body[1] = PinAt(body[0], Vec3(p.rr, 0, 0), PlanarBody(p.m2, p.i2, Vec3(-p.da, 0, 0)));
  // Body 3 about B: E at (0, -ss), spring point D at (sd, -sc).
  body[2] = PinAt(ground, Vec3(p.xb, p.yb, 0), PlanarBody(p.m3, p.i3, Vec3(p.sa, p.sb, 0)));
  // Body 5 about A with G at (zt, 0); body 4 pinned at G, reaching E at (0, -e).
  body[4] = PinAt(ground, Vec3(p.xa, p.ya, 0), PlanarBody(p.m5, p.i5, Vec3(p.ta, p.tb, 0)));
  body[3] = PinAt(body[4], Vec3(p.zt, 0, 0), PlanarBody(p.m4, p.i4, Vec3(0, -(p.e - p.ea), 0)));
  // Body 7 about A with H at (0, -u); body 6 pinned at H, reaching E at (zf, 0).
  body[6] = PinAt(ground, Vec3(p.xa, p.ya, 0), PlanarBody(p.m7, p.i7, Vec3(p.ua, p.ub, 0)));
  body[5] = PinAt(body[6], Vec3(0, -p.u, 0), PlanarBody(p.m6, p.i6, Vec3(p.zf - p.fa, 0, 0)));
  // Loop point E of body 3 shared with bodies 2, 4 and 6.
  const Vec3 p_3E(0, -p.ss, 0);
  CloseLoopAt(body[2], p_3E, body[1], Vec3(-p.d, 0, 0));
  CloseLoopAt(body[2], p_3E, body[3], Vec3(0, -p.e, 0));
  CloseLoopAt(body[2], p_3E, body[5], Vec3(p.zf, 0, 0));
  SimTK::Force::TwoPointLinearSpring(forces, ground, Vec3(p.xc, p.yc, 0), body[2],
                                     Vec3(p.sd, -p.sc, 0), p.c0, p.l0);
  SimTK::Force::MobilityConstantForce(forces, body[0], p.mom);
}


SimTK::State AndrewsSimbodyModel::MakeInitialState() {
  SimTK::State state = system.realizeTopology();
  for (int i = 0; i < 7; ++i) body[i].setOneQ(state, 0, kAndrewsQ0[i]);
  SimTK::Assembler assembler(system);
  assembler.setErrorTolerance(1e-14);
  assembler.assemble(state);
  system.realize(state, SimTK::Stage::Position);
  return state;
}

Angles AndrewsSimbodyModel::getQ(const SimTK::State& s) const {
  Angles q{};
  for (int i = 0; i < 7; ++i) q[i] = body[i].getOneQ(s, 0);
  return q;
}

Angles AndrewsSimbodyModel::getU(const SimTK::State& s) const {
  Angles u{};
  for (int i = 0; i < 7; ++i) u[i] = body[i].getOneU(s, 0);
  return u;
}

}  // namespace tiplab::validation::detail

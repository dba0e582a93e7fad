#include "validation/andrews_equations.h"

#include <Eigen/Dense>

#include <cmath>

namespace tiplab::validation {

namespace {

// Sines and cosines of the angles and angle sums that the equations use.
struct Trig {
  double sb, cb, st, ct, sg, cg, sp, sd, cd, so, se, ce;
  double sbt, cbt, spd, cpd, soe, coe;
  explicit Trig(const Vector7& q)
      : sb(std::sin(q[0])), cb(std::cos(q[0])), st(std::sin(q[1])), ct(std::cos(q[1])),
        sg(std::sin(q[2])), cg(std::cos(q[2])), sp(std::sin(q[3])), sd(std::sin(q[4])),
        cd(std::cos(q[4])), so(std::sin(q[5])), se(std::sin(q[6])), ce(std::cos(q[6])),
        sbt(std::sin(q[0] + q[1])), cbt(std::cos(q[0] + q[1])), spd(std::sin(q[3] + q[4])),
        cpd(std::cos(q[3] + q[4])), soe(std::sin(q[5] + q[6])), coe(std::cos(q[5] + q[6])) {}
};

}  // namespace

Matrix7 CalcAndrewsMassMatrix(const AndrewsParameters& p, const Vector7& q) {
  const Trig s(q);
  const double e4 = p.e - p.ea;   // body 4: pin G to its mass centre
  const double z6 = p.zf - p.fa;  // body 6: pin H to its mass centre
  Matrix7 m = Matrix7::Zero();
  m(0, 0) = p.m1 * p.ra * p.ra + p.m2 * (p.rr * p.rr - 2 * p.da * p.rr * s.ct + p.da * p.da) +
            p.i1 + p.i2;
  m(1, 0) = p.m2 * (p.da * p.da - p.da * p.rr * s.ct) + p.i2;
  m(1, 1) = p.m2 * p.da * p.da + p.i2;
  m(2, 2) = p.m3 * (p.sa * p.sa + p.sb * p.sb) + p.i3;
  m(3, 3) = p.m4 * e4 * e4 + p.i4;
  m(4, 3) = p.m4 * (e4 * e4 + p.zt * e4 * s.sp) + p.i4;
  m(4, 4) = p.m4 * (p.zt * p.zt + 2 * p.zt * e4 * s.sp + e4 * e4) +
            p.m5 * (p.ta * p.ta + p.tb * p.tb) + p.i4 + p.i5;
  m(5, 5) = p.m6 * z6 * z6 + p.i6;
  m(6, 5) = p.m6 * (z6 * z6 - p.u * z6 * s.so) + p.i6;
  m(6, 6) = p.m6 * (z6 * z6 - 2 * p.u * z6 * s.so + p.u * p.u) +
            p.m7 * (p.ua * p.ua + p.ub * p.ub) + p.i6 + p.i7;
  m(0, 1) = m(1, 0);
  m(3, 4) = m(4, 3);
  m(5, 6) = m(6, 5);
  return m;
}

Vector7 CalcAndrewsForces(const AndrewsParameters& p, const Vector7& q, const Vector7& v) {
  const Trig s(q);
  const double e4 = p.e - p.ea;
  const double z6 = p.zf - p.fa;
  // Spring from the fixed point C to point D on body 3.
  const double xd = p.sd * s.cg + p.sc * s.sg + p.xb;
  const double yd = p.sd * s.sg - p.sc * s.cg + p.yb;
  const double length = std::hypot(xd - p.xc, yd - p.yc);
  const double scale = -p.c0 * (length - p.l0) / length;
  const double fx = scale * (xd - p.xc);
  const double fy = scale * (yd - p.yc);
  const double bep = v[0], thp = v[1], php = v[3], dep = v[4], omp = v[5], epp = v[6];
  Vector7 f;
  f[0] = p.mom - p.m2 * p.da * p.rr * thp * (thp + 2 * bep) * s.st;
  f[1] = p.m2 * p.da * p.rr * bep * bep * s.st;
  f[2] = fx * (p.sc * s.cg - p.sd * s.sg) + fy * (p.sd * s.cg + p.sc * s.sg);
  f[3] = p.m4 * p.zt * e4 * dep * dep * std::cos(q[3]);
  f[4] = -p.m4 * p.zt * e4 * php * (php + 2 * dep) * std::cos(q[3]);
  f[5] = -p.m6 * p.u * z6 * epp * epp * std::cos(q[5]);
  f[6] = p.m6 * p.u * z6 * omp * (omp + 2 * epp) * std::cos(q[5]);
  return f;
}

Vector6 CalcAndrewsConstraints(const AndrewsParameters& p, const Vector7& q) {
  const Trig s(q);
  // Point E reached through crank 1 and link 2.
  const double ex = p.rr * s.cb - p.d * s.cbt;
  const double ey = p.rr * s.sb - p.d * s.sbt;
  Vector6 g;
  g[0] = ex - p.ss * s.sg - p.xb;
  g[1] = ey + p.ss * s.cg - p.yb;
  g[2] = ex - p.e * s.spd - p.zt * s.cd - p.xa;
  g[3] = ey + p.e * s.cpd - p.zt * s.sd - p.ya;
  g[4] = ex - p.zf * s.coe - p.u * s.se - p.xa;
  g[5] = ey - p.zf * s.soe + p.u * s.ce - p.ya;
  return g;
}

Matrix67 CalcAndrewsConstraintJacobian(const AndrewsParameters& p, const Vector7& q) {
  const Trig s(q);
  Matrix67 gq = Matrix67::Zero();
  for (int r = 0; r < 6; r += 2) {
    gq(r, 0) = -p.rr * s.sb + p.d * s.sbt;
    gq(r, 1) = p.d * s.sbt;
    gq(r + 1, 0) = p.rr * s.cb - p.d * s.cbt;
    gq(r + 1, 1) = -p.d * s.cbt;
  }
  gq(0, 2) = -p.ss * s.cg;
  gq(1, 2) = -p.ss * s.sg;
  gq(2, 3) = -p.e * s.cpd;
  gq(2, 4) = -p.e * s.cpd + p.zt * s.sd;
  gq(3, 3) = -p.e * s.spd;
  gq(3, 4) = -p.e * s.spd - p.zt * s.cd;
  gq(4, 5) = p.zf * s.soe;
  gq(4, 6) = p.zf * s.soe - p.u * s.ce;
  gq(5, 5) = -p.zf * s.coe;
  gq(5, 6) = -p.zf * s.coe - p.u * s.se;
  return gq;
}

Vector6 CalcAndrewsConstraintBias(const AndrewsParameters& p, const Vector7& q,
                                  const Vector7& v) {
  const Trig s(q);
  const double wb = v[0], wbt = v[0] + v[1], wg = v[2], wpd = v[3] + v[4], wd = v[4];
  const double woe = v[5] + v[6], we = v[6];
  // Second time derivative of each term a cos(x), a sin(x) at zero angular acceleration.
  const double ex = -p.rr * s.cb * wb * wb + p.d * s.cbt * wbt * wbt;
  const double ey = -p.rr * s.sb * wb * wb + p.d * s.sbt * wbt * wbt;
  Vector6 b;
  b[0] = ex + p.ss * s.sg * wg * wg;
  b[1] = ey - p.ss * s.cg * wg * wg;
  b[2] = ex + p.e * s.spd * wpd * wpd + p.zt * s.cd * wd * wd;
  b[3] = ey - p.e * s.cpd * wpd * wpd + p.zt * s.sd * wd * wd;
  b[4] = ex + p.zf * s.coe * woe * woe + p.u * s.se * we * we;
  b[5] = ey + p.zf * s.soe * woe * woe - p.u * s.ce * we * we;
  return b;
}

AndrewsAccelerations CalcAndrewsAccelerations(const AndrewsParameters& p, const Vector7& q,
                                              const Vector7& v) {
  const Matrix67 gq = CalcAndrewsConstraintJacobian(p, q);
  Eigen::Matrix<double, 13, 13> a = Eigen::Matrix<double, 13, 13>::Zero();
  a.topLeftCorner<7, 7>() = CalcAndrewsMassMatrix(p, q);
  a.topRightCorner<7, 6>() = gq.transpose();
  a.bottomLeftCorner<6, 7>() = gq;
  Eigen::Matrix<double, 13, 1> rhs;
  rhs.head<7>() = CalcAndrewsForces(p, q, v);
  rhs.tail<6>() = -CalcAndrewsConstraintBias(p, q, v);
  const Eigen::Matrix<double, 13, 1> x = a.fullPivLu().solve(rhs);
  return {x.head<7>(), x.tail<6>()};
}

}  // namespace tiplab::validation

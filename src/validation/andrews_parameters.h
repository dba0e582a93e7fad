// Andrews' squeezing mechanism: the parameters of the published benchmark (Hairer & Wanner,
// Solving ODEs II, sec. VII.7; Test Set for IVP Solvers, problem "andrews";
// ../shared/notes/reference-data.md section 5). SI units: kg, kg m^2, m, N/m, N m. No gravity;
// the mechanism moves in the x-y plane of the ground frame W, angles counter-clockwise about z.
//
// Coordinates q = (beta, theta, gamma, phi, delta, Omega, epsilon):
//   beta    crank 1 about the origin O (F = rr (cos beta, sin beta) is its tip)
//   theta   link 2 relative to crank 1, pinned at F (E = F - d (cos(beta+theta), ...))
//   gamma   body 3 about fixed B (E = B + ss (sin gamma, -cos gamma); carries spring point D)
//   phi     body 4 relative to body 5, pinned at G = A + zt (cos delta, sin delta)
//   delta   body 5 about fixed A
//   Omega   body 6 relative to body 7, pinned at H = A + u (sin epsilon, -cos epsilon)
//   epsilon body 7 about fixed A
// Bodies 2, 3, 4 and 6 meet at the loop point E.
#pragma once

namespace tiplab::validation {

struct AndrewsParameters {
  double m1 = 0.04325, m2 = 0.00365, m3 = 0.02373, m4 = 0.00706;  // masses, kg
  double m5 = 0.07050, m6 = 0.00706, m7 = 0.05498;
  double i1 = 2.194e-6, i2 = 4.410e-7, i3 = 5.255e-6, i4 = 5.667e-7;  // central z inertias
  double i5 = 1.169e-5, i6 = 5.667e-7, i7 = 1.912e-5;                 // kg m^2
  double xa = -0.06934, ya = -0.00227;  // fixed point A, m
  double xb = -0.03635, yb = 0.03273;   // fixed point B, m
  double xc = 0.014, yc = 0.072;        // fixed spring anchor C, m
  double c0 = 4530.0;                   // spring stiffness, N/m
  double l0 = 0.07785;                  // spring rest length, m
  double mom = 0.033;                   // motor torque on crank 1, N m
  double d = 0.028, da = 0.0115, e = 0.02, ea = 0.01421, rr = 0.007, ra = 0.00092;  // m
  double ss = 0.035, sa = 0.01874, sb = 0.01043, sc = 0.018, sd = 0.02;
  double ta = 0.02308, tb = 0.00916, u = 0.04, ua = 0.01228, ub = 0.00449;
  double zf = 0.02, zt = 0.04, fa = 0.01421;
};

}  // namespace tiplab::validation

// Published values of Andrews' squeezing mechanism (parameters in andrews_parameters.h).
// Initial values: reference-data.md section 5 (Hairer & Wanner; the Test Set for IVP Solvers).
// Solution at t = 0.03 s: Test Set for IVP Solvers, Release 2.3 (Mazzia, Magherini, Iavernaro,
// University of Bari, 2006), file src/problems/andrews.f rev. 1.2, subroutine andsoln:
// computed with PSIDE at rtol = atol = 1e-14 in Cray double precision. See docs/validation.md.
#pragma once

#include <array>

namespace tiplab::validation {

using Angles = std::array<double, 7>;  // (beta, theta, gamma, phi, delta, Omega, epsilon)

// Consistent initial values at t = 0; all velocities are zero.
inline constexpr Angles kAndrewsQ0 = {
    -0.0617138900142764496, 0.0, 0.455279819163070380, 0.222668390165885885,
    0.487364979543842550,   -0.222668390165885885, 1.23054744454982119};
inline constexpr Angles kAndrewsQdd0 = {14222.4439199541139, -10666.8329399655854, 0.0, 0.0,
                                        0.0, 0.0, 0.0};  // rad/s^2
inline constexpr std::array<double, 6> kAndrewsLambda0 = {98.5668703962410896,
                                                          -6.12268834425566266, 0.0, 0.0, 0.0,
                                                          0.0};

// Reference solution at t = 0.03 s: angles (rad) and rates (rad/s).
inline constexpr double kAndrewsEndTime = 0.03;
inline constexpr Angles kAndrewsQEnd = {
    0.1581077119629904e+2, -0.1575637105984298e+2, 0.4082224013073101e-1,
    -0.5347301163226948e+0, 0.5244099658805304e+0, 0.5347301163226948e+0,
    0.1048080741042263e+1};
inline constexpr Angles kAndrewsVEnd = {
    0.1139920302151208e+4, -0.1424379294994111e+4, 0.1103291221937134e+2,
    0.1929337464421385e+2, 0.5735699284790808e+0, -0.1929337464421385e+2,
    0.3231791658026955e+0};

}  // namespace tiplab::validation

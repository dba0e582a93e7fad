// Andrews' squeezing mechanism as the published index-3 DAE
//   M(q) q'' = f(q, q') - G(q)^T lambda,   g(q) = 0,   G = dg/dq,
// with the six loop-closure equations g (two per closure of point E: body 3, body 4, body 6).
// Formulas: reference-data.md section 5; q order as in andrews_parameters.h.
#pragma once

#include <Eigen/Core>

#include "validation/andrews_parameters.h"

namespace tiplab::validation {

using Vector7 = Eigen::Matrix<double, 7, 1>;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix7 = Eigen::Matrix<double, 7, 7>;
using Matrix67 = Eigen::Matrix<double, 6, 7>;

// Generalised mass matrix M(q), kg m^2 (symmetric, positive definite).
Matrix7 CalcAndrewsMassMatrix(const AndrewsParameters& p, const Vector7& q);
// Applied and velocity-dependent generalised forces f(q, v), N m: motor, spring, and the
// Coriolis/centrifugal terms.
Vector7 CalcAndrewsForces(const AndrewsParameters& p, const Vector7& q, const Vector7& v);
// Loop-closure residuals g(q), m.
Vector6 CalcAndrewsConstraints(const AndrewsParameters& p, const Vector7& q);
// Constraint Jacobian G(q) = dg/dq, m/rad.
Matrix67 CalcAndrewsConstraintJacobian(const AndrewsParameters& p, const Vector7& q);
// Velocity-squared term of the acceleration constraint: d^2 g/dt^2 = G q'' + bias(q, v), m/s^2.
Vector6 CalcAndrewsConstraintBias(const AndrewsParameters& p, const Vector7& q,
                                  const Vector7& v);

struct AndrewsAccelerations {
  Vector7 qdd;     // q'', rad/s^2
  Vector6 lambda;  // Lagrange multipliers, N
};
// Solves [M G^T; G 0] [q''; lambda] = [f; -bias], the index-1 acceleration problem.
AndrewsAccelerations CalcAndrewsAccelerations(const AndrewsParameters& p, const Vector7& q,
                                              const Vector7& v);

}  // namespace tiplab::validation

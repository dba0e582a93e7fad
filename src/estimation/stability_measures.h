// Stability measures of a ground point against the rectangular support polygon of the tracks
// (in U: x in [-track_length/2, track_length/2], y in [-(gauge + shoe_width)/2, +...]), and the
// Force-Angle Stability Measure (reference-data.md s. 4).
#pragma once

#include <Eigen/Dense>

#include "estimation/sensor_sample.h"
#include "model/excavator_model.h"
#include "model/support.h"

namespace tiplab {

EdgeMargins EdgeMarginsOf(const SupportRectangle& r, const Eigen::Vector2d& point);
double NormalizedMargin(const SupportRectangle& r, const Eigen::Vector2d& point);

// Force-Angle Stability Measure beta = min_i theta_i |d_i| |f_r| [N m] over the four edges
// (tip-over axes, vertices counter-clockwise seen from above): p_c a point on the line of action
// of f_r (in U [m]), f_r the net force on the machine other than the support reactions,
// sum m (g - a) [N] in U. theta_i > 0 while f_r passes inside edge i.
double ForceAngleMeasure(const SupportRectangle& r, const Eigen::Vector3d& p_c,
                         const Eigen::Vector3d& f_r);

// Fills margins, FASM (normalised by fasm_at_rest) and the warning of an estimate from its
// ground point, the net force f_r and the height h of the centre of mass: the FASM is evaluated
// for f_r acting through the point of its line of action (through the ground point) at height h.
void CompleteEstimate(const SupportRectangle& r, double fasm_at_rest, double warning_threshold,
                      const Eigen::Vector3d& f_r, double com_height, Estimate* e);

}  // namespace tiplab

#include "model/model_summary.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "kinematics/excavator_kinematics.h"
#include "model/support.h"
#include "model/model_checks.h"

namespace tiplab {

std::string SummariseModel(const ExcavatorModel& m) {
  const ExcavatorKinematics kin(m);
  std::string out;
  out += fmt::format("model '{}' ({})\n", m.name, m.source_file);
  out += fmt::format("  total mass            {:.3f} kg\n", m.totalMass());

  const auto ref = kin.completeLinkage(MechanismState{});
  const Eigen::Vector3d cog = kin.calcCentreOfMass(ref.value, SwingState{});
  out += fmt::format("  CoG at reference pose ({:.4f}, {:.4f}, {:.4f}) m in U\n", cog.x(), cog.y(),
                     cog.z());
  const Eigen::Vector2d tip = kin.bucketTip(ref.value);
  out += fmt::format("  bucket tip (reference) x {:.4f} m, z {:.4f} m in S\n", tip.x(), tip.y());

  out += "  joint range over each cylinder's stroke (relative to the reference pose):\n";
  for (int i = 0; i < kNumCylinders; ++i) {
    const auto id = static_cast<CylinderId>(i);
    const CylinderParams& c = m.cylinder(id);
    CylinderState lo, hi;
    lo.length = hi.length = kin.cylindersFromJoints(ref.value).value.length;
    lo.length[i] = c.length_min;
    hi.length[i] = c.length_max;
    const auto a = kin.jointsFromCylinders(lo);
    const auto b = kin.jointsFromCylinders(hi);
    const double l_ref = kin.cylinderJoint(id).lengthAt(i == 2 ? ref.value.rocker : 0.0).length;
    out += fmt::format("    {:<6} length {:.4f}..{:.4f} m (reference {:.4f}): {:+8.2f}..{:+8.2f} deg\n",
                       CylinderName(id), c.length_min, c.length_max, l_ref,
                       a.value.q[i] * 180.0 / M_PI, b.value.q[i] * 180.0 / M_PI);
  }
  const SupportRectangle support = SupportOf(m);
  const double hx = support.half_length, hy = support.half_width;
  out += fmt::format("  support polygon (U)   x {:+.4f}..{:+.4f} m, y {:+.4f}..{:+.4f} m\n", -hx, hx,
                     -hy, hy);
  const double margin = std::min({hx - std::abs(cog.x()), hy - std::abs(cog.y())});
  out += fmt::format("  static margin         {:.4f} m (CoG to nearest edge{})\n", margin,
                     margin < 0 ? "; NEGATIVE: outside the support polygon" : "");
  const GroundParams& g = m.ground;
  std::string ground = GroundTypeName(g.type);
  if (g.type == GroundType::kSoil) ground += " " + g.soil;
  const double p = MeanGroundPressure(m);
  out += fmt::format("  ground                {}: p = {:.4g} d^{:.3g} Pa{}, friction {} (mu {:.3g})\n",
                     ground, g.stiffness, g.exponent, g.plastic ? ", plastic" : "",
                     FrictionModelName(g.friction.model), g.friction.coefficient);
  out += fmt::format("  mean ground pressure  {:.2f} kPa (machine weight on both track rectangles)\n",
                     p / 1e3);
  out += fmt::format("  static sinkage        {:.4g} mm\n", StaticSinkage(g, p) * 1e3);
  return out;
}

std::vector<std::string> ModelWarnings(const ExcavatorModel& m) {
  std::vector<std::string> out;
  const ExcavatorKinematics kin(m);
  const auto ref = kin.completeLinkage(MechanismState{});
  if (!ref.ok()) return out;
  const Eigen::Vector3d cog = kin.calcCentreOfMass(ref.value, SwingState{});
  const SupportRectangle support = SupportOf(m);
  const double hx = support.half_length, hy = support.half_width;
  const double margin = std::min({hx - std::abs(cog.x()), hy - std::abs(cog.y())});
  if (margin < 0) {
    out.push_back(fmt::format(
        "{}: the centre of mass at the reference pose, ({:.4f}, {:.4f}) m in U, lies {:.4f} m "
        "outside the support polygon (x {:+.4f}..{:+.4f} m, y {:+.4f}..{:+.4f} m): the machine "
        "tips over unless the posture or the payload moves it back",
        m.source_file, cog.x(), cog.y(), -margin, -hx, hx, -hy, hy));
  }
  return out;
}

}  // namespace tiplab

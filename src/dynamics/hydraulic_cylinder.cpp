#include "dynamics/hydraulic_cylinder.h"

#include <algorithm>
#include <cmath>

namespace tiplab {

double OrificeRoot(double dp, double pl) {
  const double a = std::abs(dp);
  if (a >= pl) return std::copysign(std::sqrt(a), dp);
  // g(u) = (5u - u^3) / 4 on u = dp / pl matches sqrt at u = 1 in value and slope.
  const double u = dp / pl;
  return std::sqrt(pl) * (5.0 * u - u * u * u) / 4.0;
}

double SealFriction(const CylinderParams& c, double v) {
  return c.friction_coulomb * std::tanh(v / c.friction_velocity) + c.friction_viscous * v;
}

double CushionForce(const CylinderParams& c, double s, double v) {
  // Hunt-Crossley spring over the last cushion_length of each end; never pulls.
  const double out = s - (c.stroke_range() - c.cushion_length);
  if (out > 0) return -std::max(0.0, c.cushion_stiffness * out * (1.0 + 1.5 * c.cushion_damping * v));
  const double in = c.cushion_length - s;
  if (in > 0) return std::max(0.0, c.cushion_stiffness * in * (1.0 - 1.5 * c.cushion_damping * v));
  return 0.0;
}

double HydraulicForce(const CylinderParams& c, const HydraulicState& x, double s, double v) {
  return x.p1 * c.area_cap() - x.p2 * c.area_rod() - SealFriction(c, v) + CushionForce(c, s, v);
}

double ValveCommand(const CylinderParams& c, const HydraulicSupply& h, const HydraulicState& x,
                    double s, double s_ref, double v_ref) {
  const double kv = c.valve.rated_flow / std::sqrt(c.valve.rated_pressure_drop);
  const double pl = c.valve.laminar_pressure;
  // Feed-forward: the opening whose flow gives v_ref at the present pressures (the supply
  // edge meters into chamber 1 when extending, chamber 2 when retracting).
  double u_ff = 0;
  if (v_ref > 0) {
    const double root = OrificeRoot(h.supply_pressure - x.p1, pl);
    u_ff = root > 0 ? c.area_cap() * v_ref / (kv * root) : 1.0;
  } else if (v_ref < 0) {
    const double root = OrificeRoot(h.supply_pressure - x.p2, pl);
    u_ff = root > 0 ? c.area_rod() * v_ref / (kv * root) : -1.0;
  }
  const double u = u_ff + c.stroke_gain * (s_ref - s);
  return std::clamp(u, -1.0, 1.0);  // the spool's travel ends at full opening
}

HydraulicRates HydraulicDerivatives(const CylinderParams& c, const HydraulicSupply& h,
                                    const HydraulicState& x, double s, double v, double u) {
  const double kv = c.valve.rated_flow / std::sqrt(c.valve.rated_pressure_drop);
  const double pl = c.valve.laminar_pressure;
  double q1, q2;
  if (x.spool >= 0) {  // P -> 1, 2 -> T
    q1 = kv * x.spool * OrificeRoot(h.supply_pressure - x.p1, pl);
    q2 = -kv * x.spool * OrificeRoot(x.p2 - h.tank_pressure, pl);
  } else {  // 1 -> T, P -> 2
    q1 = kv * x.spool * OrificeRoot(x.p1 - h.tank_pressure, pl);
    q2 = -kv * x.spool * OrificeRoot(h.supply_pressure - x.p2, pl);
  }
  const auto relief = [&](double p) {
    return h.relief_flow_gain * (std::max(0.0, p - h.relief_pressure) -
                                 std::max(0.0, h.tank_pressure - p));  // relief out, check in
  };
  const double v1 = c.dead_volume + c.area_cap() * std::max(0.0, s);
  const double v2 = c.dead_volume + c.area_rod() * std::max(0.0, c.stroke_range() - s);
  HydraulicRates r;
  r.p1 = h.bulk_modulus / v1 * (q1 - c.area_cap() * v - relief(x.p1));
  r.p2 = h.bulk_modulus / v2 * (q2 + c.area_rod() * v - relief(x.p2));
  r.spool = 2.0 * M_PI * c.valve.bandwidth_hz * (u - x.spool);
  return r;
}

HydraulicState HoldingState(const CylinderParams& c, double force, double p_low) {
  HydraulicState x;
  if (force >= 0) {
    x.p2 = p_low;
    x.p1 = (force + p_low * c.area_rod()) / c.area_cap();
  } else {
    x.p1 = p_low;
    x.p2 = (p_low * c.area_cap() - force) / c.area_rod();
  }
  return x;
}

}  // namespace tiplab

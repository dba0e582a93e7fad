// A valve-controlled double-acting cylinder (no Simbody types: tested on its own).
// Chamber 1 is the cap side (piston area A1), chamber 2 the rod side (annulus A2); the stroke s
// runs from 0 (fully retracted) to the stroke range S; extension is positive.
//   V1 = V0 + A1 s,  V2 = V0 + A2 (S - s)
//   dp1/dt = beta / V1 (Q1 - A1 ds/dt - Qr1 + Qc1),  dp2/dt = beta / V2 (Q2 + A2 ds/dt - Qr2 + Qc2)
// Q1, Q2: 4/3 critical-centre valve flows, Q = Kv x phi(dp), Kv = Q_rated / sqrt(dp_rated),
// phi(dp) = sign(dp) sqrt|dp| above the laminar pressure and a C1 cubic below it;
// Qr: port relief to tank above the relief pressure; Qc: anti-cavitation check from tank.
// Spool: dx/dt = w (u - x), u = sat(u_ff + K_s (s_ref - s)), with a pressure-compensated
// feed-forward u_ff for the commanded rate.
// Rod force: F = p1 A1 - p2 A2 - F_friction(v) + F_cushion(s, v).
#pragma once

#include "model/excavator_model.h"

namespace tiplab {

struct HydraulicState {
  double spool = 0;  // normalised opening in [-1, 1]; > 0 connects supply to chamber 1
  double p1 = 0;     // cap-side pressure [Pa]
  double p2 = 0;     // rod-side pressure [Pa]
};

struct HydraulicRates {
  double spool = 0, p1 = 0, p2 = 0;
};

// The orifice function phi(dp) [sqrt(Pa)], odd, C1 at the laminar limit.
double OrificeRoot(double dp, double laminar_pressure);
// Seal friction (opposes v) [N].
double SealFriction(const CylinderParams& c, double rate);
// End-of-stroke cushion force (pushes back inside the stroke) [N].
double CushionForce(const CylinderParams& c, double stroke, double rate);
// Net force the cylinder applies, extension positive [N].
double HydraulicForce(const CylinderParams& c, const HydraulicState& x, double stroke,
                      double rate);
// Valve command for a stroke reference and its rate.
double ValveCommand(const CylinderParams& c, const HydraulicSupply& h, const HydraulicState& x,
                    double stroke, double stroke_ref, double rate_ref);
// Time derivatives of the hydraulic states for a valve command u.
HydraulicRates HydraulicDerivatives(const CylinderParams& c, const HydraulicSupply& h,
                                    const HydraulicState& x, double stroke, double rate, double u);
// Chamber pressures that hold a static force F with the lower chamber at p_low [Pa].
HydraulicState HoldingState(const CylinderParams& c, double force, double p_low);

}  // namespace tiplab

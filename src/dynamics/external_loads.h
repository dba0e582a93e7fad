// External loads of a scenario besides gravity and the track contact (no Simbody types; the
// force element is dynamics/tip_load_force.h, the laws and keys docs/loads.md):
//   - point loads along gravity (dynamics/point_load.h),
//   - a payload schedule: a mass picked up and dropped at given times,
//   - a prescribed bucket-tip force time series (a user's measured digging force),
//   - a digging soil-resistance law on the bucket tip,
//   - the bucket tip as a compliant contact point on the ground plane.
// Frames: G the ground plane's frame (z normal to the plane, up; Simbody's Ground); S the upper
// structure. Penetration d = -z_G of the bucket tip (D2), positive below the plane [m].
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Dense>

#include "dynamics/contact_law.h"
#include "dynamics/point_load.h"

namespace tiplab {

// A mass carried in the bucket from time t on (until the next step). Its weight acts at a
// point of the bucket; its inertia is not modelled (a quasi-static load: the force is m g, not
// m (g - a); a payload carried for the whole run with its inertia is Scenario::payload_mass).
struct PayloadStep {
  double t = 0;                                      // [s]
  double mass = 0;                                   // [kg], >= 0
  Eigen::Vector3d com_S = Eigen::Vector3d::Zero();   // on the bucket, S at the reference pose [m]
};

// The carried mass changes from one step's mass to the next over `transition` seconds by a
// quintic smoothstep (C2: the integrator sees no jump); no mass before the first step. Steps
// are strictly ordered in time and at least `transition` apart.
struct PayloadSchedule {
  std::vector<PayloadStep> steps;
  double transition = 0;  // [s], > 0 when there are steps

  // The weights in force at time t: (mass of a step x its share) per step that contributes
  // (at most two while a change is under way), as (mass [kg], step index).
  struct Share {
    double mass;
    int step;
  };
  std::vector<Share> sharesAt(double t) const;
  double massAt(double t) const;  // sum of the shares [kg]
};

// Prescribed bucket-tip force samples, linear between samples and held at the first and last
// value outside them. Components in G (frame kGround) or in S (kUpper: x forward in the
// mechanism's plane, z along the swing axis).
struct TipForceSeries {
  enum class Frame { kGround, kUpper };
  Frame frame = Frame::kGround;
  std::vector<double> t;                 // strictly increasing [s]
  std::vector<Eigen::Vector3d> force;    // [N] on the bucket, in `frame`
  Eigen::Vector3d at(double time) const;
};

// Digging resistance of the soil on the bucket tip while it cuts (docs/loads.md):
//   cutting part (McKyes-Reece fundamental earthmoving equation, surcharge and adhesion terms
//   dropped):  F_cut(d) = w (gamma N_gamma d^2 + c N_c d)
//   normal part (Zelenin/Dombrovsky ratio of the normal to the tangential digging resistance),
//   pushing the tip out of the soil:  F_n = psi F_cut
//   friction part (soil-metal friction under the normal part):  F_f = mu_s F_n
// The tangential part F_cut + F_f opposes the tip's velocity in the ground plane; all parts are
// scaled by s = |v_t| / sqrt(|v_t|^2 + v_s^2), so that the soil resists cutting but holds no
// force on a tip at rest (the bucket-ground contact carries a resting bucket).
struct DiggingLaw {
  double width = 0;                // w: cutting width [m], > 0
  double unit_weight = 0;          // gamma: soil unit weight [N/m^3]
  double cohesion = 0;             // c [Pa]
  double n_gamma = 0, n_c = 0;     // dimensionless factors of the equation [-]
  double normal_ratio = 0;         // psi [-]
  double soil_metal_friction = 0;  // mu_s [-]
  double transition_velocity = 0;  // v_s [m/s], > 0
  // Force on the bucket in G [N] at penetration d [m] and tip velocity v in G [m/s].
  Eigen::Vector3d force(double d, const Eigen::Vector3d& v) const;
  double cuttingForce(double d) const;  // F_cut(d) [N]
};

// The bucket tip as a compliant point contact on the plane: normal N = k d (1 + 1.5 c d')
// (the Hunt-Crossley law of the tracks, with k a point stiffness), never pulling; friction
// mu N against the tip's slip in the plane, regularised over v_s (the tracks' `regularised`
// friction law, dynamics/track_friction.h).
struct BucketGroundContact {
  double stiffness = 0;            // k [N/m], > 0
  double damping = 0;              // c [s/m]
  double friction = 0;             // mu [-]
  double transition_velocity = 0;  // v_s [m/s], > 0
  // Force on the bucket in G [N] at penetration d [m], its rate d' [m/s] and the tip's velocity
  // v in G [m/s]; the switches turn damping and friction off as for the tracks. *normal gets N.
  Eigen::Vector3d force(double d, double d_rate, const Eigen::Vector3d& v,
                        const ContactSwitches& sw, double* normal) const;
};

struct ScenarioLoads {
  PayloadSchedule payload;
  std::shared_ptr<const TipForceSeries> tip_force;     // none: null
  std::shared_ptr<const DiggingLaw> digging;           // none: null
  std::shared_ptr<const BucketGroundContact> bucket_ground;  // none: null
  bool any() const { return !payload.steps.empty() || tip_force || digging || bucket_ground; }
};

// Quintic smoothstep 6x^5 - 15x^4 + 10x^3 on [0, 1], 0 below and 1 above.
double SmoothStep5(double x);

}  // namespace tiplab

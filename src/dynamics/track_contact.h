// The track-ground contact of the two tracks as one unit (no Simbody types): the contact
// pressure of a ContactLaw turned into one wrench on the undercarriage U, the friction of each
// track, the states the contact carries, the readout the truth records use, the elastic energy.
//
// Frames: G the ground plane's frame (z_G up out of the ground, the plane z_G = 0); U the
// undercarriage (track bottoms in z_U = 0; track 0 right, centre y_U = -gauge/2; track 1 left).
// A rigid track's sinkage d = -z_G of its bottom point (x, y) is affine over the track's
// rectangle: d = d0 + a x + b y; so is its rate.
//
// Formulations (undercarriage.contact_formulation):
//   patch (default): the pressure is integrated over the loaded part of each track's rectangle,
//     split into `contact_sections` sections along x: each section is clipped by the line
//     d = 0 (and by the line where the Hunt-Crossley factor vanishes), and the clipped polygon
//     integrated by Gauss quadrature on a fan of triangles (collapsed square, m x m points).
//     For a linear law (p = k d (1 + 1.5 c d')) the integrand is a cubic and m = 3 is exact:
//     one section is the converged limit. Other laws use m = 5 per triangle and converge with
//     the sections (docs/ground-truth.md).
//   grid: the pressure sampled at the contact_points_along x contact_points_across points of
//     a trapezoidal grid per track, each carrying its tributary area (the earlier model).
// Soil memory (plastic laws), undercarriage.soil_memory; the track is assumed not to travel
//   over the ground (the machine works in place), and the memory is taken along the track's
//   centre line (a function of x only):
//   envelope (default): the largest sinkage d_max(x) is the upper envelope of the affine
//     profiles the track has pressed in, kept exactly (SoilMemory: convex, piecewise linear)
//     and raised by max(d_max, d) at the end of each accepted integrator step (a Simbody
//     auto-update discrete variable, dynamics/excavator_system.cpp). No continuous states; the
//     virgin branch uses the current sinkage, so the only error is a peak of d between two step
//     ends, and the merging of facets below soil_memory_tolerance. The patch is split at the
//     facets' ends (and within each section as below).
//   nodes: d_max at nodes fixed on the centre line (patch: the section ends; grid: the rows),
//     between nodes the convex reconstruction of memoryPieces (exact for a rut with one kink
//     per segment). States d_max' = max(d', 0) while d >= d_max, else 0; stored in units of
//     kMemoryScale (1 um) so that the integrator controls them to its accuracy times 1 um (an
//     error e in d_max is an error K_u e in the pressure).
// Friction: one TrackFriction per track (dynamics/track_friction.h), acting at the track's
//   centre of pressure.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include <Eigen/Dense>

#include "dynamics/contact_law.h"
#include "dynamics/soil_memory.h"
#include "dynamics/track_friction.h"
#include "model/excavator_model.h"

namespace tiplab {

// U's pose and velocity in G.
struct UndercarriageMotion {
  Eigen::Matrix3d R_GU = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_GUo = Eigen::Vector3d::Zero();  // U's origin [m]
  Eigen::Vector3d w_GU = Eigen::Vector3d::Zero();   // angular velocity, in G [rad/s]
  Eigen::Vector3d v_GUo = Eigen::Vector3d::Zero();  // velocity of U's origin, in G [m/s]
};

// Load of one track.
struct TrackLoad {
  double normal = 0;                                 // normal force along z_G [N]
  Eigen::Vector2d cop_U = Eigen::Vector2d::Zero();   // where it acts, U's (x, y) [m]; centre if unloaded
  double loaded_area = 0;                            // [m^2]
  double x_min = 0, x_max = 0;                       // loaded extent along x_U [m] (when normal > 0)
  Eigen::Vector2d slip_G = Eigen::Vector2d::Zero();      // velocity of U's point at cop_U, G (x, y) [m/s]
  Eigen::Vector2d friction_G = Eigen::Vector2d::Zero();  // friction force on U, G (x, y) [N]
};

struct ContactWrench {
  std::array<TrackLoad, 2> track;
  Eigen::Vector3d f_G = Eigen::Vector3d::Zero();     // total force on U, in G [N]
  Eigen::Vector3d m_Uo_G = Eigen::Vector3d::Zero();  // its moment about U's origin, in G [N m]
};

// A point of the readout grid (contact_points_along x contact_points_across per track; in the
// grid formulation the contact points themselves), fixed on U.
struct ReadoutPoint {
  double x = 0, y = 0;  // in U's track plane [m]
  double area = 0;      // tributary area [m^2]
  int track = 0;        // 0 right, 1 left
  int row = 0;          // 0 rear .. rows-1 front
};

// Which readout points carry load (the rows of the truth records), and the sampled normal load
// pressure x tributary area at each point [N], in readoutPoints() order (in the grid
// formulation these are the contact forces themselves; for the patch a sampled picture of it).
struct ContactReadout {
  int points_in_contact = 0;
  int first_loaded_row = -1, last_loaded_row = -1;  // 0 rear .. rows-1 front; -1 none
  std::vector<double> point_normal;
};

class TrackContact {
 public:
  TrackContact(const Undercarriage& uc, const GroundParams& g, const ContactSwitches& sw);

  static constexpr double kMemoryScale = 1e-6;  // [m] per unit of a memory state
  // The envelope memory of both tracks (0 right, 1 left).
  using Envelopes = std::array<SoilMemory, 2>;
  // True when the soil memory is the envelope (not continuous states).
  bool envelopeMemory() const { return law_->hasMemory() && envelope_; }
  // Continuous states: soil memory d_max per node [kMemoryScale] ("nodes" memory only), then 2
  // bristle deflections per track [m].
  int memoryCount() const {
    return law_->hasMemory() && !envelope_ ? 2 * static_cast<int>(node_x_.size()) : 0;
  }
  int frictionCount() const { return sw_.friction ? 2 * friction_.statesPerTrack() : 0; }
  int stateCount() const { return memoryCount() + frictionCount(); }

  // The wrench at a motion; z: stateCount() states (memory, then friction); env: the envelope
  // memory when envelopeMemory() (nullptr: virgin ground).
  ContactWrench calcWrench(const UndercarriageMotion& m, const double* z,
                           const Envelopes* env = nullptr) const;
  // State rates for a wrench calcWrench gave at the same motion and states.
  void calcRates(const UndercarriageMotion& m, const ContactWrench& w, const double* z,
                 double* zdot) const;
  // Initial states at a pose: memories at the present sinkage, bristles relaxed.
  void initialStates(const UndercarriageMotion& m, double* z) const;
  // Envelope memory at a pose: the present sinkage profile of each track's centre line.
  Envelopes initialEnvelopes(const UndercarriageMotion& m) const;
  // d_max = max(d_max, d) with the sinkage profiles at a motion (an accepted step's end).
  void raiseEnvelopes(const UndercarriageMotion& m, Envelopes* env) const;
  // Elastic energy stored in the ground [J] (laws with memory: 0), plus that of the bristles,
  // capacity |z|^2 / (2 s0) per track when z is given (not a potential: the capacity follows
  // the normal load, so loading a deflected bristle adds energy without work).
  double calcEnergy(const UndercarriageMotion& m, const double* z = nullptr,
                    const Envelopes* env = nullptr) const;
  ContactReadout readout(const UndercarriageMotion& m, const double* z,
                         const Envelopes* env = nullptr) const;

  const std::vector<ReadoutPoint>& readoutPoints() const { return readout_points_; }
  const ContactLaw& law() const { return *law_; }
  int rows() const { return rows_; }
  // Sinkage under the machine's weight spread evenly on both tracks [m].
  double calcStaticSinkage(double weight) const;

 private:
  struct Affine {  // f(x, y) = c0 + cx x + cy y over U's track plane
    double c0 = 0, cx = 0, cy = 0;
    double at(double x, double y) const { return c0 + cx * x + cy * y; }
  };
  struct Moments {  // integrals of p, p x, p y and the loaded area; loaded extent along x
    double p = 0, px = 0, py = 0, area = 0;
    double x_min = 1e300, x_max = -1e300;
  };
  void sinkageFields(const UndercarriageMotion& m, Affine* d, Affine* d_rate) const;
  // Memory reconstruction on segment `seg` (nodes seg, seg + 1): up to kMaxPieces affine pieces
  // d_max = c0 + cx x on [a, b], in order; returns their count.
  struct MemoryPiece {
    double a, b, c0, cx;
  };
  static constexpr int kMaxPieces = 4;
  int memoryPieces(int track, int seg, const double* memory, MemoryPiece* out) const;
  // The memory at x of either kind (node states `memory` or the envelope `env`; both null:
  // virgin ground, 0).
  double memoryAt(int track, double x, const double* memory, const Envelopes* env) const;
  Moments integratePatch(int track, const Affine& d, const Affine& dr, const double* mem,
                         const Envelopes* env) const;
  Moments sumGrid(int track, const Affine& d, const Affine& dr, const double* mem,
                  const Envelopes* env) const;

  double length_, width_, gauge_;
  int rows_, across_, sections_;
  bool patch_;
  bool envelope_;     // soil_memory: envelope
  double memory_tol_;  // soil_memory_tolerance [m]
  ContactSwitches sw_;
  std::unique_ptr<ContactLaw> law_;
  TrackFriction friction_;
  std::vector<double> node_x_;  // memory nodes along x_U (both tracks) [m]
  struct GridPoint {
    double x, y, area;
  };
  std::array<std::vector<GridPoint>, 2> grid_;
  std::vector<ReadoutPoint> readout_points_;  // both tracks, track-major
};

}  // namespace tiplab

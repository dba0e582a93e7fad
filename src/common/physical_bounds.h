// Bounds on the scale of a machine's inputs, far outside any excavator but well inside what a
// double and the contact and integrator code can carry: a value beyond them is a typo (a unit,
// an exponent), and would otherwise pass the loaders and then stall or poison the simulation
// (a mass of 1e300 kg turns the inertia matrix into NaN; a gauge of 1e6 m makes every step tiny
// against the model's own scale).
#pragma once

namespace tiplab {

// Every length and position of a model or scenario [m]: the largest mining excavators are
// about 30 m long.
constexpr double kMaxGeometry = 1000.0;
// Every body's mass and the payload [kg]: the largest excavators weigh about 1e6 kg; 1e7 kg
// squared (mass matrices, mass moments) stays far inside a double.
constexpr double kMaxBodyMass = 1.0e7;
// The smallest body mass [kg] (a 1 mg link): lighter ones make the mass matrix singular in
// double precision next to bodies of tonnes.
constexpr double kMinBodyMass = 1.0e-6;

}  // namespace tiplab

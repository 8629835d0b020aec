#pragma once
// RFA coefficients generated from indicial (step-response) theory, so that the engine runs without
// the seed's CFD-derived tables (which are not public; see physics-defaults.md "Airfoil section").
// Each exponential term A e^{-g s} of an indicial function becomes one Roger lag with gamma = g.
#include "engine/aero/rfa_coeffs.hpp"

namespace rs::aero {

// Mach numbers are clamped to this range before the compressible generator sees them: below
// kMachFloor the Leishman-Nguyen non-circulatory terms (gains ~ 1/M, rates ~ 1/M) become
// arbitrarily stiff; above kMachCeiling Prandtl-Glauert (beta = sqrt(1 - M^2)) breaks down.
inline constexpr double kMachFloor = 0.05;
inline constexpr double kMachCeiling = 0.95;

// Leishman & Nguyen, AIAA J. 28(5), 1990: compressible circulatory lift
// phi = 1 - 0.3 e^{-0.14 beta^2 s} - 0.7 e^{-0.53 beta^2 s}, slope 2 pi / beta on the 3/4-chord
// downwash, non-circulatory normal force (alpha, q) and moment (alpha: two terms, q) decaying on
// T_I = c/a, and the circulatory pitch-rate moment -(pi/8beta) q (1 - e^{-b5 beta^2 s}); moments
// about the quarter chord (the aerodynamic centre). 8 lags, C1 = 0.
RfaCoeffs leishman_nguyen_coeffs(double mach, bool quasi_steady_noncirculatory = false);
// The same coefficients written into c (every entry; no temporary): the rotor's form, per station per
// right-hand side.
void leishman_nguyen_coeffs(double mach, bool quasi_steady_noncirculatory, RfaCoeffs& c);

// Multiplies the circulatory lift of a generated set (either above: C0's lift row and lags 0-1) by
// `factor`, e.g. a measured lift slope over the set's own (2 pi / beta, 2 pi). The non-circulatory
// (apparent-mass) terms stay.
void scale_circulatory_lift(RfaCoeffs& c, double factor);

// Incompressible check: R.T. Jones' approximation of Wagner's function,
// phi = 1 - 0.165 e^{-0.0455 s} - 0.335 e^{-0.3 s}, lift slope 2 pi, plus Theodorsen's exact
// apparent-mass terms for pitch about the quarter chord as C1. 2 lags. Mach is ignored.
RfaCoeffs jones_coeffs();

}  // namespace rs::aero

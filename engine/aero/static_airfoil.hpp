#pragma once
// A section's static data from a C81 table (aero.airfoil_table), in the form the section model uses:
// the attached-flow (linear) part that the RFA carries, and the ONERA deficits against it.
//
// Linear part, fitted at each Mach number of each table by least squares over the table's nodes
// with alpha in the fit window [aero.airfoil_fit_min_deg, aero.airfoil_fit_max_deg]:
//   C_l,lin = a(M) alpha + C_l0(M)                   (the lift slope a replaces 2 pi / beta)
//   C_d,lin = cd0(M) + cd1(M) alpha + cd2(M) alpha^2   (the profile-drag polar)
//   C_m,lin = C_m0(M)                                 (the mean over the window)
// and interpolated in Mach by PCHIP between the tables' Mach numbers (held beyond them).
//
// Deficits (Petot's definition, seed 4.18-4.22: dC = linear - static, the ONERA forcing):
//   dC_l = a_RFA alpha_l + C_l0 - C_l(alpha_l, M)  (a_RFA = a(M) unless aero.rfa_table gives its own),  dC_m
//   = C_m0 - C_m(alpha_md, M), dC_d = C_d,lin(alpha_md) - C_d(alpha_md, M)
// at the stall-delayed angles. They are not zero below stall: where the table bends away from its
// linear part the deficit follows it, so a settled section reproduces the table at every angle
// (tests/unit/aero_airfoil_table.cpp). The seed's closed forms (4.24-4.26) start at alpha_cr instead.
#include <string>

#include "engine/aero/c81_table.hpp"
#include "engine/aero/onera_stall.hpp"
#include "engine/aero/pchip.hpp"

namespace rs::aero {

struct DragPolar {
  double cd0 = 0.0, cd1 = 0.0, cd2 = 0.0;  // alpha in rad
  double operator()(double alpha) const { return cd0 + cd1 * alpha + cd2 * alpha * alpha; }
};

// The Mach-dependent linear part at one Mach number, looked up once per station and right-hand side
// (SectionInputs::linear).
struct StaticLinear {
  double slope = 0.0, cl0 = 0.0, cm0 = 0.0;  // slope per rad
  DragPolar polar;
};

class StaticAirfoil {
 public:
  // Throws rs::ConfigError naming `source` when a table has too few nodes in the window (2 for lift,
  // 3 for drag, 1 for moment) or a lift slope that is not positive there.
  StaticAirfoil(C81Table table, double fit_min_deg, double fit_max_deg, const std::string& source);

  const C81Table& table() const { return table_; }
  // The whole linear part at once (the Mach interval found once per table grid).
  StaticLinear linear(double mach) const;
  double lift_slope(double mach) const { return linear(mach).slope; }  // per rad
  double cl0(double mach) const { return linear(mach).cl0; }
  double cm0(double mach) const { return linear(mach).cm0; }
  DragPolar drag_polar(double mach) const { return linear(mach).polar; }
  // Angle of the first maximum of C_l above the zero-lift angle, node by node, PCHIP in Mach: the
  // static stall angle, for diagnostics (the deficits need no onset angle).
  double stall_angle_deg(double mach) const { return stall_(mach); }

  // lift_slope: the attached model's steady lift slope at this station (per rad): lift_slope(mach) for a
  // generated RFA set, whose slope is scaled to it, a user RFA table's own C0 otherwise, so that the
  // settled section reproduces the table with either. lin: linear(mach).
  StallDeficit deficit(double mach, double lift_slope, double alpha_lift_rad, double alpha_md_rad,
                       const StaticLinear& lin) const;
  StallDeficit deficit(double mach, double lift_slope, double alpha_lift_rad, double alpha_md_rad) const {
    return deficit(mach, lift_slope, alpha_lift_rad, alpha_md_rad, linear(mach));
  }

 private:
  C81Table table_;
  pchip::CurveSet lift_, drag_, moment_;  // {slope, C_l0}, {cd0, cd1, cd2}, {C_m0} on each table's Mach grid
  bool drag_on_lift_grid_ = false, moment_on_lift_grid_ = false, drag_on_moment_grid_ = false;
  pchip::Curve stall_;
};

}  // namespace rs::aero

#pragma once
// Static section coefficients in the C81 format, the rotorcraft comprehensive codes' convention
// (Boeing's C-81 program; CAMRAD, RCAS, Dymore and DUST read it): C_l, C_d and C_m about the quarter
// chord against the angle of attack (degrees) and the Mach number, each on its own grid.
//
// Layout (Fortran formats), one coefficient after the other, lift, drag, moment:
//   line 1        A30,6I2      title; NML NAL NMD NAD NMM NAM (Mach and alpha counts of each table)
//   Mach numbers  7X,9F7.0     NM of them, 9 per line, continued on further lines
//   per alpha     F7.0,9F7.0   alpha, then the coefficient at each Mach number, 9 per line,
//                 (7X,9F7.0)   continued on further lines
// Fixed width lets numbers touch ("  -4.00-0.3200"). A line whose fixed-width fields do not all
// read as numbers is read as whitespace-separated instead (hand-written files), and must then hold
// exactly the values its place calls for. Alpha and Mach must increase strictly (alpha within +-180 deg, Mach
// >= 0). Blank lines after the moment table are allowed, anything else there is an error (a wrong count would
// otherwise go unseen). Errors are rs::ConfigError "FILE:LINE: what".
//
// Interpolation: PCHIP (engine/aero/pchip.hpp) along alpha in each Mach column, then along Mach:
// continuous, and C1 along each grid line (between Mach numbers the Mach-direction slopes are
// Fritsch-Carlson slopes of the columns, whose limiter may switch with alpha); bilinear interpolation
// would kink at every node. Outside a grid the value is held at its edge (Mach numbers from 0 up,
// 1 and above included: the rotor's sections stay below 0.95).
#include <istream>
#include <string>
#include <vector>

#include "engine/aero/pchip.hpp"

namespace rs::aero {

class C81Coefficient {
 public:
  // Where (alpha, Mach) falls in the grid: the alpha interval and its Hermite basis, the Mach
  // interval and its basis (or a held edge column). Coefficients on the same grid share one
  // (same_grid), so a caller that looks up several at the same point locates it once.
  struct Where {
    int ia = 0;
    pchip::Basis alpha_basis;
    int im = 0;  // the Mach interval; column im alone where mach_basis is not used
    bool between = false;
    pchip::Basis mach_basis;
  };

  C81Coefficient() = default;
  // values[ia * mach.size() + im]; alpha_deg and mach strictly increasing, at least 2 alphas.
  C81Coefficient(std::vector<double> mach, std::vector<double> alpha_deg, std::vector<double> values);

  const std::vector<double>& mach() const { return mach_; }
  const std::vector<double>& alpha_deg() const { return alpha_; }
  double node(int ia, int im) const { return val_[static_cast<std::size_t>(ia) * mach_.size() + im]; }
  bool same_grid(const C81Coefficient& o) const { return mach_ == o.mach_ && alpha_ == o.alpha_; }

  Where locate(double alpha_deg, double mach) const;
  double operator()(const Where& w) const;
  double operator()(double alpha_deg, double mach) const { return (*this)(locate(alpha_deg, mach)); }
  // The same interpolant with one Hermite evaluation (its own basis) per column: the plain
  // reference the located lookup is tested against (equal bit for bit) and timed against.
  double reference(double alpha_deg, double mach) const;
  // The value along alpha at Mach node im (no Mach interpolation).
  double column(int im, double alpha_deg) const;

 private:
  int alpha_interval(double alpha_deg) const;  // alpha_deg inside the grid
  double column_at(int im, int ia, double alpha_deg) const;
  double column_at(int im, int ia, const pchip::Basis& b) const;
  std::vector<double> mach_, alpha_, val_, dalpha_;  // dalpha_: PCHIP slopes along alpha, val_'s layout
};

class C81Table {
 public:
  static C81Table load(const std::string& path);
  static C81Table parse(std::istream& in, const std::string& source_name);

  std::string title;
  C81Coefficient cl, cd, cm;
};

}  // namespace rs::aero

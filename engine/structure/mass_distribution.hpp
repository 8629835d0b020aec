#pragma once
// Spanwise mass per length of the blade (blade.mass_table): a hingeless blade is heavy at its root
// fitting and at its tip weights, and its mass distribution moves the higher modes and the inertial
// loads as much as its stiffness does.
//
// CSV (engine/config/named_csv.hpp: '#' comments, one header naming each column once, in any order):
//   r_over_R, mass
// the relative mass per length at radial stations r/R, strictly increasing and covering the blade
// [rotor.root_offset, 1]; values > 0, linear between stations. Only the shape counts: it is scaled so
// that the blade's flap moment of inertia about the hub, int_e^1 m r^2 dr, is the uniform blade's
// (1 - e^3) / 3 (in units of m0 R^3), so the Lock number (rotor.lock_number, which sets m0) keeps its
// meaning. The blade's mass then differs from the uniform blade's: total() says by how much. Errors are
// rs::ConfigError "FILE:LINE: column 'NAME': what".
#include <string>
#include <vector>

namespace rs::structure {

class MassDistribution {
 public:
  static MassDistribution load(const std::string& path, double root_offset);
  static MassDistribution parse(const std::string& text, const std::string& source, double root_offset);

  // The scaled mass per length at r/R (by m0; held at the ends outside the table).
  double at(double r) const;
  // The centrifugal tension at r/R per Omega^2: int_r^1 m(s) s ds (by m0 R^2), exact for the table.
  double tension(double r) const;
  // The blade's mass int_e^1 m dr (by m0 R; 1 - e for the uniform blade).
  double total() const { return total_; }
  const std::vector<double>& nodes() const { return r_; }  // r/R of the table's stations

 private:
  std::vector<double> r_, m_;      // the table, scaled
  std::vector<double> pts_, cum_;  // [e, nodes inside, 1] and int_{pts_k}^1 m s ds
  double total_ = 0.0;
};

}  // namespace rs::structure

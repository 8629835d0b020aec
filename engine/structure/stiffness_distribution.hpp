#pragma once
// Spanwise distributions of the blade's bending and torsional stiffness (blade.stiffness_table): a
// hingeless blade is not uniform (the Bo-105's flexible root region puts its second flap mode near
// 2.8/rev, where a uniform blade with the same first mode has 3.4/rev: README "Sourced Bo-105 data").
//
// CSV (engine/config/named_csv.hpp: '#' comments, one header naming each column once, in any order):
//   r_over_R, flap, lag, torsion
// the relative EI_flap, EI_lag and GJ at radial stations r/R, strictly increasing and covering the blade
// [rotor.root_offset, 1]; values > 0, linear between stations. Only the shape counts: each column is
// scaled so that its mean over the blade is 1, and the level is the blade.*_frequency target's (or the
// blade.*_stiffness key, which then is the span-mean stiffness). Errors are rs::ConfigError
// "FILE:LINE: column 'NAME': what".
#include <array>
#include <string>
#include <vector>

namespace rs::structure {

enum class Direction;

class StiffnessDistribution {
 public:
  static StiffnessDistribution load(const std::string& path, double root_offset);
  static StiffnessDistribution parse(const std::string& text, const std::string& source, double root_offset);

  // The scaled distribution of direction d at r/R (held at the ends outside the table).
  double at(Direction d, double r) const;
  const std::vector<double>& nodes() const { return r_; }  // r/R of the table's stations

 private:
  std::vector<double> r_;
  std::array<std::vector<double>, 3> value_;  // flap, lag, torsion; scaled to a mean of 1 over [e, 1]
};

}  // namespace rs::structure

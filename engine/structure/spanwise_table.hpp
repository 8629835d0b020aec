#pragma once
// What the blade's spanwise tables (blade.stiffness_table, blade.mass_table) share: the stations'
// column r_over_R and its rules, and linear interpolation between stations held at the ends.
#include <string>
#include <vector>

#include "engine/config/named_csv.hpp"

namespace rs::structure {

// The r_over_R column (column 0) of csv, checked: at least 2 stations, strictly increasing, covering
// [root_offset, 1]. Throws rs::ConfigError "SRC:LINE: column 'r_over_R': what"; `table` names the
// table in the count message ("a mass table").
std::vector<double> spanwise_stations(const rs::NamedCsv& csv, const std::string& src, double root_offset,
                                      const std::string& table);

// y at v, linear between the stations x, held at the end values outside.
double interpolate_stations(const std::vector<double>& x, const std::vector<double>& y, double v);

}  // namespace rs::structure

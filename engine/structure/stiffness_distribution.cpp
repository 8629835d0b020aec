#include "engine/structure/stiffness_distribution.hpp"

#include <algorithm>
#include <array>
#include <string_view>

#include "engine/config/config_error.hpp"
#include "engine/config/input_file.hpp"
#include "engine/config/named_csv.hpp"
#include "engine/structure/blade_modes.hpp"
#include "engine/structure/spanwise_table.hpp"

namespace rs::structure {
namespace {

constexpr std::array<std::string_view, 4> kNames = {"r_over_R", "flap", "lag", "torsion"};

// Exact mean over [e, 1] of the piecewise-linear interpolant.
double span_mean(const std::vector<double>& x, const std::vector<double>& y, double e) {
  std::vector<double> pts = {e};
  for (double xi : x)
    if (xi > e && xi < 1.0) pts.push_back(xi);
  pts.push_back(1.0);
  double area = 0.0;
  for (std::size_t k = 0; k + 1 < pts.size(); ++k)
    area += 0.5 * (interpolate_stations(x, y, pts[k]) + interpolate_stations(x, y, pts[k + 1])) *
            (pts[k + 1] - pts[k]);
  return area / (1.0 - e);
}

}  // namespace

StiffnessDistribution StiffnessDistribution::load(const std::string& path, double root_offset) {
  return parse(rs::read_input_file(path, rs::kMaxTableFileBytes, "stiffness table (blade.stiffness_table)"),
               path, root_offset);
}

StiffnessDistribution StiffnessDistribution::parse(const std::string& text, const std::string& src,
                                                   double root_offset) {
  const rs::NamedCsv csv =
      rs::read_named_csv(text, src, {kNames.begin(), kNames.end()}, "r_over_R, flap, lag, torsion");
  StiffnessDistribution d;
  d.r_ = spanwise_stations(csv, src, root_offset, "a stiffness table");
  for (std::size_t k = 0; k < csv.rows.size(); ++k)
    for (int c = 0; c < 3; ++c) {
      const double v = csv.rows[k][c + 1];
      if (!(v > 0.0))
        rs::csv_fail(src, csv.lines[k], std::string(kNames[c + 1]),
                     "stiffness must be > 0, not " + rs::csv_number(v));
      d.value_[c].push_back(v);
    }
  for (auto& v : d.value_) {
    const double mean = span_mean(d.r_, v, root_offset);
    for (double& x : v) x /= mean;
  }
  return d;
}

double StiffnessDistribution::at(Direction dir, double r) const {
  const int c = dir == Direction::flap ? 0 : dir == Direction::lag ? 1 : 2;
  return interpolate_stations(r_, value_[c], r);
}

}  // namespace rs::structure

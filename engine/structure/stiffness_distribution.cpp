#include "engine/structure/stiffness_distribution.hpp"

#include <algorithm>
#include <array>
#include <string_view>

#include "engine/config/config_error.hpp"
#include "engine/config/input_file.hpp"
#include "engine/config/named_csv.hpp"
#include "engine/structure/blade_modes.hpp"

namespace rs::structure {
namespace {

constexpr std::array<std::string_view, 4> kNames = {"r_over_R", "flap", "lag", "torsion"};

double interpolate(const std::vector<double>& x, const std::vector<double>& y, double v) {
  if (v <= x.front()) return y.front();
  if (v >= x.back()) return y.back();
  const auto k = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), v) - x.begin()) - 1;
  const double t = (v - x[k]) / (x[k + 1] - x[k]);
  return y[k] + t * (y[k + 1] - y[k]);
}

// Exact mean over [e, 1] of the piecewise-linear interpolant.
double span_mean(const std::vector<double>& x, const std::vector<double>& y, double e) {
  std::vector<double> pts = {e};
  for (double xi : x)
    if (xi > e && xi < 1.0) pts.push_back(xi);
  pts.push_back(1.0);
  double area = 0.0;
  for (std::size_t k = 0; k + 1 < pts.size(); ++k)
    area += 0.5 * (interpolate(x, y, pts[k]) + interpolate(x, y, pts[k + 1])) * (pts[k + 1] - pts[k]);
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
  if (csv.rows.size() < 2)
    rs::csv_fail(src, csv.last_line, "",
                 "a stiffness table needs at least 2 stations, it has " + std::to_string(csv.rows.size()));
  StiffnessDistribution d;
  for (std::size_t k = 0; k < csv.rows.size(); ++k) {
    const auto& row = csv.rows[k];
    if (k > 0 && !(row[0] > d.r_.back()))
      rs::csv_fail(
          src, csv.lines[k], "r_over_R",
          "must increase strictly: " + rs::csv_number(row[0]) + " follows " + rs::csv_number(d.r_.back()));
    d.r_.push_back(row[0]);
    for (int c = 0; c < 3; ++c) {
      if (!(row[c + 1] > 0.0))
        rs::csv_fail(src, csv.lines[k], std::string(kNames[c + 1]),
                     "stiffness must be > 0, not " + rs::csv_number(row[c + 1]));
      d.value_[c].push_back(row[c + 1]);
    }
  }
  if (d.r_.front() > root_offset || d.r_.back() < 1.0)
    rs::csv_fail(src, csv.lines.front(), "r_over_R",
                 "the stations must cover the blade from rotor.root_offset = " + rs::csv_number(root_offset) +
                     " to the tip 1; they span " + rs::csv_number(d.r_.front()) + " to " +
                     rs::csv_number(d.r_.back()));
  for (auto& v : d.value_) {
    const double mean = span_mean(d.r_, v, root_offset);
    for (double& x : v) x /= mean;
  }
  return d;
}

double StiffnessDistribution::at(Direction dir, double r) const {
  const int c = dir == Direction::flap ? 0 : dir == Direction::lag ? 1 : 2;
  return interpolate(r_, value_[c], r);
}

}  // namespace rs::structure

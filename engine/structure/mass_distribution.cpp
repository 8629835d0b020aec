#include "engine/structure/mass_distribution.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>

#include "engine/config/config_error.hpp"
#include "engine/config/input_file.hpp"
#include "engine/config/named_csv.hpp"
#include "engine/structure/spanwise_table.hpp"

namespace rs::structure {
namespace {

constexpr std::array<std::string_view, 2> kNames = {"r_over_R", "mass"};

// int_a^b m(s) s^p ds for m linear on [a, b]: 2-point Gauss-Legendre, exact up to s^3 (p <= 2).
double moment(const std::vector<double>& x, const std::vector<double>& y, double a, double b, int p) {
  const double h = 0.5 * (b - a), c = 0.5 * (a + b), d = h / std::sqrt(3.0);
  double sum = 0.0;
  for (double s : {c - d, c + d}) sum += interpolate_stations(x, y, s) * std::pow(s, p);
  return h * sum;
}

}  // namespace

MassDistribution MassDistribution::load(const std::string& path, double root_offset) {
  return parse(rs::read_input_file(path, rs::kMaxTableFileBytes, "mass table (blade.mass_table)"), path,
               root_offset);
}

MassDistribution MassDistribution::parse(const std::string& text, const std::string& src, double e) {
  const rs::NamedCsv csv = rs::read_named_csv(text, src, {kNames.begin(), kNames.end()}, "r_over_R, mass");
  MassDistribution d;
  d.r_ = spanwise_stations(csv, src, e, "a mass table");
  for (std::size_t k = 0; k < csv.rows.size(); ++k) {
    const double m = csv.rows[k][1];
    if (!(m > 0.0))
      rs::csv_fail(src, csv.lines[k], "mass", "mass per length must be > 0, not " + rs::csv_number(m));
    d.m_.push_back(m);
  }
  d.pts_ = {e};
  for (double r : d.r_)
    if (r > e && r < 1.0) d.pts_.push_back(r);
  d.pts_.push_back(1.0);
  double inertia = 0.0;
  for (std::size_t k = 0; k + 1 < d.pts_.size(); ++k)
    inertia += moment(d.r_, d.m_, d.pts_[k], d.pts_[k + 1], 2);
  const double scale = (1.0 - e * e * e) / 3.0 / inertia;
  for (double& m : d.m_) m *= scale;
  d.cum_.assign(d.pts_.size(), 0.0);
  for (std::size_t k = d.pts_.size() - 1; k-- > 0;)
    d.cum_[k] = d.cum_[k + 1] + moment(d.r_, d.m_, d.pts_[k], d.pts_[k + 1], 1);
  for (std::size_t k = 0; k + 1 < d.pts_.size(); ++k)
    d.total_ += moment(d.r_, d.m_, d.pts_[k], d.pts_[k + 1], 0);
  return d;
}

double MassDistribution::at(double r) const {
  return interpolate_stations(r_, m_, r);
}

double MassDistribution::tension(double r) const {
  if (r >= 1.0) return 0.0;
  r = std::max(r, pts_.front());
  const auto k = static_cast<std::size_t>(std::upper_bound(pts_.begin(), pts_.end(), r) - pts_.begin()) - 1;
  return moment(r_, m_, r, pts_[k + 1], 1) + cum_[k + 1];
}

}  // namespace rs::structure

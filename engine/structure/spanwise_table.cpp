#include "engine/structure/spanwise_table.hpp"

#include <algorithm>

namespace rs::structure {

std::vector<double> spanwise_stations(const rs::NamedCsv& csv, const std::string& src, double e,
                                      const std::string& table) {
  if (csv.rows.size() < 2)
    rs::csv_fail(src, csv.last_line, "",
                 table + " needs at least 2 stations, it has " + std::to_string(csv.rows.size()));
  std::vector<double> r;
  for (std::size_t k = 0; k < csv.rows.size(); ++k) {
    const double v = csv.rows[k][0];
    if (k > 0 && !(v > r.back()))
      rs::csv_fail(src, csv.lines[k], "r_over_R",
                   "must increase strictly: " + rs::csv_number(v) + " follows " + rs::csv_number(r.back()));
    r.push_back(v);
  }
  if (r.front() > e || r.back() < 1.0)
    rs::csv_fail(src, csv.lines.front(), "r_over_R",
                 "the stations must cover the blade from rotor.root_offset = " + rs::csv_number(e) +
                     " to the tip 1; they span " + rs::csv_number(r.front()) + " to " +
                     rs::csv_number(r.back()));
  return r;
}

double interpolate_stations(const std::vector<double>& x, const std::vector<double>& y, double v) {
  if (v <= x.front()) return y.front();
  if (v >= x.back()) return y.back();
  const auto k = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), v) - x.begin()) - 1;
  const double t = (v - x[k]) / (x[k + 1] - x[k]);
  return y[k] + t * (y[k + 1] - y[k]);
}

}  // namespace rs::structure

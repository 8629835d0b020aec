#include "engine/actuators/microflap_table.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "engine/config/config_error.hpp"
#include "engine/config/input_file.hpp"
#include "engine/config/named_csv.hpp"

namespace rs::actuators {
namespace {

constexpr int kColumns = 4;
constexpr std::array<const char*, kColumns> kNames = {"mach", "dcl_full", "dcm_full", "dcd_full"};
constexpr const char* kBuiltinName = "built-in estimate";
// physics-defaults.md "Microflap": ESTIMATES from the Gurney-flap literature, the same at every M.
constexpr const char* kBuiltinCsv =
    "# Microflap increments at full deployment (1.5 %c): ESTIMATE, not the seed's data\n"
    "mach,dcl_full,dcm_full,dcd_full\n"
    "0.3,0.30,-0.06,0.005\n";

}  // namespace

MicroflapTable MicroflapTable::load(const std::string& path) {
  if (path.empty()) {
    MicroflapTable t = parse(kBuiltinCsv, kBuiltinName);
    t.builtin_ = true;
    return t;
  }
  return parse(
      rs::read_input_file(path, rs::kMaxTableFileBytes, "microflap table (actuator.microflap_table)"), path);
}

MicroflapTable MicroflapTable::parse(const std::string& csv_text, const std::string& src) {
  const NamedCsv csv =
      read_named_csv(csv_text, src, {kNames.begin(), kNames.end()}, "mach, dcl_full, dcm_full, dcd_full");
  const int header_line = csv.header_line, lineno = csv.last_line;
  MicroflapTable t;
  t.source_ = src;
  for (std::size_t r = 0; r < csv.rows.size(); ++r) {
    const std::vector<double>& v = csv.rows[r];
    const int line = csv.lines[r];
    if (!(v[0] >= 0.0 && v[0] < 1.0))
      csv_fail(src, line, kNames[0], "must be in [0, 1), got " + csv_number(v[0]));
    if (!t.mach_.empty() && !(v[0] > t.mach_.back()))
      csv_fail(src, line, kNames[0],
               "must increase from row to row: " + csv_number(v[0]) + " follows " +
                   csv_number(t.mach_.back()) + " of line " + std::to_string(csv.lines[r - 1]));
    t.mach_.push_back(v[0]);
    t.inc_.push_back({v[1], v[2], v[3]});
  }
  if (header_line == 0)
    csv_fail(src, lineno, "", "no header line (expected mach,dcl_full,dcm_full,dcd_full)");
  if (t.mach_.empty())
    csv_fail(src, lineno, "", "no rows after the header of line " + std::to_string(header_line));
  return t;
}

MicroflapIncrements MicroflapTable::evaluate(double mach) const {
  const int n = rows();
  if (n == 0) return {};
  if (mach <= mach_.front()) return inc_.front();
  if (mach >= mach_.back()) return inc_.back();
  // A handful of rows: a linear search is as fast as bisection and allocates nothing.
  int k = 1;
  while (mach_[k] < mach) ++k;
  const double w = (mach - mach_[k - 1]) / (mach_[k] - mach_[k - 1]);
  const MicroflapIncrements& a = inc_[k - 1];
  const MicroflapIncrements& b = inc_[k];
  return {a.dcl + w * (b.dcl - a.dcl), a.dcm + w * (b.dcm - a.dcm), a.dcd + w * (b.dcd - a.dcd)};
}

}  // namespace rs::actuators

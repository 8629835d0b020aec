#include "engine/actuators/microflap_table.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "engine/config/config_error.hpp"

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

[[noreturn]] void fail(const std::string& src, int line, const std::string& col, const std::string& what) {
  std::ostringstream os;
  os << src << ':' << line << ": ";
  if (!col.empty()) os << "column '" << col << "': ";
  os << what;
  throw rs::ConfigError(os.str());
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const auto c = s.find(',', start);
    out.push_back(trim(s.substr(start, c == std::string::npos ? std::string::npos : c - start)));
    if (c == std::string::npos) break;
    start = c + 1;
  }
  return out;
}

std::string num(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

}  // namespace

MicroflapTable MicroflapTable::load(const std::string& path) {
  if (path.empty()) {
    MicroflapTable t = parse(kBuiltinCsv, kBuiltinName);
    t.builtin_ = true;
    return t;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw rs::ConfigError(path + ": cannot open the microflap table (actuator.microflap_table)");
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), path);
}

MicroflapTable MicroflapTable::parse(const std::string& csv_text, const std::string& src) {
  std::array<int, kColumns> field_of{};
  int n_fields = 0, header_line = 0, lineno = 0, last_line = 0;
  MicroflapTable t;
  t.source_ = src;
  std::istringstream in(csv_text);
  std::string line;
  while (std::getline(in, line)) {
    ++lineno;
    const std::string s = trim(line);
    if (s.empty() || s[0] == '#') continue;
    const auto f = split(s);
    if (header_line == 0) {
      header_line = lineno;
      field_of.fill(-1);
      for (std::size_t i = 0; i < f.size(); ++i) {
        const auto it = std::find(kNames.begin(), kNames.end(), f[i]);
        if (it == kNames.end())
          fail(src, lineno, f[i], "unknown column (expected mach, dcl_full, dcm_full, dcd_full)");
        const auto c = static_cast<std::size_t>(it - kNames.begin());
        if (field_of[c] >= 0) fail(src, lineno, f[i], "appears twice in the header");
        field_of[c] = static_cast<int>(i);
      }
      for (int c = 0; c < kColumns; ++c)
        if (field_of[c] < 0) fail(src, lineno, kNames[c], "missing from the header");
      n_fields = static_cast<int>(f.size());
      continue;
    }
    if (static_cast<int>(f.size()) != n_fields) {
      for (int c = 0; c < kColumns; ++c)
        if (field_of[c] >= static_cast<int>(f.size()))
          fail(src, lineno, kNames[c],
               "missing (the row has " + std::to_string(f.size()) + " fields, the header " +
                   std::to_string(n_fields) + ")");
      fail(src, lineno, "",
           "the row has " + std::to_string(f.size()) + " fields, the header " + std::to_string(n_fields));
    }
    std::array<double, kColumns> v{};
    for (int c = 0; c < kColumns; ++c) {
      const std::string& x = f[field_of[c]];
      errno = 0;
      char* end = nullptr;
      v[c] = std::strtod(x.c_str(), &end);
      if (x.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v[c]))
        fail(src, lineno, kNames[c], "'" + x + "' is not a finite number");
    }
    if (!(v[0] >= 0.0 && v[0] < 1.0)) fail(src, lineno, kNames[0], "must be in [0, 1), got " + num(v[0]));
    if (!t.mach_.empty() && !(v[0] > t.mach_.back()))
      fail(src, lineno, kNames[0],
           "must increase from row to row: " + num(v[0]) + " follows " + num(t.mach_.back()) + " of line " +
               std::to_string(last_line));
    t.mach_.push_back(v[0]);
    t.inc_.push_back({v[1], v[2], v[3]});
    last_line = lineno;
  }
  if (header_line == 0) fail(src, lineno, "", "no header line (expected mach,dcl_full,dcm_full,dcd_full)");
  if (t.mach_.empty())
    fail(src, lineno, "", "no rows after the header of line " + std::to_string(header_line));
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

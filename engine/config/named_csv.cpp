#include "engine/config/named_csv.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "engine/config/config_error.hpp"

namespace rs {
namespace {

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

}  // namespace

void csv_fail(const std::string& source, int line, const std::string& column, const std::string& what) {
  std::ostringstream os;
  os << source << ':' << line << ": ";
  if (!column.empty()) os << "column '" << column << "': ";
  os << what;
  throw ConfigError(os.str());
}

std::string csv_number(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

NamedCsv read_named_csv(const std::string& text, const std::string& src,
                        const std::vector<std::string_view>& names, const std::string& expected) {
  const int n = static_cast<int>(names.size());
  std::vector<int> field_of(names.size(), -1);  // field index of each named column
  int n_fields = 0, lineno = 0;
  NamedCsv t;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    ++lineno;
    const std::string s = trim(line);
    if (s.empty() || s[0] == '#') continue;
    const auto f = split(s);
    if (t.header_line == 0) {
      t.header_line = lineno;
      for (std::size_t i = 0; i < f.size(); ++i) {
        const auto it = std::find(names.begin(), names.end(), f[i]);
        if (it == names.end()) csv_fail(src, lineno, f[i], "unknown column (expected " + expected + ")");
        const auto c = static_cast<std::size_t>(it - names.begin());
        if (field_of[c] >= 0) csv_fail(src, lineno, f[i], "appears twice in the header");
        field_of[c] = static_cast<int>(i);
      }
      for (int c = 0; c < n; ++c)
        if (field_of[c] < 0) csv_fail(src, lineno, std::string(names[c]), "missing from the header");
      n_fields = static_cast<int>(f.size());
      continue;
    }
    const int width = static_cast<int>(f.size());
    if (width < n_fields)
      for (int c = 0; c < n; ++c)
        if (field_of[c] >= width)
          csv_fail(src, lineno, std::string(names[c]),
                   "missing (the row has " + std::to_string(width) + " fields, the header " +
                       std::to_string(n_fields) + ")");
    if (width != n_fields)
      csv_fail(src, lineno, "",
               "the row has " + std::to_string(width) + " fields, the header " + std::to_string(n_fields));
    std::vector<double> v(names.size());
    for (int c = 0; c < n; ++c) {
      const std::string& x = f[field_of[c]];
      errno = 0;
      char* end = nullptr;
      v[c] = std::strtod(x.c_str(), &end);
      if (x.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v[c]))
        csv_fail(src, lineno, std::string(names[c]), "'" + x + "' is not a finite number");
    }
    t.rows.push_back(std::move(v));
    t.lines.push_back(lineno);
  }
  t.last_line = lineno;
  return t;
}

}  // namespace rs

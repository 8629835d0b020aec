#include "engine/aero/rfa_table.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "engine/aero/pchip.hpp"
#include "engine/config/config_error.hpp"
#include "engine/config/input_file.hpp"
#include "engine/config/named_csv.hpp"

namespace rs::aero {
namespace {

[[noreturn]] void fail(const std::string& src, int line, const std::string& col, const std::string& what) {
  rs::csv_fail(src, line, col, what);
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream is(s);
  while (std::getline(is, cur, ',')) {
    const auto b = cur.find_first_not_of(" \t\r");
    const auto e = cur.find_last_not_of(" \t\r");
    out.push_back(b == std::string::npos ? std::string() : cur.substr(b, e - b + 1));
  }
  if (!s.empty() && s.back() == ',') out.emplace_back();
  return out;
}

std::vector<std::string> column_names(int n) {
  std::vector<std::string> c = {"mach", "alpha_deg"};
  for (int i = 1; i <= n; ++i) c.push_back(std::string("gamma_").append(std::to_string(i)));
  const char* rows[] = {"l", "m", "d"};
  for (int q = 0; q < n + 2; ++q)
    for (const char* r : rows)
      for (const char* w : {"w0", "w1"}) {
        // Built by append: gcc 12 warns falsely (-Wrestrict) on "C" + std::to_string(q).
        std::string name(1, 'C');
        name.append(std::to_string(q)).append("_").append(r).append("_").append(w);
        c.push_back(std::move(name));
      }
  return c;
}

// Index of the interval [g[i], g[i+1]] holding v (v already clamped into the grid).
int interval(const std::vector<double>& g, double v) {
  if (g.size() < 2) return 0;
  const auto it = std::upper_bound(g.begin(), g.end(), v);
  return std::clamp(static_cast<int>(it - g.begin()) - 1, 0, static_cast<int>(g.size()) - 2);
}

}  // namespace

std::string RfaTable::header(int n_lags) {
  std::string h;
  for (const auto& c : column_names(n_lags)) h += (h.empty() ? "" : ",") + c;
  return h;
}

RfaTable RfaTable::load(const std::string& path) {
  std::istringstream in(rs::read_input_file(path, rs::kMaxTableFileBytes, "RFA table (aero.rfa_table)"));
  return parse(in, path);
}

RfaTable RfaTable::parse(std::istream& in, const std::string& src) {
  RfaTable t;
  std::string line;
  int lineno = 0, header_line = 0;
  std::vector<std::string> cols;
  std::map<std::pair<double, double>, std::pair<int, std::vector<double>>> rows;
  while (std::getline(in, line)) {
    ++lineno;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const auto f = split(line);
    if (cols.empty()) {
      header_line = lineno;
      int n = 0;
      while (2 + n < static_cast<int>(f.size()) && f[2 + n].rfind("gamma_", 0) == 0) ++n;
      if (n > kMaxLags) fail(src, lineno, f[2 + n - 1], "more than " + std::to_string(kMaxLags) + " lags");
      const auto want = column_names(n);
      for (std::size_t i = 0; i < std::max(want.size(), f.size()); ++i) {
        if (i >= f.size()) fail(src, lineno, want[i], "missing from the header");
        if (i >= want.size()) fail(src, lineno, f[i], "unexpected extra column");
        if (f[i] != want[i]) fail(src, lineno, f[i], "expected '" + want[i] + "'");
      }
      cols = want;
      t.n_lags_ = n;
      t.nq_ = n + 6 * (n + 2);
      continue;
    }
    if (f.size() != cols.size())
      fail(src, lineno, "",
           "has " + std::to_string(f.size()) + " fields, the header has " + std::to_string(cols.size()));
    std::vector<double> v(f.size());
    for (std::size_t i = 0; i < f.size(); ++i) {
      errno = 0;
      char* end = nullptr;
      v[i] = std::strtod(f[i].c_str(), &end);
      if (f[i].empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v[i]))
        fail(src, lineno, cols[i], "'" + f[i] + "' is not a finite number");
      if (i >= 2 && i < 2 + static_cast<std::size_t>(t.n_lags_) && v[i] <= 0.0)
        fail(src, lineno, cols[i], "lag rates must be positive");
    }
    if (v[0] < 0.0 || v[0] >= 1.0) fail(src, lineno, "mach", "must be in [0, 1)");
    const auto key = std::make_pair(v[0], v[1]);
    if (rows.count(key))
      fail(src, lineno, "", "repeats the grid node of line " + std::to_string(rows[key].first));
    rows[key] = {lineno, std::vector<double>(v.begin() + 2, v.end())};
  }
  if (cols.empty()) fail(src, lineno, "", "no header line");
  if (rows.empty())
    fail(src, lineno, "", "no data rows after the header of line " + std::to_string(header_line));
  for (const auto& [k, r] : rows) {
    t.mach_.push_back(k.first);
    t.alpha_.push_back(k.second);
  }
  for (auto* g : {&t.mach_, &t.alpha_}) {
    std::sort(g->begin(), g->end());
    g->erase(std::unique(g->begin(), g->end()), g->end());
  }
  const int nm = static_cast<int>(t.mach_.size()), na = static_cast<int>(t.alpha_.size());
  if (static_cast<int>(rows.size()) != nm * na) {
    for (double a : t.alpha_)
      for (double m : t.mach_)
        if (!rows.count({m, a})) {
          std::ostringstream os;
          os << "the grid is not complete: no row for mach " << m << ", alpha_deg " << a;
          fail(src, lineno, "", os.str());
        }
  }
  t.val_.resize(static_cast<std::size_t>(nm) * na * t.nq_);
  for (int ia = 0; ia < na; ++ia)
    for (int im = 0; im < nm; ++im) {
      const auto& r = rows[{t.mach_[im], t.alpha_[ia]}].second;
      std::copy(r.begin(), r.end(), t.val_.begin() + (static_cast<std::size_t>(ia) * nm + im) * t.nq_);
    }
  t.dmach_.resize(t.val_.size());
  for (int ia = 0; ia < na; ++ia)
    for (int q = 0; q < t.nq_; ++q)
      for (int im = 0; im < nm; ++im)
        t.dmach_[(static_cast<std::size_t>(ia) * nm + im) * t.nq_ + q] = pchip::slope(
            nm, im, [&](int i) { return t.mach_[i]; },
            [&](int i) { return t.val_[(static_cast<std::size_t>(ia) * nm + i) * t.nq_ + q]; });
  return t;
}

int RfaTable::evaluate(double mach, double alpha_deg, RfaCoeffs& out) const {
  const int nm = static_cast<int>(mach_.size()), na = static_cast<int>(alpha_.size());
  int clamps = 0;
  auto clampv = [&clamps](double v, const std::vector<double>& g) {
    const double c = std::clamp(v, g.front(), g.back());
    clamps += (c != v) || std::isnan(v);
    return std::isnan(v) ? g.front() : c;
  };
  const double M = clampv(mach, mach_), A = clampv(alpha_deg, alpha_);
  const int im = interval(mach_, M), ja = interval(alpha_, A);
  // Interpolate along mach at the alpha nodes the alpha-direction slopes need (ja-1 .. ja+2).
  const int lo = std::max(0, ja - 1), hi = std::min(na - 1, ja + 2);
  constexpr int kMaxQ = kMaxLags + 6 * (kMaxLags + 2);
  std::array<double, 4 * kMaxQ> v{};
  for (int ia = lo; ia <= hi; ++ia)
    for (int q = 0; q < nq_; ++q) {
      const auto at = [&](int i) { return (static_cast<std::size_t>(ia) * nm + i) * nq_ + q; };
      v[(ia - lo) * kMaxQ + q] =
          nm < 2 ? val_[at(0)]
                 : pchip::hermite(mach_[im], mach_[im + 1], val_[at(im)], val_[at(im + 1)], dmach_[at(im)],
                                  dmach_[at(im + 1)], M);
    }
  std::array<double, kMaxQ> r{};
  for (int q = 0; q < nq_; ++q) {
    if (na < 2) {
      r[q] = v[q];
      continue;
    }
    const auto x = [&](int i) { return alpha_[lo + i]; };
    const auto y = [&](int i) { return v[i * kMaxQ + q]; };
    const int n = hi - lo + 1;
    // Slopes at ja and ja+1 computed on the local window; the window holds every node their
    // Fritsch-Carlson formula uses, except the global end conditions, handled by the window
    // starting or ending at the grid's ends.
    const double d0 = pchip::slope(n, ja - lo, x, y), d1 = pchip::slope(n, ja + 1 - lo, x, y);
    r[q] = pchip::hermite(alpha_[ja], alpha_[ja + 1], y(ja - lo), y(ja + 1 - lo), d0, d1, A);
  }
  out = RfaCoeffs{};
  out.n_lags = n_lags_;
  for (int n = 0; n < n_lags_; ++n) out.gamma[n] = r[n];
  auto gain = [&](int blk) {
    Gain g;
    for (int j = 0; j < 3; ++j)
      for (int c = 0; c < 2; ++c) g(j, c) = r[n_lags_ + 6 * blk + 2 * j + c];
    return g;
  };
  out.C0 = gain(0);
  out.C1 = gain(1);
  for (int n = 0; n < n_lags_; ++n) out.E[n] = gain(n + 2);
  return clamps;
}

}  // namespace rs::aero

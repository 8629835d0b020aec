#include "engine/aero/c81_table.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "engine/aero/pchip.hpp"
#include "engine/config/config_error.hpp"
#include "engine/config/input_file.hpp"
#include "engine/config/named_csv.hpp"

namespace rs::aero {
namespace {

constexpr int kField = 7;    // F7.0
constexpr int kPerLine = 9;  // values per line after the first field or the 7X
constexpr int kTitle = 30;   // A30

[[noreturn]] void fail(const std::string& src, int line, const std::string& what) {
  std::ostringstream os;
  os << src << ':' << line << ": " << what;
  throw rs::ConfigError(os.str());
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

// A decimal number (strtod would also take hexadecimal, which no table means); underflow reads as the
// tiny value, overflow is refused.
bool number(const std::string& text, double& v) {
  const std::string t = trim(text);
  if (t.empty() || t.find_first_of("xX") != std::string::npos) return false;
  errno = 0;
  char* end = nullptr;
  v = std::strtod(t.c_str(), &end);
  return *end == '\0' && !(errno == ERANGE && std::abs(v) > 1.0) && std::isfinite(v);
}

// The lines of the file, numbered from 1, with carriage returns dropped.
class Lines {
 public:
  Lines(std::istream& in, std::string src) : src_(std::move(src)) {
    std::string l;
    while (std::getline(in, l)) {
      if (!l.empty() && l.back() == '\r') l.pop_back();
      lines_.push_back(std::move(l));
    }
  }
  const std::string& src() const { return src_; }
  int next_number() const { return pos_ + 1; }
  bool done() const { return pos_ >= static_cast<int>(lines_.size()); }
  const std::string& take(const std::string& what) {
    if (done()) fail(src_, std::max(pos_, 1), "the file ends where " + what + " should follow");
    return lines_[pos_++];
  }

 private:
  std::string src_;
  std::vector<std::string> lines_;
  int pos_ = 0;
};

// `count` numbers from one line: fixed width (7 characters each, after `skip` blank columns), or
// else whitespace-separated.
std::vector<double> read_values(const std::string& line, int skip, int count, const Lines& lines, int lineno,
                                const std::string& what) {
  std::vector<double> v(count);
  const bool wide = static_cast<int>(line.size()) > skip + kField * (count - 1);
  bool fixed = wide && trim(line.substr(0, std::min<std::size_t>(skip, line.size()))).empty();
  int bad = -1;  // the first fixed-width field that is not a number
  for (int k = 0; fixed && k < count; ++k)
    if (!(fixed = number(line.substr(skip + kField * k, kField), v[k]))) bad = k;
  if (fixed && static_cast<int>(line.size()) > skip + kField * count)
    fixed = trim(line.substr(skip + kField * count)).empty();
  if (fixed) return v;
  std::istringstream is(line);
  std::vector<std::string> tok;
  for (std::string t; is >> t;) tok.push_back(t);
  bool blanks = static_cast<int>(tok.size()) == count;
  for (int k = 0; blanks && k < count; ++k) blanks = number(tok[k], v[k]);
  if (blanks) return v;
  // Neither layout: say what the one the line looks like found wrong.
  if (wide && bad >= 0) {
    const int c0 = skip + kField * bad;
    fail(lines.src(), lineno,
         what + ": field " + std::to_string(bad + 1) + " (columns " + std::to_string(c0 + 1) + "-" +
             std::to_string(c0 + kField) + ") '" + line.substr(c0, kField) + "' is not a finite number");
  }
  if (static_cast<int>(tok.size()) != count)
    fail(lines.src(), lineno,
         what + ": expected " + std::to_string(count) +
             " numbers (7 characters each, or separated by blanks), read " + std::to_string(tok.size()) +
             " fields");
  for (int k = 0; k < count; ++k)
    if (!number(tok[k], v[k])) fail(lines.src(), lineno, what + ": '" + tok[k] + "' is not a finite number");
  return v;
}

void check_increasing(const std::vector<double>& g, const std::vector<int>& at, const std::string& src,
                      const std::string& what) {
  for (std::size_t i = 1; i < g.size(); ++i)
    if (!(g[i] > g[i - 1])) {
      std::ostringstream os;
      os << what << " must increase strictly: " << g[i] << " follows " << g[i - 1];
      fail(src, at[i], os.str());
    }
}

C81Coefficient read_coefficient(Lines& lines, int nm, int na, const std::string& name) {
  std::vector<double> mach, alpha, val;
  std::vector<int> mach_line, alpha_line;
  for (int done = 0; done < nm;) {
    const int k = std::min(kPerLine, nm - done);
    const int at = lines.next_number();
    const auto v =
        read_values(lines.take(name + " Mach numbers"), kField, k, lines, at, name + " Mach numbers");
    for (double m : v) {
      if (m < 0.0) fail(lines.src(), at, name + " Mach number " + rs::csv_number(m) + " is negative");
      mach.push_back(m);
      mach_line.push_back(at);
    }
    done += k;
  }
  check_increasing(mach, mach_line, lines.src(), name + " Mach numbers");
  for (int ia = 0; ia < na; ++ia) {
    const std::string what = name + " row " + std::to_string(ia + 1) + " of " + std::to_string(na);
    int at = lines.next_number();
    const int first = std::min(kPerLine, nm);
    auto v = read_values(lines.take(what), 0, 1 + first, lines, at, what);
    alpha.push_back(v[0]);
    alpha_line.push_back(at);
    if (std::abs(v[0]) > 180.0)
      fail(lines.src(), at, what + ": alpha " + rs::csv_number(v[0]) + " deg is outside [-180, 180]");
    val.insert(val.end(), v.begin() + 1, v.end());
    for (int done = first; done < nm;) {
      const int k = std::min(kPerLine, nm - done);
      at = lines.next_number();
      const auto c =
          read_values(lines.take(what + " (continued)"), kField, k, lines, at, what + " (continued)");
      val.insert(val.end(), c.begin(), c.end());
      done += k;
    }
  }
  check_increasing(alpha, alpha_line, lines.src(), name + " angles of attack");
  return C81Coefficient(std::move(mach), std::move(alpha), std::move(val));
}

// The six counts of line 1: I2 fields in columns 31-42, or else the line's last six blank-separated
// integers (titles shorter than 30 characters in hand-written files).
std::vector<int> read_counts(const std::string& line, const std::string& src, std::string& title) {
  std::vector<int> n(6);
  title = trim(line.substr(0, std::min<std::size_t>(kTitle, line.size())));
  auto as_int = [](const std::string& t, int& out) {
    const std::string s = trim(t);
    if (s.empty() || s.size() > 4 || s.find_first_not_of("0123456789") != std::string::npos) return false;
    out = std::stoi(s);
    return true;
  };
  bool fixed = line.size() >= kTitle + 12 && trim(line.substr(kTitle + 12)).empty();
  for (int k = 0; fixed && k < 6; ++k) fixed = as_int(line.substr(kTitle + 2 * k, 2), n[k]);
  if (!fixed) {
    std::istringstream is(line);
    std::vector<std::string> tok;
    for (std::string t; is >> t;) tok.push_back(t);
    bool ok = tok.size() >= 6;
    for (int k = 0; ok && k < 6; ++k) ok = as_int(tok[tok.size() - 6 + k], n[k]);
    if (ok) {  // the title is what precedes the six counts
      std::string t;
      for (std::size_t k = 0; k + 6 < tok.size(); ++k) t += (k ? " " : "") + tok[k];
      title = t;
    }
    if (!ok)
      fail(src, 1,
           "the first line must be the title (30 characters) and six counts NML NAL NMD NAD NMM NAM "
           "(Mach and alpha points of the lift, drag and moment tables)");
  }
  const char* names[] = {"NML", "NAL", "NMD", "NAD", "NMM", "NAM"};
  for (int k = 0; k < 6; ++k) {
    const int lo = k % 2 == 0 ? 1 : 2;
    if (n[k] < lo)
      fail(src, 1,
           std::string(names[k]) + " = " + std::to_string(n[k]) + ": at least " + std::to_string(lo) +
               " needed");
  }
  return n;
}

}  // namespace

C81Coefficient::C81Coefficient(std::vector<double> mach, std::vector<double> alpha_deg,
                               std::vector<double> values)
    : mach_(std::move(mach)), alpha_(std::move(alpha_deg)), val_(std::move(values)), dalpha_(val_.size()) {
  const int nm = static_cast<int>(mach_.size()), na = static_cast<int>(alpha_.size());
  if (nm < 1 || na < 2 || val_.size() != mach_.size() * alpha_.size())
    throw std::invalid_argument(
        "C81Coefficient: needs at least 1 Mach number, 2 angles and a value at each pair");
  for (int im = 0; im < nm; ++im)
    for (int ia = 0; ia < na; ++ia)
      dalpha_[static_cast<std::size_t>(ia) * nm + im] = pchip::slope(
          na, ia, [&](int i) { return alpha_[i]; }, [&](int i) { return node(i, im); });
}

int C81Coefficient::alpha_interval(double a) const {
  return std::clamp(static_cast<int>(std::upper_bound(alpha_.begin(), alpha_.end(), a) - alpha_.begin()) - 1,
                    0, static_cast<int>(alpha_.size()) - 2);
}

double C81Coefficient::column_at(int im, int ia, double a) const {
  const std::size_t nm = mach_.size();
  const std::size_t k0 = static_cast<std::size_t>(ia) * nm + im, k1 = k0 + nm;
  return pchip::hermite(alpha_[ia], alpha_[ia + 1], val_[k0], val_[k1], dalpha_[k0], dalpha_[k1], a);
}

double C81Coefficient::column_at(int im, int ia, const pchip::Basis& b) const {
  const std::size_t nm = mach_.size();
  const std::size_t k0 = static_cast<std::size_t>(ia) * nm + im, k1 = k0 + nm;
  return b(val_[k0], val_[k1], dalpha_[k0], dalpha_[k1]);
}

double C81Coefficient::column(int im, double alpha_deg) const {
  const double a = std::clamp(alpha_deg, alpha_.front(), alpha_.back());
  return column_at(im, alpha_interval(a), a);
}

C81Coefficient::Where C81Coefficient::locate(double alpha_deg, double mach) const {
  Where w;
  const double a = std::clamp(alpha_deg, alpha_.front(), alpha_.back());
  w.ia = alpha_interval(a);
  w.alpha_basis = pchip::Basis(alpha_[w.ia], alpha_[w.ia + 1], a);
  const int nm = static_cast<int>(mach_.size());
  if (nm == 1 || !(mach > mach_.front())) {
    w.im = 0;
  } else if (mach >= mach_.back()) {
    w.im = nm - 1;
  } else {
    w.im = static_cast<int>(std::upper_bound(mach_.begin(), mach_.end(), mach) - mach_.begin()) - 1;
    w.between = true;
    w.mach_basis = pchip::Basis(mach_[w.im], mach_[w.im + 1], mach);
  }
  return w;
}

// Along Mach, the Fritsch-Carlson slopes at im and im + 1 of the columns' values at this alpha; they
// use the columns im - 1 .. im + 2, the window starting or ending at the grid's ends where the global
// end conditions apply.
double C81Coefficient::operator()(const Where& w) const {
  if (!w.between) return column_at(w.im, w.ia, w.alpha_basis);
  const int nm = static_cast<int>(mach_.size()), im = w.im;
  const int lo = std::max(0, im - 1), hi = std::min(nm - 1, im + 2);
  double y[4];
  for (int j = lo; j <= hi; ++j) y[j - lo] = column_at(j, w.ia, w.alpha_basis);
  const int n = hi - lo + 1;
  const auto x = [&](int i) { return mach_[lo + i]; };
  const auto yv = [&](int i) { return y[i]; };
  const double d0 = pchip::slope(n, im - lo, x, yv), d1 = pchip::slope(n, im + 1 - lo, x, yv);
  return w.mach_basis(y[im - lo], y[im + 1 - lo], d0, d1);
}

double C81Coefficient::reference(double alpha_deg, double mach) const {
  const int nm = static_cast<int>(mach_.size());
  const double a = std::clamp(alpha_deg, alpha_.front(), alpha_.back());
  const int ia = alpha_interval(a);
  if (nm == 1 || !(mach > mach_.front())) return column_at(0, ia, a);
  if (mach >= mach_.back()) return column_at(nm - 1, ia, a);
  const int im = static_cast<int>(std::upper_bound(mach_.begin(), mach_.end(), mach) - mach_.begin()) - 1;
  const int lo = std::max(0, im - 1), hi = std::min(nm - 1, im + 2);
  double y[4];
  for (int j = lo; j <= hi; ++j) y[j - lo] = column_at(j, ia, a);
  const int n = hi - lo + 1;
  const auto x = [&](int i) { return mach_[lo + i]; };
  const auto yv = [&](int i) { return y[i]; };
  const double d0 = pchip::slope(n, im - lo, x, yv), d1 = pchip::slope(n, im + 1 - lo, x, yv);
  return pchip::hermite(mach_[im], mach_[im + 1], y[im - lo], y[im + 1 - lo], d0, d1, mach);
}

C81Table C81Table::load(const std::string& path) {
  std::istringstream in(
      rs::read_input_file(path, rs::kMaxTableFileBytes, "airfoil table (aero.airfoil_table)"));
  return parse(in, path);
}

C81Table C81Table::parse(std::istream& in, const std::string& src) {
  Lines lines(in, src);
  C81Table t;
  const std::string& head = lines.take("the title line");
  const auto n = read_counts(head, src, t.title);
  t.cl = read_coefficient(lines, n[0], n[1], "lift (C_l) table");
  t.cd = read_coefficient(lines, n[2], n[3], "drag (C_d) table");
  t.cm = read_coefficient(lines, n[4], n[5], "moment (C_m) table");
  while (!lines.done()) {
    const int at = lines.next_number();
    if (!trim(lines.take("")).empty())
      fail(src, at, "unexpected content after the moment table (check NML..NAM on line 1)");
  }
  return t;
}

}  // namespace rs::aero

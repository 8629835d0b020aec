#pragma once
// Shape-preserving piecewise cubic Hermite interpolation (Fritsch-Carlson slopes with the
// three-point, shape-preserving end conditions used by MATLAB's pchip), the scheme the seed uses
// to interpolate RFA coefficients between flight conditions (text after eq. 4.17).
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace rs::aero::pchip {

inline double sign(double v) {
  return (v > 0.0) - (v < 0.0);
}

// Slope at node k of the data (x(i), y(i)), i < n. x strictly increasing.
template <class X, class Y>
double slope(int n, int k, X x, Y y) {
  if (n < 2) return 0.0;
  auto h = [&](int i) { return x(i + 1) - x(i); };
  auto del = [&](int i) { return (y(i + 1) - y(i)) / h(i); };
  if (n == 2) return del(0);
  auto end_slope = [&](double h0, double h1, double d0, double d1) {
    double d = ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
    if (sign(d) != sign(d0)) {
      d = 0.0;
    } else if (sign(d0) != sign(d1) && std::abs(d) > std::abs(3.0 * d0)) {
      d = 3.0 * d0;
    }
    return d;
  };
  if (k == 0) return end_slope(h(0), h(1), del(0), del(1));
  if (k == n - 1) return end_slope(h(n - 2), h(n - 3), del(n - 2), del(n - 3));
  const double d0 = del(k - 1), d1 = del(k);
  if (d0 * d1 <= 0.0) return 0.0;
  const double w1 = 2.0 * h(k) + h(k - 1), w2 = h(k) + 2.0 * h(k - 1);
  return (w1 + w2) / (w1 / d0 + w2 / d1);
}

// The cubic Hermite basis on [x0, x1] at x, the slope weights scaled by the interval: one basis
// serves every curve on the same grid interval (value = w0 y0 + w1 d0 + w2 y1 + w3 d1).
struct Basis {
  double w0 = 1.0, w1 = 0.0, w2 = 0.0, w3 = 0.0;
  Basis() = default;
  Basis(double x0, double x1, double x) {
    const double hh = x1 - x0;
    const double t = (x - x0) / hh;
    const double t2 = t * t, t3 = t2 * t;
    w0 = 2 * t3 - 3 * t2 + 1;
    w1 = (t3 - 2 * t2 + t) * hh;
    w2 = -2 * t3 + 3 * t2;
    w3 = (t3 - t2) * hh;
  }
  double operator()(double y0, double y1, double d0, double d1) const {
    return w0 * y0 + w1 * d0 + w2 * y1 + w3 * d1;
  }
};

// Cubic Hermite on [x0, x1] with values y0, y1 and slopes d0, d1.
inline double hermite(double x0, double x1, double y0, double y1, double d0, double d1, double x) {
  return Basis(x0, x1, x)(y0, y1, d0, d1);
}

// A curve y(x) through nodes, PCHIP between them and held at the end values outside (C1 inside).
class Curve {
 public:
  Curve() = default;
  Curve(std::vector<double> x, std::vector<double> y) : x_(std::move(x)), y_(std::move(y)), d_(x_.size()) {
    const int n = static_cast<int>(x_.size());
    for (int k = 0; k < n; ++k)
      d_[k] = slope(
          n, k, [&](int i) { return x_[i]; }, [&](int i) { return y_[i]; });
  }
  double operator()(double x) const {
    const int n = static_cast<int>(x_.size());
    if (n == 1 || !(x > x_.front())) return y_.front();
    if (x >= x_.back()) return y_.back();
    const int k = static_cast<int>(std::upper_bound(x_.begin(), x_.end(), x) - x_.begin()) - 1;
    return hermite(x_[k], x_[k + 1], y_[k], y_[k + 1], d_[k], d_[k + 1], x);
  }

 private:
  std::vector<double> x_, y_, d_;
};

// Several curves through the same nodes x, PCHIP between them and held at the end values outside
// (each equal, bit for bit, to a Curve of its own): the interval and the Hermite basis are found once
// for all of them.
class CurveSet {
 public:
  // Where x falls: the interval k and its basis, or a held end value (k < 0: the first node, k >= n:
  // the last).
  struct Where {
    int k = -1;
    Basis basis;
  };
  CurveSet() = default;
  CurveSet(std::vector<double> x, const std::vector<std::vector<double>>& ys)
      : x_(std::move(x)), n_(static_cast<int>(x_.size())) {
    for (const auto& y : ys) {
      y_.push_back(y);
      std::vector<double> d(x_.size());
      for (int k = 0; k < n_; ++k)
        d[k] = slope(
            n_, k, [&](int i) { return x_[i]; }, [&](int i) { return y[i]; });
      d_.push_back(std::move(d));
    }
  }
  const std::vector<double>& x() const { return x_; }
  Where locate(double x) const {
    if (n_ == 1 || !(x > x_.front())) return {-1, {}};
    if (x >= x_.back()) return {n_, {}};
    const int k = static_cast<int>(std::upper_bound(x_.begin(), x_.end(), x) - x_.begin()) - 1;
    return {k, Basis(x_[k], x_[k + 1], x)};
  }
  double operator()(int curve, const Where& w) const {
    const std::vector<double>& y = y_[curve];
    if (w.k < 0) return y.front();
    if (w.k >= n_) return y.back();
    const std::vector<double>& d = d_[curve];
    return w.basis(y[w.k], y[w.k + 1], d[w.k], d[w.k + 1]);
  }

 private:
  std::vector<double> x_;
  int n_ = 0;
  std::vector<std::vector<double>> y_, d_;
};

}  // namespace rs::aero::pchip

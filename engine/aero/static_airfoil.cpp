#include "engine/aero/static_airfoil.hpp"

#include <Eigen/Dense>
#include <numbers>
#include <vector>

#include "engine/config/config_error.hpp"
#include "engine/config/named_csv.hpp"

namespace rs::aero {
namespace {

constexpr double kRad = std::numbers::pi / 180.0;

// Least-squares polynomial of `order` in alpha (rad) through the column's nodes in the window.
Eigen::VectorXd fit_column(const C81Coefficient& c, int im, double lo, double hi, int order, int& nodes) {
  std::vector<int> in;
  for (int ia = 0; ia < static_cast<int>(c.alpha_deg().size()); ++ia)
    if (c.alpha_deg()[ia] >= lo && c.alpha_deg()[ia] <= hi) in.push_back(ia);
  nodes = static_cast<int>(in.size());
  if (nodes <= order) return {};
  Eigen::MatrixXd A(nodes, order + 1);
  Eigen::VectorXd y(nodes);
  for (int r = 0; r < nodes; ++r) {
    const double a = c.alpha_deg()[in[r]] * kRad;
    double p = 1.0;
    for (int q = 0; q <= order; ++q, p *= a) A(r, q) = p;
    y(r) = c.node(in[r], im);
  }
  return A.colPivHouseholderQr().solve(y);
}

[[noreturn]] void too_few(const std::string& src, const std::string& table, double mach, int nodes, int need,
                          double lo, double hi) {
  throw rs::ConfigError(
      src + ": the " + table + " at Mach " + rs::csv_number(mach) + " has " + std::to_string(nodes) +
      " alpha nodes in the fit window [" + rs::csv_number(lo) + ", " + rs::csv_number(hi) +
      "] deg (aero.airfoil_fit_min_deg, aero.airfoil_fit_max_deg); " + std::to_string(need) + " are needed");
}

}  // namespace

StaticAirfoil::StaticAirfoil(C81Table table, double lo, double hi, const std::string& src)
    : table_(std::move(table)) {
  const auto& cl = table_.cl;
  std::vector<double> slope, cl0, stall;
  for (int im = 0; im < static_cast<int>(cl.mach().size()); ++im) {
    int nodes = 0;
    const Eigen::VectorXd p = fit_column(cl, im, lo, hi, 1, nodes);
    if (p.size() == 0) too_few(src, "lift table", cl.mach()[im], nodes, 2, lo, hi);
    if (!(p(1) > 0.0))
      throw rs::ConfigError(src + ": the lift table at Mach " + rs::csv_number(cl.mach()[im]) +
                            " has a lift slope of " + rs::csv_number(p(1)) +
                            " per rad over the fit window; it must be > 0");
    cl0.push_back(p(0));
    slope.push_back(p(1));
    // First maximum above the zero-lift angle.
    const double zero_lift_deg = -p(0) / p(1) / kRad;
    const int na = static_cast<int>(cl.alpha_deg().size());
    int k = 0;
    while (k < na - 1 && cl.alpha_deg()[k] < zero_lift_deg) ++k;
    while (k < na - 1 && cl.node(k + 1, im) > cl.node(k, im)) ++k;
    stall.push_back(cl.alpha_deg()[k]);
  }
  lift_ = pchip::CurveSet(cl.mach(), {slope, cl0});
  stall_ = pchip::Curve(cl.mach(), stall);

  const auto& cd = table_.cd;
  std::vector<double> c0, c1, c2;
  for (int im = 0; im < static_cast<int>(cd.mach().size()); ++im) {
    int nodes = 0;
    const Eigen::VectorXd p = fit_column(cd, im, lo, hi, 2, nodes);
    if (p.size() == 0) too_few(src, "drag table", cd.mach()[im], nodes, 3, lo, hi);
    c0.push_back(p(0));
    c1.push_back(p(1));
    c2.push_back(p(2));
  }
  drag_ = pchip::CurveSet(cd.mach(), {c0, c1, c2});

  const auto& cm = table_.cm;
  std::vector<double> m0;
  for (int im = 0; im < static_cast<int>(cm.mach().size()); ++im) {
    int nodes = 0;
    const Eigen::VectorXd p = fit_column(cm, im, lo, hi, 0, nodes);
    if (p.size() == 0) too_few(src, "moment table", cm.mach()[im], nodes, 1, lo, hi);
    m0.push_back(p(0));
  }
  moment_ = pchip::CurveSet(cm.mach(), {m0});
  drag_on_lift_grid_ = cd.mach() == cl.mach();
  moment_on_lift_grid_ = cm.mach() == cl.mach();
  drag_on_moment_grid_ = cd.same_grid(cm);
}

StaticLinear StaticAirfoil::linear(double mach) const {
  const pchip::CurveSet::Where wl = lift_.locate(mach);
  const pchip::CurveSet::Where wd = drag_on_lift_grid_ ? wl : drag_.locate(mach);
  const pchip::CurveSet::Where wm = moment_on_lift_grid_ ? wl : moment_.locate(mach);
  return {lift_(0, wl), lift_(1, wl), moment_(0, wm), {drag_(0, wd), drag_(1, wd), drag_(2, wd)}};
}

StallDeficit StaticAirfoil::deficit(double mach, double slope, double alpha_l, double alpha_md,
                                    const StaticLinear& lin) const {
  StallDeficit d;
  d.dcl = slope * alpha_l + lin.cl0 - table_.cl(alpha_l / kRad, mach);
  const C81Coefficient::Where wm = table_.cm.locate(alpha_md / kRad, mach);
  d.dcm = lin.cm0 - table_.cm(wm);
  d.dcd = lin.polar(alpha_md) - (drag_on_moment_grid_ ? table_.cd(wm) : table_.cd(alpha_md / kRad, mach));
  return d;
}

}  // namespace rs::aero

// C81 airfoil tables (aero.airfoil_table): both layouts read the same numbers, PCHIP is exact on
// bilinear data, bad files name their line; the fitted linear part recovers the closed-form lines
// a table was made from; a settled section reproduces the table at every angle (the references are
// the tables' own closed forms and values, not the model's output).
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "engine/aero/c81_table.hpp"
#include "engine/aero/indicial_rfa.hpp"
#include "engine/aero/pchip.hpp"
#include "engine/aero/rfa_table.hpp"
#include "engine/aero/section_model.hpp"
#include "engine/aero/static_airfoil.hpp"
#include "engine/config/config_error.hpp"
#include "tests/support/rfa_table_row.hpp"
#include "tests/support/scratch_path.hpp"

namespace {
using rs::aero::C81Table;
constexpr double kRad = std::numbers::pi / 180.0;

struct Coef {
  std::vector<double> mach, alpha;
  std::function<double(double alpha_deg, double mach)> f;
};

// A C81 file: fixed width (F7.0, values as they would be printed by Fortran) or blank-separated at full
// precision.
std::string c81(const Coef& cl, const Coef& cd, const Coef& cm, bool fixed) {
  std::ostringstream os;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%-30s", "TEST AIRFOIL");
  os << buf;
  for (const Coef* c : {&cl, &cd, &cm}) {
    std::snprintf(buf, sizeof buf, "%2d%2d", static_cast<int>(c->mach.size()),
                  static_cast<int>(c->alpha.size()));
    os << buf;
  }
  os << '\n';
  auto put = [&](double v) {
    if (fixed)
      std::snprintf(buf, sizeof buf, "%7.4f", v);
    else
      std::snprintf(buf, sizeof buf, " %.17g", v);
    os << buf;
  };
  auto put_alpha = [&](double a) {
    std::snprintf(buf, sizeof buf, fixed ? "%7.2f" : "%.17g", a);
    os << buf;
  };
  for (const Coef* c : {&cl, &cd, &cm}) {
    const int nm = static_cast<int>(c->mach.size());
    for (int k = 0; k < nm; k += 9) {
      os << "       ";
      for (int j = k; j < std::min(nm, k + 9); ++j) put(c->mach[j]);
      os << '\n';
    }
    for (double a : c->alpha) {
      put_alpha(a);
      for (int k = 0; k < nm; k += 9) {
        if (k > 0) os << "\n       ";
        for (int j = k; j < std::min(nm, k + 9); ++j) put(c->f(a, c->mach[j]));
      }
      os << '\n';
    }
  }
  return os.str();
}

C81Table parse(const std::string& text, const std::string& name = "t.c81") {
  std::istringstream is(text);
  return C81Table::parse(is, name);
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const rs::ConfigError& e) {
    return e.what();
  }
  return "";
}

// Bilinear closed forms, exact in four decimals at the grids below.
double bilinear(double a, double M) {
  return 0.1 + 0.01 * a - 0.5 * M + 0.002 * a * M;
}
const std::vector<double> kMach11 = {0.0, 0.2, 0.3, 0.35, 0.4, 0.5, 0.6, 0.65, 0.7, 0.8, 0.9};  // continues
const std::vector<double> kAlpha = {-180, -20, -10, -4, -1, 0, 2, 5, 8, 12, 20, 180};

TEST(C81Table, FixedWidthAndBlankSeparatedReadTheSame) {
  const Coef cl{kMach11, kAlpha, bilinear};
  const Coef cd{{0.0, 0.5}, {-180, 0, 180}, [](double a, double M) { return 0.01 + 0.0001 * a + M * 0.01; }};
  const Coef cm{{0.3}, {-10, 10}, [](double a, double) { return -0.001 * a; }};
  const std::string fixed = c81(cl, cd, cm, true);
  // Fixed width lets negative numbers touch: make sure the file really has such fields.
  ASSERT_NE(fixed.find("0-"), std::string::npos);
  const C81Table a = parse(fixed), b = parse(c81(cl, cd, cm, false));
  EXPECT_EQ(a.title, "TEST AIRFOIL");
  ASSERT_EQ(a.cl.mach().size(), 11u);
  ASSERT_EQ(a.cl.alpha_deg().size(), kAlpha.size());
  for (std::size_t ia = 0; ia < kAlpha.size(); ++ia)
    for (std::size_t im = 0; im < kMach11.size(); ++im) {
      EXPECT_NEAR(a.cl.node(ia, im), bilinear(kAlpha[ia], kMach11[im]), 1e-13);
      EXPECT_NEAR(a.cl.node(ia, im), b.cl.node(ia, im), 1e-13);
    }
  EXPECT_DOUBLE_EQ(a.cd.node(2, 1), 0.01 + 0.018 + 0.005);
  EXPECT_DOUBLE_EQ(a.cm.node(0, 0), 0.01);
}

TEST(C81Table, PchipIsExactOnBilinearDataAndHeldOutside) {
  const Coef cl{kMach11, kAlpha, bilinear};
  const Coef one{{0.0}, {-180, 180}, [](double, double) { return 0.0; }};
  const C81Table t = parse(c81(cl, one, one, true));
  for (double M : {0.0, 0.05, 0.31, 0.47, 0.62, 0.77, 0.9})
    for (double a : {-150.0, -15.3, -2.5, 0.4, 3.3, 9.9, 16.0, 90.0})
      EXPECT_NEAR(t.cl(a, M), bilinear(a, M), 1e-12) << "alpha " << a << " M " << M;
  EXPECT_NEAR(t.cl(3.0, 0.95), bilinear(3.0, 0.9), 1e-12);  // Mach held at the grid's end
  EXPECT_NEAR(t.cl(3.0, -0.1), bilinear(3.0, 0.0), 1e-12);
}

TEST(C81Table, BadFilesNameTheLine) {
  const Coef cl{{0.0, 0.5}, {-10, 0, 10}, bilinear};
  const std::string good = c81(cl, cl, cl, true);
  ASSERT_EQ(error_of(good), "");
  std::vector<std::string> lines;
  std::istringstream is(good);
  for (std::string l; std::getline(is, l);) lines.push_back(l);
  auto join = [](const std::vector<std::string>& v) {
    std::string s;
    for (const auto& l : v) s += l + '\n';
    return s;
  };
  auto with = [&](int k, const std::string& l) {
    auto v = lines;
    v[k] = l;
    return join(v);
  };
  EXPECT_NE(error_of(with(0, "TITLE ONLY")).find("t.c81:1: the first line must be the title"),
            std::string::npos);
  EXPECT_NE(error_of(with(0, "TITLE                          0 3 2 3 2 3")).find("NML = 0"),
            std::string::npos);
  EXPECT_NE(error_of(with(2, "  -10.0 0.1 x"))
                .find("t.c81:3: lift (C_l) table row 1 of 3: 'x' is not a finite number"),
            std::string::npos);
  EXPECT_NE(error_of(with(3, "  -10.0 0.1 0.2"))
                .find("t.c81:4: lift (C_l) table angles of attack must increase strictly: -10 follows -10"),
            std::string::npos);
  EXPECT_NE(
      error_of(with(1, "        0.0   -0.2")).find("t.c81:2: lift (C_l) table Mach number -0.2 is negative"),
      std::string::npos);
  EXPECT_EQ(error_of(with(1, "        0.0    1.0")), "");  // published tables often end at M = 1
  EXPECT_NE(error_of(with(2, "  -10.0 0x1p0 0.2")).find("t.c81:3:"), std::string::npos);  // no hexadecimal
  EXPECT_NE(error_of("").find("t.c81:1: the file ends where the title line should follow"),
            std::string::npos);
  EXPECT_EQ(parse("T 2 3 2 3 2 3\n" + good.substr(good.find('\n') + 1)).title, "T");
  EXPECT_NE(error_of(with(2, "  -10.0 0.1")).find("t.c81:3: lift (C_l) table row 1 of 3: expected 3 numbers"),
            std::string::npos);
  auto cut = lines;
  cut.pop_back();
  EXPECT_NE(error_of(join(cut)).find("the file ends where moment (C_m) table row 3 of 3 should follow"),
            std::string::npos);
  EXPECT_NE(error_of(good + "\n   99.0\n").find("t.c81:15: unexpected content after the moment table"),
            std::string::npos);
  EXPECT_EQ(error_of(good + "\n  \n"), "");
}

// A table whose linear part is known in closed form: C_l = a(M) (alpha - alpha0) inside [-6, 8] deg and
// a stall break above, C_d a quadratic polar inside the window, C_m constant there.
double slope_of(double M) {
  return 5.9 / std::sqrt(1.0 - M * M);
}
constexpr double kAlpha0 = -1.2;  // deg
double lift(double a, double M) {
  const double lin = slope_of(M) * (a - kAlpha0) * kRad;
  const double stall = 14.0 * (1.0 - M * M);  // deg, above the fit window at every M of kMach
  return a <= stall ? lin : slope_of(M) * (stall - kAlpha0) * kRad - 0.04 * (a - stall);
}
double drag(double a, double M) {
  const double r = a * kRad;
  return 0.008 + 0.01 * M + (0.01 - 0.005 * M) * r + 0.3 * r * r + (a > 12.0 ? 0.02 * (a - 12.0) : 0.0);
}
double moment(double a, double M) {
  return -0.012 - 0.01 * M - (a > 12.0 ? 0.01 * (a - 12.0) : 0.0);
}
const std::vector<double> kMach = {0.0, 0.2, 0.4, 0.5, 0.6, 0.7, 0.8};
std::vector<double> fine_alpha() {
  std::vector<double> a = {-180, -90, -30};
  for (double x = -20; x <= 25; x += 1.0) a.push_back(x);
  for (double x : {30.0, 90.0, 180.0}) a.push_back(x);
  return a;
}

// The located lookups (one Hermite basis for every column, shared between coefficients on one grid)
// against one Hermite evaluation per column, the implementation they replace: equal bit for bit, so
// no case's result moves.
TEST(C81Table, LocatedLookupsEqualTheReference) {
  // Non-bilinear data (PCHIP's limiter engages), Mach numbers on a grid of their own per coefficient.
  std::vector<double> alpha{-180, -40, -20, -12};
  for (double a = -10.0; a <= 25.0; a += 0.5) alpha.push_back(a);
  for (double a : {40.0, 90.0, 180.0}) alpha.push_back(a);
  const auto wavy = [](double a, double M) {
    return std::sin(0.11 * a) * (1.0 + M) + 0.3 * std::tanh(0.2 * (a - 14.0 * (1 - M * M))) * M;
  };
  const std::vector<double> m_cl{0.0, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8}, m_cd{0.1, 0.5, 0.9}, m_cm{0.4};
  const C81Table t = parse(c81({m_cl, alpha, wavy}, {m_cd, alpha, wavy}, {m_cm, alpha, wavy}, false));
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> ua(-200.0, 200.0), um(-0.1, 1.1);
  for (int n = 0; n < 20000; ++n) {
    const double a = n % 4 == 0 ? alpha[n / 4 % alpha.size()] : ua(rng),
                 M = n % 8 == 1 ? m_cl[n % 7] : um(rng);
    for (const rs::aero::C81Coefficient* c : {&t.cl, &t.cd, &t.cm})
      ASSERT_EQ(std::bit_cast<std::uint64_t>((*c)(a, M)), std::bit_cast<std::uint64_t>(c->reference(a, M)))
          << "alpha " << a << " M " << M;
  }
  EXPECT_FALSE(t.cl.same_grid(t.cd));
  EXPECT_TRUE(t.cl.same_grid(t.cl));
}

TEST(Pchip, CurveSetEqualsItsCurves) {
  const std::vector<double> x{0.0, 0.1, 0.35, 0.4, 0.7, 0.95};
  const std::vector<std::vector<double>> ys{{1, 2, 2, 3, 1, 0}, {0.1, -0.2, 0.3, 0.3, 0.5, 0.2}};
  const rs::aero::pchip::CurveSet set(x, ys);
  const rs::aero::pchip::Curve c0(x, ys[0]), c1(x, ys[1]);
  for (double v = -0.2; v <= 1.2; v += 0.0137) {
    const auto w = set.locate(v);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(set(0, w)), std::bit_cast<std::uint64_t>(c0(v))) << v;
    EXPECT_EQ(std::bit_cast<std::uint64_t>(set(1, w)), std::bit_cast<std::uint64_t>(c1(v))) << v;
  }
  const rs::aero::pchip::CurveSet one({0.5}, {{4.0}});
  EXPECT_EQ(one(0, one.locate(0.9)), 4.0);
}

C81Table closed_form_table() {
  const auto a = fine_alpha();
  return parse(c81({kMach, a, lift}, {kMach, a, drag}, {kMach, a, moment}, false));
}

TEST(StaticAirfoil, FitRecoversTheClosedFormLinearPart) {
  const rs::aero::StaticAirfoil af(closed_form_table(), -3.0, 5.0,
                                   "t.c81");  // the break is above 5 deg at every M
  for (double M : kMach) {
    EXPECT_NEAR(af.lift_slope(M), slope_of(M), 1e-11) << M;
    EXPECT_NEAR(af.cl0(M), -slope_of(M) * kAlpha0 * kRad, 1e-12) << M;
    const auto p = af.drag_polar(M);
    EXPECT_NEAR(p.cd0, 0.008 + 0.01 * M, 1e-12);
    EXPECT_NEAR(p.cd1, 0.01 - 0.005 * M, 1e-11);
    EXPECT_NEAR(p.cd2, 0.3, 1e-10);
    EXPECT_NEAR(af.cm0(M), -0.012 - 0.01 * M, 1e-13);
    // First maximum of C_l above the zero-lift angle: the break at 14 (1 - M^2) deg, to the 1-deg nodes.
    EXPECT_NEAR(af.stall_angle_deg(M), 14.0 * (1.0 - M * M), 1.0) << M;
    // Inside the window the deficits vanish (the table is its linear part there).
    const auto d = af.deficit(M, af.lift_slope(M), 2.0 * kRad, 2.0 * kRad);
    EXPECT_NEAR(d.dcl, 0.0, 1e-11);
    EXPECT_NEAR(d.dcm, 0.0, 1e-12);
    EXPECT_NEAR(d.dcd, 0.0, 1e-11);
  }
  // The deficits are the linear part minus the table (header), with the located lookups.
  for (double M : {0.12, 0.33, 0.58})
    for (double al_deg : {-7.0, 4.0, 13.0, 19.5}) {
      const double al = al_deg * kRad, am = (al_deg - 1.5) * kRad;
      const auto d = af.deficit(M, 6.0, al, am);
      const auto lin = af.linear(M);
      EXPECT_EQ(d.dcl, 6.0 * al + lin.cl0 - af.table().cl.reference(al / kRad, M));
      EXPECT_EQ(d.dcm, lin.cm0 - af.table().cm.reference(am / kRad, M));
      EXPECT_EQ(d.dcd, lin.polar(am) - af.table().cd.reference(am / kRad, M));
    }
  // Past the break: lift below its line, drag above its polar, moment nose down (ONERA's signs).
  const auto d = af.deficit(0.3, af.lift_slope(0.3), 16.0 * kRad, 16.0 * kRad);
  EXPECT_GT(d.dcl, 0.1);
  EXPECT_LT(d.dcd, -0.05);
  EXPECT_GT(d.dcm, 0.03);
}

TEST(StaticAirfoil, AWindowWithTooFewNodesIsAnError) {
  try {
    rs::aero::StaticAirfoil(closed_form_table(), 2.2, 2.8, "t.c81");
    FAIL() << "no error";
  } catch (const rs::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "t.c81: the lift table at Mach 0 has 0 alpha nodes in the fit window [2.2, 2.8] "
                  "deg (aero.airfoil_fit_min_deg, aero.airfoil_fit_max_deg); 2 are needed"),
              std::string::npos)
        << e.what();
  }
}

// The section settled at (alpha, M): ONERA's states at their equilibrium, attached lags at zero rate.
struct Settled {
  double cl, cd, cm;
};
Settled settle(const rs::aero::SectionParams& p, double alpha, double mach) {
  const double U = 1.0, W0 = U * alpha, W1 = 0.0, zero = 0.0, one = 1.0;
  rs::aero::SectionInputs u{&U, &mach, &alpha, &W0, &W1, &zero, &zero, &one};
  std::vector<double> x(rs::aero::state_size(p));
  rs::aero::section_initial_state(p, u, x.data());
  Settled s{};
  rs::aero::SectionOutputs y{&s.cl, &s.cm, &s.cd};
  rs::aero::section_outputs(p, x.data(), u, y);
  return s;
}

TEST(StaticAirfoil, SettledSectionReproducesTheTableAtEveryAngle) {
  const auto path = rs::test::scratch_path("closed_form.c81");
  const auto a = fine_alpha();
  std::ofstream(path) << c81({kMach, a, lift}, {kMach, a, drag}, {kMach, a, moment}, false);
  const C81Table t = closed_form_table();
  for (bool qs : {true, false}) {
    rs::AeroConfig cfg;
    cfg.airfoil_table = path.string();
    cfg.quasi_steady_noncirculatory = qs;
    const auto p = rs::aero::make_section_params(cfg, 1.0, 1);
    for (double M : {0.3, 0.47, 0.65})
      for (double deg : {-25.0, -8.0, 0.0, 2.0, 9.0, 14.0, 17.5, 24.0}) {
        const Settled s = settle(p, deg * kRad, M);
        EXPECT_NEAR(s.cl, t.cl(deg, M), 1e-12) << deg << " M " << M;
        EXPECT_NEAR(s.cd, t.cd(deg, M), 1e-12) << deg << " M " << M;
        EXPECT_NEAR(s.cm, t.cm(deg, M), 1e-12) << deg << " M " << M;
      }
  }
  // A user RFA table keeps its own slope (here Jones' 2 pi, written as a table): the deficit is taken
  // against it, so the settled section still reproduces the airfoil table.
  {
    const auto rfa = rs::test::scratch_path("jones_rfa.csv");
    std::ofstream os(rfa);
    os << rs::aero::RfaTable::header(2) << '\n';
    for (double M : {0.0, 0.9})
      for (double al : {-30.0, 30.0}) rs::test::write_rfa_row(os, M, al, rs::aero::jones_coeffs());
    os.close();
    rs::AeroConfig cfg;
    cfg.airfoil_table = path.string();
    cfg.rfa_table = rfa.string();
    const auto p = rs::aero::make_section_params(cfg, 1.0, 1);
    for (double deg : {-8.0, 2.0, 9.0, 17.5}) {
      const Settled s = settle(p, deg * kRad, 0.4);
      EXPECT_NEAR(s.cl, t.cl(deg, 0.4), 1e-12) << deg;
      EXPECT_NEAR(s.cd, t.cd(deg, 0.4), 1e-12) << deg;
      EXPECT_NEAR(s.cm, t.cm(deg, 0.4), 1e-12) << deg;
    }
  }
  // Without dynamic stall the section is the table's linear part.
  rs::AeroConfig cfg;
  cfg.airfoil_table = path.string();
  cfg.dynamic_stall = false;
  const auto p = rs::aero::make_section_params(cfg, 1.0, 1);
  const Settled s = settle(p, 16.0 * kRad, 0.4);
  EXPECT_NEAR(s.cl, slope_of(0.4) * (16.0 - kAlpha0) * kRad, 1e-11);
  EXPECT_NEAR(s.cm, -0.016, 1e-12);
}

}  // namespace

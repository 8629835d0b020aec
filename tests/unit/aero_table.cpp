// RFA tables: a table written from the analytic generators is read back and interpolated to the
// analytic coefficients; PCHIP is exact on linear data; clamps are counted; malformed files are
// rejected with file:line and the column.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "engine/aero/indicial_rfa.hpp"
#include "engine/aero/rfa_table.hpp"
#include "engine/aero/section_model.hpp"
#include "engine/config/config_error.hpp"
#include "tests/support/rfa_table_row.hpp"
#include "tests/support/scratch_path.hpp"

namespace {
using rs::aero::RfaCoeffs;

void row(std::ostream& os, double M, double a, const RfaCoeffs& c) {
  rs::test::write_rfa_row(os, M, a, c);
}

void expect_near(const RfaCoeffs& a, const RfaCoeffs& b, double rel) {
  ASSERT_EQ(a.n_lags, b.n_lags);
  auto near = [rel](double x, double y) { EXPECT_NEAR(x, y, rel * std::max(1.0, std::abs(y))); };
  for (int n = 0; n < a.n_lags; ++n) near(a.gamma[n], b.gamma[n]);
  for (int j = 0; j < 3; ++j)
    for (int k = 0; k < 2; ++k) {
      near(a.C0(j, k), b.C0(j, k));
      near(a.C1(j, k), b.C1(j, k));
      for (int n = 0; n < a.n_lags; ++n) near(a.E[n](j, k), b.E[n](j, k));
    }
}

rs::aero::RfaTable parse(const std::string& text, const std::string& name = "t.csv") {
  std::istringstream is(text);
  return rs::aero::RfaTable::parse(is, name);
}

TEST(RfaTable, JonesTableReproducesJonesSet) {
  std::ostringstream os;
  os << "# generated from the jones set\n" << rs::aero::RfaTable::header(2) << '\n';
  for (double a : {20.0, -10.0, 0.0, 10.0})  // any row order
    for (double M : {0.8, 0.0, 0.4}) row(os, M, a, rs::aero::jones_coeffs());
  const auto path = rs::test::scratch_path("jones.csv");
  std::ofstream(path) << os.str();
  rs::AeroConfig cfg;
  cfg.rfa_table = path.string();
  const auto p = rs::aero::make_section_params(cfg, 0.1, 1);
  RfaCoeffs c;
  for (auto [M, a] : {std::pair{0.33, 7.5}, std::pair{0.0, -10.0}, std::pair{0.79, 19.0}}) {
    EXPECT_EQ(rs::aero::rfa_coefficients(p, M, a * std::numbers::pi / 180, c), 0);
    expect_near(c, rs::aero::jones_coeffs(), 1e-14);
  }
  std::filesystem::remove(path);
}

TEST(RfaTable, MachGridOfLeishmanNguyenInterpolates) {
  std::ostringstream os;
  os << rs::aero::RfaTable::header(8) << '\n';
  for (double a : {0.0, 10.0})
    for (int i = 0; i <= 14; ++i)
      row(os, 0.1 + 0.05 * i, a, rs::aero::leishman_nguyen_coeffs(0.1 + 0.05 * i));
  const auto t = parse(os.str());
  RfaCoeffs c;
  t.evaluate(0.4, 3.0, c);  // a node in Mach
  expect_near(c, rs::aero::leishman_nguyen_coeffs(0.4), 1e-12);
  for (double M : {0.325, 0.575}) {
    t.evaluate(M, 5.0, c);
    expect_near(c, rs::aero::leishman_nguyen_coeffs(M), 2e-3);
  }
  EXPECT_EQ(t.evaluate(0.95, 5.0, c), 1);  // clamped in Mach
  expect_near(c, rs::aero::leishman_nguyen_coeffs(0.8), 1e-12);
  EXPECT_EQ(t.evaluate(0.95, 30.0, c), 2);
  EXPECT_EQ(t.evaluate(0.05, -1.0, c), 2);
}

TEST(RfaTable, ExactOnLinearDataAlongAlphaAndMonotone) {
  std::ostringstream os;
  os << rs::aero::RfaTable::header(0) << '\n';
  for (double a : {-10.0, -2.0, 0.0, 5.0, 12.0})
    for (double M : {0.2, 0.5}) {
      RfaCoeffs c;
      c.C0(0, 0) = 6.0 + 0.1 * a;                      // linear in alpha
      c.C0(1, 1) = a < 0 ? 0.0 : (a < 5 ? 1.0 : 2.0);  // monotone steps: PCHIP must not overshoot
      row(os, M, a, c);
    }
  const auto t = parse(os.str());
  RfaCoeffs c;
  for (double a = -10.0; a <= 12.0; a += 0.37) {
    t.evaluate(0.3, a, c);
    EXPECT_NEAR(c.C0(0, 0), 6.0 + 0.1 * a, 1e-12) << a;
    EXPECT_GE(c.C0(1, 1), 0.0);
    EXPECT_LE(c.C0(1, 1), 2.0);
  }
}

void expect_error(const std::string& text, const std::string& fragment) {
  try {
    parse(text, "bad.csv");
    FAIL() << "accepted: " << text;
  } catch (const rs::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(RfaTable, MalformedFilesNameFileLineAndColumn) {
  const std::string h = rs::aero::RfaTable::header(1);
  const std::string ok = "0.3,0,0.2,1,1,0,0,0,0,0,0,0,0,0,0,-1,-1,0,0,0,0\n";
  EXPECT_NO_THROW(parse(h + "\n" + ok));
  expect_error("# c\n" + std::string("mach,alpha_deg,gamma_1,C0_l_w0\n") + ok,
               "bad.csv:2: column 'C0_l_w1': missing");
  expect_error("mach,alpha,gamma_1\n", "bad.csv:1: column 'alpha'");
  expect_error(h + "\n" + ok + "0.5,0,0.2,1,x,0,0,0,0,0,0,0,0,0,0,-1,-1,0,0,0,0\n",
               "bad.csv:3: column 'C0_l_w1'");
  expect_error(h + "\n" + "0.5,0,-0.2,1,1,0,0,0,0,0,0,0,0,0,0,-1,-1,0,0,0,0\n",
               "bad.csv:2: column 'gamma_1'");
  expect_error(h + "\n" + "0.5,0,0.2,1\n", "bad.csv:2: has 4 fields");
  expect_error(h + "\n" + ok + ok, "bad.csv:3: repeats the grid node of line 2");
  expect_error(h + "\n" + ok + "0.5,5,0.2,1,1,0,0,0,0,0,0,0,0,0,0,-1,-1,0,0,0,0\n", "grid is not complete");
  expect_error(h + "\n", "no data rows");
  try {
    rs::aero::RfaTable::load("/nonexistent/rfa.csv");
    FAIL();
  } catch (const rs::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/rfa.csv"), std::string::npos);
  }
}

}  // namespace

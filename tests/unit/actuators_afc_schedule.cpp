// AFC ROM schedule (seed 3.10-3.22; engine/actuators/afc_schedule.hpp, docs/afc_rom_table.md).
// References, test by test:
//   - the table itself (data/afc_rom_reconstructed.csv, read here from the source tree): evaluate()
//     at a training point returns that row's values; the built-in (embedded) table is that file;
//   - direct Kriging prediction (Kriging::fit + predict, the fit the schedule documents: default
//     options on (mach, alpha_deg), tau in ln) at random points: the tabulated, bilinearly
//     interpolated evaluate() agrees within the stated tabulation tolerance;
//   - clamping: outside the training points' bounding box the value is the edge value and the
//     return is true;
//   - bad tables: the message names file:line and the column.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "engine/actuators/afc_schedule.hpp"
#include "engine/actuators/kriging.hpp"
#include "engine/config/config_error.hpp"
#include "tests/support/scratch_path.hpp"

namespace {
using rs::actuators::AfcParams;
using rs::actuators::AfcSchedule;

constexpr double kDeg = std::numbers::pi / 180.0;
const char* const kHeader =
    "mach,alpha_deg,K_l_ss,K_l_ps,K_m_ss,K_m_ps,K_d_ss,K_d_ps,tau_l_ss,tau_l_ps,tau_m_ss,tau_m_ps,tau_d_ss,"
    "tau_d_ps";

std::string data_file() {
  return (std::filesystem::path(__FILE__).parent_path() / "../../data/afc_rom_reconstructed.csv").string();
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

// Rows of a table in the header's column order (no validation: the files here are well formed).
std::vector<std::vector<double>> rows_of(const std::string& text) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(text);
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::vector<double> r;
    std::istringstream ls(line);
    std::string f;
    while (std::getline(ls, f, ',')) r.push_back(std::stod(f));
    rows.push_back(r);
  }
  return rows;
}

double param(const AfcParams& p, int q) {
  return q < 6 ? p.K[q] : p.tau[q - 6];
}

std::vector<double> ranges(const std::vector<std::vector<double>>& rows) {
  std::vector<double> r(12);
  for (int q = 0; q < 12; ++q) {
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& row : rows) {
      lo = std::min(lo, row[2 + q]);
      hi = std::max(hi, row[2 + q]);
    }
    r[q] = std::max(hi - lo,
                    1e-3 * std::max(std::abs(hi), std::abs(lo)));  // constant columns: 1e-3 of the value
  }
  return r;
}

std::string parse_error(const std::string& text) {
  try {
    AfcSchedule::parse(text, "t.csv");
  } catch (const rs::ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

// A small valid table: 3 x 3 grid, smooth values.
std::string small_table() {
  std::ostringstream os;
  os << "# test\n" << kHeader << '\n';
  for (double m : {0.2, 0.4, 0.6})
    for (double a : {0.0, 5.0, 10.0}) {
      os << m << ',' << a;
      for (int q = 0; q < 6; ++q) os << ',' << (q + 1) * (1.0 + m + 0.01 * a);
      for (int q = 0; q < 6; ++q) os << ',' << 1.0 + q + m;
      os << '\n';
    }
  return os.str();
}

TEST(AfcSchedule, BuiltInTableIsTheReconstruction) {
  const AfcSchedule s = AfcSchedule::load("");
  EXPECT_TRUE(s.is_reconstruction());
  EXPECT_EQ(s.source(), "built-in reconstruction");
  const auto rows = rows_of(read(data_file()));
  ASSERT_EQ(rows.size(), 45u);
  EXPECT_EQ(s.training_points(), 45);
  // The embedded text is the committed file: both give the same schedule.
  const AfcSchedule f = AfcSchedule::load(data_file());
  EXPECT_FALSE(f.is_reconstruction());
  EXPECT_EQ(f.source(), data_file());
  AfcParams a, b;
  for (double m : {0.12, 0.37, 0.61, 0.79})
    for (double al : {-4.0, 3.3, 14.0}) {
      s.evaluate(m, al * kDeg, a);
      f.evaluate(m, al * kDeg, b);
      EXPECT_EQ(a.K, b.K);
      EXPECT_EQ(a.tau, b.tau);
    }
}

TEST(AfcSchedule, TrainingPointsGiveTheTableValues) {
  // The built-in training points lie on tabulation nodes, so the tabulation adds only round-off.
  const AfcSchedule s = AfcSchedule::load("");
  const auto rows = rows_of(read(data_file()));
  const auto range = ranges(rows);
  for (const auto& r : rows) {
    AfcParams p;
    EXPECT_FALSE(s.evaluate(r[0], r[1] * kDeg, p)) << r[0] << ' ' << r[1];
    for (int q = 0; q < 12; ++q)
      EXPECT_NEAR(param(p, q), r[2 + q], 1e-9 * range[q]) << q << " at " << r[0] << ' ' << r[1];
  }
}

TEST(AfcSchedule, BuiltInTrends) {
  // What the reconstruction encodes (docs/afc_rom_table.md): PS raises lift, SS lowers it, nearly
  // opposite; PS grows with alpha, SS does not; drag positive for both; tau as recommended.
  const AfcSchedule s = AfcSchedule::load("");
  AfcParams lo, hi;
  s.evaluate(0.45, 0.0, lo);
  s.evaluate(0.45, 10.0 * kDeg, hi);
  EXPECT_GT(lo.K[1], 0.0);
  EXPECT_LT(lo.K[0], 0.0);
  EXPECT_GT(lo.K[2], 0.0);
  EXPECT_LT(lo.K[3], 0.0);
  EXPECT_GT(hi.K[1], 1.2 * lo.K[1]);
  EXPECT_NEAR(hi.K[0], lo.K[0], 1e-5 * std::abs(lo.K[0]));
  EXPECT_GT(lo.K[4], 0.0);
  EXPECT_GT(lo.K[5], 0.0);
  for (int j = 0; j < 2; ++j) {
    EXPECT_DOUBLE_EQ(lo.tau[j], 3.9);
    EXPECT_DOUBLE_EQ(lo.tau[2 + j], 1.3);
    EXPECT_DOUBLE_EQ(lo.tau[4 + j], 4.5);
  }
}

TEST(AfcSchedule, TabulationMatchesDirectKriging) {
  // Stated tolerance: |tabulated - direct| <= 1e-3 of each parameter's range over the table (bilinear
  // on 0.005 x 0.25 deg cells). Measured on the built-in table: printed below.
  const auto rows = rows_of(read(data_file()));
  const auto range = ranges(rows);
  const int n = static_cast<int>(rows.size());
  Eigen::MatrixXd x(n, 2);
  for (int i = 0; i < n; ++i) x.row(i) << rows[i][0], rows[i][1];
  std::vector<rs::actuators::Kriging> models;
  for (int q = 0; q < 12; ++q) {
    Eigen::VectorXd y(n);
    for (int i = 0; i < n; ++i) y(i) = q < 6 ? rows[i][2 + q] : std::log(rows[i][2 + q]);
    models.push_back(rs::actuators::Kriging::fit(x, y));
  }
  const AfcSchedule s = AfcSchedule::load("");
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> um(0.1, 0.8), ua(-5.0, 15.0);
  std::vector<double> worst(12, 0.0);
  for (int t = 0; t < 2000; ++t) {
    const double m = um(rng), a = ua(rng);
    AfcParams p;
    EXPECT_FALSE(s.evaluate(m, a * kDeg, p));
    for (int q = 0; q < 12; ++q) {
      const double direct = models[q].predict(Eigen::Vector2d(m, a));
      const double v = q < 6 ? direct : std::exp(direct);
      worst[q] = std::max(worst[q], std::abs(param(p, q) - v) / range[q]);
    }
  }
  double w = 0.0;
  for (int q = 0; q < 12; ++q) {
    EXPECT_LE(worst[q], 1e-3) << "parameter " << q;
    w = std::max(w, worst[q]);
  }
  std::printf("[ measured ] tabulated vs direct Kriging: max %.3g of the parameter range\n", w);
}

TEST(AfcSchedule, StandardErrorOfTheLiftGains) {
  // References: the Kriging predictor interpolates its data, so the mean square error is 0 at every
  // training point (the built-in ones lie on tabulation nodes); between them the tabulated error
  // follows the direct sqrt(mse) / sigma of the two lift-gain models (the larger), within the
  // bilinear tabulation's error, stated here as 0.01 (measured: printed below).
  const auto rows = rows_of(read(data_file()));
  const AfcSchedule s = AfcSchedule::load("");
  for (const auto& r : rows) {
    AfcParams p;
    s.evaluate(r[0], r[1] * kDeg, p);
    EXPECT_LT(p.sd, 1e-6) << r[0] << ' ' << r[1];
  }
  const int n = static_cast<int>(rows.size());
  Eigen::MatrixXd x(n, 2);
  for (int i = 0; i < n; ++i) x.row(i) << rows[i][0], rows[i][1];
  std::vector<rs::actuators::Kriging> lift;
  for (int q = 0; q < 2; ++q) {
    Eigen::VectorXd y(n);
    for (int i = 0; i < n; ++i) y(i) = rows[i][2 + q];
    lift.push_back(rs::actuators::Kriging::fit(x, y));
  }
  std::mt19937 rng(777);
  std::uniform_real_distribution<double> um(0.1, 0.8), ua(-5.0, 15.0);
  double worst = 0.0, largest = 0.0;
  for (int t = 0; t < 2000; ++t) {
    const double m = um(rng), a = ua(rng);
    AfcParams p;
    s.evaluate(m, a * kDeg, p);
    double direct = 0.0;
    for (const auto& k : lift) {
      double mse = 0.0;
      k.predict(Eigen::Vector2d(m, a), &mse);
      direct = std::max(direct, std::sqrt(std::max(mse, 0.0) / k.process_variance()));
    }
    worst = std::max(worst, std::abs(p.sd - direct));
    largest = std::max(largest, direct);
  }
  EXPECT_LE(worst, 0.01);
  EXPECT_GT(largest, 10 * worst);  // the check is not vacuous: the error is far from 0 between points
  std::printf(
      "[ measured ] lift-gain standard error: up to %.3g of sigma between the points, tabulated "
      "within %.3g\n",
      largest, worst);
  AfcParams empty;
  AfcSchedule().evaluate(0.5, 0.0, empty);
  EXPECT_EQ(empty.sd, 0.0);
}

TEST(AfcSchedule, ClampsOutsideTheBox) {
  const AfcSchedule s = AfcSchedule::load("");
  AfcParams in, out;
  EXPECT_FALSE(s.evaluate(0.8, 15.0 * kDeg, in));  // corner: inside
  EXPECT_TRUE(s.evaluate(0.95, 15.0 * kDeg, out));
  EXPECT_EQ(in.K, out.K);
  EXPECT_TRUE(s.evaluate(0.8, 25.0 * kDeg, out));
  EXPECT_EQ(in.K, out.K);
  EXPECT_TRUE(s.evaluate(1.2, 40.0 * kDeg, out));
  EXPECT_EQ(in.K, out.K);
  s.evaluate(0.1, -5.0 * kDeg, in);
  EXPECT_TRUE(s.evaluate(0.05, -5.0 * kDeg, out));
  EXPECT_EQ(in.K, out.K);
  EXPECT_TRUE(s.evaluate(0.1, -90.0 * kDeg, out));
  EXPECT_EQ(in.K, out.K);
  EXPECT_TRUE(s.evaluate(NAN, -5.0 * kDeg, out));  // NaN: the lower edge, reported
  EXPECT_EQ(in.K, out.K);
  EXPECT_TRUE(s.evaluate(0.3, NAN, out));
  for (double k : out.K) EXPECT_TRUE(std::isfinite(k));
}

TEST(AfcSchedule, UserTableAnyColumnOrder) {
  const std::string text = small_table();
  // Reverse the column order of every non-comment line.
  std::istringstream in(text);
  std::ostringstream rev;
  std::string line;
  while (std::getline(in, line)) {
    if (line[0] == '#') {
      rev << line << '\n';
      continue;
    }
    std::vector<std::string> f;
    std::istringstream ls(line);
    std::string c;
    while (std::getline(ls, c, ',')) f.push_back(c);
    for (std::size_t i = f.size(); i-- > 0;) rev << f[i] << (i ? "," : "\n");
  }
  const AfcSchedule a = AfcSchedule::parse(text, "a.csv"), b = AfcSchedule::parse(rev.str(), "b.csv");
  EXPECT_EQ(a.training_points(), 9);
  EXPECT_FALSE(a.is_reconstruction());
  EXPECT_EQ(a.source(), "a.csv");
  AfcParams pa, pb;
  a.evaluate(0.33, 7.0 * kDeg, pa);
  b.evaluate(0.33, 7.0 * kDeg, pb);
  EXPECT_EQ(pa.K, pb.K);
  EXPECT_EQ(pa.tau, pb.tau);
  // Training points on the grid nodes: exact; tau (1 + q + m) interpolated in ln, positive.
  a.evaluate(0.4, 5.0 * kDeg, pa);
  for (int q = 0; q < 6; ++q) {
    EXPECT_NEAR(pa.K[q], (q + 1) * 1.45, 1e-9);
    EXPECT_NEAR(pa.tau[q], 1.4 + q, 1e-9);
  }
  // A file on disk.
  const auto path = rs::test::scratch_path("afc.csv");
  std::ofstream(path) << text;
  EXPECT_EQ(AfcSchedule::load(path.string()).training_points(), 9);
}

TEST(AfcSchedule, TableAtOneAngleOfAttack) {
  // All points at alpha = 2 deg: a schedule in M alone; any other alpha is clamped to 2 deg.
  std::ostringstream os;
  os << kHeader << '\n';
  for (double m : {0.2, 0.35, 0.5, 0.65}) {
    os << m << ",2";
    for (int q = 0; q < 6; ++q) os << ',' << 10.0 * (q + 1) * m * m;
    for (int q = 0; q < 6; ++q) os << ',' << 2.0 + m;
    os << '\n';
  }
  const AfcSchedule s = AfcSchedule::parse(os.str(), "one.csv");
  AfcParams a, b;
  EXPECT_FALSE(s.evaluate(0.35, 2.0 * kDeg, a));
  EXPECT_NEAR(a.K[0], 10.0 * 0.35 * 0.35, 1e-9);
  EXPECT_NEAR(a.tau[3], 2.35, 1e-9);
  EXPECT_TRUE(s.evaluate(0.35, 7.0 * kDeg, b));
  EXPECT_EQ(a.K, b.K);
  EXPECT_FALSE(s.evaluate(0.42, 2.0 * kDeg, a));
  EXPECT_NEAR(a.K[0], 10.0 * 0.42 * 0.42, 0.01 * 10.0 * 0.42 * 0.42);
}

TEST(AfcSchedule, BadTablesNameFileLineAndColumn) {
  const std::string good = small_table();  // line 1 comment, line 2 header, rows from line 3
  auto replace_line = [&](int lineno, const std::string& with) {
    std::istringstream in(good);
    std::ostringstream os;
    std::string line;
    for (int i = 1; std::getline(in, line); ++i) os << (i == lineno ? with : line) << '\n';
    return os.str();
  };
  const std::string row4 = "0.2,5,1,2,3,4,5,6,1,2,3,4,5,6";
  EXPECT_EQ(parse_error(replace_line(4, "0.2,5,abc,2,3,4,5,6,1,2,3,4,5,6")),
            "t.csv:4: column 'K_l_ss': 'abc' is not a finite number");
  EXPECT_EQ(parse_error(replace_line(4, "0.2,5,1,2,3,4,5,6,1,2,3,4,5,")),
            "t.csv:4: column 'tau_d_ps': '' is not a finite number");
  EXPECT_EQ(parse_error(replace_line(4, "0.2,5,1,2,3,4,5,6,1,2,3,inf,5,6")),
            "t.csv:4: column 'tau_m_ps': 'inf' is not a finite number");
  EXPECT_EQ(parse_error(replace_line(4, "0.2,5,1,2,3,4,5,6,1,2,-3,4,5,6")),
            "t.csv:4: column 'tau_m_ss': time constants must be > 0, got -3");
  EXPECT_EQ(parse_error(replace_line(4, "0.2,5,1,2,3,4,5,6,1,0,3,4,5,6")),
            "t.csv:4: column 'tau_l_ps': time constants must be > 0, got 0");
  EXPECT_EQ(parse_error(replace_line(4, "0,5,1,2,3,4,5,6,1,2,3,4,5,6")),
            "t.csv:4: column 'mach': must be in (0, 1), got 0");
  EXPECT_EQ(parse_error(replace_line(4, "0.2,5,1,2,3,4,5,6,1,2,3,4,5")),
            "t.csv:4: column 'tau_d_ps': missing (the row has 13 fields, the header 14)");
  EXPECT_EQ(parse_error(replace_line(4, row4 + ",7")), "t.csv:4: the row has 15 fields, the header 14");
  EXPECT_EQ(parse_error(replace_line(4, "0.2,0,1,2,3,4,5,6,1,2,3,4,5,6")),
            "t.csv:4: columns 'mach', 'alpha_deg': training point (0.2, 0) repeats line 3");
  std::string h = kHeader;
  EXPECT_EQ(parse_error(replace_line(2, h.substr(0, h.rfind(',')))),
            "t.csv:2: column 'tau_d_ps': missing from the header");
  EXPECT_EQ(parse_error(replace_line(2, h + ",K_x_ss")),
            "t.csv:2: column 'K_x_ss': unknown column (expected mach, alpha_deg, K_<l|m|d>_<ss|ps>, "
            "tau_<l|m|d>_<ss|ps>)");
  EXPECT_EQ(parse_error(replace_line(2, "mach,mach" + h.substr(4))),
            "t.csv:2: column 'mach': appears twice in the header");
  EXPECT_EQ(
      parse_error(std::string("# only\n") + kHeader + "\n" + row4 + "\n0.3,5,1,2,3,4,5,6,1,2,3,4,5,6\n"),
      "t.csv:4: 2 training points after the header of line 2; at least 3 are needed");
  EXPECT_EQ(parse_error("# nothing\n\n"), "t.csv:2: no header line (expected mach,...)");
  EXPECT_THROW(AfcSchedule::load("/nonexistent/afc.csv"), rs::ConfigError);
  // Blank lines, comments, CRLF and spaces are fine.
  std::string crlf;
  for (char c : good) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  EXPECT_EQ(AfcSchedule::parse("\n# x\n" + crlf + "\n  \n", "c.csv").training_points(), 9);
}

TEST(AfcSchedule, CopyMoveAndEmpty) {
  const AfcSchedule s = AfcSchedule::parse(small_table(), "a.csv");
  AfcSchedule c = s;
  AfcParams p, q;
  s.evaluate(0.3, 0.1, p);
  c.evaluate(0.3, 0.1, q);
  EXPECT_EQ(p.K, q.K);
  AfcSchedule m = std::move(c);
  m.evaluate(0.3, 0.1, q);
  EXPECT_EQ(p.K, q.K);
  EXPECT_EQ(m.source(), "a.csv");
  c = m;  // assign to the moved-from object
  c.evaluate(0.3, 0.1, q);
  EXPECT_EQ(p.K, q.K);
  // Default-constructed: no table, no effect (K = 0, tau = 1), nothing clamped.
  const AfcSchedule e;
  EXPECT_EQ(e.training_points(), 0);
  EXPECT_FALSE(e.evaluate(0.3, 0.1, q));
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(q.K[k], 0.0);
    EXPECT_EQ(q.tau[k], 1.0);
  }
}

}  // namespace

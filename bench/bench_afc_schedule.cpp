// bench_afc_schedule: the jets' ROM schedule (engine/actuators/afc_schedule.hpp), which the ODE
// right-hand side queries at every actuated station, against the Kriging predictors it tabulates.
// AfcSchedule::evaluate (a bilinear look-up of the twelve parameters on the precomputed (M, alpha)
// grid) is timed against twelve direct Kriging::predict calls (seed 3.21-3.22), fitted as the schedule
// fits them (the time constants in ln) to the same training points of the built-in table
// (data/afc_rom_reconstructed.csv, run from the repository root), at the same 4,096 random (M, alpha). Best
// of N samples (--repeat N, default 7), the two alternating; the ratio is measured in the same run. Not a
// test (speed belongs here, issue 12).
#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "engine/actuators/afc_schedule.hpp"
#include "engine/actuators/kriging.hpp"
#include "engine/config/input_file.hpp"
#include "engine/config/named_csv.hpp"
#include "rotorsweep/version.hpp"

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr int kColumns = 14;  // mach, alpha_deg, then the twelve parameters

// The table's columns in the header's names (docs/afc_rom_table.md), read by the engine's CSV reader.
const std::vector<std::string_view> kNames = {"mach",     "alpha_deg", "K_l_ss",   "K_l_ps",   "K_m_ss",
                                              "K_m_ps",   "K_d_ss",    "K_d_ps",   "tau_l_ss", "tau_l_ps",
                                              "tau_m_ss", "tau_m_ps",  "tau_d_ss", "tau_d_ps"};

}  // namespace

int main(int argc, char** argv) {
  int repeat = 7;
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--repeat") == 0 && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
  const std::string table = "data/afc_rom_reconstructed.csv";
  std::vector<std::vector<double>> rows;
  try {
    rows = rs::read_named_csv(rs::read_input_file(table, rs::kMaxTableFileBytes, "AFC ROM table"), table,
                              kNames, "mach, alpha_deg, K_<l|m|d>_<ss|ps>, tau_<l|m|d>_<ss|ps>")
               .rows;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_afc_schedule: %s (run from the repository root)\n", e.what());
    return 1;
  }
  const int n = static_cast<int>(rows.size());
  Eigen::MatrixXd x(n, 2);
  for (int i = 0; i < n; ++i) x.row(i) << rows[i][0], rows[i][1];
  std::vector<rs::actuators::Kriging> models;
  // As the schedule fits them: the gains as they are, the time constants in ln (afc_schedule.cpp).
  for (int c = 2; c < kColumns; ++c) {
    Eigen::VectorXd y(n);
    for (int i = 0; i < n; ++i) y[i] = c < 8 ? rows[i][c] : std::log(rows[i][c]);
    models.push_back(rs::actuators::Kriging::fit(x, y));
  }
  const rs::actuators::AfcSchedule schedule = rs::actuators::AfcSchedule::load("");

  // Queries inside the training box (M 0.1-0.8, alpha -5 to 15 deg): no clamping on either side.
  std::vector<double> m(4096), a(4096);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> um(0.1, 0.8), ua(-5.0, 15.0);
  for (std::size_t i = 0; i < m.size(); ++i) m[i] = um(rng), a[i] = ua(rng);

  double sink = 0.0;
  auto time_schedule = [&] {
    rs::actuators::AfcParams p;
    const auto t0 = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < m.size(); ++i) {
      schedule.evaluate(m[i], a[i] * kDeg, p);
      sink += p.K[1];
    }
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  auto time_kriging = [&] {
    Eigen::VectorXd q(2);
    const auto t0 = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < m.size(); ++i) {
      q << m[i], a[i];
      for (int c = 0; c < 12; ++c) {
        const double v = models[c].predict(q);
        sink += c < 6 ? v : std::exp(v);
      }
    }
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  double tab = 1e300, direct = 1e300;
  for (int k = 0; k < repeat; ++k) {
    tab = std::min(tab, time_schedule());
    direct = std::min(direct, time_kriging());
  }
  const double per = 1e9 / static_cast<double>(m.size());
  std::printf("bench_afc_schedule: built-in table, %d training points (engine built from git %s)\n", n,
              rs::kGitRevision);
  std::printf(
      "afc schedule: evaluate %.1f ns per query (12 parameters), direct Kriging %.1f ns, ratio %.1fx "
      "(checksum %.6g)\n",
      tab * per, direct * per, direct / tab, sink);
  return 0;
}

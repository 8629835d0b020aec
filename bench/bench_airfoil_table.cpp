// bench_airfoil_table: what an airfoil table (aero.airfoil_table, engine/aero/static_airfoil.hpp)
// costs the section model per station and right-hand side, in the same run:
//  - one 2-D lookup, located (C81Coefficient::locate: one Hermite basis for the four Mach columns)
//    against the reference it is tested against (C81Coefficient::reference, a basis per column);
//  - the table's work per station: its linear part once plus the ONERA deficits (what the engine does
//    since the linear part is passed in SectionInputs::linear), against the pattern before it (the
//    linear part looked up on each of the three passes, each deficit located alone) and against the
//    seed's closed-form deficits (4.24-4.26) that run without a table.
// The table has scripts/make_c81_table.py's grids (20 Mach numbers 0-0.95; 96 angles, 0.5 deg over
// +-20 deg) and smooth values with a stall break; the stations' (alpha, M) are of a rotor at mu = 0.3.
// Best of N samples (--repeat N, default 7), the variants alternating. Not a test.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <vector>

#include "engine/aero/c81_table.hpp"
#include "engine/aero/onera_stall.hpp"
#include "engine/aero/static_airfoil.hpp"
#include "engine/config/case_config.hpp"
#include "rotorsweep/version.hpp"

namespace {

constexpr double kRad = 3.141592653589793 / 180.0;

rs::aero::C81Coefficient coefficient(const std::vector<double>& mach, const std::vector<double>& alpha,
                                     double (*f)(double, double)) {
  std::vector<double> v;
  for (double a : alpha)
    for (double m : mach) v.push_back(f(a, m));
  return {mach, alpha, v};
}

double lift(double a, double m) {
  const double acr = 15.0 * (1.0 - m * m), s = 0.11 / std::sqrt(1.0 - std::min(m, 0.95) * std::min(m, 0.95));
  return s * a - (std::abs(a) > acr ? 0.06 * (std::abs(a) - acr) * (a > 0 ? 1 : -1) : 0.0);
}
double drag(double a, double m) {
  return 0.008 + 0.01 * m + 1e-4 * a * a;
}
double moment(double a, double m) {
  return -0.012 - 0.01 * m - (std::abs(a) > 14.0 ? 0.004 * (std::abs(a) - 14.0) : 0.0);
}

struct Stations {
  std::vector<double> mach, alpha_l, alpha_md;
};

Stations rotor_stations(int n) {
  std::mt19937_64 rng(2021);
  std::uniform_real_distribution<double> psi(0.0, 2 * 3.141592653589793), r(0.2, 1.0);
  Stations s;
  for (int i = 0; i < n; ++i) {
    const double p = psi(rng), x = r(rng);
    s.mach.push_back(0.64 * std::max(0.08, x + 0.3 * std::sin(p)));
    const double a = (9.0 - 4.7 * std::sin(p) - 8.0 * (x - 0.75)) * kRad;
    s.alpha_l.push_back(a);
    s.alpha_md.push_back(a - 0.5 * kRad);
  }
  return s;
}

template <class F>
double best_of(int repeat, long calls, F&& f) {
  double best = 1e300;
  for (int k = 0; k < repeat; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    for (long c = 0; c < calls; ++c) f();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 7;
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--repeat") == 0 && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
  std::vector<double> mach, alpha{-90, -60, -40, -30, -25};
  for (int i = 0; i < 20; ++i) mach.push_back(0.05 * i);
  for (int k = -40; k <= 40; ++k) alpha.push_back(0.5 * k);
  for (double a : {25.0, 30.0, 40.0, 60.0, 90.0}) alpha.push_back(a);
  rs::aero::C81Table t;
  t.title = "bench";
  t.cl = coefficient(mach, alpha, lift);
  t.cd = coefficient(mach, alpha, drag);
  t.cm = coefficient(mach, alpha, moment);
  const rs::aero::StaticAirfoil af(t, -2.0, 2.0, "bench");
  const rs::CaseConfig cfg;
  const rs::aero::OneraParams onera{
      cfg.aero.onera_a0, cfg.aero.onera_a2,       cfg.aero.onera_r0,         cfg.aero.onera_r2,
      cfg.aero.onera_e2, cfg.aero.onera_tau_lift, cfg.aero.onera_tau_moment, cfg.aero.alpha_critical_deg};
  const int n = 19 * 64;
  const Stations s = rotor_stations(n);
  volatile double sink = 0.0;

  auto located = [&] {
    double acc = 0.0;
    for (int i = 0; i < n; ++i) acc += af.table().cl(s.alpha_l[i] / kRad, s.mach[i]);
    sink = sink + acc;
  };
  auto reference = [&] {
    double acc = 0.0;
    for (int i = 0; i < n; ++i) acc += af.table().cl.reference(s.alpha_l[i] / kRad, s.mach[i]);
    sink = sink + acc;
  };
  // Per station and right-hand side: the engine's pattern, the one before it, the closed forms.
  auto now = [&] {
    double acc = 0.0;
    for (int i = 0; i < n; ++i) {
      const rs::aero::StaticLinear lin = af.linear(s.mach[i]);
      const auto d = af.deficit(s.mach[i], lin.slope, s.alpha_l[i], s.alpha_md[i], lin);
      acc += d.dcl + d.dcm + d.dcd + lin.cl0 + lin.cm0 + lin.polar(s.alpha_l[i]);
    }
    sink = sink + acc;
  };
  auto before = [&] {
    double acc = 0.0;
    for (int i = 0; i < n; ++i) {
      const double M = s.mach[i], al = s.alpha_l[i], am = s.alpha_md[i];
      const double slope = af.linear(M).slope;                    // the RFA's lift-slope scaling
      const rs::aero::StaticLinear out = af.linear(M);            // the outputs' static parts
      const rs::aero::StaticLinear lin = af.linear(M);            // the deficits' linear part
      acc += slope * al + lin.cl0 - t.cl.reference(al / kRad, M)  // the deficits, one by one
             + lin.cm0 - t.cm.reference(am / kRad, M) + lin.polar(am) - t.cd.reference(am / kRad, M);
      acc += out.cl0 + out.cm0 + out.polar(al);
    }
    sink = sink + acc;
  };
  auto closed = [&] {
    double acc = 0.0;
    for (int i = 0; i < n; ++i) {
      const auto d = rs::aero::stall_deficit(onera, s.mach[i], s.alpha_l[i], s.alpha_md[i]);
      acc += d.dcl + d.dcm + d.dcd;
    }
    sink = sink + acc;
  };

  long calls = 4;
  while (best_of(1, calls, before) < 0.02 && calls < (1L << 24)) calls *= 2;
  double t_loc = 1e300, t_ref = 1e300, t_now = 1e300, t_before = 1e300, t_closed = 1e300;
  for (int k = 0; k < repeat; ++k) {
    t_ref = std::min(t_ref, best_of(1, calls, reference));
    t_loc = std::min(t_loc, best_of(1, calls, located));
    t_before = std::min(t_before, best_of(1, calls, before));
    t_now = std::min(t_now, best_of(1, calls, now));
    t_closed = std::min(t_closed, best_of(1, calls, closed));
  }
  const double per = 1e9 / (static_cast<double>(calls) * n);
  std::printf(
      "bench_airfoil_table: %zu Mach x %zu alpha nodes per coefficient, %d stations (engine built from git "
      "%s)\n",
      mach.size(), alpha.size(), n, rs::kGitRevision);
  std::printf("airfoil table 2-D lookup: reference %.1f ns, located %.1f ns, speedup %.2fx\n", t_ref * per,
              t_loc * per, t_ref / t_loc);
  std::printf(
      "airfoil table per station and RHS: before %.1f ns, now %.1f ns (%.2fx faster); the closed forms "
      "without a table %.1f ns (the table costs %.1f ns more)\n",
      t_before * per, t_now * per, t_before / t_now, t_closed * per, (t_now - t_closed) * per);
  return sink == 12345.0;
}

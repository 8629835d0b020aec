// `rotorsweep modes`: the uncoupled rotating blade modes (seed app. C) of a case configuration, and
// their fan plot over rotor speed.
#include <cstdio>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/config/case_config.hpp"
#include "engine/structure/blade_modes.hpp"
#include "sweeps/cli/commands.hpp"
#if __has_include("engine/config/config_loader.hpp")
#include "engine/config/config_loader.hpp"
#define RS_HAVE_CONFIG_LOADER 1
#endif

namespace rs::cli {
namespace {

namespace st = rs::structure;

struct ModesArgs {
  std::string file;
  std::vector<std::string> sets;
  bool json = false;
  bool omega_sweep = false;
};

rs::CaseConfig load(const ModesArgs& a) {
#ifdef RS_HAVE_CONFIG_LOADER
  rs::CaseConfig cfg = rs::load_case_config(a.file, a.sets);
  for (const auto& w : rs::config_warnings(cfg)) std::cerr << "rotorsweep: warning: " << w << '\n';
  return cfg;
#else
  if (!a.file.empty() || !a.sets.empty())
    throw Exit(2, "modes: configuration files and --set need the config loader, which is not built yet");
  return rs::CaseConfig{};
#endif
}

std::string g15(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.15g", v);
  return buf;
}

std::string json_array(const std::vector<double>& v, double scale = 1.0) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + g15(v[i] * scale);
  return s + "]";
}

std::vector<double> freqs(const st::ModeSet& m) {
  std::vector<double> f;
  for (int j = 0; j < m.count(); ++j) f.push_back(m.frequency(j));
  return f;
}

// Frequencies are per nominal rev; rad/s multiplies by the rotor's Omega.
std::string json_freqs(const std::vector<double>& flap, const std::vector<double>& lag,
                       const std::vector<double>& torsion, double omega) {
  return "\"flap\": " + json_array(flap) + ", \"lag\": " + json_array(lag) +
         ", \"torsion\": " + json_array(torsion) + ", \"flap_rad_s\": " + json_array(flap, omega) +
         ", \"lag_rad_s\": " + json_array(lag, omega) + ", \"torsion_rad_s\": " + json_array(torsion, omega);
}

void print_modes(const rs::CaseConfig& cfg, const st::BladeModeInput& in, bool json) {
  const st::BladeModes m = st::compute_blade_modes(in);
  const double om = cfg.rotor.omega;
  const auto fl = freqs(m.flap), lg = freqs(m.lag), to = freqs(m.torsion);
  if (json) {
    std::cout << "{" << json_freqs(fl, lg, to, om) << ", \"stiffness\": {\"flap\": " << g15(m.flap_stiffness)
              << ", \"lag\": " << g15(m.lag_stiffness) << ", \"torsion\": " << g15(m.torsion_stiffness)
              << "}, \"omega_rad_s\": " << g15(om) << ", \"root_offset\": " << g15(in.root_offset)
              << ", \"ritz_functions\": " << in.ritz_functions << "}\n";
    return;
  }
  const char* blade = in.distribution && in.mass ? "hingeless blade with stiffness and mass tables"
                      : in.distribution          ? "hingeless blade with a stiffness table"
                      : in.mass                  ? "hingeless blade with a mass table"
                                                 : "uniform hingeless blade";
  std::printf("Uncoupled rotating blade modes (%s, seed app. C)\n", blade);
  if (in.mass)
    std::printf("  blade mass %.6g m0 R (uniform blade: %.6g)\n", in.mass->total(), 1.0 - in.root_offset);
  std::printf("  e/R = %g, Omega = %g rad/s, k_m/R = %.6g, %d Ritz functions\n\n", in.root_offset, om,
              std::sqrt(in.km_sq), in.ritz_functions);
  std::printf("  %-8s %4s %12s %12s\n", "mode", "", "/rev", "rad/s");
  auto rows = [&](const char* name, const std::vector<double>& f) {
    for (std::size_t j = 0; j < f.size(); ++j)
      std::printf("  %-8s %4zu %12.6f %12.4f\n", name, j + 1, f[j], f[j] * om);
  };
  rows("flap", fl);
  rows("lag", lg);
  rows("torsion", to);
  std::printf("\n  stiffness (nondimensional, / m0 Omega^2 R^4)\n");
  std::printf("  EI flap  %.8g\n  EI lag   %.8g\n  GJ       %.8g\n", m.flap_stiffness, m.lag_stiffness,
              m.torsion_stiffness);
}

void print_fan(const rs::CaseConfig& cfg, const st::BladeModeInput& in, bool json) {
  std::vector<double> ratios;
  for (int k = 0; k <= 12; ++k) ratios.push_back(0.1 * k);
  const auto fan = st::fan_plot(in, ratios);
  const double om = cfg.rotor.omega;
  if (json) {
    std::cout << "[";
    for (std::size_t k = 0; k < fan.size(); ++k)
      std::cout << (k ? ",\n " : "") << "{\"omega_ratio\": " << g15(fan[k].omega_ratio) << ", "
                << json_freqs(fan[k].flap, fan[k].lag, fan[k].torsion, om) << "}";
    std::cout << "]\n";
    return;
  }
  std::printf("Fan plot: fixed dimensional stiffness, frequencies in units of nominal Omega = %g rad/s\n",
              om);
  std::printf("%-9s", "Om/Om_n");
  for (std::size_t j = 0; j < fan[0].flap.size(); ++j) std::printf("   flap%zu", j + 1);
  for (std::size_t j = 0; j < fan[0].lag.size(); ++j) std::printf("    lag%zu", j + 1);
  for (std::size_t j = 0; j < fan[0].torsion.size(); ++j) std::printf("   tors%zu", j + 1);
  std::printf("   (then rad/s)\n");
  for (const auto& p : fan) {
    std::printf("%-9.2f", p.omega_ratio);
    for (const auto* v : {&p.flap, &p.lag, &p.torsion})
      for (double f : *v) std::printf(" %7.4f", f);
    std::printf("  |");
    for (const auto* v : {&p.flap, &p.lag, &p.torsion})
      for (double f : *v) std::printf(" %7.2f", f * om);
    std::printf("\n");
  }
}

}  // namespace

void register_modes_command(CLI::App& app) {
  auto args = std::make_shared<ModesArgs>();
  auto* sub = app.add_subcommand("modes", "Uncoupled rotating flap, lag and torsion modes of the blade");
  sub->add_option("file", args->file, "case configuration file (TOML)");
  sub->add_option("--set", args->sets, "override a configuration key: key=value (repeatable)")
      ->allow_extra_args(false);
  sub->add_flag("--json", args->json, "print JSON only");
  sub->add_flag("--omega-sweep", args->omega_sweep,
                "fan plot: Omega/Omega_nom from 0 to 1.2 in steps of 0.1");
  sub->callback([args] {
    const rs::CaseConfig cfg = load(*args);
    st::BladeModeInput in;
    try {
      in = st::blade_mode_input(cfg);
      if (args->omega_sweep)
        print_fan(cfg, in, args->json);
      else
        print_modes(cfg, in, args->json);
    } catch (const std::invalid_argument& e) {
      throw Exit(2, std::string("modes: ") + e.what());
    }
  });
}

}  // namespace rs::cli

// `rotorsweep section`: the 2-D section model alone on a prescribed motion (engine/aero/
// section_driver.hpp), CSV or JSON on stdout.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "engine/aero/section_driver.hpp"
#include "engine/config/config_error.hpp"
#include "sweeps/cli/commands.hpp"

namespace rs::cli {
namespace {

struct SectionOptions {
  std::string motion = "pitch", model = "leishman_nguyen", table, airfoil;
  double mean_deg = 0.0, amp_deg = NAN, k = NAN, mach = NAN, length = 20.0;
  double fit_min_deg = rs::AeroConfig{}.airfoil_fit_min_deg,
         fit_max_deg = rs::AeroConfig{}.airfoil_fit_max_deg;
  int cycles = 3;
  bool json = false, no_stall = false, quasi_steady = false;
};

void print_json_array(const char* name, const std::vector<double>& v, bool last) {
  std::printf("  \"%s\": [", name);
  for (std::size_t i = 0; i < v.size(); ++i) std::printf("%s%.10g", i ? ", " : "", v[i]);
  std::printf("]%s\n", last ? "" : ",");
}

void run(const SectionOptions& o) {
  rs::aero::SectionRun r;
  if (o.motion == "pitch") {
    r.motion = rs::aero::SectionMotion::pitch;
  } else if (o.motion == "plunge") {
    r.motion = rs::aero::SectionMotion::plunge;
  } else if (o.motion == "step") {
    r.motion = rs::aero::SectionMotion::step;
  } else {
    throw Exit(2, "section: --motion must be pitch, plunge or step, not '" + o.motion + "'");
  }
  if (std::isnan(o.amp_deg)) throw Exit(2, "section: --amp-deg is required");
  if (std::isnan(o.mach)) throw Exit(2, "section: --mach is required");
  if (r.motion != rs::aero::SectionMotion::step && std::isnan(o.k))
    throw Exit(2, "section: --k is required for --motion " + o.motion);
  r.mean_deg = o.mean_deg;
  r.amp_deg = o.amp_deg;
  r.k = std::isnan(o.k) ? 0.0 : o.k;
  r.mach = o.mach;
  r.cycles = o.cycles;
  r.length = o.length;
  if (const auto msg = rs::aero::validate(r); !msg.empty()) throw Exit(2, "section: " + msg);

  rs::AeroConfig cfg;
  if (o.model == "jones") {
    cfg.indicial = rs::IndicialSet::jones;
  } else if (o.model != "leishman_nguyen") {
    throw Exit(2, "section: --model must be leishman_nguyen or jones, not '" + o.model + "'");
  }
  cfg.rfa_table = o.table;
  cfg.airfoil_table = o.airfoil;
  cfg.airfoil_fit_min_deg = o.fit_min_deg;
  cfg.airfoil_fit_max_deg = o.fit_max_deg;
  if (!(o.fit_min_deg < o.fit_max_deg))
    throw Exit(2, "section: --airfoil-fit-min-deg must be below --airfoil-fit-max-deg");
  cfg.dynamic_stall = !o.no_stall;
  // The standalone section keeps every indicial lag as a state (the rotor case folds the fast
  // non-circulatory ones into apparent mass; --quasi-steady-noncirculatory does the same here).
  cfg.quasi_steady_noncirculatory = o.quasi_steady;
  rs::aero::SectionHistory h;
  try {
    h = rs::aero::run_section(cfg, r);
  } catch (const rs::ConfigError& e) {
    throw Exit(2, std::string("section: ") + e.what());
  }
  if (o.json) {
    std::printf("{\n");
    print_json_array("s", h.s, false);
    print_json_array("alpha_deg", h.alpha_deg, false);
    print_json_array("cl", h.cl, false);
    print_json_array("cm", h.cm, false);
    print_json_array("cd", h.cd, true);
    std::printf("}\n");
  } else {
    std::printf("s,alpha_deg,cl,cm,cd\n");
    for (std::size_t i = 0; i < h.s.size(); ++i)
      std::printf("%.10g,%.10g,%.10g,%.10g,%.10g\n", h.s[i], h.alpha_deg[i], h.cl[i], h.cm[i], h.cd[i]);
  }
  std::fflush(stdout);
}

}  // namespace

void register_section_command(CLI::App& app) {
  auto opt = std::make_shared<SectionOptions>();
  auto* sub = app.add_subcommand(
      "section",
      "2-D section aerodynamics (RFA + ONERA stall) on a prescribed motion at constant speed; "
      "prints s,alpha_deg,cl,cm,cd (s = reduced time in semichords)");
  sub->add_option("--motion", opt->motion, "pitch (about c/4), plunge, or step (of W0)")
      ->capture_default_str();
  sub->add_option("--mean-deg", opt->mean_deg, "mean angle of attack, deg")->capture_default_str();
  sub->add_option("--amp-deg", opt->amp_deg,
                  "amplitude, deg (plunge: equivalent angle hdot_max/U; step: size of the step)");
  sub->add_option("--k", opt->k, "reduced frequency omega b / U (pitch, plunge)");
  sub->add_option("--mach", opt->mach, "Mach number, [0, 1)");
  sub->add_option("--cycles", opt->cycles, "cycles to run (pitch, plunge)")->capture_default_str();
  sub->add_option("--length", opt->length, "semichords after the step (step)")->capture_default_str();
  sub->add_option("--model", opt->model, "leishman_nguyen or jones")->capture_default_str();
  sub->add_option("--rfa-table", opt->table, "CSV table of RFA coefficients (docs/rfa_table.md)");
  sub->add_option(
      "--airfoil-table", opt->airfoil,
      "C81 table of static C_l, C_d, C_m (docs/airfoil_table.md): lift slope, polar and stall from it");
  sub->add_option("--airfoil-fit-min-deg", opt->fit_min_deg,
                  "lower end of the alpha window of the table's linear part (aero.airfoil_fit_min_deg)")
      ->capture_default_str();
  sub->add_option("--airfoil-fit-max-deg", opt->fit_max_deg,
                  "upper end of that window (aero.airfoil_fit_max_deg)")
      ->capture_default_str();
  sub->add_flag("--no-stall", opt->no_stall, "switch the ONERA dynamic-stall model off");
  sub->add_flag("--quasi-steady-noncirculatory", opt->quasi_steady,
                "fold the fast non-circulatory lags into apparent mass, as the rotor case does");
  sub->add_flag("--json", opt->json, "JSON object of arrays instead of CSV");
  sub->callback([opt] { run(*opt); });
}

}  // namespace rs::cli

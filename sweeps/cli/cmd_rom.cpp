// `rotorsweep rom prml|fit|eval`: the pulsed-jet ROM's training signal (engine/actuators/prml.hpp),
// its identification from time histories (process_fit.hpp) and its response at one flow condition
// (afc_rom_standalone.hpp with the schedule of afc_schedule.hpp). File layouts: docs/rom.md.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/actuators/afc_rom_standalone.hpp"
#include "engine/actuators/afc_schedule.hpp"
#include "engine/actuators/afc_signal.hpp"
#include "engine/actuators/prml.hpp"
#include "engine/actuators/process_fit.hpp"
#include "engine/config/config_error.hpp"
#include "sweeps/cli/commands.hpp"

namespace rs::cli {
namespace {

namespace ra = rs::actuators;

std::string g10(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

// The whole text at once: to `path` through a temporary file renamed into place (a failure leaves
// nothing half-written), or to stdout when path is empty.
void write_output(const std::string& path, const std::string& text, const char* cmd) {
  if (path.empty()) {
    std::fwrite(text.data(), 1, text.size(), stdout);
    std::fflush(stdout);
    return;
  }
  const std::string tmp = path + ".tmp";
  {
    std::ofstream os(tmp, std::ios::binary);
    if (!os) throw Exit(2, std::string(cmd) + ": cannot write '" + tmp + "'");
    os << text;
    os.close();
    if (!os) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw Exit(2, std::string(cmd) + ": writing '" + tmp + "' failed");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw Exit(2, std::string(cmd) + ": cannot write '" + path + "'");
  }
}

bool finite(double v) {
  return std::isfinite(v);
}

// ---------------------------------------------------------------------------------------------- prml

struct PrmlOptions {
  int stages = 3;
  double clock_per_rev = ra::kPrmlDefaultClockPerRev, samples_per_rev = 360.0, revs = NAN, omega = NAN;
  std::string out;
};

void run_prml(const PrmlOptions& o) {
  if (o.stages < ra::kPrmlMinStages || o.stages > ra::kPrmlMaxStages)
    throw Exit(2, "rom prml: --stages must be " + std::to_string(ra::kPrmlMinStages) + " to " +
                      std::to_string(ra::kPrmlMaxStages) + ", not " + std::to_string(o.stages));
  if (!(o.clock_per_rev > 0) || !finite(o.clock_per_rev))
    throw Exit(2, "rom prml: --clock-per-rev must be > 0, not " + g10(o.clock_per_rev));
  if (!(o.samples_per_rev > 0) || !finite(o.samples_per_rev))
    throw Exit(2, "rom prml: --samples-per-rev must be > 0, not " + g10(o.samples_per_rev));
  if (!std::isnan(o.omega) && (!(o.omega > 0) || !finite(o.omega)))
    throw Exit(2, "rom prml: --omega must be > 0 (rad/s), not " + g10(o.omega));
  const auto levels = ra::prml_levels(ra::prml_feedback(o.stages));
  // Default: one period of the sequence.
  const double revs = std::isnan(o.revs) ? static_cast<double>(levels.size()) / o.clock_per_rev : o.revs;
  if (!(revs >= 0) || !finite(revs) || revs * o.samples_per_rev > 1e8)
    throw Exit(2, "rom prml: --revs must be >= 0 and give at most 1e8 samples, not " + g10(revs));
  const auto u = ra::prml_signal(levels, o.clock_per_rev, o.samples_per_rev, revs);
  const bool with_time = !std::isnan(o.omega);
  std::string text = with_time ? "psi_deg,time,level\n" : "psi_deg,level\n";
  for (std::size_t i = 0; i < u.size(); ++i) {
    const double rev = static_cast<double>(i) / o.samples_per_rev;
    text.append(g10(360.0 * rev)).append(",");
    if (with_time) text.append(g10(2.0 * std::numbers::pi * rev / o.omega)).append(",");
    text.append(std::to_string(u[i])).append("\n");
  }
  write_output(o.out, text, "rom prml");
}

// ----------------------------------------------------------------------------------------------- fit

struct FitOptions {
  std::vector<std::string> files;
  double mach = NAN, alpha_deg = NAN, tau_min = 0.0, tau_max = 0.0;
  int grid = 40;
  std::string out;
};

void run_fit(const FitOptions& o) {
  if (!std::isnan(o.mach) && !(o.mach >= 0 && o.mach < 1))
    throw Exit(2, "rom fit: --mach must be >= 0 and < 1, not " + g10(o.mach));
  if (!std::isnan(o.alpha_deg) && !finite(o.alpha_deg)) throw Exit(2, "rom fit: --alpha-deg must be finite");
  if (o.tau_min < 0 || o.tau_max < 0 || !finite(o.tau_min) || !finite(o.tau_max))
    throw Exit(2, "rom fit: --tau-min and --tau-max must be >= 0 (0: automatic)");
  if (o.grid < 3 || o.grid > 400)
    throw Exit(2, "rom fit: --grid must be 3 to 400, not " + std::to_string(o.grid));
  std::string comments =
      "# rotorsweep rom fit: process models K / (1 + tau s) identified from time histories\n"
      "# Units: mach [-], alpha_deg [deg], K_* [m/s] (steady dC = K u / U), tau_* [semichords].\n";
  std::string rows;
  std::string summary;
  std::vector<std::string> warnings;
  for (const auto& file : o.files) {
    const ra::AfcHistory h = ra::read_afc_history(file);
    const double mach = std::isnan(o.mach) ? h.mach : o.mach;
    const double alpha = std::isnan(o.alpha_deg) ? h.alpha_deg : o.alpha_deg;
    if (std::isnan(o.mach) && !h.has_mach)
      throw Exit(2, "rom fit: " + file + ": no Mach number: put '# mach = M' in the file or give --mach");
    if (std::isnan(o.alpha_deg) && !h.has_alpha)
      throw Exit(2, "rom fit: " + file +
                        ": no angle of attack: put '# alpha_deg = A' in the file or give --alpha-deg");
    ra::ProcessFitOptions fo;
    fo.tau_min = o.tau_min;
    fo.tau_max = o.tau_max;
    fo.grid = o.grid;
    const ra::ProcessFit fit = ra::fit_process_models(h, fo);
    rows.append(ra::afc_table_row(mach, alpha, fit.params)).append("\n");
    std::ostringstream line;
    line << file << ": mach " << g10(mach) << ", alpha_deg " << g10(alpha) << ", " << h.s.size()
         << " samples; rms residual / rms of dC U: lift " << g10(fit.rms_residual[0] / fit.rms_data[0])
         << ", moment " << g10(fit.rms_residual[1] / fit.rms_data[1]) << ", drag "
         << g10(fit.rms_residual[2] / fit.rms_data[2]);
    comments.append("# ").append(line.str()).append("\n");
    summary.append(line.str()).append("\n");
    for (int k = 0; k < ra::kAfcChannels; ++k)
      if (fit.tau_at_bound[k])
        warnings.push_back(file + ": tau_" + ra::afc_channel_name(k) + " = " + g10(fit.params.tau[k]) +
                           " is on the search bound [" + g10(fit.tau_min) + ", " + g10(fit.tau_max) +
                           "] semichords: not identified (K_" + ra::afc_channel_name(k) + " = " +
                           g10(fit.params.K[k]) + ")");
  }
  write_output(o.out, comments + ra::afc_table_header() + "\n" + rows, "rom fit");
  for (const auto& w : warnings) std::cerr << "rotorsweep: warning: " << w << '\n';
  if (!o.out.empty()) std::fputs(summary.c_str(), stdout);
}

// ---------------------------------------------------------------------------------------------- eval

struct EvalOptions {
  double mach = NAN, alpha_deg = NAN, semichord = 0.135, speed_of_sound = 340.3, length = 100.0, ds = 0.05;
  std::string table, input, step, out;
};

void run_eval(const EvalOptions& o) {
  if (std::isnan(o.mach) || !(o.mach > 0 && o.mach < 1))
    throw Exit(2, "rom eval: --mach must be > 0 and < 1");
  if (std::isnan(o.alpha_deg) || !finite(o.alpha_deg)) throw Exit(2, "rom eval: --alpha-deg is required");
  if (o.input.empty() == o.step.empty()) throw Exit(2, "rom eval: give one of --input CSV and --step ss|ps");
  if (!o.step.empty() && o.step != "ss" && o.step != "ps")
    throw Exit(2, "rom eval: --step must be ss or ps, not '" + o.step + "'");
  if (!(o.semichord > 0) || !finite(o.semichord)) throw Exit(2, "rom eval: --semichord must be > 0 (m)");
  if (!(o.speed_of_sound > 0) || !finite(o.speed_of_sound))
    throw Exit(2, "rom eval: --speed-of-sound must be > 0 (m/s)");
  if (!(o.length > 0) || !finite(o.length)) throw Exit(2, "rom eval: --length must be > 0 (semichords)");
  if (!(o.ds > 0) || !finite(o.ds) || o.length / o.ds > 1e8)
    throw Exit(2, "rom eval: --ds must be > 0 and give at most 1e8 samples");
  const double U_free = o.mach * o.speed_of_sound;

  std::vector<double> t, s, u_ss, u_ps, U;
  bool with_time = false;
  if (!o.step.empty()) {
    const auto n = static_cast<std::size_t>(std::floor(o.length / o.ds + 1e-9)) + 1;
    for (std::size_t i = 0; i < n; ++i) {
      s.push_back(static_cast<double>(i) * o.ds);
      u_ss.push_back(o.step == "ss" ? 1.0 : 0.0);
      u_ps.push_back(o.step == "ps" ? 1.0 : 0.0);
      U.push_back(U_free);
    }
  } else {
    const ra::NumericCsv csv = ra::read_numeric_csv(o.input);
    const int c_s = csv.column("reduced_time"), c_t = csv.column("time"), c_U = csv.column("U");
    const int c_ss = csv.column("u_ss"), c_ps = csv.column("u_ps"), c_level = csv.column("level");
    if (c_s < 0 && c_t < 0) csv.fail_header("needs a column 'reduced_time' (semichords) or 'time' (s)");
    if ((c_ss < 0 || c_ps < 0) && c_level < 0)
      csv.fail_header("needs the columns 'u_ss' and 'u_ps' (each in [0, 1]) or 'level' (in [-1, 1])");
    const std::size_t n = csv.row_line.size();
    if (n < 2)
      throw rs::ConfigError(o.input + ": " + std::to_string(n) +
                            " data rows; an input history needs at least 2");
    const bool jets = c_ss >= 0 && c_ps >= 0;
    with_time = c_s < 0;
    for (std::size_t r = 0; r < n; ++r) {
      if (c_t >= 0) t.push_back(csv.columns[c_t][r]);
      if (c_s >= 0) s.push_back(csv.columns[c_s][r]);
      const std::vector<double>& ts = c_s >= 0 ? s : t;
      const int c_time = c_s >= 0 ? c_s : c_t;
      if (r > 0 && !(ts[r] > ts[r - 1]))
        csv.fail_at(r, c_time, g10(ts[r]) + " does not increase on the previous row's " + g10(ts[r - 1]));
      if (jets) {
        for (int c : {c_ss, c_ps}) {
          const double u = csv.columns[c][r];
          if (u < 0 || u > 1) csv.fail_at(r, c, g10(u) + " is outside [0, 1] (jet off 0, full strength 1)");
        }
        u_ss.push_back(csv.columns[c_ss][r]);
        u_ps.push_back(csv.columns[c_ps][r]);
      } else {
        const double l = csv.columns[c_level][r];
        if (l < -1 || l > 1) csv.fail_at(r, c_level, g10(l) + " is outside [-1, 1] (-1 PS jet, +1 SS jet)");
        const auto j = ra::jet_inputs(l);  // seed 5.21-5.22, 1 % threshold
        u_ss.push_back(j.ss);
        u_ps.push_back(j.ps);
      }
      if (c_U >= 0) {
        const double u = csv.columns[c_U][r];
        if (!(u > 0)) csv.fail_at(r, c_U, g10(u) + " must be > 0 (m/s)");
        U.push_back(u);
      } else {
        U.push_back(U_free);
      }
    }
    if (with_time) s = ra::reduced_time(t, U, o.semichord);
  }

  const ra::AfcSchedule schedule = ra::AfcSchedule::load(o.table);
  ra::AfcParams p;
  const bool clamped = schedule.evaluate(o.mach, o.alpha_deg * std::numbers::pi / 180.0, p);
  if (const auto msg = ra::validate(p); !msg.empty())
    throw Exit(2, "rom eval: the table gives " + msg + " at mach " + g10(o.mach) + ", alpha_deg " +
                      g10(o.alpha_deg));
  const ra::AfcRomHistory h = ra::afc_rom_simulate(p, s, u_ss, u_ps, U);

  std::string text = "# rotorsweep rom eval: pulsed-jet ROM (seed 3.5-3.9) from rest at the first sample\n";
  text.append("# table = ")
      .append(schedule.source())
      .append(clamped ? " (query clamped into its training points)\n" : "\n");
  text.append("# mach = ")
      .append(g10(o.mach))
      .append("\n# alpha_deg = ")
      .append(g10(o.alpha_deg))
      .append("\n");
  for (const char* what : {"K_", "tau_"})
    for (int k = 0; k < ra::kAfcChannels; ++k)
      text.append("# ")
          .append(what)
          .append(ra::afc_channel_name(k))
          .append(" = ")
          .append(g10(what[0] == 'K' ? p.K[k] : p.tau[k]))
          .append("\n");
  text.append(with_time ? "time,reduced_time,u_ss,u_ps,U,dcl,dcm,dcd\n"
                        : "reduced_time,u_ss,u_ps,U,dcl,dcm,dcd\n");
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (with_time) text.append(g10(t[i])).append(",");
    text.append(g10(s[i])).append(",").append(g10(u_ss[i])).append(",").append(g10(u_ps[i])).append(",");
    text.append(g10(U[i])).append(",").append(g10(h.dcl[i])).append(",").append(g10(h.dcm[i])).append(",");
    text.append(g10(h.dcd[i])).append("\n");
  }
  write_output(o.out, text, "rom eval");
  if (clamped)
    std::cerr << "rotorsweep: warning: rom eval: (mach " << g10(o.mach) << ", alpha_deg " << g10(o.alpha_deg)
              << ") lies outside the table's training points; the parameters are those of the nearest edge\n";
}

}  // namespace

void register_rom_command(CLI::App& app) {
  auto* rom = app.add_subcommand("rom",
                                 "the pulsed-jet (AFC) reduced-order model alone: training signal, "
                                 "identification, response (docs/rom.md)");
  rom->require_subcommand(1);

  auto po = std::make_shared<PrmlOptions>();
  auto* prml = rom->add_subcommand("prml",
                                   "pseudorandom ternary maximum-length training signal; prints "
                                   "psi_deg,level (level +1 SS jet on, -1 PS jet on, 0 off)");
  prml->add_option("--stages", po->stages, "shift-register stages, 2 to 8 (period 3^n - 1 clocks)")
      ->capture_default_str();
  prml->add_option("--clock-per-rev", po->clock_per_rev, "clock rate, per revolution")->capture_default_str();
  prml->add_option("--revs", po->revs, "length in revolutions (default: one period of the sequence)");
  prml->add_option("--samples-per-rev", po->samples_per_rev, "output samples per revolution")
      ->capture_default_str();
  prml->add_option("--omega", po->omega, "rotor speed in rad/s: adds a column 'time' in s");
  prml->add_option("-o,--output", po->out, "write to FILE instead of stdout");
  prml->callback([po] { run_prml(*po); });

  auto fo = std::make_shared<FitOptions>();
  auto* fit = rom->add_subcommand("fit",
                                  "identify K and tau of each (load, jet) from time histories; one "
                                  "schedule-table row per file");
  fit->add_option("histories", fo->files, "history CSV files (reduced_time,u_ss,u_ps,U,dcl,dcm,dcd)")
      ->required();
  fit->add_option("--mach", fo->mach, "Mach number of every file (default: each file's '# mach = M')");
  fit->add_option("--alpha-deg", fo->alpha_deg,
                  "angle of attack, deg, of every file (default: '# alpha_deg = A')");
  fit->add_option("--tau-min", fo->tau_min,
                  "smallest tau searched, semichords (0: a quarter of the sample spacing)");
  fit->add_option("--tau-max", fo->tau_max,
                  "largest tau searched, semichords (0: twice the history's length)");
  fit->add_option("--grid", fo->grid, "grid points per tau before refinement")->capture_default_str();
  fit->add_option("-o,--output", fo->out,
                  "write the table to FILE (and a summary to stdout) instead of stdout");
  fit->callback([fo] { run_fit(*fo); });

  auto eo = std::make_shared<EvalOptions>();
  auto* ev = rom->add_subcommand(
      "eval", "ROM response at one (M, alpha); prints reduced_time,u_ss,u_ps,U,dcl,dcm,dcd");
  ev->add_option("--mach", eo->mach, "Mach number, (0, 1)");
  ev->add_option("--alpha-deg", eo->alpha_deg, "angle of attack, deg");
  ev->add_option("--table", eo->table, "parameter table CSV (default: the built-in reconstruction)");
  ev->add_option("--input", eo->input,
                 "input history CSV (reduced_time or time; u_ss,u_ps or level; U optional)");
  ev->add_option("--step", eo->step, "unit step of one jet from rest: ss or ps");
  ev->add_option("--length", eo->length, "step: semichords to run")->capture_default_str();
  ev->add_option("--ds", eo->ds, "step: sample spacing, semichords")->capture_default_str();
  ev->add_option("--semichord", eo->semichord, "b in m, for a 'time' column (s = int U dt / b)")
      ->capture_default_str();
  ev->add_option("--speed-of-sound", eo->speed_of_sound, "m/s; U = M a where the input has no 'U' column")
      ->capture_default_str();
  ev->add_option("-o,--output", eo->out, "write to FILE instead of stdout");
  ev->callback([eo] { run_eval(*eo); });
}

}  // namespace rs::cli

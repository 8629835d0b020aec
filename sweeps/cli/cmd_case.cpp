// `rotorsweep case [FILE] [--set k=v]... [--json] [--loads-map FILE]`: one trimmed aeroelastic case.
// Exit status: 0 trimmed and periodic, 2 bad input, 3 the case did not converge (trim or periodicity).
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "engine/case/closed_loop.hpp"
#include "engine/case/run_case.hpp"
#include "engine/case/table_check.hpp"
#include "engine/config/config_loader.hpp"
#include "engine/control/control_layout.hpp"
#include "kernels/simd_archs.hpp"
#include "rotorsweep/version.hpp"
#include "sweeps/cli/commands.hpp"
#include "sweeps/cli/json_writer.hpp"

namespace rs::cli {
namespace {

struct CaseArgs {
  std::string file;
  std::vector<std::string> sets;
  bool json = false;
  std::string loads_map;
  std::string wake, inflow_map;
  bool stability = false;
};

constexpr const char* kHarmonicNames[12] = {"Fx4c", "Fx4s", "Fy4c", "Fy4s", "Fz4c", "Fz4s",
                                            "Mx4c", "Mx4s", "My4c", "My4s", "Mz4c", "Mz4s"};
constexpr const char* kTrimNames[6] = {"theta0_deg",  "theta1c_deg", "theta1s_deg",
                                       "theta0t_deg", "alpha_R_deg", "phi_R_deg"};

// Written to a temporary file and renamed, so a failure leaves no half-written map.
void write_loads_map(const std::string& path, const dynamics::LoadsMap& m) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream os(tmp);
    if (!os) throw Exit(2, "cannot write loads map '" + path + "'");
    os << "# rotorsweep " << kVersion << " loads map: azimuth x station fields of the final revolution\n";
    os << "psi_deg,r_over_R,alpha_eff_deg,mach,M2Cn,M2Cm\n";
    char buf[256];
    for (int k = 0; k < m.samples; ++k)
      for (int i = 0; i < m.stations; ++i) {
        const std::size_t o = static_cast<std::size_t>(k) * m.stations + i;
        const double a = m.alpha_eff[o], M = m.mach[o];
        // Normal force coefficient relative to the chord from lift and drag at the effective angle.
        const double cn = m.cl[o] * std::cos(a) + m.cd[o] * std::sin(a);
        std::snprintf(buf, sizeof buf, "%.6f,%.6f,%.10g,%.10g,%.10g,%.10g\n",
                      m.psi[k] * 180.0 / std::numbers::pi, m.r[i], a * 180.0 / std::numbers::pi, M,
                      M * M * cn, M * M * m.cm[o]);
        os << buf;
      }
    if (!os) throw Exit(2, "cannot write loads map '" + path + "'");
  }
  std::filesystem::rename(tmp, path);
}

// The free wake's tip vortices (one row per marker) or its induced velocity at the blade stations at
// the wake steps, written like the loads map (temporary file, then renamed).
void write_wake_csv(const std::string& path, const CaseConfig& cfg, const CaseResult::WakeSnapshot& w,
                    bool inflow) {
  const std::string tmp = path + ".tmp";
  const double R = cfg.rotor.radius, OR = cfg.rotor.omega * R;
  const double step = 360.0 / w.J;
  {
    std::ofstream os(tmp);
    if (!os) throw Exit(2, "cannot write '" + path + "'");
    char buf[320];
    if (!inflow) {
      os << "# rotorsweep " << kVersion
         << " free-wake tip vortex of the reference blade, hub frame (x aft, y "
         << "starboard, z up along the shaft); the other blades' wakes are this one at psi + 360 b / N_b\n";
      os << "psi_deg,age_deg,x_m,y_m,z_m,x_over_R,y_over_R,z_over_R,gamma_m2_s,core_radius_m\n";
      for (int j = 0; j < w.J; ++j)
        for (int k = 0; k <= w.K; ++k) {
          const std::size_t o = static_cast<std::size_t>(j) * (w.K + 1) + k;
          const int c = ((j - k) % w.J + w.J) % w.J;
          std::snprintf(buf, sizeof buf, "%.4f,%.4f,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g\n", j * step,
                        k * step, w.x[o] * R, w.y[o] * R, w.z[o] * R, w.x[o], w.y[o], w.z[o],
                        w.gamma[c] * OR * R, w.core[k] * R);
          os << buf;
        }
    } else {
      os << "# rotorsweep " << kVersion
         << " free-wake induced velocity at the blade stations at the wake steps "
         << "(lambda_i positive down through the disk; in-plane along x aft and y starboard)\n";
      os << "psi_deg,r_over_R,lambda_i,ux_i,uy_i,w_down_m_s\n";
      for (int j = 0; j < w.J; ++j)
        for (int i = 0; i < w.M; ++i) {
          const std::size_t o = static_cast<std::size_t>(j) * w.M + i;
          std::snprintf(buf, sizeof buf, "%.4f,%.6f,%.8g,%.8g,%.8g,%.8g\n", j * step, w.stations[i],
                        w.normal[o], w.ux[o], w.uy[o], w.normal[o] * OR);
          os << buf;
        }
    }
    if (!os) throw Exit(2, "cannot write '" + path + "'");
  }
  std::filesystem::rename(tmp, path);
}

// Amplitude and phase of each control harmonic: u_Nc cos N psi + u_Ns sin N psi = A cos(N psi - phi).
void harmonic_amplitudes(const Eigen::VectorXd& u, std::vector<double>& amp, std::vector<double>& phase_deg) {
  amp.clear();
  phase_deg.clear();
  for (int n = 0; n < 4; ++n) {
    amp.push_back(std::hypot(u[2 * n], u[2 * n + 1]));
    phase_deg.push_back(std::atan2(u[2 * n + 1], u[2 * n]) * 180.0 / std::numbers::pi);
  }
}

std::vector<std::string> names(const auto& a) {
  return std::vector<std::string>(a.begin(), a.end());
}

void matrix(JsonWriter& j, std::string_view key, const Eigen::MatrixXd& m) {
  j.begin_array(key);
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    j.begin_array();
    for (Eigen::Index k = 0; k < m.cols(); ++k) j.item(m(i, k));
    j.end_array();
  }
  j.end_array();
}

// Floquet stability (--stability; README, "Stability"): one object per blade mode.
void write_stability_json(JsonWriter& j, const CaseResult& r) {
  j.begin_object("stability");
  j.value("method", "Floquet, frozen inflow");
  if (!r.stability_error.empty()) {
    j.value("error", r.stability_error);
    j.end_object();
    return;
  }
  j.value("states", r.stability.states).value("revolutions", r.stability.revolutions);
  j.value("largest_multiplier", r.stability.largest_multiplier)
      .value("largest_mode", r.stability.largest_mode);
  j.begin_array("modes");
  for (const auto& md : r.stability.modes) {
    j.begin_object();
    j.value("mode", md.mode).value("frequency_per_rev", md.frequency).value("damping_ratio", md.damping);
    j.value("decay_per_rad", md.decay)
        .value("multiplier", md.multiplier)
        .value("participation", md.participation);
    j.end_object();
  }
  j.end_array();
  j.end_object();
}

void control_json(JsonWriter& j, const CaseConfig& cfg, const ClosedLoopResult& c) {
  const bool afc = cfg.actuator.kind == ActuatorKind::afc;
  j.begin_object("control");
  j.value("ok", c.ok);
  if (c.ok)
    j.null("reason");
  else
    j.value("reason", c.reason);
  j.value("hhc", cfg.control.hhc == HhcMode::adaptive ? "adaptive" : "classical");
  j.value("actuator", afc ? "afc" : "microflap");
  j.value("converged", c.converged).value("control_updates", c.updates);
  j.value("max_updates", cfg.control.max_updates).value("update_tol", cfg.control.update_tol);
  j.value("saturated", c.saturated);
  j.begin_object("limit");
  j.value("signal_lo", c.limit.lo).value("signal_hi", c.limit.hi);
  if (afc) {
    j.value("u_lim", c.u_limit);
    if (cfg.control.saturation_power_kw)
      j.value("saturation_power_kw", *cfg.control.saturation_power_kw);
    else
      j.null("saturation_power_kw");
  }
  j.value("max_excess", c.limit_check_excess);
  j.end_object();
  j.strings("control_input", names(control::kControlInputNames));
  const Eigen::VectorXd& u = c.u_history.back();
  j.array("u", u);
  std::vector<double> amp, ph;
  harmonic_amplitudes(u, amp, ph);
  j.array("harmonics", control::kControlHarmonics).array("amplitude", amp).array("phase_deg", ph);
  j.begin_object("history");
  j.begin_array("u");
  for (const auto& uk : c.u_history) j.array({}, uk);
  j.end_array();
  j.array("J_nd", c.J_history).array("J_predicted_nd", c.J_predicted);
  j.end_object();
  j.value("vibration_reduction_pct", c.vibration_reduction_pct);
  j.value("vibration_reduction_discrete_pct", c.vibration_reduction_discrete_pct);
  j.value("jet_power_kw", c.jet_power_kw).value("jet_power_peak_per_blade_kw", c.jet_power_peak_per_blade_kw);
  j.value("power_penalty_drag_pct", c.power_penalty_drag_pct);
  j.value("power_penalty_actuation_pct", c.power_penalty_actuation_pct);
  j.begin_object("baseline");
  j.array("harmonics_nd", c.baseline.hub_harmonics_nd);
  j.value("vibration_objective_nd", c.baseline.vibration_objective_nd);
  j.value("power_kw", c.baseline.power_kw).value("CT", c.baseline.CT);
  j.array("trim_deg", c.baseline.trim_deg);
  j.end_object();
  if (c.discrete) {
    const CaseResult& d = *c.discrete;
    j.begin_object("discrete");
    j.array("harmonics_nd", d.hub_harmonics_nd);
    j.value("vibration_objective_nd", d.vibration_objective_nd);
    j.value("power_kw", d.power_kw).value("CT", d.CT).value("jet_power_kw", d.jet_power_kw);
    j.value("power_penalty_drag_pct", c.power_penalty_drag_discrete_pct);
    j.value("power_penalty_actuation_pct", c.power_penalty_actuation_discrete_pct);
    j.value("revolutions", d.revolutions);
    j.value("periodic", c.discrete_periodic);
    if (!c.discrete_note.empty()) j.value("note", c.discrete_note);
    j.end_object();
  } else {
    j.null("discrete");
  }
  j.begin_object("sensitivity");
  j.strings("output", names(control::kHubOutputNames)).strings("input", names(control::kControlInputNames));
  matrix(j, "T", c.sensitivity.T);
  j.value("stencil", c.sensitivity.stencil == control::FdStencil::Central ? "central" : "forward");
  j.array("steps", c.sensitivity.steps).array("linearity", c.sensitivity.linearity);
  j.value("evaluations", c.sensitivity.evaluations);
  matrix(j, "block_determinants", c.block_determinants);
  if (cfg.control.hhc == HhcMode::adaptive) matrix(j, "T_final", c.T_final);
  j.end_object();
  j.value("revolutions", c.revolutions).value("identification_revolutions", c.identification_revolutions);
  j.value("wall_time_s", c.wall_time_s);
  j.end_object();
}

void print_json(const CaseConfig& cfg, const CaseResult& r, const ClosedLoopResult* cl) {
  JsonWriter j(std::cout);
  j.begin_object();
  j.value("converged", r.converged);
  if (r.converged)
    j.null("reason");
  else
    j.value("reason", r.reason);
  j.value("mu", cfg.flight.mu).value("CW", cfg.flight.CW);
  j.value("trim_mode", cfg.flight.trim == TrimMode::propulsive ? "propulsive" : "windtunnel");
  j.begin_object("trim");
  for (int k = 0; k < 6; ++k) j.value(kTrimNames[k], r.trim_deg[k]);
  j.array("residual", r.trim_residual).value("residual_norm", r.trim_residual_norm);
  j.value("tolerance", cfg.solver.trim_tol).value("iterations", r.trim_iterations);
  j.value("jacobian_evaluations", r.trim_jacobian_evaluations);
  j.value("residual_evaluations", r.trim_residual_evaluations);
  j.end_object();
  j.begin_object("hub");
  j.strings("components", std::vector<std::string>(kHarmonicNames, kHarmonicNames + 12));
  j.array("harmonics_nd", r.hub_harmonics_nd).array("harmonics_si", r.hub_harmonics_si);
  j.strings("mean_components", {"Fx", "Fy", "Fz", "Mx", "My", "Mz"});
  j.array("mean_nd", r.hub_mean_nd).array("mean_si", r.hub_mean_si);
  j.value("vibration_objective_nd", r.vibration_objective_nd);
  j.value("sqrt_vibration_objective_nd", std::sqrt(r.vibration_objective_nd));
  j.value("units_si", "N for forces, N m for moments; frame 1 (x aft, y starboard, z up along the shaft)");
  j.end_object();
  j.value("CT", r.CT).value("CP", r.CP).value("thrust_n", r.thrust_n).value("torque_nm", r.torque_nm);
  j.value("power_kw", r.power_kw).value("tail_rotor_power_kw", r.tail_power_kw);
  j.begin_object("inflow");
  j.value("model", cfg.inflow.model == InflowModel::uniform  ? "uniform"
                   : cfg.inflow.model == InflowModel::linear ? "linear"
                                                             : "free_wake");
  j.value("lambda_mean", r.lambda_mean);
  if (r.free_wake) {
    j.begin_object("wake");
    j.value("geometry_iterations", r.wake.iterations).value("last_change_over_R", r.wake.last_change);
    j.value("tolerance_over_R", cfg.wake.tolerance);
    j.value("tip_gamma_min_m2_s", r.wake_tip_gamma_min_m2_s)
        .value("tip_gamma_max_m2_s", r.wake_tip_gamma_max_m2_s);
    j.value("dual_peak_steps", r.wake.dual_peak_steps);
    j.value("miss_distance_m", r.wake_miss_distance_m).value("miss_distance_over_R", r.wake.miss_distance);
    j.value("miss_psi_deg", r.wake.miss_psi * 180.0 / std::numbers::pi).value("miss_r_over_R", r.wake.miss_r);
    j.value("segments", r.wake.segments);
    j.end_object();
  }
  j.end_object();
  if (r.stability.states > 0 || !r.stability_error.empty()) write_stability_json(j, r);
  if (r.actuated && cfg.actuator.kind == ActuatorKind::microflap) {
    const bool builtin = cfg.actuator.microflap_table.empty();
    j.begin_object("actuator");
    j.value("kind", "microflap");
    j.value("jet_power_kw", 0.0);
    j.value("power_note", "electromechanical flap: actuation power not modelled (0); compare power_kw");
    j.value("mean_deflection", r.mean_deflection);
    j.value("increment_table",
            builtin ? "built-in estimate (E, not the seed's data)" : cfg.actuator.microflap_table);
    j.end_object();
  } else if (r.actuated) {
    const bool builtin = cfg.actuator.afc_table.empty();
    j.begin_object("actuator");
    j.value("kind", "afc");
    j.value("jet_power_kw", r.jet_power_kw).value("cmu_avg", r.cmu_avg);
    j.value("rom_table", builtin ? "built-in reconstruction (not the seed's CFD)" : cfg.actuator.afc_table);
    j.value("rom_clamped_queries", r.rom_clamped_queries);
    j.value("rom_sd_max", r.rom_sd_max).value("rom_sd_mean", r.rom_sd_mean);
    j.end_object();
  }
  if (cl) control_json(j, cfg, *cl);
  j.value("revolutions", r.revolutions);
  j.begin_object("periodic").value("change", r.periodic_change).value("tolerance", r.periodic_tolerance);
  j.value("max_revolutions", cfg.solver.max_revolutions).end_object();
  j.value("ode_steps", r.ode_steps).value("rhs_evaluations", r.rhs_evaluations);
  j.begin_object("modes").array("flap", r.frequencies_flap).array("lag", r.frequencies_lag);
  j.array("torsion", r.frequencies_torsion).end_object();
  j.value("wall_time_s", r.wall_time_s);
  j.value("version", kVersion).value("git_revision", kGitRevision).value("kernels", kernels::kernel_arch());
  j.end_object();
  j.finish();
}

void print_control_text(const CaseConfig& cfg, const ClosedLoopResult& c) {
  std::printf("\nclosed-loop HHC (%s, %s): %s after %d control updates%s\n",
              cfg.control.hhc == HhcMode::adaptive ? "adaptive" : "classical",
              cfg.actuator.kind == ActuatorKind::afc ? "jets" : "microflap",
              c.converged ? "converged" : "NOT converged", c.updates, c.saturated ? ", saturated" : "");
  if (!c.ok) std::printf("FAILED: %s\n", c.reason.c_str());
  std::printf("J baseline %.4e -> final %.4e: vibration reduction %.1f %%", c.baseline.vibration_objective_nd,
              c.final.vibration_objective_nd, c.vibration_reduction_pct);
  if (c.discrete) std::printf(" (discrete jets %.1f %%)", c.vibration_reduction_discrete_pct);
  std::printf("\nlimit on u_cont [%.4f, %.4f], final max excess %.2e\n", c.limit.lo, c.limit.hi,
              c.limit_check_excess);
  std::vector<double> amp, ph;
  harmonic_amplitudes(c.u_history.back(), amp, ph);
  for (int n = 0; n < 4; ++n)
    std::printf("  %d/rev  amplitude %.5f  phase %+7.1f deg\n", n + 2, amp[n], ph[n]);
  std::printf("power penalty: drag %+.2f %%, actuation %.2f %% (jets %.3f kW) of the baseline %.2f kW\n",
              c.power_penalty_drag_pct, c.power_penalty_actuation_pct, c.jet_power_kw, c.baseline.power_kw);
  std::printf("%d revolutions in all (%d for T), %.2f s\n", c.revolutions, c.identification_revolutions,
              c.wall_time_s);
  std::printf("\nthe controlled case:\n");
}

void print_text(const CaseConfig& cfg, const CaseResult& r) {
  std::printf("rotorsweep case: mu = %.3f, C_W = %.4f, %s trim, %s inflow\n", cfg.flight.mu, cfg.flight.CW,
              cfg.flight.trim == TrimMode::propulsive ? "propulsive" : "wind-tunnel",
              cfg.inflow.model == InflowModel::uniform  ? "uniform"
              : cfg.inflow.model == InflowModel::linear ? "linear"
                                                        : "free-wake");
  std::printf("%s\n", r.converged ? "converged" : ("NOT CONVERGED: " + r.reason).c_str());
  std::printf(
      "\ntrim (deg)      theta0 %.4f  theta1c %.4f  theta1s %.4f  theta0t %.4f  alpha_R %.4f  phi_R %.4f\n",
      r.trim_deg[0], r.trim_deg[1], r.trim_deg[2], r.trim_deg[3], r.trim_deg[4], r.trim_deg[5]);
  std::printf("trim residual   %.3e (tolerance %.1e) after %d iterations, %d Jacobians\n",
              r.trim_residual_norm, cfg.solver.trim_tol, r.trim_iterations, r.trim_jacobian_evaluations);
  std::printf("\n%d/rev hub loads   nondimensional          SI (N, N m)\n", cfg.rotor.blades);
  for (int k = 0; k < 12; ++k)
    std::printf("  %-6s        %+.6e        %+.6e\n", kHarmonicNames[k], r.hub_harmonics_nd[k],
                r.hub_harmonics_si[k]);
  std::printf("vibration objective J = %.6e (sqrt J = %.6e), nondimensional\n", r.vibration_objective_nd,
              std::sqrt(r.vibration_objective_nd));
  std::printf("\nthrust %.1f N (C_T = %.6f), torque %.1f N m, power %.2f kW (tail rotor %.2f kW)\n",
              r.thrust_n, r.CT, r.torque_nm, r.power_kw, r.tail_power_kw);
  std::printf("mean inflow lambda = %.6f\n", r.lambda_mean);
  if (r.free_wake)
    std::printf(
        "free wake: %d relaxations (last RMS change %.2e R), tip vortex %.4f..%.4f m^2/s, closest "
        "miss %.3f m at psi %.0f deg r/R %.2f, %ld segments\n",
        r.wake.iterations, r.wake.last_change,
        r.wake.tip_gamma_min * cfg.rotor.omega * cfg.rotor.radius * cfg.rotor.radius,
        r.wake.tip_gamma_max * cfg.rotor.omega * cfg.rotor.radius * cfg.rotor.radius,
        r.wake.miss_distance * cfg.rotor.radius, r.wake.miss_psi * 180.0 / std::numbers::pi, r.wake.miss_r,
        r.wake.segments);
  if (r.stability.states > 0) {
    std::printf("\nstability (Floquet, frozen inflow, %d states): largest multiplier %.4f (%s)\n",
                r.stability.states, r.stability.largest_multiplier, r.stability.largest_mode.c_str());
    std::printf("  mode        frequency (/rev)  damping ratio  multiplier  participation\n");
    for (const auto& md : r.stability.modes)
      std::printf("  %-10s  %16.4f  %13.4f  %10.4f  %13.2f\n", md.mode.c_str(), md.frequency, md.damping,
                  md.multiplier, md.participation);
  } else if (!r.stability_error.empty()) {
    std::printf("\nstability: not computed: %s\n", r.stability_error.c_str());
  }
  if (r.actuated && cfg.actuator.kind == ActuatorKind::microflap)
    std::printf("microflap: mean deflection %.4f c (actuation power not modelled)\n", r.mean_deflection);
  else if (r.actuated)
    std::printf("jets: %.3f kW (all blades), C_mu,avg %.5f, %ld ROM queries clamped to the table\n",
                r.jet_power_kw, r.cmu_avg, r.rom_clamped_queries);
  std::printf("revolutions %d, periodic change %.2e (tolerance %.1e), %ld ODE steps, %.2f s\n", r.revolutions,
              r.periodic_change, r.periodic_tolerance, r.ode_steps, r.wall_time_s);
}

// Where `key` got its value: the last --set that assigns it, else its line in FILE (for messages
// about what it names, such as a table that does not load).
std::string where_set(std::string_view key, const std::string& file, const std::vector<std::string>& sets) {
  for (auto it = sets.rbegin(); it != sets.rend(); ++it) {
    const auto eq = it->find('=');
    std::string name = it->substr(0, eq);
    name.erase(0, name.find_first_not_of(" \t"));
    name.erase(name.find_last_not_of(" \t") + 1);
    if (name == key) return "--set " + *it;
  }
  if (!file.empty()) {
    const toml::table doc = parse_toml_file(file);
    const auto dot = key.find('.');
    if (const auto* t = doc[key.substr(0, dot)].as_table())
      if (const toml::node* n = t->get(key.substr(dot + 1))) {
        const auto& b = n->source().begin;
        return file + ":" + std::to_string(b.line) + ":" + std::to_string(b.column);
      }
    return file;
  }
  return "the configuration";
}

// The loads map is written only after the case has run: its folder is checked first, so that a
// missing folder fails before the computation, not after the result was printed.
void check_output_file(const std::string& path, const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto dir = fs::path(path).parent_path();
  const std::string folder = dir.empty() ? std::string(".") : dir.string();
  if (!fs::is_directory(folder, ec))
    throw Exit(2, what + " '" + path + "': the folder '" + folder + "' does not exist");
  if (fs::is_directory(path, ec)) throw Exit(2, what + " '" + path + "' is a folder");
  if (::access(folder.c_str(), W_OK) != 0)
    throw Exit(2, what + " '" + path + "': cannot write in '" + folder + "'");
}

}  // namespace

void register_case_command(CLI::App& app) {
  auto args = std::make_shared<CaseArgs>();
  auto* sub = app.add_subcommand("case", "run one trimmed aeroelastic case of the configured rotor");
  sub->add_option("file", args->file, "TOML configuration file (defaults: the built-in bo105 rotor)");
  sub->add_option("--set", args->sets, "override one key, e.g. --set flight.mu=0.25 (repeatable)");
  sub->add_flag("--json", args->json, "print the result as JSON (layout in README.md)");
  sub->add_option("--loads-map", args->loads_map,
                  "write alpha_eff, M^2 C_n, M^2 C_m over azimuth x station (CSV)");
  sub->add_option("--wake", args->wake,
                  "free wake: write the tip-vortex geometry (CSV; scripts/plot_wake.py)");
  sub->add_option("--inflow-map", args->inflow_map,
                  "free wake: write the induced velocity at the stations over azimuth (CSV)");
  sub->add_flag("--stability", args->stability,
                "Floquet stability of the converged response (frozen inflow): frequency and damping of each "
                "blade mode (seconds more)");
  sub->callback([args] {
    const CaseConfig cfg = load_case_config(args->file, args->sets);
    check_table_files(cfg, [&](std::string_view key) { return where_set(key, args->file, args->sets); });
    for (const auto& w : config_warnings(cfg)) std::cerr << "rotorsweep: warning: " << w << '\n';
    CaseOptions opt;
    opt.loads_map = !args->loads_map.empty();
    if (opt.loads_map) check_output_file(args->loads_map, "--loads-map");
    opt.wake = !args->wake.empty() || !args->inflow_map.empty();
    opt.stability = args->stability;
    if (opt.wake && cfg.inflow.model != InflowModel::free_wake)
      throw Exit(2, "--wake and --inflow-map need inflow.model = \"free_wake\"");
    if (!args->wake.empty()) check_output_file(args->wake, "--wake");
    if (!args->inflow_map.empty()) check_output_file(args->inflow_map, "--inflow-map");
    CaseResult r;
    std::optional<ClosedLoopResult> cl;
    try {
      if (cfg.control.hhc != HhcMode::none) {
        if (opt.loads_map) throw Exit(2, "--loads-map is not available with control.hhc (closed loop)");
        if (opt.stability) throw Exit(2, "--stability is not available with control.hhc (closed loop)");
        cl = run_closed_loop(cfg);
        r = cl->final.revolutions > 0 ? cl->final : cl->baseline;
      } else {
        r = run_case(cfg, opt);
      }
    } catch (const std::invalid_argument& e) {
      throw Exit(2, e.what());
    }
    // Everything that can fail is done before anything is printed.
    if (opt.loads_map && r.converged) write_loads_map(args->loads_map, r.loads_map);
    // The wake is written even when it did not converge: that is when a person wants to look at it.
    if (!args->wake.empty() && r.wake_snapshot.J > 0) write_wake_csv(args->wake, cfg, r.wake_snapshot, false);
    if (!args->inflow_map.empty() && r.wake_snapshot.J > 0)
      write_wake_csv(args->inflow_map, cfg, r.wake_snapshot, true);
    if (args->json) {
      print_json(cfg, r, cl ? &*cl : nullptr);
    } else {
      if (cl) print_control_text(cfg, *cl);
      print_text(cfg, r);
    }
    if (!r.converged || (cl && !cl->ok)) throw Exit(3, "");
  });
}

}  // namespace rs::cli

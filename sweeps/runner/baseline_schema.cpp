#include "sweeps/runner/baseline_schema.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <set>
#include <string>

namespace rs::runner {

bool uses_free_wake(const sweep::Plan& plan) {
  if (plan.base.inflow.model == InflowModel::free_wake) return true;
  for (const auto& a : plan.spec.axes)
    if (a.key == "inflow.model" &&
        (a.labels.empty() || std::find(a.labels.begin(), a.labels.end(), "free_wake") != a.labels.end()))
      return true;
  return false;
}

namespace {

// Dimension name for an axis: a study's named axis ("actuator"); else the field name of its key
// ("flight.mu" -> "mu") unless two axes share it; a choice axis by its whole key ("inflow_model":
// its field alone, "model", says nothing).
std::string underscored(std::string key) {
  for (char& c : key)
    if (c == '.') c = '_';
  return key;
}

std::string field_of(const sweep::Axis& a) {
  if (!a.name.empty()) return a.name;
  if (!a.labels.empty()) return underscored(a.key);
  return a.key.substr(a.key.rfind('.') + 1);
}

std::vector<std::string> axis_dim_names(const sweep::Plan& plan) {
  std::vector<std::string> names;
  std::multiset<std::string> fields;
  for (const auto& a : plan.spec.axes) fields.insert(field_of(a));
  for (const auto& a : plan.spec.axes) {
    std::string f = field_of(a);
    if (fields.count(f) > 1) f = underscored(a.key);
    names.push_back(f);
  }
  return names;
}

}  // namespace

cube::Schema baseline_schema(const sweep::Plan& plan) {
  const auto names = axis_dim_names(plan);
  const bool grid = plan.spec.sampling == sweep::Sampling::grid;
  std::vector<cube::Dimension> axes;
  for (std::size_t k = 0; k < plan.spec.axes.size(); ++k) {
    const auto& a = plan.spec.axes[k];
    const bool labelled = !a.labels.empty();  // a choice axis: its names are the coordinate
    axes.push_back({names[k], a.units, a.long_name.empty() ? a.key : a.long_name,
                    grid && !labelled ? a.values : std::vector<double>{},
                    labelled ? a.labels : std::vector<std::string>{}, 0});
  }
  cube::Schema s =
      cube::rotor_sweep_schema(axes, grid ? std::nullopt : std::optional<std::size_t>(plan.size()),
                               {"theta0", "theta1c", "theta1s", "theta0t", "alpha_R", "phi_R"});
  cube::Variable lam{"lambda_mean",
                     s.case_dims,
                     cube::Variable::Type::f64,
                     std::string("1"),
                     std::string("mean inflow ratio through the disk"),
                     {},
                     {},
                     {},
                     {}};
  if (!grid)
    for (const auto& n : names) {
      if (!lam.coordinates.empty()) lam.coordinates += ' ';
      lam.coordinates += n;
    }
  s.variables.push_back(lam);
  cube::Variable start{
      "case_start",
      s.case_dims,
      cube::Variable::Type::i8,
      std::string("1"),
      std::string("what the case started from (docs/sweep-spec.md, shared prerequisites)"),
      {kStartDefaultGuess, kStartPrerequisite, kStartFromPrerequisite, kStartPrerequisiteFailed},
      kStartMeanings,
      lam.coordinates,
      {}};
  s.variables.push_back(start);
  s.attributes.push_back({"study", plan.spec.study_name});
  // Where the actuators' data come from (the keys are not sweepable: one answer per cube).
  const ActuatorConfig& a = plan.base.actuator;
  s.attributes.push_back(
      {"actuator_tables",
       "jets' ROM: " +
           (a.afc_table.empty()
                ? std::string(
                      "built-in table, a RECONSTRUCTION from the trends the seed reports, not its CFD "
                      "(data/afc_rom_reconstructed.csv)")
                : a.afc_table) +
           "; microflap increments: " +
           (a.microflap_table.empty() ? std::string("built-in ESTIMATE (physics-defaults.md)")
                                      : a.microflap_table)});
  s.attributes.push_back({"sweep_name", plan.spec.name});
  // The model of every case, or, where an axis chooses it, the choices and the dimension that holds them.
  std::string inflow = plan.base.inflow.model == InflowModel::uniform  ? "uniform"
                       : plan.base.inflow.model == InflowModel::linear ? "linear"
                                                                       : "free_wake";
  for (const auto& a : plan.spec.axes)
    if (a.key == "inflow.model") {
      inflow.clear();
      for (const auto& l : a.labels) inflow += (inflow.empty() ? "" : ", ") + l;
      inflow += " (by case: the inflow_model dimension)";
    }
  s.attributes.push_back({"inflow_model", inflow});
  if (uses_free_wake(plan)) {
    // The free wake's diagnostics per case (NaN for a case without one, or one that failed).
    using T = cube::Variable::Type;
    add_case_variable(s, "wake_iterations", {}, "1", "free wake: geometry relaxations", T::f64);
    add_case_variable(
        s, "wake_last_change", {}, "R",
        "free wake: RMS change of the tip-vortex markers over the disk in the last relaxation, by R", T::f64);
    add_case_variable(s, "wake_tip_gamma_min", {}, "m^2/s", "free wake: smallest tip-vortex circulation",
                      T::f64);
    add_case_variable(s, "wake_tip_gamma_max", {}, "m^2/s", "free wake: largest tip-vortex circulation",
                      T::f64);
    add_case_variable(s, "wake_dual_peak_steps", {}, "1", "free wake: wake steps with the dual-peak model",
                      T::f64);
    add_case_variable(s, "wake_miss_distance", {}, "m",
                      "free wake: closest approach of a tip vortex to the reference blade", T::f64);
    add_case_variable(s, "wake_miss_psi", {}, "deg", "free wake: blade azimuth of the closest approach",
                      T::f64);
    add_case_variable(s, "wake_miss_r", {}, "R", "free wake: station radius of the closest approach, by R",
                      T::f64);
  }
  if (plan.spec.stability) {
    // Floquet stability of every case's periodic response (engine/dynamics/floquet.hpp, README
    // "Stability"); NaN and "" for a case without one (failed, or its analysis failed: floquet_error).
    using T = cube::Variable::Type;
    add_case_variable(s, "floquet_largest_multiplier", {}, "1",
                      "Floquet: largest |multiplier| over one revolution, inflow frozen (> 1: unstable)",
                      T::f64);
    add_case_variable(s, "floquet_largest_mode", {}, "",
                      "Floquet: blade mode dominating the largest multiplier's eigenvector (aero: section "
                      "states)",
                      T::str);
    add_case_variable(s, "floquet_least_damped_mode", {}, "",
                      "Floquet: the blade mode with the least damping ratio (flap 1, lag 1, torsion 1, ...)",
                      T::str);
    add_case_variable(s, "floquet_least_damping_ratio", {}, "1",
                      "Floquet: damping ratio of the least damped blade mode (negative: unstable)", T::f64);
    add_case_variable(s, "floquet_least_damped_frequency", {}, "1/rev",
                      "Floquet: frequency of the least damped blade mode, per revolution", T::f64);
    add_case_variable(s, "floquet_error", {}, "",
                      "Floquet: why the analysis of a converged case did not finish", T::str);
  }
  s.attributes.push_back(
      {"trim_variable_note", "theta0 is the collective at 0.75 R; all trim angles in degrees"});
  return s;
}

void add_rom_uncertainty_variables(cube::Schema& s, const std::string& response) {
  add_case_variable(s, "rom_sd_max", {}, "1",
                    "jet ROM schedule: largest standard error of the lift gains by the Kriging process "
                    "deviation, where a jet was on (" +
                        response + ")");
  add_case_variable(s, "rom_sd_mean", {}, "1",
                    "jet ROM schedule: jet-weighted mean standard error of the lift gains by the Kriging "
                    "process deviation (" +
                        response + ")");
}

void add_rom_uncertainty_record(CaseRecord& rec, const CaseResult* r) {
  rec.numeric.push_back({"rom_sd_max", {r ? r->rom_sd_max : NAN}});
  rec.numeric.push_back({"rom_sd_mean", {r ? r->rom_sd_mean : NAN}});
}

void add_case_variable(cube::Schema& s, std::string name, std::vector<std::string> trailing,
                       std::string units, std::string long_name, cube::Variable::Type type) {
  cube::Variable v;
  for (const auto& c : s.variables)
    if (c.name == "case_start") v.coordinates = c.coordinates;
  v.name = std::move(name);
  v.dims = s.case_dims;
  v.dims.insert(v.dims.end(), trailing.begin(), trailing.end());
  v.type = type;
  v.units = std::move(units);
  v.long_name = std::move(long_name);
  s.variables.push_back(std::move(v));
}

CaseRecord baseline_record(const sweep::Plan& plan, const sweep::CasePoint& p, int status,
                           const CaseResult* r, const std::string& error, double wall_time_s, int start) {
  CaseRecord rec;
  const bool ok = status == kStatusOk && r;
  const double nan = NAN;
  auto val = [&](double v) { return ok ? v : nan; };
  if (plan.spec.sampling != sweep::Sampling::grid) {
    const auto names = axis_dim_names(plan);
    for (std::size_t k = 0; k < names.size(); ++k) rec.numeric.push_back({names[k], {p.values[k]}});
  }
  std::vector<double> h_nd(12, nan), h_si(12, nan), mean(6, nan), trim(6, nan);
  if (ok) {
    for (int k = 0; k < 12; ++k) h_nd[k] = r->hub_harmonics_nd[k], h_si[k] = r->hub_harmonics_si[k];
    for (int k = 0; k < 6; ++k) mean[k] = r->hub_mean_si[k], trim[k] = r->trim_deg[k];
  }
  rec.numeric.push_back({"hub_loads_4p_nd", h_nd});
  rec.numeric.push_back({"hub_loads_4p", h_si});
  rec.numeric.push_back({"hub_loads_mean", mean});
  rec.numeric.push_back({"vibration_objective_nd", {val(r ? r->vibration_objective_nd : nan)}});
  rec.numeric.push_back({"CT", {val(r ? r->CT : nan)}});
  rec.numeric.push_back({"rotor_power_kw", {val(r ? r->power_kw : nan)}});
  rec.numeric.push_back({"trim", trim});
  rec.numeric.push_back({"lambda_mean", {val(r ? r->lambda_mean : nan)}});
  if (uses_free_wake(plan)) {
    const bool w = ok && r->free_wake;
    auto wv = [&](double v) { return w ? v : nan; };
    rec.numeric.push_back({"wake_iterations", {wv(r ? r->wake.iterations : 0)}});
    rec.numeric.push_back({"wake_last_change", {wv(r ? r->wake.last_change : 0)}});
    rec.numeric.push_back({"wake_tip_gamma_min", {wv(r ? r->wake_tip_gamma_min_m2_s : 0)}});
    rec.numeric.push_back({"wake_tip_gamma_max", {wv(r ? r->wake_tip_gamma_max_m2_s : 0)}});
    rec.numeric.push_back({"wake_dual_peak_steps", {wv(r ? r->wake.dual_peak_steps : 0)}});
    rec.numeric.push_back({"wake_miss_distance", {wv(r ? r->wake_miss_distance_m : 0)}});
    rec.numeric.push_back({"wake_miss_psi", {wv(r ? r->wake.miss_psi * 180.0 / std::numbers::pi : 0)}});
    rec.numeric.push_back({"wake_miss_r", {wv(r ? r->wake.miss_r : 0)}});
  }
  if (plan.spec.stability) {
    const bool f = ok && r->stability.states > 0;
    const dynamics::FloquetMode* least = nullptr;
    if (f)
      for (const auto& m : r->stability.modes)
        if (m.mode != "aero" && (!least || m.damping < least->damping)) least = &m;
    rec.numeric.push_back({"floquet_largest_multiplier", {f ? r->stability.largest_multiplier : nan}});
    rec.strings.push_back({"floquet_largest_mode", f ? r->stability.largest_mode : std::string{}});
    rec.strings.push_back({"floquet_least_damped_mode", least ? least->mode : std::string{}});
    rec.numeric.push_back({"floquet_least_damping_ratio", {least ? least->damping : nan}});
    rec.numeric.push_back({"floquet_least_damped_frequency", {least ? least->frequency : nan}});
    rec.strings.push_back({"floquet_error", ok ? r->stability_error : std::string{}});
  }
  rec.numeric.push_back({"revolutions", {r ? static_cast<double>(r->revolutions) : 0.0}});
  rec.numeric.push_back({"wall_time_s", {wall_time_s}});
  rec.numeric.push_back({"case_id", {static_cast<double>(p.case_id)}});
  rec.numeric.push_back({"case_status", {static_cast<double>(status)}});
  if (start != kStartNone) rec.numeric.push_back({"case_start", {static_cast<double>(start)}});
  rec.strings.push_back({"error_message", ok ? std::string{} : error});
  return rec;
}

}  // namespace rs::runner

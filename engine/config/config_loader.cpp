#include "engine/config/config_loader.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <tuple>

#include "engine/config/input_file.hpp"
#include "engine/config/message_text.hpp"

namespace rs {
namespace {

constexpr std::string_view kPresetKey = "preset";
constexpr std::string_view kPresetBo105 = "bo105";

// ---- suggestions --------------------------------------------------------------------------------

std::string_view field_part(std::string_view dotted) {
  const auto dot = dotted.rfind('.');
  return dot == std::string_view::npos ? dotted : dotted.substr(dot + 1);
}

// The registry key closest to a misspelled one: first by the whole dotted name, then, for a key put in
// the wrong table (rotor.mu) or given without one (mu), by the field name alone.
std::optional<std::string_view> closest_key(std::string_view name) {
  std::vector<std::string_view> names, fields;
  for (const auto& k : config_keys()) {
    names.push_back(k.name);
    fields.push_back(k.key());
  }
  if (const auto best = closest(name, names, true)) return best;
  const auto f = closest(field_part(name), fields, true);
  if (!f) return std::nullopt;
  return names[static_cast<std::size_t>(std::find(fields.begin(), fields.end(), *f) - fields.begin())];
}

bool is_table(std::string_view name) {
  return std::ranges::any_of(config_tables(), [&](const TableInfo& t) { return t.name == name; });
}

std::string unknown_key_message(std::string_view name) {
  // A known dotted name that reached here was one quoted key: TOML reads "inflow.model" = ... as a
  // key whose name contains a dot, not as the key model of the table inflow.
  if (const auto dot = name.rfind('.'); dot != std::string_view::npos && find_key(name))
    return "'\"" + std::string(name) + "\"' is one quoted key whose name contains a dot: write " +
           std::string(name) + " = ... without the quotes, or " + std::string(name.substr(dot + 1)) +
           " = ... under [" + std::string(name.substr(0, dot)) + "]";
  std::string msg = "unknown key '" + excerpt(name) + "'";
  if (const auto s = closest_key(name)) return msg + " (did you mean '" + std::string(*s) + "'?)";
  const auto dot = name.find('.');
  if (dot != std::string_view::npos && is_table(name.substr(0, dot))) {
    const auto table = name.substr(0, dot);
    msg += "; the keys of [" + std::string(table) + "] are:";
    const char* sep = " ";
    for (const auto& k : config_keys()) {
      if (k.table() == table) msg += sep + std::string(k.key()), sep = ", ";
    }
  }
  return msg;
}

std::string unknown_table_message(std::string_view name) {
  std::string msg = "unknown table [" + excerpt(name) + "]";
  std::vector<std::string_view> tables;
  for (const auto& t : config_tables()) tables.push_back(t.name);
  if (const auto best = closest(name, tables, true))
    return msg + " (did you mean [" + std::string(*best) + "]?)";
  msg += "; the tables are:";
  const char* sep = " ";
  for (const auto& t : config_tables()) msg += sep + std::string(t.name), sep = ", ";
  return msg;
}

// ---- checking one value -------------------------------------------------------------------------

std::string unit_suffix(const KeyInfo& k) {
  return (k.unit.empty() || k.unit == "1") ? std::string() : " (" + std::string(k.unit) + ")";
}

// The value as the user would recognise it in a message ("-1", "nan", "\"hover\"").
std::string value_text(const toml::node& n) {
  if (const auto* i = n.as_integer()) return std::to_string(i->get());
  if (const auto* f = n.as_floating_point()) return format_double(f->get());
  if (const auto* b = n.as_boolean()) return b->get() ? "true" : "false";
  if (const auto* s = n.as_string()) return format_toml_value(KeyValue{excerpt(s->get())});
  return toml_noun(n);
}

std::string expected(const KeyInfo& k) {
  switch (k.type) {
    case KeyType::integer:
      return "an integer";
    case KeyType::real:
    case KeyType::optional_real:
      return "a number";
    case KeyType::boolean:
      return "true or false";
    case KeyType::string:
      return "a string";
    case KeyType::enumeration:
      return "a string";
  }
  return "?";
}

std::string type_error(const KeyInfo& k, const toml::node& n) {
  std::string msg =
      std::string(k.name) + ": expected " + expected(k) + unit_suffix(k) + ", got " + toml_noun(n);
  if (n.is_value()) msg += " " + value_text(n);
  return msg;
}

std::string range_error(std::string_view name, const std::string& text, const KeyInfo& k, double x) {
  const std::string finite = std::isfinite(x) ? "" : "finite and ";
  return std::string(name) + " = " + text + " is out of range: must be " + finite + k.range.describe() +
         unit_suffix(k);
}

std::string choice_error(const KeyInfo& k, const std::string& got) {
  std::string msg = std::string(k.name) + " = " + format_toml_value(KeyValue{excerpt(got)}) +
                    " is not allowed: must be one of";
  const char* sep = " ";
  for (const auto c : k.choices) msg += sep + format_toml_value(KeyValue{std::string(c)}), sep = ", ";
  if (const auto best = closest(got, k.choices, true))
    msg += " (did you mean \"" + std::string(*best) + "\"?)";
  return msg;
}

struct Checked {
  std::optional<KeyValue> value;
  std::string error;  // set when value is empty
};

Checked fail(std::string msg) {
  return {std::nullopt, std::move(msg)};
}

// Type, range and allowed-value check of one TOML value for one key.
Checked check_value(const KeyInfo& k, const toml::node& n) {
  switch (k.type) {
    case KeyType::integer: {
      const auto* i = n.as_integer();
      if (!i) return fail(type_error(k, n));
      const std::int64_t v = i->get();
      // Compared as double: every bound is a small integer, so this is exact where it matters.
      if (!k.range.contains(static_cast<double>(v))) {
        return fail(range_error(k.name, std::to_string(v), k, static_cast<double>(v)));
      }
      return {KeyValue{v}, {}};
    }
    case KeyType::real:
    case KeyType::optional_real: {
      double v;
      if (const auto* i = n.as_integer()) {
        v = static_cast<double>(i->get());  // "radius = 5" means 5.0
      } else if (const auto* f = n.as_floating_point()) {
        v = f->get();
      } else {
        return fail(type_error(k, n));
      }
      if (!k.range.contains(v)) return fail(range_error(k.name, value_text(n), k, v));
      // A subnormal value (4.9e-324) passes "> 0" but means nothing and breaks the physics later.
      if (std::fpclassify(v) == FP_SUBNORMAL)
        return fail(std::string(k.name) + " = " + value_text(n) +
                    " is too small to mean anything (a subnormal number, below 2.2e-308)");
      return {KeyValue{v}, {}};
    }
    case KeyType::boolean: {
      const auto* b = n.as_boolean();
      if (!b) return fail(type_error(k, n));
      return {KeyValue{b->get()}, {}};
    }
    case KeyType::string: {
      const auto* s = n.as_string();
      if (!s) return fail(type_error(k, n));
      return {KeyValue{s->get()}, {}};
    }
    case KeyType::enumeration: {
      const auto* s = n.as_string();
      if (!s) return fail(type_error(k, n));
      if (std::ranges::find(k.choices, std::string_view(s->get())) == k.choices.end()) {
        return fail(choice_error(k, s->get()));
      }
      return {KeyValue{s->get()}, {}};
    }
  }
  return fail("internal error: unhandled key type");
}

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t");
  return std::string(s.substr(b, e - b + 1));
}

struct Problem {
  std::uint32_t line, column;
  std::string message;
};

void throw_problems(std::vector<Problem>& problems) {
  std::ranges::stable_sort(problems, [](const Problem& a, const Problem& b) {
    return std::tie(a.line, a.column) < std::tie(b.line, b.column);
  });
  std::string all;
  for (const auto& p : problems) all += (all.empty() ? "" : "\n") + p.message;
  throw ConfigError(all);
}

}  // namespace

CaseConfig preset_config(std::string_view name) {
  if (name == kPresetBo105) return CaseConfig{};
  throw ConfigError("unknown preset '" + std::string(name) + "' (the presets are: bo105)");
}

toml::table parse_toml_file(const std::string& path) {
  return parse_toml_text(read_input_file(path, kMaxConfigFileBytes, "configuration file"), path);
}

toml::table parse_toml_text(const std::string& text, const std::string& path) {
  try {
    return toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw ConfigError(path + ":" + std::to_string(b.line) + ":" + std::to_string(b.column) + ": " +
                      std::string(e.description()));
  }
}

void apply_toml(CaseConfig& cfg, const toml::table& doc, const std::string& source_name) {
  CaseConfig work = cfg;
  std::vector<Problem> problems;
  auto report = [&](const toml::source_region& where, const std::string& msg) {
    const auto& b = where.begin;
    std::string prefix = source_name;
    if (b.line > 0) prefix += ":" + std::to_string(b.line) + ":" + std::to_string(b.column);
    problems.push_back({b.line, b.column, prefix + ": " + msg});
  };

  // The preset comes first whatever its place in the file: the file's keys are changes to it.
  if (const toml::node* p = doc.get(kPresetKey)) {
    if (const auto* s = p->as_string()) {
      try {
        work = preset_config(s->get());
      } catch (const ConfigError& e) {
        report(p->source(), e.what());
      }
    } else {
      report(p->source(), "preset: expected a string, got " + toml_noun(*p) + " " + value_text(*p));
    }
  }

  for (auto&& [table_key, node] : doc) {
    const std::string_view table = table_key.str();
    if (table == kPresetKey) continue;
    if (!is_table(table)) {
      report(table_key.source(), node.is_table() ? unknown_table_message(table) : unknown_key_message(table));
      continue;
    }
    const auto* entries = node.as_table();
    if (!entries) {
      report(node.source(), "'" + std::string(table) + "' must be a table [" + std::string(table) +
                                "], got " + toml_noun(node) + " " + value_text(node));
      continue;
    }
    for (auto&& [key, value] : *entries) {
      const std::string name = std::string(table) + "." + std::string(key.str());
      const KeyInfo* info = find_key(name);
      if (!info) {
        report(key.source(), unknown_key_message(name));
        continue;
      }
      const Checked c = check_value(*info, value);
      if (c.value) {
        info->set(work, *c.value);
      } else {
        report(value.source(), c.error);
      }
    }
  }
  if (!problems.empty()) throw_problems(problems);
  cfg = std::move(work);
}

void apply_set(CaseConfig& cfg, const std::string& assignment) {
  const std::string source = "--set " + assignment;
  const auto eq = assignment.find('=');
  if (eq == std::string::npos) throw ConfigError(source + ": expected table.key=value");
  const std::string name = trim(std::string_view(assignment).substr(0, eq));
  const std::string text = trim(std::string_view(assignment).substr(eq + 1));
  const KeyInfo* info = find_key(name);
  if (!info) throw ConfigError(source + ": " + unknown_key_message(name));

  // The value is parsed as the right-hand side of a TOML key-value pair; a second key (an embedded
  // newline) or a parse failure leaves no node.
  std::optional<toml::table> parsed;
  try {
    parsed = toml::parse("v = " + text, std::string_view{"--set"});
  } catch (const toml::parse_error&) {
  }
  const toml::node* node = (parsed && parsed->size() == 1) ? parsed->get("v") : nullptr;
  std::optional<toml::value<std::string>> bare;
  if ((info->type == KeyType::string || info->type == KeyType::enumeration) && !(node && node->is_string())) {
    node = &bare.emplace(text);
  }
  if (!node) {
    throw ConfigError(source + ": " + std::string(info->name) + ": expected " + expected(*info) +
                      unit_suffix(*info) + ", got '" + text + "'");
  }
  const Checked c = check_value(*info, *node);
  if (!c.value) throw ConfigError(source + ": " + c.error);
  info->set(cfg, *c.value);  // one field: nothing to undo if it cannot fail
}

CaseConfig load_case_config(const std::string& file, const std::vector<std::string>& sets) {
  CaseConfig cfg = preset_config(kPresetBo105);
  if (!file.empty()) apply_toml(cfg, parse_toml_file(file), file);
  for (const auto& s : sets) apply_set(cfg, s);
  validate(cfg);
  return cfg;
}

void validate(const CaseConfig& c) {
  std::vector<std::string> errors;
  for (const auto& k : config_keys()) {
    const KeyValue v = k.get(c);
    if (const auto* d = std::get_if<double>(&v); d && !k.range.contains(*d)) {
      errors.push_back(range_error(k.name, format_double(*d), k, *d));
    } else if (const auto* i = std::get_if<std::int64_t>(&v);
               i && !k.range.contains(static_cast<double>(*i))) {
      errors.push_back(range_error(k.name, std::to_string(*i), k, static_cast<double>(*i)));
    } else if (const auto* s = std::get_if<std::string>(&v);
               s && k.type == KeyType::enumeration && std::ranges::find(k.choices, *s) == k.choices.end()) {
      errors.push_back(choice_error(k, *s));
    }
  }
  auto num = [](double x) { return format_double(x); };
  auto need = [&](bool ok, const std::string& msg) {
    if (!ok) errors.push_back(msg);
  };

  need(c.rotor.chord < c.rotor.radius,
       "rotor.chord = " + num(c.rotor.chord) + " must be smaller than rotor.radius = " + num(c.rotor.radius));
  need(c.tail_rotor.chord < c.tail_rotor.radius,
       "tail_rotor.chord = " + num(c.tail_rotor.chord) +
           " must be smaller than tail_rotor.radius = " + num(c.tail_rotor.radius));
  // Airloads act on the elastic blade, which starts at the root offset.
  need(c.rotor.root_offset <= c.aero.root_cutout,
       "rotor.root_offset = " + num(c.rotor.root_offset) + " must not exceed aero.root_cutout = " +
           num(c.aero.root_cutout) + " (airloads act only on the blade)");
  const auto modes = [&](std::string_view key, int n) {
    need(n <= c.blade.ritz_functions,
         "blade." + std::string(key) + " = " + std::to_string(n) +
             " must not exceed blade.ritz_functions = " + std::to_string(c.blade.ritz_functions) +
             " (modes are combinations of the Ritz functions)");
  };
  modes("flap_modes", c.blade.flap_modes);
  modes("lag_modes", c.blade.lag_modes);
  modes("torsion_modes", c.blade.torsion_modes);

  // The other blades are the reference blade shifted by steps_per_rev / N_b samples, so the shift must
  // be a whole number of samples; the (N_b +- 1)/rev root loads behind the N_b/rev hub loads must be
  // resolved.
  const int nb = c.rotor.blades, steps = c.solver.steps_per_rev;
  need(nb > 0 && steps % nb == 0, "solver.steps_per_rev = " + std::to_string(steps) +
                                      " must be a multiple of rotor.blades = " + std::to_string(nb) +
                                      " (the other blades are whole-sample phase shifts of the first)");
  need(steps > 2 * (nb + 1), "solver.steps_per_rev = " + std::to_string(steps) +
                                 " must exceed 2 (rotor.blades + 1) = " + std::to_string(2 * (nb + 1)) +
                                 " to resolve the (N_b + 1)/rev blade loads");

  // The free wake: one blade's wake, phase-shifted by whole wake steps for the others (blade
  // periodicity), sampled from the blade's own revolution record at whole samples.
  if (c.inflow.model == InflowModel::free_wake) {
    const double per_rev = 360.0 / c.wake.azimuth_step_deg;
    const long J = std::lround(per_rev);
    need(std::abs(per_rev - static_cast<double>(J)) < 1e-9,
         "wake.azimuth_step_deg = " + num(c.wake.azimuth_step_deg) + " must divide 360 deg into whole steps");
    if (std::abs(per_rev - static_cast<double>(J)) < 1e-9) {
      need(J % nb == 0, "360 / wake.azimuth_step_deg = " + std::to_string(J) +
                            " must be a multiple of rotor.blades = " + std::to_string(nb) +
                            " (the other blades' wakes are whole-step phase shifts of the first)");
      need(steps % J == 0, "solver.steps_per_rev = " + std::to_string(steps) +
                               " must be a multiple of 360 / wake.azimuth_step_deg = " + std::to_string(J) +
                               " (the wake samples the blade's circulation at whole steps)");
    }
    // The lifting line's tip trailer 0.003 R from the last station gives the circulation-inflow loop a
    // gain of 5 - 10, which the plain update does not hold: a trimmed hover diverged in 4 revolutions.
    need(c.wake.lifting_line_core_chords == 0.0 || c.wake.circulation_update == CirculationUpdate::newton,
         "wake.lifting_line_core_chords = " + num(c.wake.lifting_line_core_chords) +
             " needs wake.circulation_update = \"newton\" (the unrolled near wake's loop gain near the "
             "tip diverges under the fixed-point update)");
  }

  // The actuated segment lies on the part of the blade that carries airloads.
  if (c.actuator.kind != ActuatorKind::none) {
    const double lo = c.actuator.segment_center - 0.5 * c.actuator.segment_length;
    const double hi = c.actuator.segment_center + 0.5 * c.actuator.segment_length;
    need(lo >= c.aero.root_cutout && hi <= 1.0,
         "actuator.segment_center +- actuator.segment_length / 2 = [" + num(lo) + ", " + num(hi) +
             "] must lie within [aero.root_cutout, 1] = [" + num(c.aero.root_cutout) + ", 1]");
  }
  need(c.aero.airfoil_fit_min_deg < c.aero.airfoil_fit_max_deg,
       "aero.airfoil_fit_min_deg = " + num(c.aero.airfoil_fit_min_deg) +
           " must be below aero.airfoil_fit_max_deg = " + num(c.aero.airfoil_fit_max_deg) +
           " (the alpha window of the airfoil table's linear part)");
  if (c.actuator.kind == ActuatorKind::microflap) {
    need(c.actuator.microflap_delta0 <= c.actuator.microflap_max,
         "actuator.microflap_delta0 = " + num(c.actuator.microflap_delta0) +
             " must not exceed actuator.microflap_max = " + num(c.actuator.microflap_max) +
             " (the flap deploys between 0 and its maximum)");
  }

  // The compressible indicial aerodynamics (beta^2 = 1 - M^2) need subsonic sections everywhere.
  const double tip_speed = c.rotor.omega * c.rotor.radius;
  const double advancing_mach = (1.0 + c.flight.mu) * tip_speed / c.flight.speed_of_sound;
  need(advancing_mach < 1.0,
       "advancing-tip Mach number (1 + flight.mu) rotor.omega rotor.radius / "
       "flight.speed_of_sound = " +
           num(advancing_mach) + " must be < 1 (the section aerodynamics are subsonic)");
  const double tail_mach =
      (c.tail_rotor.omega * c.tail_rotor.radius + c.flight.mu * tip_speed) / c.flight.speed_of_sound;
  need(tail_mach < 1.0,
       "advancing-tip Mach number of the tail rotor (tail_rotor.omega tail_rotor.radius + "
       "flight.mu rotor.omega rotor.radius) / flight.speed_of_sound = " +
           num(tail_mach) + " must be < 1");

  if (!errors.empty()) {
    std::string all = "inconsistent configuration: ";
    for (std::size_t i = 0; i < errors.size(); ++i) all += (i ? "\n  " : "") + errors[i];
    throw ConfigError(all);
  }
}

std::vector<std::string> config_warnings(const CaseConfig& c) {
  std::vector<std::string> w;
  const CaseConfig d;
  const auto unused_target = [&](std::string_view mode, double freq, double default_freq,
                                 const std::optional<double>& stiffness) {
    if (stiffness && freq != default_freq) {
      w.push_back("blade." + std::string(mode) + "_frequency = " + format_double(freq) +
                  " is unused: blade." + std::string(mode) + "_stiffness is set and replaces it");
    }
  };
  unused_target("flap", c.blade.flap_frequency, d.blade.flap_frequency, c.blade.flap_stiffness);
  unused_target("lag", c.blade.lag_frequency, d.blade.lag_frequency, c.blade.lag_stiffness);
  unused_target("torsion", c.blade.torsion_frequency, d.blade.torsion_frequency, c.blade.torsion_stiffness);
  if (c.flight.trim == TrimMode::propulsive && c.flight.shaft_angle_deg != 0.0) {
    w.push_back("flight.shaft_angle_deg = " + format_double(c.flight.shaft_angle_deg) +
                " is unused: propulsive trim solves for the shaft angle");
  }
  const auto unused_aero = [&](std::string_view key, double v, double dv, std::string_view why) {
    if (v != dv)
      w.push_back("aero." + std::string(key) + " = " + format_double(v) + " is unused: " + std::string(why));
  };
  if (!c.aero.airfoil_table.empty()) {
    for (const auto& [key, v, dv] :
         {std::tuple{"cd0", c.aero.cd0, d.aero.cd0},
          {"cd1", c.aero.cd1, d.aero.cd1},
          {"cd2", c.aero.cd2, d.aero.cd2},
          {"cm0", c.aero.cm0, d.aero.cm0},
          {"alpha_critical_deg", c.aero.alpha_critical_deg, d.aero.alpha_critical_deg}})
      unused_aero(key, v, dv, "aero.airfoil_table is set");
  } else {
    unused_aero("airfoil_fit_min_deg", c.aero.airfoil_fit_min_deg, d.aero.airfoil_fit_min_deg,
                "aero.airfoil_table is empty");
    unused_aero("airfoil_fit_max_deg", c.aero.airfoil_fit_max_deg, d.aero.airfoil_fit_max_deg,
                "aero.airfoil_table is empty");
  }
  if (!c.aero.rfa_table.empty() && c.aero.indicial != d.aero.indicial) {
    w.push_back("aero.indicial = \"" + std::string(to_string(c.aero.indicial)) +
                "\" is unused: aero.rfa_table is set");
  }
  // A first mode within 0.02/rev of a harmonic that the rotor is forced at (1/rev up to (N_b + 1)/rev)
  // responds resonantly; legitimate to study, rarely intended. A stiff in-plane rotor (lag above 1/rev)
  // is not warned about as such.
  const auto near_harmonic = [&](std::string_view mode, double freq, const std::optional<double>& stiffness) {
    if (stiffness) return;  // the frequency target is not what the structure will have
    const double n = std::round(freq);
    if (n >= 1 && n <= c.rotor.blades + 1 && std::abs(freq - n) < 0.02) {
      w.push_back("blade." + std::string(mode) + "_frequency = " + format_double(freq) +
                  " is within 0.02/rev of " + std::to_string(static_cast<int>(n)) +
                  "/rev forcing: expect a resonant response");
    }
  };
  near_harmonic("flap", c.blade.flap_frequency, c.blade.flap_stiffness);
  near_harmonic("lag", c.blade.lag_frequency, c.blade.lag_stiffness);
  near_harmonic("torsion", c.blade.torsion_frequency, c.blade.torsion_stiffness);
  // A closed loop stops when an update would move the control by less than control.update_tol. With the
  // free wake every held run's loads carry the geometry's convergence error; at 1e-3 R it moved the
  // control by 0.003-0.007 per update (mu = 0.30, update_tol 1e-3), and at 2e-4 R the loop converged in
  // 3-5 updates at 0.1-2.7 kW (README, "Closed-loop HHC").
  constexpr double kClosedLoopWakeTolerance = 2e-4;
  if (c.control.hhc != HhcMode::none && c.inflow.model == InflowModel::free_wake &&
      c.wake.tolerance > kClosedLoopWakeTolerance) {
    w.push_back("wake.tolerance = " + format_double(c.wake.tolerance) +
                " with a closed loop (control.hhc): the wake's convergence error moves the control by more "
                "than control.update_tol, so the loop may run to control.max_updates; 2e-4 lets it converge");
  }
  return w;
}

std::string to_toml(const CaseConfig& cfg, TomlStyle style) {
  const bool annotated = style == TomlStyle::annotated;
  std::string out;
  if (annotated) {
    out +=
        "# rotorsweep case configuration: every key with its default (`rotorsweep keys --toml`).\n"
        "# Each key is preceded by its description, (unit; allowed values) and [where the default comes\n"
        "# from: S sourced, C commonly quoted, E engineering estimate]. See docs/configuration.md.\n";
  } else {
    out += "# rotorsweep case configuration, fully resolved: every key.\n";
  }
  out += "preset = \"bo105\"\n";
  std::string_view table;
  for (const auto& k : config_keys()) {
    if (k.table() != table) {
      table = k.table();
      out += "\n[" + std::string(table) + "]\n";
      if (annotated) {
        for (const auto& t : config_tables()) {
          if (t.name == table) out += "# " + std::string(t.description) + "\n";
        }
      }
    }
    if (annotated) {
      out += "\n# " + std::string(k.description) + " (";
      if (!k.unit.empty() && k.unit != "1") out += std::string(k.unit) + "; ";
      switch (k.type) {
        case KeyType::integer:
        case KeyType::real:
        case KeyType::optional_real:
          out += k.range.describe();
          break;
        case KeyType::boolean:
          out += "true or false";
          break;
        case KeyType::string:
          out += "a string";
          break;
        case KeyType::enumeration: {
          out += "one of";
          const char* sep = " ";
          for (const auto ch : k.choices) out += sep + std::string(ch), sep = ", ";
          break;
        }
      }
      out += ")";
      if (!k.confidence.empty()) out += " [" + std::string(k.confidence) + "]";
      out += "\n";
    }
    const KeyValue v = k.get(cfg);
    if (std::holds_alternative<std::monostate>(v)) {
      // TOML has no null: an unset optional can only be shown, not written.
      out += "# " + std::string(k.key()) + " = (unset)\n";
    } else {
      out += std::string(k.key()) + " = " + format_toml_value(v) + "\n";
    }
  }
  return out;
}

std::string toml_noun(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a floating-point number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    case toml::node_type::none:
      break;
  }
  return "nothing";
}

}  // namespace rs

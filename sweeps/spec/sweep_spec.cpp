// Loading a sweep spec: [sweep], [base], [axes], [sampling] (docs/sweep-spec.md).
#include "sweeps/spec/sweep_spec.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <tuple>

#include "engine/config/config_loader.hpp"
#include "engine/config/config_registry.hpp"
#include "engine/config/input_file.hpp"
#include "engine/config/message_text.hpp"

namespace rs::sweep {
namespace {

// A sweep holds at most 10^7 cases (a cube of ~4 GB allocated up front, a journal of ~0.3 GB; at
// 0.5 s a case, 60 core-days) and an axis at most as many values: bigger studies are several sweeps.
constexpr double kMaxCases = 1e7;
constexpr double kMaxAxisValues = kMaxCases;

struct Problem {
  std::uint32_t line, column;
  std::string message;
};

class Problems {
 public:
  explicit Problems(std::string source) : source_(std::move(source)) {}
  void add(const toml::source_region& where, const std::string& msg) {
    add(where.begin.line, where.begin.column, msg);
  }
  void add(std::uint32_t line, std::uint32_t column, const std::string& msg) {
    std::string prefix = source_;
    if (line > 0) prefix += ":" + std::to_string(line) + ":" + std::to_string(column);
    list_.push_back({line, column, prefix + ": " + msg});
  }
  // A message that already carries its position ("file:line:col: ..."), as from rs::apply_toml.
  void add_positioned(const std::string& msg) {
    std::uint32_t line = 0, column = 0;
    if (msg.rfind(source_ + ":", 0) == 0) {
      std::sscanf(msg.c_str() + source_.size() + 1, "%u:%u", &line, &column);
    }
    list_.push_back({line, column, msg});
  }
  bool empty() const { return list_.empty(); }
  [[noreturn]] void raise() {
    std::ranges::stable_sort(list_, [](const Problem& a, const Problem& b) {
      return std::tie(a.line, a.column) < std::tie(b.line, b.column);
    });
    std::string all;
    for (const auto& p : list_) all += (all.empty() ? "" : "\n") + p.message;
    throw ConfigError(all);
  }

 private:
  std::string source_;
  std::vector<Problem> list_;
};

// " (did you mean 'x'?)" for the closest of the candidates (engine/config/message_text.hpp), else "".
std::string suggestion(std::string_view word, const std::vector<std::string_view>& candidates) {
  const auto best = rs::closest(word, candidates);
  return best ? " (did you mean '" + std::string(*best) + "'?)" : "";
}

std::string join(const std::vector<std::string_view>& words) {
  std::string out;
  for (const auto w : words) out += (out.empty() ? "" : ", ") + std::string(w);
  return out;
}

std::optional<double> number(const toml::node& n) {
  if (const auto* i = n.as_integer()) return static_cast<double>(i->get());
  if (const auto* f = n.as_floating_point()) return f->get();
  return std::nullopt;
}

// Generated values are rounded to 15 significant digits, so 0.2 + 2 * 0.05 is 0.3, not 0.30000000000000004.
double round15(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.15g", x);
  return std::strtod(buf, nullptr);
}

std::string text_of(double x) {
  return rs::format_double(x);
}

// The message the case loader gives for an unknown key, with its suggestion.
std::string unknown_key_message(const std::string& name) {
  rs::CaseConfig scratch;
  const std::string assignment = name + "=0";
  try {
    rs::apply_set(scratch, assignment);
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    const std::string prefix = "--set " + assignment + ": ";
    return msg.rfind(prefix, 0) == 0 ? msg.substr(prefix.size()) : msg;
  }
  return "unknown key '" + name + "'";
}

// Named study axes (docs/sweep-spec.md): open_loop's short names for its [actuator] keys. "actuator"
// chooses the device (actuator.kind); the others are numeric.
struct NamedAxis {
  std::string_view name, key;
};
constexpr NamedAxis kOpenLoopAxes[] = {
    {"harmonic", "actuator.harmonic"},
    {"phase_offset_deg", "actuator.phase_offset_deg"},
    {"amplitude", "actuator.amplitude"},
    {"actuator", "actuator.kind"},
};

constexpr NamedAxis kClosedLoopAxes[] = {
    {"actuator", "actuator.kind"},
    {"hhc", "control.hhc"},
    {"saturation_power_kw", "control.saturation_power_kw"},
};

// The configuration key a study's named axis stands for; empty when the name is not one. A
// sensitivity study's control is the harmonic signal: of the named axes only the device applies.
std::string_view study_axis_key(Study study, std::string_view name) {
  if (study == Study::sensitivity) return name == "actuator" ? "actuator.kind" : std::string_view{};
  if (study == Study::closed_loop) {
    for (const auto& a : kClosedLoopAxes)
      if (a.name == name) return a.key;
    return {};
  }
  if (study != Study::open_loop) return {};
  for (const auto& a : kOpenLoopAxes)
    if (a.name == name) return a.key;
  return {};
}

// The named axis a study gives a configuration key (the reverse of study_axis_key); empty if none.
std::string_view study_axis_name(Study study, std::string_view key) {
  for (const auto& a : kOpenLoopAxes)
    if (study_axis_key(study, a.name) == key) return a.name;
  for (const auto& a : kClosedLoopAxes)
    if (study_axis_key(study, a.name) == key) return a.name;
  return {};
}

// Why a choice axis over this key would give a dimension of identical cells in this study; empty if
// it does not.
std::string choice_without_effect(Study study, std::string_view key) {
  const std::string k(key), in = "study = \"" + std::string(to_string(study)) + "\"";
  if (key.starts_with("control.") && study != Study::closed_loop && study != Study::sensitivity)
    return in + " runs no control loop, so " + k + " changes nothing";
  if (key == "control.hhc" && study == Study::sensitivity)
    return in + " identifies T and runs no loop, so control.hhc changes nothing";
  if (key == "actuator.signal" && (study == Study::closed_loop || study == Study::sensitivity))
    return in + " always commands the harmonic signal, so actuator.signal changes nothing";
  if (key == "control.fd_stencil" && study == Study::sensitivity)
    return "the stencil sets the layout of T in the cube (fd_runs_per_point): run one sensitivity study "
           "per stencil";
  return {};
}

struct MethodName {
  std::string_view name;
  Sampling sampling;
};
constexpr MethodName kMethods[] = {
    {"grid", Sampling::grid},
    {"list", Sampling::list},
    {"lhs", Sampling::lhs},
    {"sobol", Sampling::sobol},
    {"centered", Sampling::centered},
    {"multidim_parameter_study", Sampling::grid},  // Dakota's names
    {"list_parameter_study", Sampling::list},
    {"centered_parameter_study", Sampling::centered},
    {"sampling", Sampling::lhs},  // with sample_type = "lhs", Dakota's default
};

// Keys a table may hold; anything else is an error with a suggestion.
void check_keys(const toml::table& t, std::string_view table, const std::vector<std::string_view>& allowed,
                Problems& problems) {
  for (auto&& [key, node] : t) {
    if (std::ranges::find(allowed, key.str()) != allowed.end()) continue;
    problems.add(key.source(), "unknown key '" + rs::excerpt(key.str()) + "' in [" + std::string(table) +
                                   "]" + suggestion(key.str(), allowed) + "; the keys of [" +
                                   std::string(table) + "] are: " + join(allowed));
  }
}

template <class T>
const toml::value<T>* typed(const toml::table& t, std::string_view table, std::string_view key,
                            std::string_view what, Problems& problems) {
  const toml::node* n = t.get(key);
  if (!n) return nullptr;
  if (const auto* v = n->as<T>()) return v;
  problems.add(n->source(), std::string(table) + "." + std::string(key) + ": expected " + std::string(what) +
                                ", got " + rs::toml_noun(*n));
  return nullptr;
}

// The value of one [base] key as a --set right-hand side.
std::string set_text(const toml::node& n) {
  if (const auto* i = n.as_integer()) return std::to_string(i->get());
  if (const auto* f = n.as_floating_point()) return rs::format_double(f->get());
  if (const auto* b = n.as_boolean()) return b->get() ? "true" : "false";
  if (const auto* s = n.as_string()) return rs::format_toml_value(rs::KeyValue{s->get()});
  return {};
}

struct RawAxis {
  std::string name;
  const toml::key* key;
  const toml::node* value;
};

bool whole(double x) {
  return std::abs(x - std::round(x)) <= 1e-9 * std::max(1.0, std::abs(x));
}

// An axis of a grid, list or centered study, or the bounds of lhs/sobol, from its TOML value.
class AxisReader {
 public:
  AxisReader(Sampling sampling, const rs::CaseConfig& base, Problems& problems)
      : sampling_(sampling), base_(base), problems_(problems) {}

  std::optional<std::vector<double>> read(const std::string& name, const rs::KeyInfo& info,
                                          const toml::node& n) {
    name_ = name;
    info_ = &info;
    if (const auto* arr = n.as_array()) return read_array(*arr);
    if (const auto* t = n.as_table()) return read_table(*t);
    return fail(n,
                "expected a list of numbers or a table such as {start = 0.2, stop = 0.4, step = 0.05}, got " +
                    rs::toml_noun(n));
  }

 private:
  std::nullopt_t fail(const toml::node& n, const std::string& msg) {
    problems_.add(n.source(), name_ + ": " + msg);
    return std::nullopt;
  }

  std::optional<double> num(const toml::table& t, std::string_view key) {
    const toml::node* n = t.get(key);
    if (!n) return std::nullopt;
    const auto v = number(*n);
    if (!v) {
      fail(*n, std::string(key) + " must be a number, got " + rs::toml_noun(*n));
      bad_ = true;
    } else if (!std::isfinite(*v)) {
      fail(*n, std::string(key) + " must be finite, got " + text_of(*v));
      bad_ = true;
    }
    return v;
  }

  std::optional<std::int64_t> count(const toml::table& t, std::string_view key) {
    const toml::node* n = t.get(key);
    if (!n) return std::nullopt;
    const auto* i = n->as_integer();
    if (!i) {
      fail(*n, std::string(key) + " must be an integer, got " + rs::toml_noun(*n));
      bad_ = true;
      return std::nullopt;
    }
    return i->get();
  }

  bool integral_ok(const toml::node& where, const std::vector<double>& values) {
    if (!info_ || info_->type != rs::KeyType::integer) return true;
    for (const double v : values) {
      if (!whole(v)) {
        fail(where, "is an integer key: " + text_of(v) + " is not a whole number");
        return false;
      }
    }
    return true;
  }

  std::optional<std::vector<double>> read_array(const toml::array& arr) {
    if (sampling_ == Sampling::centered) {
      return fail(
          arr, "a centered study takes {step = ..., steps = ...} (and optionally center = ...), not a list");
    }
    if (arr.empty()) return fail(arr, "the axis is empty: give at least one value");
    std::vector<double> values;
    for (const auto& e : arr) {
      const auto v = number(e);
      if (!v) return fail(e, "expected numbers, got " + rs::toml_noun(e));
      if (!std::isfinite(*v)) return fail(e, "values must be finite, got " + text_of(*v));
      values.push_back(*v);
    }
    if (sampling_ == Sampling::lhs || sampling_ == Sampling::sobol) {
      if (values.size() != 2) {
        return fail(arr, "lhs and sobol axes take bounds [lower, upper] or {lower = ..., upper = ...}, got " +
                             std::to_string(values.size()) + " values");
      }
      return bounds(arr, values[0], values[1]);
    }
    if (values.size() > kMaxAxisValues)
      return fail(arr, std::to_string(values.size()) + " values, more than the 10^7 an axis may have");
    if (sampling_ == Sampling::grid) {
      // Sorted, a repeated value sits next to itself: O(n log n) for an axis of 10^6 values.
      std::vector<double> sorted = values;
      std::ranges::sort(sorted);
      const auto twice = std::ranges::adjacent_find(sorted);
      if (twice != sorted.end()) return fail(arr, "value " + text_of(*twice) + " appears twice");
    }
    if (!integral_ok(arr, values)) return std::nullopt;
    return values;
  }

  std::optional<std::vector<double>> bounds(const toml::node& where, double lo, double hi) {
    if (!(lo < hi)) {
      return fail(where, "lower bound " + text_of(lo) + " must be below upper bound " + text_of(hi));
    }
    if (info_ && info_->type == rs::KeyType::integer) {
      return fail(where,
                  "is an integer key: lhs and sobol sample continuous axes only (use a grid or a list)");
    }
    return std::vector<double>{lo, hi};
  }

  std::optional<std::vector<double>> read_table(const toml::table& t) {
    bad_ = false;
    std::vector<std::string_view> allowed;
    switch (sampling_) {
      case Sampling::grid:
        allowed = {"start", "stop", "step", "num", "lower", "upper", "partitions"};
        break;
      case Sampling::lhs:
      case Sampling::sobol:
        allowed = {"lower", "upper"};
        break;
      case Sampling::centered:
        allowed = {"center", "step", "steps"};
        break;
      case Sampling::list:
        return fail(t, "list sampling takes a column of values [v1, v2, ...] (or a CSV file), not a table");
    }
    for (auto&& [key, node] : t) {
      if (std::ranges::find(allowed, key.str()) == allowed.end()) {
        problems_.add(key.source(), name_ + ": unknown key '" + rs::excerpt(key.str()) + "' in the axis" +
                                        suggestion(key.str(), allowed) + "; " +
                                        std::string(to_string(sampling_)) + " axes take: " + join(allowed));
        bad_ = true;
      }
    }
    if (bad_) return std::nullopt;
    if (sampling_ == Sampling::lhs || sampling_ == Sampling::sobol) {
      const auto lo = num(t, "lower"), hi = num(t, "upper");
      if (bad_) return std::nullopt;
      if (!lo || !hi) return fail(t, "needs both lower and upper");
      return bounds(t, *lo, *hi);
    }
    if (sampling_ == Sampling::centered) return read_centered(t);
    if (t.contains("lower") || t.contains("upper") || t.contains("partitions")) return read_partitions(t);
    return read_range(t);
  }

  // Dakota's multidim_parameter_study: partitions + 1 evenly spaced values from lower to upper.
  std::optional<std::vector<double>> read_partitions(const toml::table& t) {
    if (t.contains("start") || t.contains("stop") || t.contains("step") || t.contains("num")) {
      return fail(t, "give either {lower, upper, partitions} or {start, stop, step|num}, not both");
    }
    const auto lo = num(t, "lower"), hi = num(t, "upper");
    const auto parts = count(t, "partitions");
    if (bad_) return std::nullopt;
    if (!lo || !hi || !parts) return fail(t, "needs lower, upper and partitions");
    if (*parts < 1)
      return fail(*t.get("partitions"), "partitions must be >= 1, got " + std::to_string(*parts));
    if (!(*lo < *hi)) return fail(t, "lower " + text_of(*lo) + " must be below upper " + text_of(*hi));
    return linspace(t, *lo, *hi, *parts + 1);
  }

  std::optional<std::vector<double>> linspace(const toml::node& where, double a, double b, std::int64_t n) {
    if (static_cast<double>(n) > kMaxAxisValues)
      return fail(where, std::to_string(n) + " values, more than the 10^7 an axis may have");
    std::vector<double> values(static_cast<std::size_t>(n));
    for (std::int64_t i = 0; i < n; ++i) {
      values[static_cast<std::size_t>(i)] =
          n == 1 ? a : round15(a + (b - a) * static_cast<double>(i) / static_cast<double>(n - 1));
    }
    if (n > 1) values.back() = b;
    if (!integral_ok(where, values)) return std::nullopt;
    return values;
  }

  std::optional<std::vector<double>> read_range(const toml::table& t) {
    const auto start = num(t, "start"), stop = num(t, "stop"), step = num(t, "step");
    const auto n = count(t, "num");
    if (bad_) return std::nullopt;
    if (!start || !stop) return fail(t, "needs start and stop (and step or num)");
    if (step && n) return fail(t, "give step or num, not both");
    if (!step && !n) return fail(t, "needs step or num");
    if (n) {
      if (*n < 1) return fail(*t.get("num"), "num must be >= 1, got " + std::to_string(*n));
      if (*n == 1 && *start != *stop) return fail(*t.get("num"), "num = 1 needs start == stop");
      return linspace(t, *start, *stop, *n);
    }
    const toml::node& at = *t.get("step");
    if (*step == 0) return fail(at, "step must not be zero");
    const double span = *stop - *start;
    if (span * *step < 0) {
      return fail(at, "step " + text_of(*step) + " has the wrong sign: from " + text_of(*start) + " to " +
                          text_of(*stop) + " needs a " + (span > 0 ? "positive" : "negative") + " step");
    }
    const double k = span / *step;
    if (k + 1 > kMaxAxisValues)
      return fail(at, text_of(std::floor(k + 1)) + " values, more than the 10^7 an axis may have");
    // stop is included when it lands within 1e-9 |step| of a step.
    const auto steps = static_cast<std::int64_t>(std::floor(k + 1e-9));
    std::vector<double> values;
    for (std::int64_t i = 0; i <= steps; ++i)
      values.push_back(round15(*start + static_cast<double>(i) * *step));
    if (std::abs(*start + static_cast<double>(steps) * *step - *stop) <= 1e-9 * std::abs(*step))
      values.back() = *stop;
    if (!integral_ok(t, values)) return std::nullopt;
    return values;
  }

  // Dakota's centered_parameter_study: centre +- j step, j = 1..steps.
  std::optional<std::vector<double>> read_centered(const toml::table& t) {
    auto center = num(t, "center");
    const auto step = num(t, "step");
    const auto steps = count(t, "steps");
    if (bad_) return std::nullopt;
    if (!step) return fail(t, "needs step (Dakota's step_vector entry)");
    if (!(*step > 0))
      return fail(*t.get("step"), "step " + text_of(*step) + " has the wrong sign: must be > 0");
    const std::int64_t s = steps.value_or(1);
    if (s < 0 || s > 100000) return fail(*t.get("steps"), "steps must be >= 0 and <= 100000");
    if (!center) {
      const rs::KeyValue v = info_->get(base_);
      if (const auto* d = std::get_if<double>(&v)) {
        center = *d;
      } else if (const auto* i = std::get_if<std::int64_t>(&v)) {
        center = static_cast<double>(*i);
      } else {
        return fail(t, "needs center: the base configuration leaves this optional key unset");
      }
    }
    std::vector<double> values;
    for (std::int64_t j = -s; j <= s; ++j)
      values.push_back(j == 0 ? *center : round15(*center + static_cast<double>(j) * *step));
    if (!integral_ok(t, values)) return std::nullopt;
    return values;
  }

  Sampling sampling_;
  const rs::CaseConfig& base_;
  Problems& problems_;
  std::string name_;
  const rs::KeyInfo* info_ = nullptr;
  bool bad_ = false;
};

std::string short_description(std::string_view d) {
  return std::string(d.substr(0, d.find(';')));
}

// A choice axis (inflow.model = ["uniform", "free_wake"], an open-loop "actuator", ...): distinct
// names of the key's choices, on a grid only (the cube holds it as a dimension of labels).
std::optional<std::vector<std::string>> read_choices(const std::string& name, const rs::KeyInfo& info,
                                                     const toml::node& n, Sampling sampling,
                                                     Problems& problems) {
  const auto* arr = n.as_array();
  if (sampling != Sampling::grid) {
    problems.add(n.source(), name + " chooses among names: such an axis needs grid sampling");
    return std::nullopt;
  }
  if (!arr || arr->empty()) {
    problems.add(n.source(), name + ": expected a list of names such as [\"" +
                                 std::string(info.choices.empty() ? "" : info.choices.back()) + "\"], got " +
                                 rs::toml_noun(n));
    return std::nullopt;
  }
  std::vector<std::string> labels;
  bool ok = true;
  for (const auto& e : *arr) {
    const auto* str = e.as_string();
    if (!str) {
      problems.add(e.source(), name + ": expected names, got " + rs::toml_noun(e));
      ok = false;
      continue;
    }
    const std::string v = str->get();
    if (std::ranges::find(info.choices, std::string_view(v)) == info.choices.end()) {
      problems.add(e.source(), name + ": unknown choice '" + rs::excerpt(v) + "'" +
                                   suggestion(v, info.choices) + "; the choices are: " + join(info.choices));
      ok = false;
    } else if (std::ranges::find(labels, v) != labels.end()) {
      problems.add(e.source(), name + ": '" + v + "' appears twice");
      ok = false;
    } else {
      labels.push_back(v);
    }
  }
  if (!ok) return std::nullopt;
  return labels;
}

// list sampling from a CSV file: a header of axis keys, then one row per case.
void read_list_file(SweepSpec& spec, Study study, Problems& problems, const toml::node& where) {
  std::istringstream in;
  try {
    in.str(rs::read_input_file(spec.list_file, rs::kMaxTableFileBytes, "list file"));
  } catch (const ConfigError& e) {
    problems.add(where.source(), std::string("sampling.file: ") + e.what());
    return;
  }
  const std::string& f = spec.list_file;
  std::string line;
  std::size_t lineno = 0;
  bool header = false;
  auto err = [&](const std::string& msg) {
    problems.add_positioned(f + ":" + std::to_string(lineno) + ": " + msg);
  };
  auto split = [](const std::string& s) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream ss(s);
    while (std::getline(ss, cell, ',')) {
      const auto b = cell.find_first_not_of(" \t\r\"");
      const auto e = cell.find_last_not_of(" \t\r\"");
      cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
    }
    return cells;
  };
  while (std::getline(in, line)) {
    ++lineno;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const auto cells = split(line);
    if (!header) {
      header = true;
      for (const auto& name : cells) {
        const std::string_view alias = study_axis_key(study, name);
        const std::string key = alias.empty() ? name : std::string(alias);
        const rs::KeyInfo* info = rs::find_key(key);
        if (info && info->type == rs::KeyType::enumeration) {
          err(name + " chooses among names: such an axis needs grid sampling (a list under [axes])");
        } else if (!info) {
          err(unknown_key_message(name));
        } else if (info->type != rs::KeyType::real && info->type != rs::KeyType::integer &&
                   info->type != rs::KeyType::optional_real) {
          err(name + " is a " + std::string(rs::type_name(info->type)) +
              " key; a sweep axis must be numeric");
        } else {
          for (const auto& a : spec.axes) {
            if (a.key == key) err("column " + name + " appears twice");
          }
          Axis a;
          a.key = key;
          a.name = alias.empty() ? std::string{} : name;
          a.units = std::string(info->unit);
          a.long_name = short_description(info->description);
          a.integer = info->type == rs::KeyType::integer;
          spec.axes.push_back(std::move(a));
        }
      }
      if (spec.axes.size() != cells.size()) return;
      continue;
    }
    if (cells.size() != spec.axes.size()) {
      err("expected " + std::to_string(spec.axes.size()) + " values, got " + std::to_string(cells.size()));
      return;
    }
    for (std::size_t j = 0; j < cells.size(); ++j) {
      double v = 0;
      const char* b = cells[j].data();
      const char* e = b + cells[j].size();
      if (!cells[j].empty() && *b == '+') ++b;
      const auto r = std::from_chars(b, e, v);
      if (cells[j].empty() || r.ec != std::errc() || r.ptr != e || !std::isfinite(v)) {
        err(spec.axes[j].key + ": '" + rs::excerpt(cells[j]) + "' is not a finite number");
        return;
      }
      if (spec.axes[j].integer && !whole(v)) {
        err(spec.axes[j].key + " is an integer key: " + text_of(v) + " is not a whole number");
        return;
      }
      spec.axes[j].values.push_back(v);
    }
  }
  if (!header || spec.axes.empty()) {
    problems.add_positioned(f + ": no header line naming the axes (e.g. flight.mu,flight.CW)");
  } else if (spec.axes[0].values.empty()) {
    problems.add_positioned(f + ": no points: give at least one row after the header");
  }
}

}  // namespace

std::string_view to_string(Study study) {
  switch (study) {
    case Study::baseline:
      return "baseline";
    case Study::open_loop:
      return "open_loop";
    case Study::sensitivity:
      return "sensitivity";
    case Study::closed_loop:
      return "closed_loop";
  }
  return "?";
}

std::string_view to_string(Sampling sampling) {
  switch (sampling) {
    case Sampling::grid:
      return "grid";
    case Sampling::list:
      return "list";
    case Sampling::lhs:
      return "lhs";
    case Sampling::sobol:
      return "sobol";
    case Sampling::centered:
      return "centered";
  }
  return "?";
}

SweepSpec load_sweep_spec(const std::string& path) {
  SweepSpec spec;
  spec.path = path;
  spec.text = rs::read_input_file(path, rs::kMaxConfigFileBytes, "sweep spec");
  const toml::table doc = rs::parse_toml_text(spec.text, path);  // file:line:col on a syntax error
  Problems problems(path);

  check_keys(doc, "top level", {"sweep", "base", "axes", "sampling"}, problems);
  auto section = [&](std::string_view name) -> const toml::table* {
    const toml::node* n = doc.get(name);
    if (!n) return nullptr;
    if (const auto* t = n->as_table()) return t;
    problems.add(n->source(), "'" + std::string(name) + "' must be a table [" + std::string(name) +
                                  "], got " + rs::toml_noun(*n));
    return nullptr;
  };
  const toml::table* sweep = section("sweep");
  const toml::table* base = section("base");
  const toml::table* axes = section("axes");
  const toml::table* sampling = section("sampling");

  // [sweep]
  spec.name = std::filesystem::path(path).stem().string();
  spec.study_name = "baseline";
  if (sweep) {
    check_keys(*sweep, "sweep", {"name", "study", "output", "threads", "retrim", "stability"}, problems);
    if (const auto* s = typed<std::string>(*sweep, "sweep", "name", "a string", problems))
      spec.name = s->get();
    if (const auto* s = typed<std::string>(*sweep, "sweep", "output", "a string", problems))
      spec.output = s->get();
    if (const auto* s = typed<std::string>(*sweep, "sweep", "study", "a string", problems)) {
      spec.study_name = s->get();
      if (spec.study_name == "baseline") {
        spec.study = Study::baseline;
      } else if (spec.study_name == "open_loop") {
        spec.study = Study::open_loop;
      } else if (spec.study_name == "sensitivity") {
        spec.study = Study::sensitivity;
      } else if (spec.study_name == "closed_loop") {
        spec.study = Study::closed_loop;
      } else {
        problems.add(s->source(), "sweep.study: unknown study '" + rs::excerpt(spec.study_name) + "'" +
                                      suggestion(spec.study_name,
                                                 {"baseline", "open_loop", "sensitivity", "closed_loop"}) +
                                      "; the studies are: baseline, open_loop, sensitivity, closed_loop");
      }
    }
    if (const auto* b = typed<bool>(*sweep, "sweep", "retrim", "true or false", problems)) {
      if (spec.study != Study::open_loop)
        problems.add(b->source(),
                     "sweep.retrim belongs to study = \"open_loop\" (it re-trims actuated cases)");
      spec.retrim = b->get();
    }
    if (const auto* b = typed<bool>(*sweep, "sweep", "stability", "true or false", problems)) {
      if (spec.study != Study::baseline && spec.study != Study::open_loop)
        problems.add(b->source(),
                     "sweep.stability belongs to study = \"baseline\" or \"open_loop\" (a closed loop's "
                     "control changes within the case, a sensitivity's cases are perturbations)");
      spec.stability = b->get();
    }
    if (const auto* i = typed<std::int64_t>(*sweep, "sweep", "threads", "an integer", problems)) {
      if (i->get() < 0 || i->get() > 4096) {
        problems.add(i->source(), "sweep.threads = " + std::to_string(i->get()) +
                                      " must be >= 0 (0: all cores) and <= 4096");
      } else {
        spec.threads = static_cast<int>(i->get());
      }
    }
  }
  if (spec.name.empty()) {
    problems.add(sweep && sweep->get("name") ? sweep->get("name")->source() : toml::source_region{},
                 "sweep.name must not be empty");
  }
  if (spec.output.empty()) spec.output = spec.name + ".h5";

  // [base]: checked by the case loader itself (same keys, same messages), then kept as assignments.
  rs::CaseConfig base_cfg = rs::preset_config("bo105");
  bool base_ok = true;
  if (base) {
    try {
      rs::apply_toml(base_cfg, *base, path);
    } catch (const ConfigError& e) {
      base_ok = false;
      std::istringstream lines(e.what());
      for (std::string l; std::getline(lines, l);) problems.add_positioned(l);
    }
    if (base_ok) {
      if (const auto* p = base->get_as<std::string>("preset")) spec.preset = p->get();
      std::vector<std::tuple<std::uint32_t, std::uint32_t, std::string>> sets;
      for (auto&& [table, node] : *base) {
        const auto* t = node.as_table();
        if (!t) continue;  // preset
        for (auto&& [key, value] : *t) {
          const auto& at = key.source().begin;
          sets.emplace_back(at.line, at.column,
                            std::string(table.str()) + "." + std::string(key.str()) + "=" + set_text(value));
          spec.base_where[std::string(table.str()) + "." + std::string(key.str())] =
              path + ":" + std::to_string(at.line) + ":" + std::to_string(at.column);
        }
      }
      std::ranges::sort(sets);
      for (auto& s : sets) spec.base_sets.push_back(std::get<2>(s));
    }
  }

  // [sampling] (read before the axes: it decides how they are read)
  const toml::node* file_node = nullptr;
  spec.method_name = "grid";
  if (sampling) {
    check_keys(*sampling, "sampling", {"method", "samples", "seed", "scramble", "file", "sample_type"},
               problems);
    if (const auto* m = typed<std::string>(*sampling, "sampling", "method", "a string", problems)) {
      spec.method_name = m->get();
      const auto it = std::ranges::find(kMethods, std::string_view(spec.method_name), &MethodName::name);
      if (it == std::end(kMethods)) {
        std::vector<std::string_view> names;
        for (const auto& k : kMethods) names.push_back(k.name);
        problems.add(m->source(), "unknown sampling method '" + rs::excerpt(spec.method_name) + "'" +
                                      suggestion(spec.method_name, names) +
                                      "; the methods are: grid, list, lhs, sobol, centered (Dakota's "
                                      "multidim_parameter_study, list_parameter_study, sampling with "
                                      "sample_type = \"lhs\", centered_parameter_study are accepted too)");
      } else {
        spec.sampling = it->sampling;
      }
    }
    if (const auto* st = typed<std::string>(*sampling, "sampling", "sample_type", "a string", problems)) {
      if (spec.method_name != "sampling") {
        problems.add(st->source(),
                     "sampling.sample_type belongs to method = \"sampling\" (Dakota's); use method = \"" +
                         rs::excerpt(st->get()) + "\"");
      } else if (st->get() != "lhs") {
        problems.add(st->source(), "sampling.sample_type = \"" + rs::excerpt(st->get()) +
                                       "\" is not supported: only \"lhs\"");
      }
    }
    if (const auto* n = typed<std::int64_t>(*sampling, "sampling", "samples", "an integer", problems)) {
      if (n->get() < 1 || static_cast<double>(n->get()) > kMaxCases) {
        problems.add(n->source(),
                     "sampling.samples = " + std::to_string(n->get()) + " must be >= 1 and <= 10^7");
      } else {
        spec.samples = static_cast<int>(std::min<std::int64_t>(n->get(), std::numeric_limits<int>::max()));
      }
    }
    if (const auto* s = typed<std::int64_t>(*sampling, "sampling", "seed", "an integer", problems)) {
      if (s->get() < 0) {
        problems.add(s->source(), "sampling.seed = " + std::to_string(s->get()) + " must be >= 0");
      } else {
        spec.seed = static_cast<unsigned long>(s->get());
      }
    }
    if (const auto* b = typed<bool>(*sampling, "sampling", "scramble", "true or false", problems))
      spec.scramble = b->get();
    if (const auto* f = typed<std::string>(*sampling, "sampling", "file", "a string", problems)) {
      file_node = f;
      const std::filesystem::path p(f->get());
      spec.list_file =
          p.is_absolute() ? p.string() : (std::filesystem::path(path).parent_path() / p).string();
    }
    const bool sampled = spec.sampling == Sampling::lhs || spec.sampling == Sampling::sobol;
    if (!sampled && sampling->contains("samples")) {
      problems.add(sampling->get("samples")->source(),
                   "sampling.samples is for lhs and sobol, not " + spec.method_name);
    }
    if (file_node && spec.sampling != Sampling::list) {
      problems.add(file_node->source(), "sampling.file is for list sampling, not " + spec.method_name);
    }
    if (spec.sampling != Sampling::sobol && sampling->contains("scramble")) {
      problems.add(sampling->get("scramble")->source(),
                   "sampling.scramble is for sobol, not " + spec.method_name);
    }
    if (sampled && !sampling->contains("samples")) {
      problems.add(sampling->source(), "sampling.samples is required for " + spec.method_name);
    }
  }

  // [axes], in declaration order (toml++ keeps tables sorted by name, so order by position).
  std::vector<RawAxis> raw;
  if (axes) {
    for (auto&& [key, node] : *axes) {
      const std::string name(key.str());
      const auto* group = node.as_table();
      if (name.find('.') == std::string::npos && group &&
          std::ranges::any_of(rs::config_tables(), [&](const rs::TableInfo& t) { return t.name == name; })) {
        for (auto&& [k, v] : *group) raw.push_back({name + "." + std::string(k.str()), &k, &v});
      } else {
        raw.push_back({name, &key, &node});
      }
    }
  }
  std::ranges::sort(raw, [](const RawAxis& a, const RawAxis& b) {
    const auto& x = a.key->source().begin;
    const auto& y = b.key->source().begin;
    return std::tie(x.line, x.column) < std::tie(y.line, y.column);
  });
  AxisReader reader(spec.sampling, base_cfg, problems);
  for (const auto& r : raw) {
    if (std::ranges::any_of(spec.axes, [&](const Axis& a) { return a.key == r.name; })) {
      problems.add(r.key->source(), "axis " + r.name + " is declared twice");
      continue;
    }
    const std::string_view alias = study_axis_key(spec.study, r.name);
    const std::string key = alias.empty() ? r.name : std::string(alias);
    if (!alias.empty() && std::ranges::any_of(spec.axes, [&](const Axis& a) { return a.key == key; })) {
      problems.add(r.key->source(), "axis " + r.name + " is " + key + ", which is declared already");
      continue;
    }
    const rs::KeyInfo* info = rs::find_key(key);
    if (!info) {
      problems.add(r.key->source(), unknown_key_message(r.name));
      continue;
    }
    if (info->type == rs::KeyType::enumeration) {
      // A choice axis (grid only): the device of an open-loop study, the inflow model of any study.
      // A key a study names (actuator.kind) gets that name however it is written.
      if (const std::string why = choice_without_effect(spec.study, key); !why.empty()) {
        problems.add(r.key->source(), r.name + ": " + why);
        continue;
      }
      if (auto labels = read_choices(r.name, *info, *r.value, spec.sampling, problems)) {
        Axis a;
        a.key = key;
        a.name = std::string(study_axis_name(spec.study, key));
        a.long_name = key == "actuator.kind" ? "device (actuator.kind)" : "choice of " + key;
        a.labels = std::move(*labels);
        a.line = static_cast<int>(r.key->source().begin.line);
        for (std::size_t k = 0; k < a.labels.size(); ++k) a.values.push_back(static_cast<double>(k));
        spec.axes.push_back(std::move(a));
      }
      continue;
    }
    if (info->type != rs::KeyType::real && info->type != rs::KeyType::integer &&
        info->type != rs::KeyType::optional_real) {
      problems.add(r.key->source(), r.name + " is a " + std::string(rs::type_name(info->type)) +
                                        " key; a sweep axis must be a numeric (int or double) key");
      continue;
    }
    if (auto values = reader.read(key, *info, *r.value)) {
      Axis a;
      a.key = key;
      a.name = alias.empty() ? std::string{} : r.name;
      a.units = std::string(info->unit);
      a.long_name = short_description(info->description);
      a.values = std::move(*values);
      a.integer = info->type == rs::KeyType::integer;
      a.line = static_cast<int>(r.key->source().begin.line);
      spec.axes.push_back(std::move(a));
    }
  }

  if (spec.sampling == Sampling::list) {
    if (!spec.list_file.empty()) {
      if (!raw.empty()) {
        problems.add(raw.front().key->source(),
                     "list sampling from a file takes its axes from the file's header; remove [axes]");
      } else {
        read_list_file(spec, spec.study, problems, *file_node);
      }
    } else if (!spec.axes.empty()) {
      for (const auto& a : spec.axes) {
        if (a.values.size() != spec.axes.front().values.size()) {
          problems.add(static_cast<std::uint32_t>(a.line), 1,
                       a.key + " has " + std::to_string(a.values.size()) + " values but " +
                           spec.axes.front().key + " has " + std::to_string(spec.axes.front().values.size()) +
                           ": the columns of a list study must have equal lengths");
        }
      }
    }
  }
  if (raw.empty() && spec.list_file.empty() && problems.empty()) {
    problems.add(axes ? axes->source() : toml::source_region{},
                 "no axes: give at least one under [axes], e.g. flight.mu = [0.2, 0.3]");
  }
  if (spec.sampling == Sampling::sobol && spec.axes.size() > kSobolMaxDims) {
    problems.add(axes->source(),
                 "sobol sampling supports at most " + std::to_string(kSobolMaxDims) + " axes");
  }
  if (spec.sampling == Sampling::grid && problems.empty()) {
    double n = 1;
    for (const auto& a : spec.axes) n *= static_cast<double>(a.values.size());
    if (n > kMaxCases)
      problems.add(axes->source(),
                   "the grid has " + text_of(n) + " cases, more than the 10^7 a sweep may have");
  }
  if (!problems.empty()) problems.raise();
  return spec;
}

}  // namespace rs::sweep

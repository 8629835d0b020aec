// The Plan: case count, case ids, points, resolved configurations, fingerprint and estimate.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "engine/config/config_loader.hpp"
#include "engine/config/config_registry.hpp"
#include "engine/config/table_files.hpp"
#include "rotorsweep/version.hpp"
#include "sweeps/spec/prerequisites.hpp"
#include "sweeps/spec/sensitivity_points.hpp"
#include "sweeps/spec/sweep_spec.hpp"

namespace rs::sweep {
namespace {

// FNV-1a, 64 bits: stable across platforms and runs (std::hash is not).
std::uint64_t fnv1a(std::string_view s, std::uint64_t h = 0xcbf29ce484222325ull) {
  for (const unsigned char c : s) h = (h ^ c) * 0x100000001b3ull;
  return h;
}

std::string hex(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string value_text(const Axis& a, double v) {
  if (!a.labels.empty()) return a.labels.at(static_cast<std::size_t>(std::llround(v)));
  return a.integer ? std::to_string(std::llround(v)) : rs::format_double(v);
}

std::string canonical_text(const Plan& plan) {
  const SweepSpec& s = plan.spec;
  std::ostringstream out;
  out << "rotorsweep " << rs::kVersion << "\n";
  out << "study " << to_string(s.study) << "\n";
  if (s.study == Study::open_loop) out << "retrim " << (s.retrim ? 1 : 0) << "\n";
  if (s.stability) out << "stability 1\n";  // written only when on: the cubes before it keep their identity
  out << "sampling " << to_string(s.sampling);
  if (s.sampling == Sampling::lhs) out << " samples " << s.samples << " seed " << s.seed;
  if (s.sampling == Sampling::sobol) {
    out << " samples " << s.samples << " scramble " << (s.scramble ? 1 : 0);
    if (s.scramble) out << " seed " << s.seed;
  }
  out << "\n";
  for (const auto& a : s.axes) {
    out << "axis " << a.key;
    if (s.sampling == Sampling::list) {
      // The column can be long: its hash stands for it.
      std::uint64_t h = fnv1a("");
      for (const double v : a.values) h = fnv1a(value_text(a, v) + ",", h);
      out << " list " << a.values.size() << " values fnv1a " << hex(h);
    } else {
      for (const double v : a.values) out << " " << value_text(a, v);
    }
    out << "\n";
  }
  out << "base\n" << rs::to_toml(plan.base, rs::TomlStyle::compact);
  // What a case reads besides its configuration: the tables' bytes, not only their names.
  for (const auto& f : rs::table_files(plan.base))
    out << "file " << f.key << " " << f.path << " fnv1a " << rs::file_digest(f.path) << "\n";
  return out.str();
}

std::string strip_set_prefix(const std::string& msg, const std::string& assignment) {
  const std::string prefix = "--set " + assignment + ": ";
  return msg.rfind(prefix, 0) == 0 ? msg.substr(prefix.size()) : msg;
}

std::string human_seconds(double s) {
  char buf[64];
  if (s < 120) {
    std::snprintf(buf, sizeof buf, "%.3g s", s);
  } else if (s < 7200) {
    std::snprintf(buf, sizeof buf, "%.3g min", s / 60);
  } else {
    std::snprintf(buf, sizeof buf, "%.3g h", s / 3600);
  }
  return buf;
}

std::string human_bytes(double b) {
  const char* units[] = {"B", "KB", "MB", "GB", "TB"};
  int u = 0;
  while (b >= 1000 && u < 4) b /= 1000, ++u;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g %s", b, units[u]);
  return buf;
}

}  // namespace

std::size_t Plan::size() const {
  std::size_t n = 1;
  for (const auto s : shape) n *= s;
  return n;
}

// A closed-loop study whose spec sets control.hhc nowhere ([base] or an axis) runs classical HHC.
bool closed_loop_default_hhc(const SweepSpec& spec) {
  return spec.study == Study::closed_loop && !spec.base_where.contains("control.hhc") &&
         std::ranges::none_of(spec.axes, [](const Axis& a) { return a.key == "control.hhc"; });
}

Plan make_plan(const SweepSpec& spec) {
  Plan plan;
  plan.spec = spec;
  try {
    plan.base = rs::preset_config(spec.preset);
    for (const auto& s : spec.base_sets) rs::apply_set(plan.base, s);
    // A closed-loop study runs the loop: classical HHC (seed §5.1.1) unless the spec names the
    // algorithm. "none" written out stays what it says, and each point fails with its message.
    if (closed_loop_default_hhc(spec)) plan.base.control.hhc = rs::HhcMode::classical;
    rs::validate(plan.base);
  } catch (const ConfigError& e) {
    throw ConfigError(spec.path + ": [base]: " + e.what());
  }
  if (spec.study == Study::closed_loop && plan.base.control.hhc == rs::HhcMode::none &&
      std::ranges::none_of(spec.axes, [](const Axis& a) { return a.key == "control.hhc"; }))
    throw ConfigError(spec.base_where.at("control.hhc") +
                      ": control.hhc = \"none\": a closed-loop study runs the loop at every point; name "
                      "\"classical\" or \"adaptive\", or leave the key out (classical)");
  const std::size_t d = spec.axes.size();
  std::size_t n = 0;
  switch (spec.sampling) {
    case Sampling::grid:
      for (const auto& a : spec.axes) {
        plan.case_dims.push_back(a.key);
        plan.shape.push_back(a.values.size());
      }
      break;
    case Sampling::list:
      n = d ? spec.axes.front().values.size() : 0;
      break;
    case Sampling::lhs:
      n = static_cast<std::size_t>(spec.samples);
      plan.unit_design = lhs_unit_design(n, d, spec.seed);
      break;
    case Sampling::sobol:
      n = static_cast<std::size_t>(spec.samples);
      if (spec.scramble) {
        std::mt19937_64 rng(spec.seed);
        for (std::size_t j = 0; j < d; ++j)
          plan.sobol_shift.push_back(static_cast<std::uint32_t>(rng() >> 32));
      }
      break;
    case Sampling::centered:
      n = 1;
      for (const auto& a : spec.axes) n += a.values.size() - 1;
      break;
  }
  if (spec.sampling != Sampling::grid) {
    plan.case_dims = {"case"};
    plan.shape = {n};
  }
  plan.canonical = canonical_text(plan);
  plan.fingerprint = hex(fnv1a(plan.canonical));
  return plan;
}

CasePoint point(const Plan& plan, std::size_t case_id) {
  if (case_id >= plan.size()) {
    throw std::out_of_range("case_id " + std::to_string(case_id) + " is outside the plan (" +
                            std::to_string(plan.size()) + " cases)");
  }
  const auto& axes = plan.spec.axes;
  const std::size_t d = axes.size();
  CasePoint p{case_id, {}, std::vector<double>(d)};
  switch (plan.spec.sampling) {
    case Sampling::grid: {
      p.index.resize(d);
      std::size_t rest = case_id;
      for (std::size_t j = d; j-- > 0;) {  // row-major: the last axis runs fastest
        p.index[j] = rest % plan.shape[j];
        rest /= plan.shape[j];
        p.values[j] = axes[j].values[p.index[j]];
      }
      return p;
    }
    case Sampling::list:
      for (std::size_t j = 0; j < d; ++j) p.values[j] = axes[j].values[case_id];
      break;
    case Sampling::lhs:
      for (std::size_t j = 0; j < d; ++j) {
        const double lo = axes[j].values[0], hi = axes[j].values[1];
        p.values[j] = lo + plan.unit_design[case_id * d + j] * (hi - lo);
      }
      break;
    case Sampling::sobol: {
      const auto u = sobol_point(case_id, d, plan.sobol_shift);
      for (std::size_t j = 0; j < d; ++j) {
        const double lo = axes[j].values[0], hi = axes[j].values[1];
        p.values[j] = lo + u[j] * (hi - lo);
      }
      break;
    }
    case Sampling::centered: {
      for (std::size_t j = 0; j < d; ++j) p.values[j] = axes[j].values[axes[j].values.size() / 2];
      if (case_id == 0) break;
      std::size_t k = case_id - 1;
      for (std::size_t j = 0; j < d; ++j) {
        const std::size_t s = axes[j].values.size() / 2, width = 2 * s;
        if (k < width) {
          p.values[j] = axes[j].values[k < s ? k : k + 1];  // ascending, the centre skipped
          break;
        }
        k -= width;
      }
      break;
    }
  }
  p.index = {case_id};
  return p;
}

std::string axis_value_text(const Axis& axis, double value) {
  return value_text(axis, value);
}

Resolved resolve(const Plan& plan, const CasePoint& point) {
  return resolve_some(plan, point, {});
}

Resolved resolve_some(const Plan& plan, const CasePoint& point, const std::vector<bool>& apply) {
  Resolved r;
  r.config = plan.base;
  const auto& axes = plan.spec.axes;
  for (std::size_t j = 0; j < axes.size() && j < point.values.size(); ++j) {
    if (!apply.empty() && !apply[j]) continue;
    const std::string assignment = axes[j].key + "=" + value_text(axes[j], point.values[j]);
    try {
      rs::apply_set(r.config, assignment);
    } catch (const ConfigError& e) {
      r.error = strip_set_prefix(e.what(), assignment);
      return r;
    }
  }
  if (plan.spec.study == Study::sensitivity || plan.spec.study == Study::closed_loop) {
    // The control is the harmonic signal (seed 5.23-5.24): its u2c ... u5s are the base control u0.
    if (r.config.actuator.kind == ActuatorKind::none) {
      r.error = "a " + std::string(to_string(plan.spec.study)) +
                " study needs an actuator: actuator.kind = \"afc\" or \"microflap\"";
      return r;
    }
    r.config.actuator.signal = ActuationSignal::harmonic;
  }
  try {
    rs::validate(r.config);
  } catch (const ConfigError& e) {
    r.error = e.what();
    return r;
  }
  r.ok = true;
  r.toml = rs::to_toml(r.config, rs::TomlStyle::compact);
  return r;
}

PlanEstimate estimate(const Plan& plan, int threads) {
  PlanEstimate e;
  e.cases = plan.size();
  std::vector<std::size_t> ids(e.cases);
  for (std::size_t i = 0; i < e.cases; ++i) ids[i] = i;
  const PrerequisiteGroups groups = group_by_prerequisite(plan, ids);
  e.flight_conditions = groups.size();
  for (std::size_t g = 0; g < groups.size(); ++g) {
    if (!groups.shared(g)) continue;
    ++e.prerequisites;
    bool is_a_case = false;
    for (std::size_t k = groups.starts[g]; k < groups.starts[g + 1]; ++k) {
      const bool own = is_own_prerequisite(plan, point(plan, groups.cases[k]));
      is_a_case = is_a_case || own;
      e.from_prerequisite += own ? 0 : 1;
    }
    e.trims += is_a_case ? 0 : 1;
  }
  e.trims += e.cases - e.from_prerequisite;
  e.threads = threads > 0             ? threads
              : plan.spec.threads > 0 ? plan.spec.threads
                                      : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  e.seconds_per_case = kSecondsPerTrimmedCase;
  switch (plan.spec.study) {
    case Study::baseline:
      e.seconds_per_dependent_case = kSecondsPerCaseFromPrerequisite;
      break;
    case Study::open_loop:
      e.seconds_per_dependent_case = plan.spec.retrim ? kSecondsPerTrimmedCase : kSecondsPerHeldCase;
      break;
    case Study::sensitivity:  // a point is its perturbed runs, each held at the point's trim
      e.seconds_per_dependent_case = static_cast<double>(sensitivity_runs(plan.base)) * kSecondsPerHeldCase;
      break;
    case Study::closed_loop:  // updates and a retrim (and a discrete rerun); T is the prerequisite's
      e.seconds_per_dependent_case =
          (plan.base.control.max_updates / 2.0 + 1.0) * kSecondsPerHeldCase + kSecondsPerTrimmedCase;
      break;
  }
  if (plan.spec.stability) {  // every case, a prerequisite that is a case too
    e.seconds_per_case += kSecondsPerStability;
    e.seconds_per_dependent_case += kSecondsPerStability;
  }
  if (plan.spec.study == Study::closed_loop)  // each prerequisite identifies T too
    e.seconds_per_case += static_cast<double>(sensitivity_runs(plan.base)) * kSecondsPerHeldCase;
  e.core_seconds = e.seconds_per_case * static_cast<double>(e.trims) +
                   e.seconds_per_dependent_case * static_cast<double>(e.from_prerequisite);
  // A case waits for its prerequisite: no sweep is shorter than one trim plus one case from it.
  const double chain = e.seconds_per_case + (e.from_prerequisite ? e.seconds_per_dependent_case : 0.0);
  e.wall_seconds = std::max(e.core_seconds / e.threads, e.cases ? chain : 0.0);
  // Until results_schema/ defines the cube: 64 scalars (trim controls, 4/rev hub harmonics, power,
  // J, status), three azimuth x station loads maps, and a 2 KB configuration record per case.
  const double maps = 3.0 * plan.base.solver.steps_per_rev * plan.base.aero.stations * 8.0;
  e.bytes_per_case = 64 * 8.0 + maps + 2048.0;
  e.cube_bytes = e.bytes_per_case * static_cast<double>(e.cases);
  return e;
}

std::string describe_plan(const Plan& plan) {
  const SweepSpec& s = plan.spec;
  const PlanEstimate e = estimate(plan);
  std::ostringstream out;
  out << "sweep " << s.name << " (" << s.path << ")\n";
  const bool open_loop = s.study == Study::open_loop;
  const bool sensitivity = s.study == Study::sensitivity;
  out << "study: " << to_string(s.study);
  if (open_loop)
    out << (s.retrim ? " (actuated cases re-trimmed, against the trimmed baseline of their configuration)"
                     : " (actuated cases at the trim of their baseline: the same configuration without the "
                       "actuator, trimmed)");
  else if (s.study == Study::closed_loop)
    out << " (HHC per point from the trimmed baseline and T of its configuration, shared by the points that "
           "differ only in control.* settings; T by "
        << sensitivity_runs(plan.base) << " runs in parallel)";
  else if (sensitivity)
    out << " (T = dz/du per point: trimmed at its base control, then " << sensitivity_runs(plan.base) << " "
        << (plan.base.control.fd_stencil == FdStencil::central ? "central" : "forward")
        << "-difference runs at that trim, step " << format_double(plan.base.control.fd_step) << ")";
  else
    out << " (one trimmed case per point)";
  if (s.stability) out << "; Floquet stability of every case (inflow frozen)";
  out << "\n";
  out << "sampling: " << to_string(s.sampling);
  if (s.method_name != to_string(s.sampling)) out << " (as " << s.method_name << ")";
  switch (s.sampling) {
    case Sampling::grid:
      out << ", full factorial; case_id is row-major over the axes, the last one fastest";
      break;
    case Sampling::list:
      out << ", one case per " << (s.list_file.empty() ? "listed point" : "row of " + s.list_file);
      break;
    case Sampling::lhs:
      out << ", " << s.samples << " samples, seed " << s.seed;
      break;
    case Sampling::sobol:
      out << ", " << s.samples << " samples"
          << (s.scramble ? ", digital shift from seed " + std::to_string(s.seed) : "");
      if (s.samples & (s.samples - 1)) out << " (balance holds for powers of 2)";
      break;
    case Sampling::centered:
      out << ", case 0 the centre, then each axis in turn";
      break;
  }
  out << "\ncases: " << e.cases;
  if (s.sampling == Sampling::grid && plan.shape.size() > 1) {
    out << " =";
    for (std::size_t j = 0; j < plan.shape.size(); ++j) out << (j ? " x " : " ") << plan.shape[j];
  }
  out << "\naxes:\n";
  for (const auto& a : s.axes) {
    out << "  " << a.key << " [" << a.units << "] " << a.long_name << ": ";
    if (s.sampling == Sampling::lhs || s.sampling == Sampling::sobol) {
      out << "from " << value_text(a, a.values[0]) << " to " << value_text(a, a.values[1]);
    } else {
      const std::size_t n = a.values.size();
      const std::size_t show = n <= 8 ? n : 6;
      for (std::size_t i = 0; i < show; ++i) out << (i ? ", " : "") << value_text(a, a.values[i]);
      if (show < n) out << ", ... " << value_text(a, a.values.back()) << " (" << n << " values)";
    }
    out << "\n";
  }
  out << "base: preset " << s.preset;
  for (const auto& b : s.base_sets) out << ", " << b;
  if (closed_loop_default_hhc(s)) out << ", control.hhc=\"classical\" (the closed-loop default)";
  if (sensitivity) {
    out << "\npoints: " << e.prerequisites << " trimmed at their base control; each then runs "
        << sensitivity_runs(plan.base) << " perturbed runs, independent tasks of the graph\n";
  } else if (s.study == Study::closed_loop) {
    out << "\nbaselines and T: " << e.prerequisites
        << " (the configurations without the control.* axes), each trimmed and identified once; "
        << e.from_prerequisite << " point" << (e.from_prerequisite == 1 ? " runs its" : "s run their")
        << " loop from one\n";
  } else if (open_loop) {
    out << "\nbaselines: " << e.prerequisites
        << " (the configurations without the actuator), each trimmed once; " << e.from_prerequisite << " case"
        << (e.from_prerequisite == 1 ? " starts" : "s start") << " from its baseline's state"
        << (s.retrim ? ", trim and Jacobian" : " at its trim") << ", " << e.cases - e.from_prerequisite
        << " with the actuator off " << (e.cases - e.from_prerequisite == 1 ? "is" : "are")
        << " a baseline\n";
  } else {
    out << "\nshared prerequisites: " << e.prerequisites << " of " << e.flight_conditions
        << " distinct flight condition" << (e.flight_conditions == 1 ? "" : "s")
        << " (the flight.* axis values at the base configuration) " << (e.prerequisites == 1 ? "is" : "are")
        << " shared by several cases and trimmed once; " << e.from_prerequisite << " case"
        << (e.from_prerequisite == 1 ? " starts" : "s start") << " from one (its trim, Jacobian and state), "
        << e.cases - e.from_prerequisite << " from the default guess\n";
  }
  char buf[160];
  std::snprintf(buf, sizeof buf, "%.2g", e.seconds_per_case);
  out << "estimated run time: " << e.trims << " trim" << (e.trims == 1 ? "" : "s")
      << " from the default guess x ~" << buf << " s";
  std::snprintf(buf, sizeof buf, "%.2g", e.seconds_per_dependent_case);
  out << " + " << e.from_prerequisite
      << (open_loop     ? " from a baseline x ~"
          : sensitivity ? " points' runs x ~"
                        : " from a prerequisite x ~")
      << buf << " s, per core (assumed) = " << human_seconds(e.core_seconds) << " of CPU; ~"
      << human_seconds(e.wall_seconds) << " on " << e.threads << " thread" << (e.threads == 1 ? "" : "s")
      << "\n";
  out << "cube size: ~" << human_bytes(e.cube_bytes) << " uncompressed (assumed ~"
      << human_bytes(e.bytes_per_case) << " per case: scalars, three loads maps, configuration record)\n";
  out << "output: " << s.output << "\n";
  out << "fingerprint: " << plan.fingerprint << "\n";
  return out.str();
}

}  // namespace rs::sweep

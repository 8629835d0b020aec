#pragma once
// Sweep specifications and plans: a sweep spec (TOML, docs/sweep-spec.md) names a study, a base case and
// the axes to vary; the Plan enumerates its cases, each with a stable case_id, without holding a list
// of cases (a grid of 10^5 cases costs a few hundred bytes). The runner asks point(plan, id) for the
// axis values of one case and resolve() for its configuration, one case at a time.
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "engine/config/case_config.hpp"
#include "engine/config/config_error.hpp"

namespace rs::sweep {

// baseline: trimmed cases; open_loop: actuated cases against the trimmed baseline of their
// configuration (seed §6.3, docs/sweep-spec.md "Open-loop studies"); sensitivity: the matrix
// T = dz/du of each point by finite differences about its base control (seed §6.4, "Sensitivity
// studies"); closed_loop: HHC per point from the trimmed baseline and T of its configuration, shared
// by the points that differ only in control settings (seed §6.5, "Closed-loop studies").
enum class Study { baseline, open_loop, sensitivity, closed_loop };
enum class Sampling { grid, list, lhs, sobol, centered };

std::string_view to_string(Study study);
std::string_view to_string(Sampling sampling);

struct Axis {
  std::string key;  // dotted config key, e.g. "flight.mu"
  // A study's named axis ("harmonic", "actuator"; also when written by its key); else empty.
  std::string name;
  std::string units, long_name;  // from the config registry (find_key)
  // grid: the values in declared order; list: the column of the design (one value per case);
  // centered: the 2 s + 1 values centre - s step ... centre + s step, ascending (centre in the middle);
  // lhs/sobol: {lo, hi} bounds.
  std::vector<double> values;
  bool integer = false;  // an integer key (rotor.blades): values are whole numbers
  // A choice axis (a key of names: "actuator", inflow.model, ...): values are 0, 1, ... indexing these
  // choices. Grid only.
  std::vector<std::string> labels;
  int line = 0;  // where the axis was declared (0 for columns of a list file)
};

struct SweepSpec {
  std::string path, name, study_name, output;
  Study study = Study::baseline;
  bool retrim = false;     // open_loop: trim every actuated case again (default: hold the baseline's trim)
  bool stability = false;  // baseline, open_loop: Floquet stability of every case into the cube
  int threads = 0;         // 0: all hardware threads
  std::string preset = "bo105";
  std::vector<std::string> base_sets;  // [base] as "table.key=value" assignments (apply with rs::apply_set)
  std::map<std::string, std::string> base_where;  // [base] key -> "file:line:col" where it is set
  std::vector<Axis> axes;                         // in declaration order
  Sampling sampling = Sampling::grid;
  std::string method_name;  // as written ("grid", "multidim_parameter_study", ...)
  int samples = 0;          // lhs/sobol
  unsigned long seed = 0;   // lhs; sobol with scramble
  bool scramble = false;    // sobol: random digital shift from the seed
  std::string list_file;    // list: the CSV file, resolved relative to the spec's folder; empty: inline
  std::string text;         // the spec file's text, for provenance
};

// Reads, parses and checks a sweep spec. Every problem of the file is reported at once, in line order,
// as rs::ConfigError "file:line:col: message" naming the key. Axis values are not range-checked here:
// an impossible point fails as one case (resolve()), not the whole sweep.
SweepSpec load_sweep_spec(const std::string& path);

struct Plan {
  SweepSpec spec;
  rs::CaseConfig base;                 // preset + [base], validated
  std::vector<std::string> case_dims;  // grid: the axis keys; otherwise {"case"}
  std::vector<std::size_t> shape;      // grid: axis lengths; otherwise {n_cases}
  std::size_t size() const;            // number of cases
  // Stable hash (16 hex digits) of the resolved plan: engine version, study, sampling and its
  // parameters, every axis with its values, the resolved base configuration and the contents of
  // every table file it names (engine/config/table_files.hpp). Name, output path, threads, comments
  // and layout of the file do not enter it. Resume refuses a cube of another plan.
  std::string fingerprint;
  std::string canonical;  // the text the fingerprint hashes (for provenance and debugging)
  // lhs: the n x d design in [0, 1), row-major (memory n d doubles); list keeps its design in the axes.
  std::vector<double> unit_design;
  std::vector<std::uint32_t> sobol_shift;  // sobol with scramble: the digital shift per axis
};

// Builds the Plan: base configuration (preset, [base], validate), case count, the designs of lhs.
// Throws rs::ConfigError for a base configuration that does not validate (it names the spec file).
Plan make_plan(const SweepSpec& spec);

struct CasePoint {
  std::size_t case_id;
  std::vector<std::size_t> index;  // along case_dims
  std::vector<double> values;      // per axis
};

// The axis values of one case: O(axes) per call, nothing allocated per plan. Throws std::out_of_range
// for case_id >= plan.size().
CasePoint point(const Plan& plan, std::size_t case_id);

// The resolved configuration of one point: base + axis values (via the registry) + validate(). An
// impossible value gives ok = false and the message (naming the key), never an exception.
struct Resolved {
  bool ok = false;
  rs::CaseConfig config;
  std::string error;
  std::string toml;  // ok: rs::to_toml(config) (compact), the provenance record of the case
};
Resolved resolve(const Plan& plan, const CasePoint& point);
// resolve() applying only the axes j with apply[j] (empty: all); the others keep their base values.
Resolved resolve_some(const Plan& plan, const CasePoint& point, const std::vector<bool>& apply);
// The text an axis value is applied as ("0.3", "4"): what resolve() hands to rs::apply_set.
std::string axis_value_text(const Axis& axis, double value);

// Rough cost of a plan, for `rotorsweep plan`.
struct PlanEstimate {
  std::size_t cases = 0;
  // Shared prerequisites (prerequisites.hpp): distinct flight conditions, those shared by several
  // cases (trimmed once), the cases that start from one, and the trims from the default guess (every
  // other case, and each shared prerequisite that is not itself a case).
  std::size_t flight_conditions = 0, prerequisites = 0, from_prerequisite = 0, trims = 0;
  double seconds_per_case = 0;            // per core, assumed, a trim from the default guess
  double seconds_per_dependent_case = 0;  // per core, assumed, a case from its prerequisite
  double core_seconds = 0;
  int threads = 0;
  double wall_seconds = 0;
  double bytes_per_case = 0;  // uncompressed outputs, assumed
  double cube_bytes = 0;
};
inline constexpr double kSecondsPerTrimmedCase = 0.6;  // per core, a trimmed baseline case (bench/)
// Per core, a case started from its prerequisite (no initial finite-difference Jacobian, a converged
// state): about 40 % of a trim from the default guess for blade and aero axes at the default rotor and
// tolerances (docs/sweep-spec.md).
inline constexpr double kSecondsPerCaseFromPrerequisite = 0.25;
// Per core, an open-loop case held at its baseline's trim: ~17 revolutions to the new periodic
// response at ~16 ms each with the jets' square wave (their switches shorten CVODE's steps), at mu = 0.3
// and the default tolerances (sweeps/examples/open_loop_fig6_3.toml, timed by scripts/bench). A re-trimmed
// one is assumed to cost a trim (kSecondsPerTrimmedCase).
inline constexpr double kSecondsPerHeldCase = 0.3;
// A Floquet analysis (sweep.stability): 2n one-revolution integrations at tight tolerances; the
// default case's took 7.1 s on one core of this VM (README, "Stability").
inline constexpr double kSecondsPerStability = 7.0;
PlanEstimate estimate(const Plan& plan, int threads = 0);

// What `rotorsweep plan SPEC` prints: case count, axes, shared prerequisites, estimated run time and
// cube size, fingerprint.
std::string describe_plan(const Plan& plan);

// ---- designs (exposed for tests) ----------------------------------------------------------------

// Latin hypercube in [0, 1)^d, n x d row-major: for each axis in order, a Fisher-Yates permutation of
// the n strata, then one uniform offset per stratum, all drawn from std::mt19937_64(seed) with our own
// integer-to-real conversion, so the design is the same on every platform and standard library.
std::vector<double> lhs_unit_design(std::size_t n, std::size_t d, unsigned long seed);

// Point i (from 0, which is the origin) of the Sobol sequence in d <= kSobolMaxDims dimensions, Joe-Kuo
// direction numbers (new-joe-kuo-6.21201), 32 bits, XOR-ed with shift[j] when shift is not empty.
inline constexpr std::size_t kSobolMaxDims = 16;
std::vector<double> sobol_point(std::uint64_t i, std::size_t d, const std::vector<std::uint32_t>& shift = {});

}  // namespace rs::sweep

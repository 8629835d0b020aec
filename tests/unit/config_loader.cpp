// Loading configurations: defaults, files, --set, error messages with positions, round trips.
#include "engine/config/config_loader.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "tests/support/scratch_path.hpp"

namespace rs {
namespace {

// Every field of CaseConfig, written out by hand from case_config.hpp so that this list, not the
// registry, decides what "every field" is: a field the registry misses fails the coverage and
// round-trip tests below.
// clang-format off
#define RS_CASE_FIELDS(X) \
  X(rotor, blades) X(rotor, radius) X(rotor, omega) X(rotor, chord) X(rotor, twist_deg)                  \
  X(rotor, precone_deg) X(rotor, root_offset) X(rotor, lock_number) X(rotor, lock_lift_slope)            \
  X(blade, flap_frequency) X(blade, lag_frequency) X(blade, torsion_frequency)                           \
  X(blade, flap_stiffness) X(blade, lag_stiffness) X(blade, torsion_stiffness)                           \
  X(blade, radius_of_gyration) X(blade, damping_ratio) X(blade, ritz_functions)                          \
  X(blade, flap_modes) X(blade, lag_modes) X(blade, torsion_modes) X(blade, gauss_points) X(blade, stiffness_table) X(blade, mass_table)                \
  X(aero, stations) X(aero, root_cutout) X(aero, indicial) X(aero, rfa_table) X(aero, cd0)               \
  X(aero, cd1) X(aero, cd2) X(aero, cm0) X(aero, dynamic_stall) X(aero, reverse_flow) X(aero, quasi_steady_noncirculatory)                    \
  X(aero, onera_a0) X(aero, onera_a2) X(aero, onera_r0) X(aero, onera_r2) X(aero, onera_e2)              \
  X(aero, onera_tau_lift) X(aero, onera_tau_moment) X(aero, onera_tau_drag)                              \
  X(aero, alpha_critical_deg) X(aero, airfoil_table) X(aero, airfoil_fit_min_deg)                         \
  X(aero, airfoil_fit_max_deg)                                                                           \
  X(flight, mu) X(flight, CW) X(flight, trim) X(flight, shaft_angle_deg) X(flight, density)              \
  X(flight, speed_of_sound) X(flight, gravity)                                                           \
  X(inflow, model)                                                                                       \
  X(wake, azimuth_step_deg) X(wake, turns) X(wake, near_wake_deg) X(wake, core)                          \
  X(wake, core_radius_chords) X(wake, eddy_viscosity_factor) X(wake, kinematic_viscosity)                \
  X(wake, sheet_core_chords) X(wake, far_wake_trailers) X(wake, own_shed_wake)                           \
  X(wake, lifting_line_core_chords) X(wake, geometry) X(wake, self_induction)                            \
  X(wake, circulation_update)                                                                            \
  X(wake, relaxation) X(wake, tolerance) X(wake, max_iterations)                                         \
  X(wake, structure_tolerance) X(wake, structure_iterations) X(wake, dual_peak_threshold)                \
  X(fuselage, drag_coefficient) X(fuselage, x_cg) X(fuselage, z_cg) X(fuselage, x_ac)                    \
  X(fuselage, z_ac)                                                                                      \
  X(tail_rotor, radius) X(tail_rotor, blades) X(tail_rotor, chord) X(tail_rotor, omega)                  \
  X(tail_rotor, lift_slope) X(tail_rotor, cd0) X(tail_rotor, x_hub) X(tail_rotor, z_hub)                 \
  X(actuator, kind) X(actuator, segment_center) X(actuator, segment_length) X(actuator, signal)          \
  X(actuator, amplitude) X(actuator, harmonic) X(actuator, phase_offset_deg) X(actuator, switch_deg)     \
  X(actuator, u2c) X(actuator, u2s) X(actuator, u3c) X(actuator, u3s) X(actuator, u4c) X(actuator, u4s)  \
  X(actuator, u5c) X(actuator, u5s) X(actuator, afc_table) X(actuator, cmu_full) X(actuator, cmu_mach)   \
  X(actuator, afc_gain_scale) X(actuator, afc_ss_gain_scale)                                             \
  X(actuator, jet_power_full_kw) X(actuator, microflap_delta0) X(actuator, microflap_max)                \
  X(actuator, microflap_table) X(actuator, microflap_lag) X(actuator, discrete)                         \
  X(actuator, discrete_strength) X(actuator, discrete_clock_deg) X(actuator, discrete_mach)             \
  X(actuator, discrete_alpha_deg)                                                                        \
  X(control, hhc) X(control, fd_stencil) X(control, fd_step) X(control, saturation_power_kw)             \
  X(control, control_weight) X(control, max_updates) X(control, update_tol) X(control, retrim)          \
  X(control, discrete_rerun) X(control, q_fx) X(control, q_fy) X(control, q_fz) X(control, q_mx)        \
  X(control, q_my) X(control, q_mz)                                                                      \
  X(solver, rtol) X(solver, atol) X(solver, steps_per_rev) X(solver, max_revolutions)                    \
  X(solver, periodic_tol) X(solver, trim_tol) X(solver, max_trim_iterations) X(solver, max_case_seconds)                             \
  X(solver, trim_relaxation) X(solver, inflow_relaxation)
// clang-format on

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}
bool same_bits(int a, int b) {
  return a == b;
}
bool same_bits(bool a, bool b) {
  return a == b;
}
bool same_bits(const std::string& a, const std::string& b) {
  return a == b;
}
bool same_bits(const std::optional<double>& a, const std::optional<double>& b) {
  return a.has_value() == b.has_value() && (!a || same_bits(*a, *b));
}
template <class E>
requires std::is_enum_v<E>
bool same_bits(E a, E b) {
  return a == b;
}

// Names of the fields whose bits differ.
std::vector<std::string> differences(const CaseConfig& a, const CaseConfig& b) {
  std::vector<std::string> diff;
#define RS_COMPARE(group, member) \
  if (!same_bits(a.group.member, b.group.member)) diff.push_back(#group "." #member);
  RS_CASE_FIELDS(RS_COMPARE)
#undef RS_COMPARE
  return diff;
}

// A value of every field different from its default, within range and consistent.
double perturb(double x) {
  return x * 1.1 + std::numbers::pi * 1e-3;
}
int perturb(int x) {
  return x + 1;
}
bool perturb(bool x) {
  return !x;
}
std::string perturb(const std::string&) {
  return "tables/rfa \"v2\" \\ é\t.csv";
}
std::optional<double> perturb(const std::optional<double>&) {
  return 1.0 / 3.0 * 0.01;
}
TrimMode perturb(TrimMode) {
  return TrimMode::windtunnel;
}
InflowModel perturb(InflowModel) {
  return InflowModel::linear;
}
WakeCore perturb(WakeCore) {
  return WakeCore::scully;
}
WakeGeometry perturb(WakeGeometry) {
  return WakeGeometry::time_marching;
}
WakeSelfInduction perturb(WakeSelfInduction) {
  return WakeSelfInduction::curved;
}
CirculationUpdate perturb(CirculationUpdate) {
  return CirculationUpdate::newton;
}
IndicialSet perturb(IndicialSet) {
  return IndicialSet::jones;
}
ActuatorKind perturb(ActuatorKind) {
  return ActuatorKind::afc;
}
ActuationSignal perturb(ActuationSignal) {
  return ActuationSignal::harmonic;
}
HhcMode perturb(HhcMode) {
  return HhcMode::adaptive;
}
FdStencil perturb(FdStencil) {
  return FdStencil::forward;
}

CaseConfig everything_changed() {
  CaseConfig c;
#define RS_PERTURB(group, member) c.group.member = perturb(c.group.member);
  RS_CASE_FIELDS(RS_PERTURB)
#undef RS_PERTURB
  c.solver.steps_per_rev = 80;        // a multiple of the 5 blades
  c.solver.inflow_relaxation = 0.5;   // its default is its upper bound
  c.blade.torsion_stiffness.reset();  // and keep one optional unset
  return c;
}

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = rs::test::scratch_path(name).string();
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// The message of the ConfigError that f throws; fails the test if it throws nothing.
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ConfigError thrown";
  return "";
}

TEST(ConfigLoader, TheFieldListCoversTheRegistryExactly) {
  std::size_t n = 0;
#define RS_COUNT(group, member) \
  ++n;                          \
  EXPECT_NE(find_key(#group "." #member), nullptr) << #group "." #member " has no key";
  RS_CASE_FIELDS(RS_COUNT)
#undef RS_COUNT
  EXPECT_EQ(config_keys().size(), n);
}

TEST(ConfigLoader, DefaultsLoadAsTheBo105Preset) {
  const CaseConfig c = load_case_config("", {});
  EXPECT_TRUE(differences(c, CaseConfig{}).empty());
  EXPECT_EQ(c.rotor.blades, 4);
  EXPECT_EQ(c.rotor.radius, 4.91);
  EXPECT_EQ(c.flight.trim, TrimMode::propulsive);
  EXPECT_NO_THROW(validate(CaseConfig{}));
  EXPECT_TRUE(config_warnings(CaseConfig{}).empty());
}

TEST(ConfigLoader, FileOverridesDefaults) {
  const auto path = write_file("over.toml",
                               "preset = \"bo105\"\n"
                               "[rotor]\nradius = 5\nblades = 5\n"
                               "[flight]\nmu = 0.25\ntrim = \"windtunnel\"\nshaft_angle_deg = -4.5\n"
                               "[aero]\ndynamic_stall = false\nrfa_table = \"rfa.csv\"\n"
                               "[blade]\nflap_stiffness = 0.0106\n"
                               "[solver]\nsteps_per_rev = 80\n");
  const CaseConfig c = load_case_config(path, {});
  CaseConfig want;
  want.rotor.radius = 5.0;  // an integer is accepted for a double
  want.rotor.blades = 5;
  want.flight.mu = 0.25;
  want.flight.trim = TrimMode::windtunnel;
  want.flight.shaft_angle_deg = -4.5;
  want.aero.dynamic_stall = false;
  want.aero.rfa_table = "rfa.csv";
  want.blade.flap_stiffness = 0.0106;
  want.solver.steps_per_rev = 80;
  EXPECT_EQ(differences(c, want), std::vector<std::string>{});
}

TEST(ConfigLoader, SetOverridesTheFileInOrder) {
  const auto path = write_file("set.toml", "[rotor]\nradius = 5.0\n[flight]\nmu = 0.2\n");
  const CaseConfig c = load_case_config(
      path, {"rotor.radius=6", "flight.mu = 0.35", "rotor.radius=5.2", "aero.dynamic_stall=false",
             "flight.trim=windtunnel", "inflow.model=\"linear\"", "aero.rfa_table=dir/t.csv",
             "blade.lag_stiffness=2e-2", "rotor.blades=3", "solver.steps_per_rev=72"});
  EXPECT_EQ(c.rotor.radius, 5.2);
  EXPECT_EQ(c.flight.mu, 0.35);
  EXPECT_FALSE(c.aero.dynamic_stall);
  EXPECT_EQ(c.flight.trim, TrimMode::windtunnel);
  EXPECT_EQ(c.inflow.model, InflowModel::linear);
  EXPECT_EQ(c.aero.rfa_table, "dir/t.csv");
  EXPECT_EQ(c.blade.lag_stiffness, 0.02);
  EXPECT_EQ(c.rotor.blades, 3);
  // A quoted word is a TOML string; an empty value clears a string.
  CaseConfig d;
  apply_set(d, "aero.rfa_table=\"a b.csv\"");
  EXPECT_EQ(d.aero.rfa_table, "a b.csv");
  apply_set(d, "aero.rfa_table=");
  EXPECT_EQ(d.aero.rfa_table, "");
}

TEST(ConfigLoader, UnknownKeysSuggestTheClosestOne) {
  const auto path = write_file("unknown.toml", "[rotor]\nradius = 5.0\nradus = 5.0\n");
  EXPECT_EQ(error_of([&] { load_case_config(path, {}); }),
            path + ":3:1: unknown key 'rotor.radus' (did you mean 'rotor.radius'?)");
  EXPECT_EQ(error_of([] { load_case_config("", {"rotor.radus=5"}); }),
            "--set rotor.radus=5: unknown key 'rotor.radus' (did you mean 'rotor.radius'?)");
  // Wrong table, no table, unknown table, nothing close.
  EXPECT_NE(error_of([] { load_case_config("", {"rotor.mu=0.2"}); }).find("did you mean 'flight.mu'?"),
            std::string::npos);
  // A quoted dotted key is one key named "flight.mu": say so, not "did you mean 'flight.mu'".
  const auto quoted = write_file("quoted.toml", "\"flight.mu\" = 0.2\n");
  EXPECT_EQ(error_of([&] { load_case_config(quoted, {}); }),
            quoted + ":1:1: '\"flight.mu\"' is one quoted key whose name contains a dot: write flight.mu = ... "
                     "without the quotes, or mu = ... under [flight]");
  const auto top = write_file("top.toml", "mu = 0.2\n");
  EXPECT_EQ(error_of([&] { load_case_config(top, {}); }),
            top + ":1:1: unknown key 'mu' (did you mean 'flight.mu'?)");
  const auto table = write_file("table.toml", "\n[rotr]\nradius = 5.0\n");
  EXPECT_EQ(error_of([&] { load_case_config(table, {}); }),
            table + ":2:2: unknown table [rotr] (did you mean [rotor]?)");
  const auto far = write_file("far.toml", "[inflow]\nwake_age = 3\n");
  EXPECT_EQ(error_of([&] { load_case_config(far, {}); }),
            far + ":2:1: unknown key 'inflow.wake_age'; the keys of [inflow] are: model");
}

TEST(ConfigLoader, MalformedTomlNamesFileLineAndColumn) {
  const auto path = write_file("bad.toml", "[rotor]\nradius = 4.91\nchord = = 0.3\n");
  const std::string msg = error_of([&] { load_case_config(path, {}); });
  EXPECT_EQ(msg.rfind(path + ":3:9: ", 0), 0u) << msg;
  const auto open = write_file("open.toml", "[flight]\nmu = 0.3\ntrim = \"windtunnel\n");
  const std::string msg2 = error_of([&] { load_case_config(open, {}); });
  EXPECT_EQ(msg2.rfind(open + ":3:", 0), 0u) << msg2;
  const std::string missing = error_of([] { load_case_config("/nonexistent/case.toml", {}); });
  EXPECT_NE(missing.find("'/nonexistent/case.toml'"), std::string::npos) << missing;
}

TEST(ConfigLoader, OutOfRangeAndNonFiniteValuesNameTheKey) {
  const auto neg = write_file("neg.toml", "[rotor]\nradius = -1\n");
  EXPECT_EQ(error_of([&] { load_case_config(neg, {}); }),
            neg + ":2:10: rotor.radius = -1 is out of range: must be > 0 and <= 50 (m)");
  const auto nan = write_file("nan.toml", "[rotor]\nradius = nan\n");
  EXPECT_EQ(error_of([&] { load_case_config(nan, {}); }),
            nan + ":2:10: rotor.radius = nan is out of range: must be finite and > 0 and <= 50 (m)");
  EXPECT_EQ(error_of([] { load_case_config("", {"flight.mu=-0.1"}); }),
            "--set flight.mu=-0.1: flight.mu = -0.1 is out of range: must be >= 0 and < 1");
  EXPECT_EQ(error_of([] { load_case_config("", {"flight.mu=1"}); }),
            "--set flight.mu=1: flight.mu = 1 is out of range: must be >= 0 and < 1");
  EXPECT_EQ(error_of([] { load_case_config("", {"flight.CW=0"}); }),
            "--set flight.CW=0: flight.CW = 0 is out of range: must be >= 1e-04 and < 0.05");
  EXPECT_NE(
      error_of([] { load_case_config("", {"flight.CW=-inf"}); }).find("flight.CW = -inf is out of range"),
      std::string::npos);
  EXPECT_EQ(error_of([] { load_case_config("", {"rotor.blades=9"}); }),
            "--set rotor.blades=9: rotor.blades = 9 is out of range: must be >= 2 and <= 8");
  EXPECT_EQ(error_of([] { load_case_config("", {"aero.stations=2"}); }),
            "--set aero.stations=2: aero.stations = 2 is out of range: must be >= 3 and <= 200");
  EXPECT_NE(error_of([] { load_case_config("", {"rotor.blades=99999999999"}); }).find("out of range"),
            std::string::npos);
  EXPECT_NE(error_of([] { load_case_config("", {"blade.flap_frequency=0"}); }).find("must be > 1"),
            std::string::npos);
}

TEST(ConfigLoader, WrongTypesSayWhatWasExpected) {
  const auto path =
      write_file("types.toml", "[rotor]\nblades = 4.5\nradius = \"big\"\n[aero]\ndynamic_stall = 1\n");
  const std::string msg = error_of([&] { load_case_config(path, {}); });
  // Every problem of the file, in line order.
  EXPECT_EQ(msg, path + ":2:10: rotor.blades: expected an integer, got a floating-point number 4.5\n" + path +
                     ":3:10: rotor.radius: expected a number (m), got a string \"big\"\n" + path +
                     ":5:17: aero.dynamic_stall: expected true or false, got an integer 1");
  EXPECT_EQ(error_of([] { load_case_config("", {"rotor.radius=abc"}); }),
            "--set rotor.radius=abc: rotor.radius: expected a number (m), got 'abc'");
  EXPECT_EQ(error_of([] { load_case_config("", {"rotor.blades=4.0"}); }),
            "--set rotor.blades=4.0: rotor.blades: expected an integer, got a floating-point number 4.0");
  EXPECT_EQ(error_of([] { load_case_config("", {"rotor.radius"}); }),
            "--set rotor.radius: expected table.key=value");
  // A second assignment smuggled into the value is not a value.
  EXPECT_NE(
      error_of([] { load_case_config("", {"flight.mu=0.2\nrotor.radius = 1"}); }).find("expected a number"),
      std::string::npos);
  const auto tbl = write_file("tbl.toml", "rotor = 5\n");
  EXPECT_NE(error_of([&] { load_case_config(tbl, {}); }).find(":1:9: 'rotor' must be a table"),
            std::string::npos);
  const auto preset = write_file("preset.toml", "preset = \"uh60\"\n");
  EXPECT_EQ(error_of([&] { load_case_config(preset, {}); }),
            preset + ":1:10: unknown preset 'uh60' (the presets are: bo105)");
}

TEST(ConfigLoader, EnumValuesAreValidated) {
  EXPECT_EQ(error_of([] { load_case_config("", {"flight.trim=windtunel"}); }),
            "--set flight.trim=windtunel: flight.trim = \"windtunel\" is not allowed: must be one of "
            "\"propulsive\", \"windtunnel\" (did you mean \"windtunnel\"?)");
  const auto path = write_file("enum.toml", "[inflow]\nmodel = \"vortex_lattice\"\n");
  EXPECT_EQ(error_of([&] { load_case_config(path, {}); }),
            path +
                ":2:9: inflow.model = \"vortex_lattice\" is not allowed: must be one of \"uniform\", "
                "\"linear\", \"free_wake\"");
  EXPECT_NE(error_of([] { load_case_config("", {"aero.indicial=3"}); }).find("is not allowed"),
            std::string::npos);
  const auto num = write_file("enum2.toml", "[aero]\nindicial = 3\n");
  EXPECT_EQ(error_of([&] { load_case_config(num, {}); }),
            num + ":2:12: aero.indicial: expected a string, got an integer 3");
  EXPECT_EQ(load_case_config("", {"aero.indicial=jones"}).aero.indicial, IndicialSet::jones);
}

TEST(ConfigLoader, CrossFieldChecksNameEveryKeyInvolved) {
  EXPECT_NE(error_of([] {
              load_case_config("", {"rotor.blades=5"});
            }).find("solver.steps_per_rev = 72 must be a multiple of rotor.blades = 5"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              load_case_config("", {"rotor.root_offset=0.3"});
            }).find("rotor.root_offset = 0.3 must not exceed aero.root_cutout = 0.2"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              load_case_config("", {"blade.lag_modes=10"});
            }).find("blade.lag_modes = 10 must not exceed blade.ritz_functions = 9"),
            std::string::npos);
  EXPECT_NE(error_of([] { load_case_config("", {"rotor.omega=70"}); }).find("advancing-tip Mach number"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              load_case_config("", {"rotor.chord=5", "rotor.radius=4"});
            }).find("rotor.chord = 5.0 must be smaller than rotor.radius = 4.0"),
            std::string::npos);
  // The free wake's grid: whole steps per revolution, a multiple of the blades, sampled from the
  // blade's revolution at whole samples.
  EXPECT_NE(error_of([] {
              load_case_config("", {"inflow.model=free_wake", "wake.azimuth_step_deg=7"});
            }).find("wake.azimuth_step_deg = 7.0 must divide 360 deg into whole steps"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              load_case_config("", {"inflow.model=free_wake", "wake.azimuth_step_deg=24"});
            }).find("360 / wake.azimuth_step_deg = 15 must be a multiple of rotor.blades = 4"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              load_case_config("", {"inflow.model=free_wake", "wake.azimuth_step_deg=4"});
            }).find("solver.steps_per_rev = 72 must be a multiple of 360 / wake.azimuth_step_deg = 90"),
            std::string::npos);
  EXPECT_EQ(load_case_config("", {"inflow.model=free_wake", "wake.azimuth_step_deg=5"}).wake.azimuth_step_deg,
            5.0);
  // The lifting line's own near wake needs the Newton update of the circulation (free_wake.hpp).
  EXPECT_NE(error_of([] {
              load_case_config("", {"inflow.model=free_wake", "wake.lifting_line_core_chords=0.01"});
            }).find("wake.lifting_line_core_chords = 0.01 needs wake.circulation_update = \"newton\""),
            std::string::npos);
  EXPECT_EQ(load_case_config("", {"inflow.model=free_wake", "wake.lifting_line_core_chords=0.01",
                                  "wake.circulation_update=newton"})
                .wake.lifting_line_core_chords,
            0.01);
  // An intermediate state may be inconsistent: only the end result is validated.
  EXPECT_EQ(load_case_config("", {"rotor.blades=5", "solver.steps_per_rev=80"}).rotor.blades, 5);
  CaseConfig bad;
  bad.rotor.radius = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(error_of([&] { validate(bad); }).find("rotor.radius = nan is out of range"), std::string::npos);
  CaseConfig cast;
  cast.flight.trim = static_cast<TrimMode>(7);
  EXPECT_NE(error_of([&] { validate(cast); }).find("flight.trim = \"invalid(7)\" is not allowed"),
            std::string::npos);
}

TEST(ConfigLoader, WarningsForUnusedOrResonantSettings) {
  const CaseConfig c = load_case_config("", {"blade.flap_stiffness=0.01", "blade.flap_frequency=1.2",
                                             "flight.shaft_angle_deg=3", "blade.lag_frequency=1.01"});
  const auto w = config_warnings(c);
  ASSERT_EQ(w.size(), 3u);
  EXPECT_NE(w[0].find("blade.flap_frequency = 1.2 is unused"), std::string::npos);
  EXPECT_NE(w[1].find("flight.shaft_angle_deg = 3.0 is unused"), std::string::npos);
  EXPECT_NE(w[2].find("blade.lag_frequency = 1.01 is within 0.02/rev of 1/rev"), std::string::npos);
}

TEST(ConfigLoader, WarnsOfALooseWakeToleranceInAClosedLoop) {
  // Reference: the README's measurement (mu = 0.30, 1.2 kW): at wake.tolerance 1e-3 R the control kept
  // moving above control.update_tol for 20 updates; at 2e-4 R the loop converged in 5.
  const std::vector<std::string> loop{"inflow.model=free_wake", "actuator.kind=afc", "control.hhc=classical"};
  const auto w = config_warnings(load_case_config("", loop));
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("wake.tolerance = "), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("control.max_updates"), std::string::npos) << w[0];
  std::vector<std::string> tight = loop;
  tight.push_back("wake.tolerance=2e-4");
  EXPECT_TRUE(config_warnings(load_case_config("", tight)).empty());
  // Without a loop, or with another inflow, the default tolerance is not warned about.
  EXPECT_TRUE(config_warnings(load_case_config("", {"inflow.model=free_wake"})).empty());
  EXPECT_TRUE(config_warnings(load_case_config("", {"actuator.kind=afc", "control.hhc=classical"})).empty());
}

TEST(ConfigLoader, ToTomlRoundTripsEveryFieldBitwise) {
  const CaseConfig original = everything_changed();
  EXPECT_NO_THROW(validate(original));
  // The perturbation really changed every field, so a key that reads or writes the wrong field shows.
  const auto changed = differences(original, CaseConfig{});
  EXPECT_EQ(changed.size(), config_keys().size() - 1);  // all but torsion_stiffness (unset in both)

  for (const TomlStyle style : {TomlStyle::compact, TomlStyle::annotated}) {
    const std::string text = to_toml(original, style);
    const auto path = write_file("roundtrip.toml", text);
    const CaseConfig reloaded = load_case_config(path, {});
    EXPECT_EQ(differences(original, reloaded), std::vector<std::string>{}) << text;
    EXPECT_EQ(to_toml(reloaded, style), text);
  }
  // Awkward doubles survive too.
  CaseConfig c;
  // The smallest normal double (a subnormal is refused as meaningless: config_loader.cpp).
  c.solver.atol = std::numeric_limits<double>::min();
  c.solver.rtol = 0.1 + 0.2 - 0.3 + 1e-7;
  c.flight.mu = std::nextafter(0.3, 1.0);
  c.rotor.twist_deg = -0.0;
  c.flight.CW = 1.0 / 300.0;
  const auto path = write_file("awkward.toml", to_toml(c));
  EXPECT_EQ(differences(c, load_case_config(path, {})), std::vector<std::string>{});
}

TEST(ConfigLoader, NothingIsAppliedOnError) {
  CaseConfig c = everything_changed();
  const CaseConfig before = c;
  toml::table doc = toml::parse("[rotor]\nradius = 5.5\nblades = 3\n[flight]\nmu = -0.1\n");
  EXPECT_THROW(apply_toml(c, doc, "doc"), ConfigError);
  EXPECT_EQ(differences(c, before), std::vector<std::string>{});
  doc = toml::parse("preset = \"bo105\"\n[rotor]\nradus = 5.5\n");
  EXPECT_THROW(apply_toml(c, doc, "doc"), ConfigError);
  EXPECT_EQ(differences(c, before), std::vector<std::string>{});
  EXPECT_THROW(apply_set(c, "flight.CW=0.05"), ConfigError);
  EXPECT_THROW(apply_set(c, "flight.trim=hover"), ConfigError);
  EXPECT_EQ(differences(c, before), std::vector<std::string>{});
  // And a good document applies, the preset first: everything else returns to the defaults.
  doc = toml::parse("preset = \"bo105\"\n[rotor]\nradius = 5.5\n");
  apply_toml(c, doc, "doc");
  CaseConfig want;
  want.rotor.radius = 5.5;
  EXPECT_EQ(differences(c, want), std::vector<std::string>{});
}

}  // namespace
}  // namespace rs

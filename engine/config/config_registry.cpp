#include "engine/config/config_registry.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <type_traits>
#include <utility>

namespace rs {
namespace {

constexpr std::array<std::string_view, 2> kTrimNames{"propulsive", "windtunnel"};
constexpr std::array<std::string_view, 3> kInflowNames{"uniform", "linear", "free_wake"};
constexpr std::array<std::string_view, 2> kWakeCoreNames{"vatistas", "scully"};
constexpr std::array<std::string_view, 2> kWakeGeometryNames{"relaxation", "time_marching"};
constexpr std::array<std::string_view, 2> kCirculationUpdateNames{"fixed_point", "newton"};
constexpr std::array<std::string_view, 2> kSelfInductionNames{"segments", "curved"};
constexpr std::array<std::string_view, 2> kIndicialNames{"leishman_nguyen", "jones"};
constexpr std::array<std::string_view, 3> kActuatorNames{"none", "afc", "microflap"};
constexpr std::array<std::string_view, 2> kSignalNames{"square", "harmonic"};
constexpr std::array<std::string_view, 3> kHhcNames{"none", "classical", "adaptive"};
constexpr std::array<std::string_view, 2> kStencilNames{"forward", "central"};

// Names indexed by enumerator value; the unit tests check the mapping both ways.
template <class E>
constexpr std::span<const std::string_view> enum_names() {
  if constexpr (std::is_same_v<E, TrimMode>) {
    return kTrimNames;
  } else if constexpr (std::is_same_v<E, InflowModel>) {
    return kInflowNames;
  } else if constexpr (std::is_same_v<E, WakeCore>) {
    return kWakeCoreNames;
  } else if constexpr (std::is_same_v<E, WakeGeometry>) {
    return kWakeGeometryNames;
  } else if constexpr (std::is_same_v<E, CirculationUpdate>) {
    return kCirculationUpdateNames;
  } else if constexpr (std::is_same_v<E, WakeSelfInduction>) {
    return kSelfInductionNames;
  } else if constexpr (std::is_same_v<E, IndicialSet>) {
    return kIndicialNames;
  } else if constexpr (std::is_same_v<E, ActuatorKind>) {
    return kActuatorNames;
  } else if constexpr (std::is_same_v<E, HhcMode>) {
    return kHhcNames;
  } else if constexpr (std::is_same_v<E, FdStencil>) {
    return kStencilNames;
  } else {
    static_assert(std::is_same_v<E, ActuationSignal>, "an enumeration key needs its names here");
    return kSignalNames;
  }
}

template <auto Group, auto Field>
using field_t = std::remove_cvref_t<decltype(std::declval<CaseConfig&>().*Group.*Field)>;

template <auto Group, auto Field>
auto& field(CaseConfig& c) {
  return c.*Group.*Field;
}
template <auto Group, auto Field>
const auto& field(const CaseConfig& c) {
  return c.*Group.*Field;
}

constexpr Bound in(double v) {
  return {v, true};
}  // inclusive bound
constexpr Bound ex(double v) {
  return {v, false};
}  // exclusive bound

template <auto G, auto F>
KeyInfo real(std::string_view name, std::string_view unit, KeyRange range, std::string_view conf,
             std::string_view desc) {
  static_assert(std::is_same_v<field_t<G, F>, double>, "real key on a non-double field");
  return {name,
          KeyType::real,
          unit,
          conf,
          desc,
          range,
          {},
          [](const CaseConfig& c) -> KeyValue { return field<G, F>(c); },
          [](CaseConfig& c, const KeyValue& v) { field<G, F>(c) = std::get<double>(v); }};
}

template <auto G, auto F>
KeyInfo optional_real(std::string_view name, std::string_view unit, KeyRange range, std::string_view conf,
                      std::string_view desc) {
  static_assert(std::is_same_v<field_t<G, F>, std::optional<double>>, "optional key on another field");
  return {name,
          KeyType::optional_real,
          unit,
          conf,
          desc,
          range,
          {},
          [](const CaseConfig& c) -> KeyValue {
            const auto& f = field<G, F>(c);
            return f ? KeyValue{*f} : KeyValue{};
          },
          [](CaseConfig& c, const KeyValue& v) {
            auto& f = field<G, F>(c);
            if (std::holds_alternative<std::monostate>(v)) {
              f.reset();
            } else {
              f = std::get<double>(v);
            }
          }};
}

template <auto G, auto F>
KeyInfo integer(std::string_view name, std::string_view unit, KeyRange range, std::string_view conf,
                std::string_view desc) {
  static_assert(std::is_same_v<field_t<G, F>, int>, "integer key on a non-int field");
  return {
      name,
      KeyType::integer,
      unit,
      conf,
      desc,
      range,
      {},
      [](const CaseConfig& c) -> KeyValue { return std::int64_t{field<G, F>(c)}; },
      // The range check has already bounded the value well inside int.
      [](CaseConfig& c, const KeyValue& v) { field<G, F>(c) = static_cast<int>(std::get<std::int64_t>(v)); }};
}

template <auto G, auto F>
KeyInfo boolean(std::string_view name, std::string_view conf, std::string_view desc) {
  static_assert(std::is_same_v<field_t<G, F>, bool>, "bool key on a non-bool field");
  return {name,
          KeyType::boolean,
          "1",
          conf,
          desc,
          {},
          {},
          [](const CaseConfig& c) -> KeyValue { return field<G, F>(c); },
          [](CaseConfig& c, const KeyValue& v) { field<G, F>(c) = std::get<bool>(v); }};
}

template <auto G, auto F>
KeyInfo text(std::string_view name, std::string_view conf, std::string_view desc) {
  static_assert(std::is_same_v<field_t<G, F>, std::string>, "string key on a non-string field");
  return {name,
          KeyType::string,
          "",
          conf,
          desc,
          {},
          {},
          [](const CaseConfig& c) -> KeyValue { return field<G, F>(c); },
          [](CaseConfig& c, const KeyValue& v) { field<G, F>(c) = std::get<std::string>(v); }};
}

template <auto G, auto F>
KeyInfo choice(std::string_view name, std::string_view conf, std::string_view desc) {
  using E = field_t<G, F>;
  static_assert(std::is_enum_v<E>, "enumeration key on a non-enum field");
  const auto names = enum_names<E>();
  return {name,
          KeyType::enumeration,
          "",
          conf,
          desc,
          {},
          {names.begin(), names.end()},
          [](const CaseConfig& c) -> KeyValue {
            // A value cast in from outside the enumerators reads as a name validate() rejects.
            const auto i = static_cast<std::size_t>(field<G, F>(c));
            const auto n = enum_names<E>();
            return i < n.size() ? std::string(n[i]) : "invalid(" + std::to_string(i) + ")";
          },
          [](CaseConfig& c, const KeyValue& v) {
            const auto n = enum_names<E>();
            for (std::size_t i = 0; i < n.size(); ++i) {
              if (n[i] == std::get<std::string>(v)) field<G, F>(c) = static_cast<E>(i);
            }
          }};
}

// The key name is spelled from the group and field tokens themselves, so it cannot drift from the
// struct: renaming a field in case_config.hpp renames its key (or fails to compile here).
#define RS_KEY(kind, group, member, ...) \
  kind<&CaseConfig::group, &decltype(CaseConfig::group)::member>(#group "." #member, __VA_ARGS__)

constexpr std::array<TableInfo, 11> kTables{{
    {"rotor", "Main-rotor geometry and blade mass (through the Lock number)"},
    {"blade", "Blade structure: rotating frequency targets or stiffnesses, modes, quadrature"},
    {"aero", "Section aerodynamics: stations, drag polar, unsteady attached flow, ONERA dynamic stall"},
    {"flight", "Flight condition, trim and atmosphere"},
    {"inflow", "Rotor inflow model"},
    {"wake", "Free-vortex wake (inflow.model = \"free_wake\"): resolution, vortex cores, relaxation"},
    {"fuselage", "Fuselage drag and the hub position relative to the c.g. (trim moments)"},
    {"tail_rotor", "Tail rotor (blade-element theory, uniform inflow) for propulsive trim"},
    {"actuator",
     "Trailing-edge flow control on a blade segment: pulsed jets (AFC ROM) or a microflap, and their signal"},
    {"control",
     "Higher-harmonic control of the actuator (seed ch. 5) and its finite-difference sensitivity T"},
    {"solver", "Time integration, periodicity and trim iteration"},
}};

std::vector<KeyInfo> build_registry() {
  return {
      // clang-format off
      // ---- [rotor] -------------------------------------------------------------------------------------
      RS_KEY(integer, rotor, blades, "1", {in(2), in(8)}, "S", "Number of main-rotor blades N_b (hingeless, identical)"),
      RS_KEY(real, rotor, radius, "m", {ex(0), in(50)}, "S", "Main-rotor radius R"),
      RS_KEY(real, rotor, omega, "rad/s", {ex(0), in(1000)}, "S", "Main-rotor speed Omega (44.4 rad/s = 424 rpm)"),
      RS_KEY(real, rotor, chord, "m", {ex(0), in(5)}, "S/C", "Blade chord c, constant along the span; must be < rotor.radius"),
      RS_KEY(real, rotor, twist_deg, "deg", {in(-45), in(45)}, "S", "Linear pretwist, root to tip (negative: tip nose-down)"),
      RS_KEY(real, rotor, precone_deg, "deg", {in(-10), in(10)}, "S", "Precone angle beta_p (2.5 deg: the Bo-105 hub's in USAAMRDL TR-75-50 and NASA TM-103867, read second-hand: README 'Sourced Bo-105 data')"),
      RS_KEY(real, rotor, root_offset, "R", {in(0), ex(0.5)}, "E", "Blade root offset e/R from the shaft; must be <= aero.root_cutout; default is an estimate"),
      RS_KEY(real, rotor, lock_number, "1", {ex(0), in(30)}, "C", "Lock number gamma = rho a c R^4 / I_b; sets the blade mass per length"),
      RS_KEY(real, rotor, lock_lift_slope, "1/rad", {ex(0), in(10)}, "E", "Lift-curve slope a in the Lock-number definition; default is an estimate"),
      // ---- [blade] -------------------------------------------------------------------------------------
      RS_KEY(real, blade, flap_frequency, "/rev", {ex(1), in(20)}, "S", "Target first rotating flap frequency; > 1 since centrifugal stiffening alone gives 1/rev. 1.12/rev is MBB's measured (README 'Sourced Bo-105 data'). Unused when blade.flap_stiffness is set"),
      RS_KEY(real, blade, lag_frequency, "/rev", {ex(0), in(20)}, "S", "Target first rotating lag frequency (< 1: soft in-plane). 0.73/rev is Boeing's Y-71 beam of the Bo-105 blade (0.732; MBB measured 0.66: README 'Sourced Bo-105 data'). Unused when blade.lag_stiffness is set"),
      RS_KEY(real, blade, torsion_frequency, "/rev", {ex(0), in(50)}, "S", "Target first rotating torsion frequency. 3.17/rev is Boeing's Y-71 beam (3.176; NASA's analyses: 3.56, and 3.79 with the control system; README 'Sourced Bo-105 data'). Unused when blade.torsion_stiffness is set"),
      RS_KEY(optional_real, blade, flap_stiffness, "1", {ex(0), in(10)}, "", "Flap bending stiffness EI / (m0 Omega^2 R^4); when set it replaces blade.flap_frequency"),
      RS_KEY(optional_real, blade, lag_stiffness, "1", {ex(0), in(10)}, "", "Lag bending stiffness EI / (m0 Omega^2 R^4); when set it replaces blade.lag_frequency"),
      RS_KEY(optional_real, blade, torsion_stiffness, "1", {ex(0), in(10)}, "", "Torsional stiffness GJ / (m0 Omega^2 R^4); when set it replaces blade.torsion_frequency"),
      RS_KEY(real, blade, radius_of_gyration, "1", {ex(0), in(1)}, "E", "Polar mass radius of gyration of the section k_m / c; default is an estimate"),
      RS_KEY(real, blade, damping_ratio, "1", {in(0), ex(1)}, "S/E", "Structural viscous damping, fraction of critical in every mode. 1 % is what Boeing's C-81 deck of the Bo-105 uses (an analysis input, not a measurement: README 'Sourced Bo-105 data')"),
      RS_KEY(integer, blade, ritz_functions, "1", {in(1), in(20)}, "S", "Nonrotating cantilever modes per direction used as Ritz functions (seed app. C)"),
      RS_KEY(integer, blade, flap_modes, "1", {in(1), in(20)}, "S", "Rotating flap modes kept; must be <= blade.ritz_functions"),
      RS_KEY(integer, blade, lag_modes, "1", {in(1), in(20)}, "S", "Rotating lag modes kept; must be <= blade.ritz_functions"),
      RS_KEY(integer, blade, torsion_modes, "1", {in(1), in(20)}, "S", "Rotating torsion modes kept; must be <= blade.ritz_functions"),
      RS_KEY(integer, blade, gauss_points, "1", {in(4), in(200)}, "", "Gauss points over the span for the structural integrals"),
      RS_KEY(text, blade, stiffness_table, "E", "CSV of the relative spanwise EI_flap, EI_lag, GJ against r/R (docs/blade_stiffness_table.md), each scaled to a mean of 1 over the blade, the level set by the blade.*_frequency targets; empty: a uniform blade"),
      RS_KEY(text, blade, mass_table, "E", "CSV of the relative spanwise mass per length against r/R (docs/blade_mass_table.md), scaled so that the blade's flap inertia about the hub is the uniform blade's (the Lock number keeps its meaning); empty: a uniform blade"),
      // ---- [aero] --------------------------------------------------------------------------------------
      RS_KEY(integer, aero, stations, "1", {in(3), in(200)}, "S", "Aerodynamic stations between aero.root_cutout and the tip (seed Fig. 3.1)"),
      RS_KEY(real, aero, root_cutout, "R", {in(0), ex(1)}, "S", "Root cutout r/R: no airloads inboard of it"),
      RS_KEY(choice, aero, indicial, "S", "Indicial functions the RFA is generated from when aero.rfa_table is empty: compressible Leishman-Nguyen, or incompressible R.T. Jones (a check)"),
      RS_KEY(text, aero, rfa_table, "", "CSV of RFA coefficients on an (M, alpha) grid, relative to the working directory; empty: generate from aero.indicial"),
      RS_KEY(real, aero, cd0, "1", {in(0), in(1)}, "S", "Profile drag polar C_d = cd0 + cd1 alpha + cd2 alpha^2: constant term"),
      RS_KEY(real, aero, cd1, "1/rad", {in(-10), in(10)}, "S", "Profile drag polar: linear term (alpha in rad)"),
      RS_KEY(real, aero, cd2, "1/rad^2", {in(0), in(100)}, "S", "Profile drag polar: quadratic term (alpha in rad); >= 0 keeps the polar convex"),
      RS_KEY(real, aero, cm0, "1", {in(-1), in(1)}, "E", "Zero-lift pitching-moment coefficient about the quarter chord; default is an estimate"),
      RS_KEY(boolean, aero, dynamic_stall, "", "ONERA dynamic stall on; false gives attached flow only"),
      RS_KEY(boolean, aero, reverse_flow, "", "Zero lift and moment in the reverse-flow region r < -mu sin(psi) (seed 4.35)"),
      RS_KEY(boolean, aero, quasi_steady_noncirculatory, "",
             "Leishman-Nguyen set: non-circulatory lags (decay in a few c/a) replaced by their low-frequency limit, an apparent mass"),
      RS_KEY(real, aero, onera_a0, "1", {ex(0), in(10)}, "C", "ONERA a = a0 + a2 dC^2: a0 (Peters/Petot lift set)"),
      RS_KEY(real, aero, onera_a2, "1", {in(-10), in(10)}, "C", "ONERA a = a0 + a2 dC^2: a2"),
      RS_KEY(real, aero, onera_r0, "1", {ex(0), in(10)}, "C", "ONERA sqrt(r) = r0 + r2 dC^2: r0"),
      RS_KEY(real, aero, onera_r2, "1", {in(-10), in(10)}, "C", "ONERA sqrt(r) = r0 + r2 dC^2: r2"),
      RS_KEY(real, aero, onera_e2, "1", {in(-10), in(10)}, "C", "ONERA E = e2 dC^2: e2"),
      RS_KEY(real, aero, onera_tau_lift, "semichords", {ex(0), in(100)}, "S", "ONERA stall time delay of lift, in semichords travelled"),
      RS_KEY(real, aero, onera_tau_moment, "semichords", {ex(0), in(100)}, "S", "ONERA stall time delay of the pitching moment"),
      RS_KEY(real, aero, onera_tau_drag, "semichords", {ex(0), in(100)}, "S", "ONERA stall time delay of drag"),
      RS_KEY(real, aero, alpha_critical_deg, "deg", {ex(0), in(30)}, "S", "Static stall angle at M = 0: alpha_cr = this * (1 - M^2)"),
      RS_KEY(text, aero, airfoil_table, "", "C81 table of static C_l, C_d, C_m against alpha and Mach, relative to the working directory; empty: lift slope 2 pi / beta, the aero.cd0-cd2 polar, aero.cm0 and the seed's ONERA closed forms (4.24-4.26) with aero.alpha_critical_deg"),
      RS_KEY(real, aero, airfoil_fit_min_deg, "deg", {in(-20), in(20)}, "E", "Lower end of the alpha window over which the linear part of aero.airfoil_table (lift slope, zero-lift C_l, drag polar, C_m0) is fitted"),
      RS_KEY(real, aero, airfoil_fit_max_deg, "deg", {in(-20), in(20)}, "E", "Upper end of that window; must exceed aero.airfoil_fit_min_deg"),
      // ---- [flight] ------------------------------------------------------------------------------------
      RS_KEY(real, flight, mu, "1", {in(0), ex(1)}, "S", "Advance ratio V / (Omega R); < 1, beyond it the whole retreating side is in reverse flow"),
      RS_KEY(real, flight, CW, "1", {in(1e-4), ex(0.05)}, "S", "Weight coefficient C_W = W / (rho pi R^2 (Omega R)^2); below 1e-4 (50 times below the Bo-105's) a rotor carries nothing to trim"),
      RS_KEY(choice, flight, trim, "S", "propulsive: free-flight trim of theta0, theta1c, theta1s, theta0t, alpha_R, phi_R (seed C.15-C.20); windtunnel: C_T and zero 1/rev flapping at flight.shaft_angle_deg"),
      RS_KEY(real, flight, shaft_angle_deg, "deg", {in(-30), in(30)}, "", "Shaft angle alpha_R of wind-tunnel trim, positive forward tilt; unused by propulsive trim"),
      RS_KEY(real, flight, density, "kg/m^3", {ex(0), in(2)}, "E", "Air density (ISA sea level); default is an estimate"),
      RS_KEY(real, flight, speed_of_sound, "m/s", {ex(100), in(500)}, "E", "Speed of sound (ISA sea level); default is an estimate"),
      RS_KEY(real, flight, gravity, "m/s^2", {ex(0), in(100)}, "", "Gravitational acceleration (standard gravity)"),
      // ---- [inflow] ------------------------------------------------------------------------------------
      RS_KEY(choice, inflow, model, "", "Inflow model: uniform momentum inflow, linear (fore-aft and lateral gradients on top of it), or free_wake (tip-vortex free wake with a near-wake sheet, seed 4.31-4.34; [wake])"),
      // ---- [wake] --------------------------------------------------------------------------------------
      RS_KEY(real, wake, azimuth_step_deg, "deg", {in(2), in(30)}, "", "Azimuth step of the wake geometry and its influence coefficients; 360 / it must be a whole multiple of rotor.blades and divide solver.steps_per_rev"),
      RS_KEY(integer, wake, turns, "1", {in(1), in(20)}, "", "Wake revolutions kept behind each blade (far end truncated)"),
      RS_KEY(real, wake, near_wake_deg, "deg", {in(0), in(180)}, "", "Wake age over which the inboard trailed and shed sheet is kept (seed 4.34, K_NW steps; rounded to whole steps, at least one)"),
      RS_KEY(choice, wake, core, "E", "Vortex core: vatistas (n = 2) or scully (n = 1)"),
      RS_KEY(real, wake, core_radius_chords, "1", {ex(0), in(5)}, "E", "Initial tip-vortex core radius r_c0 / c; default is an estimate"),
      RS_KEY(real, wake, eddy_viscosity_factor, "1", {in(0), in(10000)}, "E", "Squire's eddy-viscosity factor delta of the core growth r_c^2 = r_c0^2 + 4 alpha delta nu t (alpha = 1.25643); default is an estimate"),
      RS_KEY(real, wake, kinematic_viscosity, "m^2/s", {ex(0), in(1e-2)}, "E", "Kinematic viscosity of air nu in the core growth (ISA sea level); default is an estimate"),
      RS_KEY(real, wake, sheet_core_chords, "1", {ex(0), in(10)}, "E", "Core radius / c of the near-wake sheet, the root vortex and the bound vortices (diffuse vorticity); default is an estimate"),
      RS_KEY(integer, wake, far_wake_trailers, "1", {in(0), in(16)}, "", "Trailers of the inboard sheet kept in the far wake (older than wake.near_wake_deg), between the root vortex and the peak: the sheet spread over that many + 1 bands of equal width, each of the circulation at its centre, at a prescribed geometry (released like the root vortex, contracting with the tip vortex). 0: the seed's rolled-up far wake (Figs. 4.4-4.5), every inboard trailed vorticity in the root vortex, so every station inside the tip vortex sees the whole wake tube's inflow however little it trails itself (README, \"Free wake: the far wake's inboard sheet\")"),
      RS_KEY(real, wake, lifting_line_core_chords, "1", {in(0), in(1)}, "E", "Core radius / c of a blade's own near wake as its stations see it, not rolled up (a lifting line: a trailer of Gamma_(i-1) - Gamma_i at every strip edge, the tip edge's Gamma at the tip, wake.near_wake_deg long, wake_lattice.hpp). 0: the seed's near wake (Fig. 4.4), whose tip vortex leaves at the centroid of the outboard trailed vorticity, within a core radius of the outer stations, so the circulation has no tip loss. Other blades, the far wake and the markers see the rolled-up wake either way. Small cores need wake.circulation_update = newton (README, \"Free wake: the tip loss\"); default is an estimate"),
      RS_KEY(boolean, wake, own_shed_wake, "", "Whether a blade's own near-wake shed vorticity (the sheet's spanwise rows younger than wake.near_wake_deg) enters its induced velocity, as in the seed's near wake (Fig. 4.4). Default false: its near wake is then trailed vorticity only, since the section model's unsteady lags (Wagner's function) already account for the section's own shed wake. Counted twice, it made the marched wake at mu = 0.15 and 5 deg steps diverge within a periodic response. Other blades' near wakes, the far wake and the markers' velocities keep all of it (README, \"Free wake: what is measured\")"),
      RS_KEY(choice, wake, geometry, "", "How each geometry update between periodic solves is computed: relaxation (Bagai & Leishman's five-point scheme for the periodic geometry, seed 4.32) or time_marching (one revolution of the time-accurate wake, Heun's predictor-corrector along the markers' paths, from the current geometry). The same periodic wake by another scheme (mu = 0.2 - 0.35: J within 1 - 9 %); it converges at mu = 0.15, where the relaxation cycles at 10 deg (README, \"Free wake: time marching\"). wake.relaxation blends either"),
      RS_KEY(choice, wake, self_induction, "", "How a tip vortex's own curvature moves it: segments (the straight segments' sum alone, seed 4.32: a marker's two segments induce nothing at it and the segment law damps every nearly collinear segment within sqrt(2 r_c / kappa) of it, so a ring moves at 0.41-0.64 of Saffman's speed at any resolution) or curved (those segments replaced by the circular arc through the marker and its neighbours and by Rosenhead-Moore-regularised segments, delta chosen for the core's own swirl: a ring moves at Saffman's speed within 2.5 %; engine/inflow/filament_curvature.hpp, README \"Free wake: the curved tip vortex\"). Only the markers' velocities change, not the blades' inflow from a given geometry"),
      RS_KEY(choice, wake, circulation_update, "", "How each revolution's bound circulation updates the wake's within a periodic solve: fixed_point (the wake takes the revolution's circulation, seed 4.34) or newton (a Newton step on the circulation-inflow loop with the quasi-steady lifting line's Jacobian, Gamma <- Gamma + (I + S C)^-1 (Gamma_rev - Gamma), S = 2 pi b / sqrt(1 - M^2) the section's dGamma/dlambda, C the wake's influence matrix). The same fixed point; newton holds the loop's gain near the tip that small cores give (README, \"Free wake: the tip loss\")"),
      RS_KEY(real, wake, relaxation, "1", {ex(0), in(1)}, "", "Relaxation factor omega of the geometry: X <- X + omega (X_new - X). The converged answer does not depend on it (0.5 and 0.75 agree to 0.4 % on the 4/rev loads at wake.tolerance = 2e-4 R, mu = 0.2); at the default tolerance 0.75 converges in 10 - 13 relaxations at mu = 0.2 - 0.35 (0.5: 19 - 24)"),
      RS_KEY(real, wake, tolerance, "R", {ex(0), in(1)}, "", "Geometry converged when the RMS change of the tip-vortex markers in one relaxation is below this"),
      RS_KEY(integer, wake, max_iterations, "1", {in(1), in(500)}, "", "Geometry relaxations before the case fails (each followed by a periodic solve at the new geometry)"),
      RS_KEY(real, wake, structure_tolerance, "R", {in(0), in(1)}, "", "Once a relaxation changes the geometry by less than this (RMS, as wake.tolerance), the single or dual peak choice at each wake step (seed Figs. 4.4-4.5, wake.dual_peak_threshold) is held; the peak stations, release radii and strengths still follow the circulation. The roll-up is continuous in the circulation (the outboard envelope, README) except for that choice: actuated cases whose choice kept switching did not converge (3 of 32 open-loop cases at mu = 0.3 with 0). 0: never held. Without dual-peak steps the hold changes nothing"),
      RS_KEY(integer, wake, structure_iterations, "1", {in(1), in(1000)}, "", "At most this many relaxations rebuild the trailed structure (wake.structure_tolerance); the default, more than wake.max_iterations allows, does not limit them"),
      RS_KEY(real, wake, dual_peak_threshold, "1", {in(0), in(1)}, "E", "A negative outboard circulation peak larger than this fraction of the inboard peak selects the dual-peak model at that azimuth (seed Fig. 4.5); default is an estimate"),
      // ---- [fuselage] ----------------------------------------------------------------------------------
      RS_KEY(real, fuselage, drag_coefficient, "1", {in(0), in(1)}, "C", "Fuselage drag D_f = 1/2 rho V^2 C_df pi R^2 (seed C.13, with its 1/2): C_df"),
      RS_KEY(real, fuselage, x_cg, "R", {in(-5), in(5)}, "S/E", "Longitudinal hub-to-c.g. offset X_FC / R"),
      RS_KEY(real, fuselage, z_cg, "R", {in(-5), in(5)}, "S/E", "Height of the hub above the c.g. Z_FC / R (Padfield hub height 1.48 m)"),
      RS_KEY(real, fuselage, x_ac, "R", {in(-5), in(5)}, "S/E", "Longitudinal hub-to-fuselage-aerodynamic-centre offset X_FA / R"),
      RS_KEY(real, fuselage, z_ac, "R", {in(-5), in(5)}, "S/E", "Height of the hub above the fuselage aerodynamic centre Z_FA / R"),
      // ---- [tail_rotor] --------------------------------------------------------------------------------
      RS_KEY(real, tail_rotor, radius, "m", {ex(0), in(20)}, "S/E", "Tail-rotor radius R_t"),
      RS_KEY(integer, tail_rotor, blades, "1", {in(2), in(8)}, "S/E", "Tail-rotor blades"),
      RS_KEY(real, tail_rotor, chord, "m", {ex(0), in(2)}, "S/E", "Tail-rotor chord c_t; must be < tail_rotor.radius"),
      RS_KEY(real, tail_rotor, omega, "rad/s", {ex(0), in(2000)}, "S/E", "Tail-rotor speed Omega_t"),
      RS_KEY(real, tail_rotor, lift_slope, "1/rad", {ex(0), in(10)}, "S/E", "Tail-rotor blade lift-curve slope"),
      RS_KEY(real, tail_rotor, cd0, "1", {in(0), in(1)}, "S/E", "Tail-rotor blade profile drag coefficient"),
      RS_KEY(real, tail_rotor, x_hub, "R", {ex(0), in(5)}, "S/E", "Tail-rotor hub distance aft of the main hub, / R"),
      RS_KEY(real, tail_rotor, z_hub, "R", {in(-5), in(5)}, "S/E", "Tail-rotor hub height above the main hub, / R"),
      // ---- [actuator] ----------------------------------------------------------------------------------
      RS_KEY(choice, actuator, kind, "S", "none; afc: pulsed trailing-edge jets (pressure and suction side) through the process-model ROM (seed 3.5-3.11); microflap: a deployable Gurney flap driven by the same signal (seed 5.3, 5.18-5.19)"),
      RS_KEY(real, actuator, segment_center, "R", {ex(0), in(1)}, "S", "Centre r/R of the actuated segment (seed: 0.75)"),
      RS_KEY(real, actuator, segment_length, "R", {ex(0), in(1)}, "S", "Length / R of the actuated segment (seed: 0.12, i.e. 0.69 R - 0.81 R); aerodynamic stations inside it are actuated"),
      RS_KEY(choice, actuator, signal, "S", "square: amplitude sgn(cos(N psi - phase)) (seed 6.3); harmonic: sum of u_Nc cos N psi + u_Ns sin N psi, N = 2..5 (seed 5.23)"),
      RS_KEY(real, actuator, amplitude, "1", {in(0), in(1)}, "S", "Square wave: signal strength u, fraction of full jet strength (0.5 in seed 6.3); 0 is the baseline for the jets (a microflap keeps microflap_delta0)"),
      RS_KEY(integer, actuator, harmonic, "/rev", {in(1), in(12)}, "S", "Square wave: frequency N of the switching, per revolution"),
      RS_KEY(real, actuator, phase_offset_deg, "deg", {in(-360), in(360)}, "S", "Square wave: phase offset of cos(N psi - phase), blade azimuth psi"),
      RS_KEY(real, actuator, switch_deg, "deg", {in(0), in(20)}, "E", "Square wave: azimuth over which a jet switches on or off (a tanh ramp; the valve time); 0 is an ideal jump; default is an estimate"),
      RS_KEY(real, actuator, u2c, "1", {in(-1), in(1)}, "S", "Harmonic signal: cos 2 psi amplitude (u_cont is clipped to [-1, 1]; > 0 SS jet, < 0 PS jet)"),
      RS_KEY(real, actuator, u2s, "1", {in(-1), in(1)}, "S", "Harmonic signal: sin 2 psi amplitude"),
      RS_KEY(real, actuator, u3c, "1", {in(-1), in(1)}, "S", "Harmonic signal: cos 3 psi amplitude"),
      RS_KEY(real, actuator, u3s, "1", {in(-1), in(1)}, "S", "Harmonic signal: sin 3 psi amplitude"),
      RS_KEY(real, actuator, u4c, "1", {in(-1), in(1)}, "S", "Harmonic signal: cos 4 psi amplitude"),
      RS_KEY(real, actuator, u4s, "1", {in(-1), in(1)}, "S", "Harmonic signal: sin 4 psi amplitude"),
      RS_KEY(real, actuator, u5c, "1", {in(-1), in(1)}, "S", "Harmonic signal: cos 5 psi amplitude"),
      RS_KEY(real, actuator, u5s, "1", {in(-1), in(1)}, "S", "Harmonic signal: sin 5 psi amplitude"),
      RS_KEY(boolean, actuator, discrete, "", "Discrete jets: the signal delta-modulated into pulses of -1, 0, +1 times actuator.discrete_strength (seed 5.4: standalone ROM at M = 0.45, alpha = 5 deg, +-10 % band; the level changes only where the ROM lift leaves the band, by the seed's rules, at the ticks of actuator.discrete_clock_deg)"),
      RS_KEY(optional_real, actuator, discrete_strength, "1", {ex(0), in(1)}, "S", "Discrete jets: strength u of a jet that is on; unset: the continuous signal's peak |u_cont|"),
      RS_KEY(real, actuator, discrete_clock_deg, "deg", {in(0.05), in(10)}, "E", "Discrete jets: azimuth between the modulator's decisions (the valves' clock; 1 deg is 2.5 kHz at the Bo-105's 44.4 rad/s); the jets switch at its ticks; default is an estimate"),
      RS_KEY(real, actuator, discrete_mach, "1", {ex(0), ex(1)}, "S", "Discrete jets: Mach number of the standalone ROM the modulator follows (seed 5.4: 0.45, the mean at 75 % span, 'not critical'; with the free wake at mu = 0.20 the discrete result depends on it, README 'Closed-loop studies')"),
      RS_KEY(real, actuator, discrete_alpha_deg, "deg", {in(-20), in(20)}, "S", "Discrete jets: angle of attack of the standalone ROM the modulator follows (seed 5.4: 5 deg)"),
      RS_KEY(text, actuator, afc_table, "", "CSV of identified jet process models (docs/afc_rom_table.md), relative to the working directory; empty: the built-in table, a reconstruction from the seed's reported trends (not its CFD)"),
      RS_KEY(real, actuator, afc_gain_scale, "1", {in(0), in(10)}, "", "Factor on every gain K of the jets' ROM table (lift, moment, drag; both jets): their aerodynamic authority per unit strength, for sensitivity studies; C_mu and the jet power do not change; 1: the table as it is (data/afc_rom_calibrated.csv is the reconstruction at 0.444)"),
      RS_KEY(real, actuator, afc_ss_gain_scale, "1", {in(0), in(10)}, "", "Factor on the suction-side jet's gains only, on top of actuator.afc_gain_scale: the balance of the two jets (the built-in table's SS lift and moment are -0.95 x PS, an estimate)"),
      RS_KEY(real, actuator, cmu_full, "1", {ex(0), in(1)}, "S", "Jet momentum coefficient C_mu at full strength at actuator.cmu_mach (C_mu ~ u^2 (cmu_mach / M)^2 at fixed jet velocity)"),
      RS_KEY(real, actuator, cmu_mach, "1", {ex(0), ex(1)}, "S", "Mach number at which C_mu = actuator.cmu_full"),
      RS_KEY(real, actuator, jet_power_full_kw, "kW", {in(0), in(1000)}, "S", "Jet power per blade at full strength (P ~ u^3)"),
      RS_KEY(real, actuator, microflap_delta0, "1", {in(0), in(0.1)}, "S", "Microflap: static deflection delta_0 / chord (seed 5.18: 0.0075); the command is clip(delta_0 + (microflap_max / 2) u_cont, 0, microflap_max); must be <= microflap_max"),
      RS_KEY(real, actuator, microflap_max, "1", {ex(0), in(0.1)}, "S", "Microflap: full deployment / chord (seed: 0.015, a 1.5 %c Gurney flap); the table's increments are at this deflection"),
      RS_KEY(text, actuator, microflap_table, "E", "Microflap: CSV of dC_l, dC_m, dC_d at full deployment on Mach (docs/microflap_table.md); empty: the built-in estimate +0.30, -0.06, +0.005 at every M, from the Gurney-flap literature, not the seed"),
      RS_KEY(real, actuator, microflap_lag, "semichords", {ex(0), in(100)}, "E", "Microflap: time constant of the first-order lag of the loads behind the command, in semichords travelled; default is an estimate"),
      // ---- [control] -----------------------------------------------------------------------------------
      RS_KEY(choice, control, hhc, "", "none; classical: HHC with T identified first (seed 5.1-5.9); adaptive: T updated by recursive least squares (seed 5.10-5.15)"),
      RS_KEY(choice, control, fd_stencil, "", "Finite differences for T = dz/du: forward (8 perturbed runs) or central (16)"),
      RS_KEY(real, control, fd_step, "1", {ex(0), in(0.5)}, "", "Perturbation of each control harmonic for T, fraction of full strength (above the 1 % jets-off threshold)"),
      RS_KEY(optional_real, control, saturation_power_kw, "kW", {ex(0), in(1000)}, "S", "Jet-power limit per blade; the jets' peak strength is (P / actuator.jet_power_full_kw)^(1/3) (seed 5.2); unset: full strength"),
      RS_KEY(real, control, control_weight, "1", {in(0), in(1e6)}, "", "R = control_weight I in J = z'Qz + u'Ru (Q = I; seed 5.4)"),
      RS_KEY(real, control, q_fx, "1", {in(0), in(1e6)}, "", "Weight of the Fx (longitudinal shear) N_b/rev cosine and sine in J = z'Qz + u'Ru (Q diagonal; seed 5.4: Q = I)"),
      RS_KEY(real, control, q_fy, "1", {in(0), in(1e6)}, "", "Weight of the Fy (lateral shear) N_b/rev cosine and sine in J = z'Qz + u'Ru (Q diagonal; seed 5.4: Q = I)"),
      RS_KEY(real, control, q_fz, "1", {in(0), in(1e6)}, "", "Weight of the Fz (vertical shear) N_b/rev cosine and sine in J = z'Qz + u'Ru (Q diagonal; seed 5.4: Q = I)"),
      RS_KEY(real, control, q_mx, "1", {in(0), in(1e6)}, "", "Weight of the Mx (roll moment) N_b/rev cosine and sine in J = z'Qz + u'Ru (Q diagonal; seed 5.4: Q = I)"),
      RS_KEY(real, control, q_my, "1", {in(0), in(1e6)}, "", "Weight of the My (pitch moment) N_b/rev cosine and sine in J = z'Qz + u'Ru (Q diagonal; seed 5.4: Q = I)"),
      RS_KEY(real, control, q_mz, "1", {in(0), in(1e6)}, "", "Weight of the Mz (yaw moment) N_b/rev cosine and sine in J = z'Qz + u'Ru (Q diagonal; seed 5.4: Q = I)"),
      RS_KEY(integer, control, max_updates, "1", {in(1), in(1000)}, "", "Control updates before the loop stops unconverged"),
      RS_KEY(real, control, update_tol, "1", {ex(0), in(1)}, "", "The loop has converged when the control changes by less than this (Euclidean norm of the 8 harmonics)"),
      RS_KEY(boolean, control, retrim, "", "Trim again with the final control on (seed 5.1.2)"),
      RS_KEY(boolean, control, discrete_rerun, "", "Jets: run the final control again as discrete jets by delta modulation (seed 5.4) and report both"),
      // ---- [solver] ------------------------------------------------------------------------------------
      RS_KEY(real, solver, rtol, "1", {ex(0), in(0.1)}, "", "CVODE relative tolerance; 1e-5 moves the 4/rev hub loads by ~0.1 % against 1e-7, within the periodic tolerance"),
      RS_KEY(real, solver, atol, "1", {ex(0), in(0.1)}, "", "CVODE absolute tolerance on the nondimensional states"),
      RS_KEY(integer, solver, steps_per_rev, "/rev", {in(8), in(3600)}, "", "Output azimuth samples per revolution; a multiple of rotor.blades, > 2 (rotor.blades + 1)"),
      RS_KEY(integer, solver, max_revolutions, "rev", {in(1), in(10000)}, "", "Cap on revolutions per periodic response"),
      RS_KEY(real, solver, periodic_tol, "1", {ex(0), ex(1)}, "", "Periodicity: relative rev-to-rev change of the hub-load harmonics"),
      RS_KEY(real, solver, trim_tol, "1", {ex(0), ex(1)}, "", "Trim residual norm (nondimensional)"),
      RS_KEY(integer, solver, max_trim_iterations, "1", {in(1), in(1000)}, "", "Cap on trim iterations"),
      RS_KEY(real, solver, max_case_seconds, "s", {in(0), in(1e6)}, "",
             "Wall-clock limit of one case (0: none); a case past it is recorded as failed"),
      RS_KEY(real, solver, inflow_relaxation, "1", {ex(0), in(1)}, "", "Under-relaxation beta of the inflow state from one revolution of a periodic response to the next, before the Anderson mixing: s <- s + beta (s_new - s); 1: none. The periodic response it converges to does not depend on it (the periodic tolerance is held by the change over beta). With the free wake's smaller cores the circulation-inflow loop's gain is more than the mixing holds and the response diverges within a periodic solve: at mu = 0.30, 0.5 converges near-wake sheet cores of 0.25 c and 0.25 converges 0.1 c (README, \"Free wake: the circulation's under-relaxation\")"),
      RS_KEY(real, solver, trim_relaxation, "1", {ex(0), ex(2)}, "", "Relaxation factor of the trim update (seed C.37); 1 takes the full step"),
      // clang-format on
  };
}

#undef RS_KEY

std::string format_number(double x) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, res.ptr);
}

}  // namespace

std::string_view type_name(KeyType type) {
  switch (type) {
    case KeyType::integer:
      return "int";
    case KeyType::real:
      return "double";
    case KeyType::boolean:
      return "bool";
    case KeyType::string:
      return "string";
    case KeyType::enumeration:
      return "enum";
    case KeyType::optional_real:
      return "optional double";
  }
  return "?";
}

bool KeyRange::contains(double x) const {
  if (!std::isfinite(x)) return false;
  if (min && (min->inclusive ? x < min->value : x <= min->value)) return false;
  if (max && (max->inclusive ? x > max->value : x >= max->value)) return false;
  return true;
}

std::string KeyRange::describe() const {
  std::string lo, hi;
  if (min) lo = (min->inclusive ? ">= " : "> ") + format_number(min->value);
  if (max) hi = (max->inclusive ? "<= " : "< ") + format_number(max->value);
  if (min && max) return lo + " and " + hi;
  if (min) return lo;
  if (max) return hi;
  return "any finite value";
}

const std::vector<KeyInfo>& config_keys() {
  static const std::vector<KeyInfo> keys = build_registry();
  return keys;
}

std::span<const TableInfo> config_tables() {
  return kTables;
}

const KeyInfo* find_key(std::string_view dotted_name) {
  for (const auto& k : config_keys()) {
    if (k.name == dotted_name) return &k;
  }
  return nullptr;
}

std::string_view to_string(TrimMode mode) {
  return kTrimNames[static_cast<std::size_t>(mode)];
}
std::string_view to_string(InflowModel model) {
  return kInflowNames[static_cast<std::size_t>(model)];
}
std::string_view to_string(IndicialSet set) {
  return kIndicialNames[static_cast<std::size_t>(set)];
}
std::string_view to_string(ActuatorKind kind) {
  return kActuatorNames[static_cast<std::size_t>(kind)];
}

std::string format_double(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  std::string s = format_number(x);
  // to_chars writes 4.0 as "4", which TOML would read as an integer.
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string format_toml_value(const KeyValue& value) {
  struct Visitor {
    std::string operator()(std::monostate) const { return ""; }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(double d) const { return format_double(d); }
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(const std::string& s) const {
      std::string out = "\"";
      for (const char ch : s) {
        const auto u = static_cast<unsigned char>(ch);
        switch (ch) {
          case '"':
            out += "\\\"";
            break;
          case '\\':
            out += "\\\\";
            break;
          case '\n':
            out += "\\n";
            break;
          case '\t':
            out += "\\t";
            break;
          case '\r':
            out += "\\r";
            break;
          default:
            if (u < 0x20 || u == 0x7f) {
              char buf[8];
              std::snprintf(buf, sizeof buf, "\\u%04x", u);
              out += buf;
            } else {
              out += ch;  // UTF-8 passes through: TOML files are UTF-8
            }
        }
      }
      return out + "\"";
    }
  };
  return std::visit(Visitor{}, value);
}

}  // namespace rs

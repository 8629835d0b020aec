# Sourced by the sweep runner's command-line tests whose cases must trim but whose subject is the
# runner, not the engine: cheap case settings (loose tolerances, 5 aerodynamic stations, 36 azimuth
# steps, 2 flap, 1 lag and 1 torsion mode, attached flow; ~0.7 s a case against ~1.3 s with 8 stations
# and the defaults, and 2.8 s against 4.9 s under ThreadSanitizer).
#   CHEAP        the settings, key=value
#   cheap_base   prints them as the lines of a TOML table ([base] of a spec)
#   cheap_sets   the same as --set options of `rotorsweep case`
CHEAP=(solver.periodic_tol=1e-3 solver.trim_tol=1e-3 aero.stations=5 solver.steps_per_rev=36
       blade.flap_modes=2 blade.lag_modes=1 blade.torsion_modes=1 aero.dynamic_stall=false)
cheap_base() { local kv; for kv in "${CHEAP[@]}"; do echo "${kv%%=*} = ${kv#*=}"; done; }
cheap_sets=()
for kv in "${CHEAP[@]}"; do cheap_sets+=(--set "$kv"); done

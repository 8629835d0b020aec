#!/usr/bin/python3
"""Draw an open-loop study cube the way seed Fig. 6.3 does (Patterson 2021, §6.3).

  /usr/bin/python3 scripts/plot_open_loop.py CUBE.h5 [-o PREFIX] [--select dim=value ...]

Writes PREFIX_hub_planes.png: for each hub-load component, its N_b/rev cosine-sine plane with the
baseline point and one closed curve of cases per actuation harmonic, swept over the phase offset
(Fig. 6.3a-e); and PREFIX_objective_power.png: the vibration objective and the rotor power, in % of
the baseline, against the phase offset (Fig. 6.3f-g). The cube needs a phase_offset_deg axis; a
harmonic axis, when present, gives one curve per harmonic. Any other axis must be fixed with
--select (e.g. --select amplitude=0.5 --select mu=0.3). Failed cases are left out and counted.
"""
import argparse
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import xarray as xr  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cube_selection import Usage, open_study, run, select  # noqa: E402

COMPONENTS = {
    "Fx": "longitudinal shear",
    "Fy": "lateral shear",
    "Fz": "vertical shear",
    "Mx": "roll moment",
    "My": "pitch moment",
    "Mz": "yaw moment",
}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("cube")
    ap.add_argument("-o", "--output", help="prefix of the PNG files (default: the cube's name)")
    ap.add_argument("--select", action="append", default=[], metavar="DIM=VALUE")
    args = ap.parse_args()
    ds = open_study(args.cube, "open_loop")
    if "phase_offset_deg" not in ds.dims:
        raise Usage(f"{args.cube}: needs a phase_offset_deg axis (a grid over actuator.phase_offset_deg)")
    ds = select(ds, args.select)
    case_dims = [d for d in ds["vibration_objective_nd"].dims]
    free = [d for d in case_dims if d not in ("phase_offset_deg", "harmonic")]
    if free:
        raise Usage(f"fix the other axes with --select: {', '.join(f'{d}=...' for d in free)}")
    if "harmonic" not in ds.dims:
        # One harmonic, the base's: read it from the resolved base configuration the cube records.
        m = re.search(r"^harmonic\s*=\s*(\d+)", ds.attrs.get("resolved_base_toml", ""), re.M)
        ds = ds.expand_dims(harmonic=[float(m.group(1)) if m else 0.0])
    prefix = args.output or os.path.splitext(args.cube)[0]
    ok = ds["case_status"] == 0
    failed = int((~ok).sum())

    phase = ds["phase_offset_deg"].values
    # Close each curve: the first phase again after the last (the seed sweeps 0-360 deg).
    closing = np.r_[np.arange(phase.size), 0]
    base = ds["baseline_hub_loads_4p_nd"].where(ok).mean(dim=["harmonic", "phase_offset_deg"])
    scale = 1e-4

    fig, axes = plt.subplots(2, 3, figsize=(13, 8.2))
    for ax, comp in zip(axes.flat, ds["component"].values):
        for n in ds["harmonic"].values:
            h = ds["hub_loads_4p_nd"].sel(harmonic=n, component=comp).where(ok.sel(harmonic=n))
            c, s = h.sel(reim="cosine").values[closing], h.sel(reim="sine").values[closing]
            ax.plot(s / scale, c / scale, "o-", ms=3.5, lw=1.0, label=f"{int(n)}/rev")
        b = base.sel(component=comp)
        ax.plot(b.sel(reim="sine") / scale, b.sel(reim="cosine") / scale, "k*", ms=11, label="baseline")
        ax.axhline(0, color="0.7", lw=0.6)
        ax.axvline(0, color="0.7", lw=0.6)
        ax.set_xlabel(f"{COMPONENTS.get(str(comp), comp)} sin(N_b psi) [1e-4]")
        ax.set_ylabel(f"{COMPONENTS.get(str(comp), comp)} cos(N_b psi) [1e-4]")
        ax.set_aspect("equal", adjustable="datalim")
    axes.flat[0].legend(fontsize=8)
    fig.suptitle(f"{ds.attrs.get('sweep_name', '')}: N_b/rev hub loads (nondimensional), phase offset swept "
                 f"{phase.min():g}-{phase.max():g} deg; {ds.attrs.get('trim_policy', '')}", fontsize=10)
    fig.tight_layout()
    planes = f"{prefix}_hub_planes.png"
    fig.savefig(planes, dpi=110)
    plt.close(fig)

    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 4.4))
    for n in ds["harmonic"].values:
        d = ds.sel(harmonic=n)
        k = ok.sel(harmonic=n)
        a1.plot(phase, (100 + d["vibration_objective_change_pct"]).where(k), "o-", ms=4, label=f"{int(n)}/rev")
        a2.plot(phase, (100 + d["rotor_power_change_pct"]).where(k), "o-", ms=4, label=f"{int(n)}/rev")
    for ax, what in ((a1, "vibration objective"), (a2, "rotor power")):
        ax.axhline(100, color="k", lw=1, label="baseline")
        ax.set_xlabel("phase offset [deg]")
        ax.set_ylabel(f"{what} [% of baseline]")
        ax.set_xticks(np.arange(0, 361, 90))
        ax.grid(alpha=0.3)
    a1.legend(fontsize=8)
    fig.tight_layout()
    curves = f"{prefix}_objective_power.png"
    fig.savefig(curves, dpi=110)
    plt.close(fig)
    print(planes)
    print(curves)
    if failed:
        print(f"plot_open_loop: {failed} failed case(s) left out", file=sys.stderr)


if __name__ == "__main__":
    run(main, "plot_open_loop")

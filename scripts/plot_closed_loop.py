#!/usr/bin/python3
"""Draw a closed-loop study cube the way seed §6.5 does (Patterson 2021).

  /usr/bin/python3 scripts/plot_closed_loop.py CUBE.h5 [-o PREFIX] [--select dim=value ...]

Writes, for the axes the cube has (others must be fixed with --select):
  PREFIX_saturation.png  vibration reduction (continuous and discrete jets) and jet power against the
                         saturation limit (Fig. 6.12), when the cube has a saturation_power_kw axis;
  PREFIX_devices.png     4/rev hub-load amplitudes, baseline against controlled, per device (Fig. 6.14),
                         when it has an actuator axis;
  PREFIX_mu.png          vibration reduction and the power penalty (drag, actuation) against the advance
                         ratio (Figs. 6.19-6.22), when it has a mu axis;
  PREFIX_signals.png     the final control signal u_cont(psi) over one revolution for every point
                         (Figs. 6.13, 6.20; continuous, from the control harmonics).
Failed points are left out and counted.
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cube_selection import Usage, open_study, run, select  # noqa: E402

OWN = ("saturation_power_kw", "actuator", "mu")


def u_cont(u, psi):
    return sum(u[2 * k] * np.cos((k + 2) * psi) + u[2 * k + 1] * np.sin((k + 2) * psi) for k in range(4))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("cube")
    ap.add_argument("-o", "--output", help="prefix of the PNG files (default: the cube's name)")
    ap.add_argument("--select", action="append", default=[], metavar="DIM=VALUE")
    args = ap.parse_args()
    ds = select(open_study(args.cube, "closed_loop"), args.select)
    dims = list(ds["vibration_objective_nd"].dims)
    free = [d for d in dims if d not in OWN]
    if free:
        raise Usage(f"fix these axes with --select: {', '.join(f'{d}=...' for d in free)}")
    if len(dims) > 1:
        raise Usage(f"plot one of {', '.join(dims)} at a time: fix the others with --select")
    prefix = args.output or os.path.splitext(args.cube)[0]
    ok = ds["case_status"] == 0
    written = []

    def save(fig, name):
        fig.tight_layout()
        path = f"{prefix}_{name}.png"
        fig.savefig(path, dpi=110)
        plt.close(fig)
        written.append(path)

    if "saturation_power_kw" in dims:
        x = ds["saturation_power_kw"].values
        fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.2))
        a1.plot(x, ds["vibration_reduction_pct"].where(ok), "o-", label="continuous")
        a1.plot(x, ds["vibration_reduction_discrete_pct"].where(ok), "s--", label="discrete jets")
        a1.set_xlabel("saturation limit [kW per blade]")
        a1.set_ylabel("vibration reduction [%]")
        a1.legend()
        a2.plot(x, ds["jet_power_kw"].where(ok), "o-", label="continuous")
        a2.plot(x, ds["jet_power_discrete_kw"].where(ok), "s--", label="discrete jets")
        a2.set_xlabel("saturation limit [kW per blade]")
        a2.set_ylabel("jet power, all blades [kW]")
        a2.legend()
        for a in (a1, a2):
            a.grid(alpha=0.3)
        save(fig, "saturation")

    if "actuator" in dims:
        comps = list(ds["component"].values)
        fig, ax = plt.subplots(figsize=(9, 4.2))
        w = 0.8 / (1 + ds.sizes["actuator"])
        base = ds["baseline_hub_loads_4p_nd"].isel(actuator=0)
        amp = lambda h: np.hypot(h.sel(reim="cosine"), h.sel(reim="sine")).values  # noqa: E731
        xs = np.arange(len(comps))
        ax.bar(xs, amp(base) / 1e-4, w, label="baseline", color="0.6")
        for i, dev in enumerate(ds["actuator"].values):
            h = ds["hub_loads_4p_nd"].sel(actuator=dev).where(ok.sel(actuator=dev))
            ax.bar(xs + (i + 1) * w, amp(h) / 1e-4, w, label=str(dev))
        ax.set_xticks(xs + w * ds.sizes["actuator"] / 2, comps)
        ax.set_ylabel("N_b/rev amplitude [1e-4, nondimensional]")
        ax.legend()
        save(fig, "devices")

    if "mu" in dims:
        mu = ds["mu"].values
        fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.2))
        a1.plot(mu, ds["vibration_reduction_pct"].where(ok), "o-", label="continuous")
        a1.plot(mu, ds["vibration_reduction_discrete_pct"].where(ok), "s--", label="discrete jets")
        a1.set_xlabel("advance ratio")
        a1.set_ylabel("vibration reduction [%]")
        a1.legend()
        a2.bar(mu - 0.006, ds["power_penalty_drag_pct"].where(ok), 0.012, label="in-plane drag")
        a2.bar(mu + 0.006, ds["power_penalty_actuation_pct"].where(ok), 0.012, label="actuation")
        a2.set_xlabel("advance ratio")
        a2.set_ylabel("power penalty [% of baseline rotor power]")
        a2.legend()
        for a in (a1, a2):
            a.grid(alpha=0.3)
        save(fig, "mu")

    psi = np.linspace(0, 2 * np.pi, 721)
    fig, ax = plt.subplots(figsize=(9, 4))
    labels = ds[dims[0]].values
    for k, lab in enumerate(labels):
        point = ds.isel({dims[0]: k})
        if int(point["case_status"]) != 0:
            continue
        line, = ax.plot(np.degrees(psi), u_cont(point["control"].values, psi), label=f"{dims[0]} = {lab}")
        if "control_signal_discrete" in point and np.isfinite(point["control_signal_discrete"].values).any():
            ax.step(point["azimuth_deg"].values, point["control_signal_discrete"].values, where="mid",
                    color=line.get_color(), alpha=0.45, lw=0.8, label=f"{dims[0]} = {lab}, discrete")
    ax.set_xlabel("blade azimuth [deg]")
    ax.set_ylabel("u_cont (+ suction side, - pressure side)")
    ax.set_xticks(np.arange(0, 361, 90))
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, "signals")

    for p in written:
        print(p)
    failed = int((~ok).sum())
    if failed:
        print(f"plot_closed_loop: {failed} failed point(s) left out", file=sys.stderr)


if __name__ == "__main__":
    run(main, "plot_closed_loop")

#!/usr/bin/python3
"""Draw a free wake written by `rotorsweep case --wake WAKE.csv --inflow-map INFLOW.csv`.

  /usr/bin/python3 scripts/plot_wake.py WAKE.csv [INFLOW.csv] [-o PREFIX] [--psi DEG]

Writes PREFIX_wake.png: the tip vortices of all blades when the reference blade stands at azimuth
--psi (default 0: over the tail), seen from above (x aft, y starboard) and from the side (x, z), and,
given the inflow map, PREFIX_inflow.png: the induced inflow lambda_i over the disk (positive down).
The other blades' wakes are the reference blade's at psi + 360 b / N_b (blade periodicity).
"""
import argparse
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read(path):
    with open(path) as f:
        lines = [line for line in f if not line.startswith("#")]
    names = lines[0].strip().split(",")
    data = np.array([[float(v) for v in line.split(",")] for line in lines[1:] if line.strip()])
    return {n: data[:, i] for i, n in enumerate(names)}


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("wake")
    p.add_argument("inflow", nargs="?")
    p.add_argument("-o", "--output", default="wake")
    p.add_argument("--psi", type=float, default=0.0)
    p.add_argument("--blades", type=int, default=4)
    a = p.parse_args()
    w = read(a.wake)
    steps = np.unique(w["psi_deg"])
    step = steps[1] - steps[0]
    fig, (top, side) = plt.subplots(1, 2, figsize=(13, 5.5))
    for b in range(a.blades):
        psi = (a.psi + 360.0 * b / a.blades) % 360.0
        j = np.argmin(np.abs(steps - psi))
        sel = w["psi_deg"] == steps[j]
        order = np.argsort(w["age_deg"][sel])
        x, y, z = (w[k][sel][order] for k in ("x_over_R", "y_over_R", "z_over_R"))
        top.plot(x, y, lw=1, label=f"blade {b + 1}")
        side.plot(x, z, lw=1)
        blade = np.radians(steps[j])
        top.plot([0.2 * np.cos(blade), np.cos(blade)], [0.2 * np.sin(blade), np.sin(blade)], "k", lw=3)
    t = np.linspace(0, 2 * np.pi, 200)
    top.plot(np.cos(t), np.sin(t), "k:", lw=0.8)
    top.set(xlabel="x / R (aft)", ylabel="y / R (starboard)", title="tip vortices, top view", aspect="equal")
    top.legend(fontsize=8)
    side.set(xlabel="x / R (aft)", ylabel="z / R (up)", title="side view")
    side.axhline(0, color="k", lw=0.5)
    fig.suptitle(f"free wake, reference blade at psi = {steps[np.argmin(np.abs(steps - a.psi))]:.0f} deg "
                 f"(step {step:.0f} deg)")
    fig.tight_layout()
    fig.savefig(a.output + "_wake.png", dpi=120)
    print(a.output + "_wake.png")
    if a.inflow:
        f = read(a.inflow)
        psi = np.unique(f["psi_deg"])
        r = np.unique(f["r_over_R"])
        lam = f["lambda_i"].reshape(len(psi), len(r))
        psi_c = np.radians(np.append(psi, 360.0))
        lam_c = np.vstack([lam, lam[:1]])
        P, Rr = np.meshgrid(psi_c, r, indexing="ij")
        fig = plt.figure(figsize=(6.5, 5.5))
        ax = fig.add_subplot(111)
        m = ax.pcolormesh(Rr * np.cos(P), Rr * np.sin(P), lam_c, shading="gouraud", cmap="RdBu_r")
        fig.colorbar(m, label="lambda_i (positive down)")
        ax.set(xlabel="x / R (aft)", ylabel="y / R (starboard)", aspect="equal",
               title="induced inflow over the disk (psi = 0 over the tail)")
        fig.tight_layout()
        fig.savefig(a.output + "_inflow.png", dpi=120)
        print(a.output + "_inflow.png")


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Write a C81 airfoil table (aero.airfoil_table) of the engine's default section: the seed's
closed-form ONERA static data (seed eqs. 4.24-4.27 as the README reconstructs them), the
Prandtl-Glauert lift slope 2 pi / beta, the Bo-105 profile-drag polar and C_m0.

It is the template for real data (a VR-12 or NACA 23012 table from wind-tunnel or CFD polars replaces
it file for file), and an independent implementation of the closed forms: the engine run with this
table must give the engine run without it (tests/cli/airfoil_table.sh). --alpha-cr-deg moves the
static stall angle alpha_cr = A (1 - M^2), to ask what an earlier stall does.

  /usr/bin/python3 scripts/make_c81_table.py OUT.c81 [--alpha-cr-deg 15] [--title TEXT] [--precise]
"""
import argparse
import math
import sys


def static_coefficients(alpha_deg, mach, alpha_cr0, cd0, cd1, cd2, cm0):
    """(C_l, C_d, C_m) of the settled section: the linear part less the ONERA deficit."""
    m = min(max(mach, 0.0), 0.95)  # the engine's Mach clamps (Leishman-Nguyen and the closed forms)
    m_slope = min(max(mach, 0.05), 0.95)
    beta = math.sqrt(1.0 - m_slope * m_slope)
    a = math.radians(alpha_deg)
    cl = 2.0 * math.pi / beta * a
    cd = cd0 + cd1 * a + cd2 * a * a
    cm = cm0
    acr = alpha_cr0 * (1.0 - m * m)
    mag = abs(alpha_deg)
    if mag > acr:
        sign = 1.0 if alpha_deg > 0 else -1.0
        da = mag - acr
        p0 = 0.1 * (1.0 - m ** 8) / math.sqrt(1.0 - m * m)                       # 4.27
        dcl = (p0 - 0.1 * m ** 4) * da - 0.7 * (1.0 - m) * (math.exp((-0.5 + (1.5 - m) * m * m) * da) - 1.0)  # 4.24
        amp = -0.11 - 0.19 * math.exp(-40.0 * (m - 0.6) ** 2)
        rate = -0.4 - 0.21 * math.atan(22.0 * (0.45 - m))
        dcm = amp * (math.exp(rate * da) - 1.0)                                    # 4.25
        held = min(mag, 25.0)
        expo = (25.0 - acr) / (18.0 - 2.0 * math.atan(4.0 * m))
        dcd = (0.008 - 0.3) * (1.0 - ((25.0 - held) / (25.0 - acr)) ** expo)       # 4.26
        cl -= sign * dcl
        cm -= sign * dcm
        cd -= dcd
    return cl, cd, cm


def field(v):
    """One F7.0 field: the most decimals that fit in 7 characters."""
    for d in (4, 3, 2, 1, 0):
        s = f"{v:7.{d}f}"
        if len(s) <= 7:
            return s
    raise ValueError(f"{v} does not fit a 7-character field")


def precise(v):
    """A blank-separated field at full precision (the engine reads either layout)."""
    return f" {v:.12g}"


def table_lines(mach, alpha, f, fmt):
    out = []
    for k in range(0, len(mach), 9):
        out.append(" " * 7 + "".join(fmt(m) for m in mach[k:k + 9]))
    for a in alpha:
        vals = [f(a, m) for m in mach]
        line = fmt(a) + "".join(fmt(v) for v in vals[:9])
        out.append(line)
        for k in range(9, len(vals), 9):
            out.append(" " * 7 + "".join(fmt(v) for v in vals[k:k + 9]))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out")
    ap.add_argument("--alpha-cr-deg", type=float, default=15.0, help="static stall angle at M = 0 (default 15, aero.alpha_critical_deg)")
    ap.add_argument("--cd0", type=float, default=0.0074)
    ap.add_argument("--cd1", type=float, default=0.00961)
    ap.add_argument("--cd2", type=float, default=0.29395)
    ap.add_argument("--cm0", type=float, default=0.0)
    ap.add_argument("--title", default="")
    ap.add_argument("--precise", action="store_true",
                    help="blank-separated fields at 12 digits instead of C81's 7-character ones (4 decimals)")
    a = ap.parse_args()
    if not 0.0 < a.alpha_cr_deg <= 30.0:
        sys.exit("--alpha-cr-deg must be in (0, 30]")
    mach = [round(0.05 * i, 2) for i in range(20)]  # 0 ... 0.95
    alpha = ([-90.0, -60.0, -40.0, -30.0, -25.0] + [x * 0.5 for x in range(-40, 41)]
             + [25.0, 30.0, 40.0, 60.0, 90.0])
    coef = lambda k: (lambda al, m: static_coefficients(al, m, a.alpha_cr_deg, a.cd0, a.cd1, a.cd2, a.cm0)[k])
    title = (a.title or f"ONERA closed forms acr {a.alpha_cr_deg:g}")[:30]
    n = len(mach)
    lines = [f"{title:<30}" + "".join(f"{c:2d}" for c in (n, len(alpha), n, len(alpha), n, len(alpha)))]
    for k in (0, 1, 2):
        lines += table_lines(mach, alpha, coef(k), precise if a.precise else field)
    with open(a.out, "w") as fh:
        fh.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Surge front of the 2D dam break (cases/sph/dam_break_2d.toml) against the
experiments of Martin & Moyce (1952).

Reads <run>/monitors/front.csv (t, x_max) and <run>/case.resolved.toml; the
front is Z = x_max + dx/2 (the outer edge of the outermost particle's cell, so
Z/L = 1 at t = 0), taken from the left wall at x = domain.lo. Prints the
dimensionless front Z/L against T = t sqrt(2g/L) and the rms of the relative
difference (Z_sim - Z_exp)/Z_exp at the experimental points with T <= --t-max.
Exit status 1 when --tolerance is given and the rms is above it.

Usage: dam_break_front.py RUN_DIR [--column-width L] [--t-max 3] [--tolerance 0.15]
"""
import argparse
import csv
import math
import sys
import tomllib

# Martin, J. C. & Moyce, W. J. (1952), "An experimental study of the collapse
# of liquid columns on a rigid horizontal plane", Phil. Trans. R. Soc. Lond. A
# 244, 312-324, doi:10.1098/rsta.1952.0007, Figure 3, n^2 = 2: Z/a against
# T = t sqrt(2g/a), digitised as shipped in PySPH's examples
# (pysph/examples/db_exp_data.py, mm_data_1 and mm_data_2).
MARTIN_MOYCE = {
    "a = 1.125 in": [(0.849, 1.245), (1.212, 1.443), (1.602, 1.884), (2.283, 2.689), (2.950, 3.728),
                     (3.598, 4.528), (3.905, 4.999), (4.592, 5.841), (4.961, 6.271), (5.316, 6.717)],
    "a = 2.25 in": [(0.832, 1.217), (1.219, 1.474), (1.997, 2.292), (2.547, 2.995), (3.345, 4.134),
                    (4.034, 4.944), (4.418, 5.881), (5.091, 6.980), (5.685, 7.945), (6.306, 8.966)],
}


def interpolate(ts, zs, t):
    for i in range(1, len(ts)):
        if ts[i] >= t:
            w = (t - ts[i - 1]) / (ts[i] - ts[i - 1])
            return zs[i - 1] + w * (zs[i] - zs[i - 1])
    return None


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("run")
    parser.add_argument("--column-width", type=float, default=None, help="L, m (default: the first sph.fill box's width)")
    parser.add_argument("--t-max", type=float, default=3.0)
    parser.add_argument("--tolerance", type=float, default=None)
    args = parser.parse_args()

    with open(f"{args.run}/case.resolved.toml", "rb") as f:
        case = tomllib.load(f)
    sph = case["sph"]
    dx = sph["spacing"]
    x0 = case["domain"]["lo"][0]
    L = args.column_width or (sph["fill"][0]["hi"][0] - sph["fill"][0]["lo"][0])
    g = math.sqrt(sum(c * c for c in case["fluid"]["gravity"]))
    scale = math.sqrt(2.0 * g / L)
    ts, zs = [], []
    with open(f"{args.run}/monitors/front.csv") as f:
        for row in csv.DictReader(f):
            ts.append(float(row["t"]) * scale)
            zs.append((float(row["x_max"]) + 0.5 * dx - x0) / L)
    print(f"T reached {ts[-1]:.3f}")
    squares = []
    for name, points in MARTIN_MOYCE.items():
        for t, z in points:
            if t > args.t_max:
                continue
            sim = interpolate(ts, zs, t)
            if sim is None:
                continue
            squares.append(((sim - z) / z) ** 2)
            print(f"{name}  T = {t:.3f}  Z/L experiment {z:.3f}  simulation {sim:.3f}  ({100 * (sim - z) / z:+.1f}%)")
    if not squares:
        print("no experimental point within the run")
        return 1
    rms = math.sqrt(sum(squares) / len(squares))
    print(f"front rms relative difference (T <= {args.t_max}): {100 * rms:.1f}% over {len(squares)} points")
    if args.tolerance is not None and rms > args.tolerance:
        print(f"FAIL above the tolerance {100 * args.tolerance:.1f}%")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

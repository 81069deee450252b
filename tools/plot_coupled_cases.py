#!/usr/bin/env python3
"""Plots the coupled SPH-DEM cases from their output folders (matplotlib).

  plot_coupled_cases.py single_particle OUT_DIR [OUT_DIR ...]   v_z(t) of each run, analytic lines
  plot_coupled_cases.py porous_block_flow OUT_DIR               u_plane(t), analytic lines
  plot_coupled_cases.py porous_block_settling OUT_DIR           v_block(t), analytic curves, pressures, profile
Writes PNG files next to the first output folder's summary.json.
"""
import csv
import json
import os
import sys


def read_csv(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]} if rows else {}


def summary(folder):
    with open(os.path.join(folder, "summary.json")) as f:
        return json.load(f)["results"]


def main():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    kind, folders = sys.argv[1], sys.argv[2:]
    if kind == "single_particle":
        fig, ax = plt.subplots()
        for folder in folders:
            s, r = read_csv(os.path.join(folder, "series.csv")), summary(folder)
            label = f"{os.path.basename(folder)} d={r['diameter']*1e3:.0f} mm {r['coupling_mode']}"
            ax.plot(s["t"], [-v for v in s["v_z"]], label=label)
            ax.axhline(r["analytic_terminal_velocity"], ls="--", lw=0.8, color="k")
        ax.set_xlabel("t, s"), ax.set_ylabel("|v_z|, m/s"), ax.legend(fontsize=7)
        fig.savefig(os.path.join(folders[0], "single_particle.png"), dpi=150)
    elif kind == "porous_block_flow":
        folder = folders[0]
        s, r = read_csv(os.path.join(folder, "series.csv")), summary(folder)
        fig, ax = plt.subplots()
        ax.plot(s["t"], s["u_plane"], label="DEM-SPH")
        ax.axhline(r["analytic_velocity_uniform"], ls="--", color="k", label="analytic, eps = lattice")
        ax.axhline(r["analytic_velocity_measured"], ls=":", color="k", label="analytic, measured layer eps")
        ax.set_xlabel("t, s"), ax.set_ylabel("u, m/s"), ax.legend()
        fig.savefig(os.path.join(folder, "porous_block_flow.png"), dpi=150)
    elif kind == "porous_block_settling":
        folder = folders[0]
        s, r = read_csv(os.path.join(folder, "series.csv")), summary(folder)
        a = read_csv(os.path.join(folder, "profiles", "settling_analytic.csv"))
        p = read_csv(os.path.join(folder, "profiles", "pressure_init.csv"))
        fig, axes = plt.subplots(1, 3, figsize=(15, 4.5))
        t0 = r["window"][0] - json.load(open(os.path.join(folder, "summary.json")))["parameters"]["coupling.analysis.steady_after"]
        axes[0].plot([t - t0 for t in s["t"]], [-v for v in s["v_block"]], label="DEM-SPH")
        axes[0].plot(a["t"], a["v_uniform"], "--", label="analytic, eps = lattice")
        axes[0].plot(a["t"], a["v_measured"], ":", label="analytic, measured eps")
        axes[0].set_xlabel("t after release, s"), axes[0].set_ylabel("settling velocity, m/s"), axes[0].legend()
        axes[1].plot(s["t"], s["p_level1"], label="level 1")
        axes[1].plot(s["t"], s["p_level2"], label="level 2")
        axes[1].plot(s["t"], [x - y for x, y in zip(s["p_level1"], s["p_level2"])], label="difference")
        axes[1].axhline(r["pressure_difference_analytic"], ls="--", color="k", label="analytic difference")
        axes[1].set_xlabel("t, s"), axes[1].set_ylabel("p, Pa"), axes[1].legend()
        axes[2].plot(p["p_block"], p["z"], label="block in fluid")
        axes[2].plot(p["p_fluid_only"], p["z"], label="only fluid")
        axes[2].plot(p["p_hydrostatic"], p["z"], "--", label="hydrostatic")
        axes[2].set_xlabel("p, Pa"), axes[2].set_ylabel("z, m"), axes[2].legend()
        fig.tight_layout()
        fig.savefig(os.path.join(folder, "porous_block_settling.png"), dpi=150)
    else:
        sys.exit(f"unknown case kind {kind}")


if __name__ == "__main__":
    main()

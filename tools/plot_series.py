#!/usr/bin/env python3
"""Plot every column of a run's series.csv against time, into series.png.

Usage: plot_series.py OUTPUT_FOLDER
"""
import csv
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main() -> int:
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    folder = pathlib.Path(sys.argv[1])
    with open(folder / "series.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        print(f"{folder}/series.csv has no rows")
        return 1
    columns = [c for c in rows[0] if c != "t"]
    t = [float(r["t"]) for r in rows]
    fig, axes = plt.subplots(len(columns), 1, figsize=(7, 2.2 * len(columns)), sharex=True, squeeze=False)
    for ax, column in zip(axes[:, 0], columns):
        ax.plot(t, [float(r[column]) for r in rows], lw=1.2)
        ax.set_ylabel(column)
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("t [s]")
    fig.suptitle(folder.name)
    fig.tight_layout()
    fig.savefig(folder / "series.png", dpi=120)
    print(f"wrote {folder / 'series.png'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

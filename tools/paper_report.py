#!/usr/bin/env python3
"""Report of the paper's cases: REPORT/index.html (self-contained, PNG figures
embedded), REPORT/figures/NN_title.png (the same figures) and
REPORT/summary.csv, from the runs `laden paper` made in REPORT/runs/<name>/.
Every number comes from those runs; a missing run or key is shown as "not
run" or "n/a", never filled in. The paper's numbers appear only in the
table's "paper" column and in the discussion.

Usage: paper_report.py REPORT_DIR [--quick]
"""
import base64
import csv
import html
import io
import pathlib
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import paper_discussion  # noqa: E402
import paper_figures as figs  # noqa: E402
import paper_figures_settling as settling  # noqa: E402
from paper_runs import Runs, timings  # noqa: E402
from paper_table import difference, fmt, reference, rows  # noqa: E402
from paper_verdict import tolerance_text  # noqa: E402

COLUMNS = ("paper", "sph", "fvm", "analytic")


def slug(title):
    """A file name from a figure title: lower case, runs of other characters as one underscore."""
    return re.sub(r"[^a-z0-9]+", "_", title.lower()).strip("_")[:60].rstrip("_")


def figure_png(fig):
    """The figure as PNG bytes; figures with a layout engine of their own (constrained) keep it."""
    buffer = io.BytesIO()
    if fig.get_layout_engine() is None:
        fig.tight_layout()
    fig.savefig(buffer, format="png", dpi=100, bbox_inches="tight")  # legends right of the axes included
    plt.close(fig)
    return buffer.getvalue()


def figures():
    """(title, paper figure, function of runs) in the paper's order."""
    return [
        ("Poiseuille flow at 1.2, 6 and 30 ms", "fig:pipe_velocities", figs.poiseuille),
        ("Periodic lattice of cylinders: cut lines 1 and 2, cubic and quintic spline", "fig:cil_velocities",
         figs.cylinder),
        ("Single particle sedimentation velocity, d = 2, 4, 8 mm", "fig:Particle-sedimentation-velocity",
         figs.single_particle),
        ("Flow through a porous block: velocity", "fig:gb-Flow-velocity", figs.block_flow),
        ("Fluid fraction per layer of spheres, DEM-SPH and DEM-FVM", "fig:gb-ffraction-inside-block",
         figs.layer_fractions),
        ("Superficial and physical density after initialisation (DEM-SPH)", "fig:pb_densities", figs.densities),
        ("Pressure after initialisation, with and without the block (DEM-SPH)", "fig:pb_press_vs_z",
         figs.pressure_init),
        ("Settling velocity of the porous block", "fig:pb_velocity", settling.block_settling),
        ("Layer fluid fraction during settling (DEM-FVM)", "fig:pb_ffraction_variation", settling.layer_fraction_time),
        ("Pressures at levels 1 and 2 and their difference", "fig:pb_press_vs_time", settling.pressure_levels),
        ("Beyond the paper: FVM settling velocity, transfer grid and smoothed porosity", "fix 1",
         settling.fvm_settling_fixes),
        ("Beyond the paper: FVM layer fluid fraction, transfer grid and smoothed porosity", "fix 1",
         lambda runs: settling.side_by_side(runs, lambda rr, name: settling.layer_fraction_time(rr, name, legend=False),
                                            ("block_settling_fvm", "block_settling_fvm_smoothed"),
                                            ("transfer grid (run block_settling_fvm)",
                                             "smoothed (run block_settling_fvm_smoothed)"))),
        ("Beyond the paper: SPH pressure difference without and with delta-SPH", "fix 2",
         settling.sph_pressure_difference_fix),
    ]


# What each zoomed figure shows; {velocity} and {pressure}: the discussion's tolerances.
CAPTIONS = {
    "Single particle sedimentation velocity, d = 2, 4, 8 mm":
        "Top: the whole fall. Bottom: the same curves near the terminal velocity, with the analytic velocity at each "
        "method's eps and the {velocity} band the discussion judges the terminal velocity by.",
    "Flow through a porous block: velocity":
        "Right: the steady windows, where the steady velocity is averaged, with the analytic velocity at each "
        "method's layer eps and its {velocity} band.",
    "Settling velocity of the porous block":
        "Right: each run in its steady window (the averaging window of its summary), with its mean, the analytic "
        "velocity at its layer eps and the {velocity} band.",
    "Pressures at levels 1 and 2 and their difference":
        "Top two panels: each method's steady window, where the table's mean is taken, scaled to the analytic "
        "difference and its {pressure} band (the FVM as its mean since the window start over the clipped raw trace). "
        "Bottom: the whole run, with the start-up transient of the SPH fluid at t = 0 and the FVM spikes.",
    "Beyond the paper: FVM settling velocity, transfer grid and smoothed porosity":
        "Right: the steady windows, with each run's mean, its analytic velocity and the {velocity} band.",
    "Beyond the paper: SPH pressure difference without and with delta-SPH":
        "Both runs in their steady windows on one scale; the inset shows the delta-SPH run at its own scale, with "
        "the {fix} band its mean is judged by.",
}


def write_csv(path, table):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["id", "quantity", "paper", "laden_sph", "laden_fvm", "analytic", "difference", "sph_reference",
                    "fvm_reference"])
        for r in table:
            w.writerow([r["id"], r["quantity"], *(fmt(r[c], 6) for c in COLUMNS), difference(r),
                        *(fmt(reference(r, m)[0], 6) for m in ("sph", "fvm"))])


def timing_table(report):
    rows_ = timings(report / "runs")
    if not rows_:
        return ""
    cpu = [r["cpu_seconds"] for r in rows_ if isinstance(r["cpu_seconds"], (int, float)) and r["cpu_seconds"] > 0]
    parts = ["<h2>Runs</h2><table border=1 cellpadding=3><tr><th>run</th><th>status</th><th>CPU s</th>"
             "<th>wall s</th><th>threads</th></tr>"]
    for r in rows_:
        cells = (r["name"], r["status"], *(f"{r[k]:.1f}" if isinstance(r[k], float) else str(r[k] or "")
                                           for k in ("cpu_seconds", "wall_seconds")), str(r["threads"] or ""))
        parts.append("<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in cells) + "</tr>")
    parts.append("</table>")
    if cpu:
        parts.append(f"<p>CPU time in all: {sum(cpu):.0f} s; longest run {max(cpu):.0f} s; on 2 quiet cores the "
                     f"campaign needs {max(sum(cpu) / 2, max(cpu)):.0f} to {sum(cpu) / 2 + max(cpu) / 2:.0f} s "
                     "(wall times above are as measured, on a machine that may have been loaded).</p>")
    return "\n".join(parts)


def main():
    if len(sys.argv) < 2:
        print(__doc__)
        return 2
    report = pathlib.Path(sys.argv[1])
    quick = "--quick" in sys.argv
    runs = Runs(report / "runs")
    table = rows(runs)
    write_csv(report / "summary.csv", table)
    parts = [f"<h1>laden: the paper's cases{' (quick tier)' if quick else ''}</h1>",
             "<p>Markauskas et al., \"Comparative study on mesh-based and mesh-less coupled CFD-DEM methods to model "
             "particle-laden flow\". Every number and curve below comes from the runs in <code>runs/</code> made by "
             "<code>laden paper</code>; the paper's own numbers appear only in the column \"paper\" and in the "
             "discussion, which compares with them. \"not run\": the run is missing or did not complete; \"n/a\": the "
             "method or run has no such number.</p>",
             "<table border=1 cellpadding=4><tr><th>quantity</th><th>paper</th><th>laden SPH</th>"
             "<th>laden FVM</th><th>analytic</th><th>difference</th></tr>"]
    for r in table:
        parts.append("<tr>" + "".join(f"<td>{html.escape(v)}</td>" for v in
                                      (r["quantity"], *(fmt(r[c]) for c in COLUMNS), difference(r))) + "</tr>")
    parts.append("</table>")
    folder = report / "figures"
    folder.mkdir(exist_ok=True)
    for stale in folder.glob("[0-9][0-9]_*.png"):  # a figure no longer drawn must not stay from an earlier report
        stale.unlink()
    for number, (title, label, make) in enumerate(figures(), 1):
        tolerance = {k: tolerance_text(paper_discussion.tol(n))
                     for k, n in (("velocity", "velocity"), ("pressure", "pressure_difference"), ("fix", "fix"))}
        caption = f" {html.escape(CAPTIONS[title].format(**tolerance))}" if title in CAPTIONS else ""
        parts.append(f"<h2>{html.escape(title)}</h2><p><small>paper: {html.escape(label)}.{caption}</small></p>")
        try:
            fig = make(runs)
        except (KeyError, IndexError, ValueError) as e:  # a run of an older layout: say so, draw the rest
            fig = None
            parts.append(f"<p>could not be drawn: {html.escape(repr(e))}</p>")
        if fig is None:
            parts.append("<p>not run</p>")
            continue
        png = figure_png(fig)
        (folder / f"{number:02d}_{slug(title)}.png").write_bytes(png)
        parts.append(f'<img src="data:image/png;base64,{base64.b64encode(png).decode()}"/>')
    parts.append(paper_discussion.html_section(table, quick))
    parts.append(timing_table(report))
    (report / "index.html").write_text("<!doctype html><meta charset=utf-8><title>laden paper report</title>\n"
                                       + "\n".join(parts) + "\n")
    print(f"wrote {report / 'index.html'}, {report / 'summary.csv'} and {folder}/")
    return 0


if __name__ == "__main__":
    sys.exit(main())

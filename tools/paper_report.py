#!/usr/bin/env python3
"""Report of the paper's cases: report/index.html (self-contained, PNG figures
embedded) and report/summary.csv, from the runs `laden paper` made in
REPORT/runs/<name>/. Every number comes from those runs; a missing run is
reported as missing, never filled in.

Usage: paper_report.py REPORT_DIR [--quick]
"""
import base64
import csv
import html
import io
import json
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

DIAMETERS_MM = (2, 4, 8)
PAPER_EPS = {2: 0.999, 4: 0.992, 8: 0.935}


class Runs:
    def __init__(self, root: pathlib.Path):
        self.root = root

    def summary(self, name):
        path = self.root / name / "summary.json"
        if not path.exists():
            return None
        data = json.loads(path.read_text())
        return data if data.get("status") == "completed" else None

    def result(self, name, key):
        s = self.summary(name)
        if s is None:
            return None
        return s.get("results", {}).get(key)

    def table(self, name, relative):
        path = self.root / name / relative
        if not path.exists():
            return None
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
        if not rows:
            return None
        return {k: [float(r[k]) for r in rows] for k in rows[0]}


def figure_png(fig):
    buffer = io.BytesIO()
    fig.tight_layout()
    fig.savefig(buffer, format="png", dpi=110)
    plt.close(fig)
    return base64.b64encode(buffer.getvalue()).decode()


def fig_poiseuille(runs):
    fig, ax = plt.subplots(figsize=(6, 4))
    found = False
    for t in ("0.0012", "0.006", "0.03"):
        p = runs.table("poiseuille", f"profiles/u_t{t}.csv")
        if p is None:
            continue
        found = True
        y_mm = [y * 1e3 for y in p["y"]]
        ax.plot(p["u"], y_mm, "o", ms=3, label=f"SPH t = {float(t) * 1e3:g} ms")
        ax.plot(p["u_exact"], y_mm, "k-", lw=0.8)
    if not found:
        return None
    ax.set_xlabel("u [m/s]")
    ax.set_ylabel("y [mm]")
    ax.legend(title="lines: series solution")
    ax.set_title("Poiseuille flow")
    return fig


def fig_cylinder(runs):
    fig, axes = plt.subplots(1, 2, figsize=(9, 4), sharey=True)
    found = False
    for kernel in ("cubic", "quintic"):
        for cut, ax in zip((1, 2), axes):
            p = runs.table(f"cylinder_{kernel}", f"profiles/cut{cut}.csv")
            if p is None:
                continue
            found = True
            ax.plot([u * 1e5 for u in p["u"]], p["y"], label=f"{kernel} spline")
            ax.set_title(f"cut line {cut}")
            ax.set_xlabel("u [1e-5 m/s]")
    if not found:
        return None
    axes[0].set_ylabel("y [m]")
    axes[0].legend()
    return fig


def fig_single_particle(runs):
    fig, axes = plt.subplots(1, 3, figsize=(12, 4.5))
    found = False
    for d, ax in zip(DIAMETERS_MM, axes):
        for method, style in (("sph", "-"), ("fvm", "--")):
            for mode in ("oneway", "twoway"):
                name = f"single_d{d}_{mode}_{method}"
                s = runs.table(name, "series.csv")
                if s is None:
                    continue
                found = True
                ax.plot([abs(v) for v in s["v_z"]], s["z"], style, lw=1.2, label=f"{method.upper()} {mode}")
        analytic = runs.result(f"single_d{d}_oneway_sph", "analytic_terminal_velocity")
        if analytic:
            ax.axvline(abs(analytic), color="k", ls=":", label="analytic")
        faces = runs.table(f"single_d{d}_oneway_fvm", "profiles/cell_faces.csv")
        if faces:
            for z in faces.get("z", []):
                ax.axhline(z, color="0.8", lw=0.6)
        ax.set_title(f"d = {d} mm")
        ax.set_xlabel("|v| [m/s]")
    if not found:
        return None
    axes[0].set_ylabel("z [m]")
    axes[0].legend(fontsize=8)
    return fig


def fig_block_flow(runs):
    fig, ax = plt.subplots(figsize=(6, 4))
    found = False
    for method in ("sph", "fvm"):
        name = f"block_flow_{method}"
        s = runs.table(name, "series.csv")
        if s is None:
            continue
        found = True
        line = ax.plot(s["t"], s["u_plane"], label=f"DEM-{method.upper()}")[0]
        measured = runs.result(name, "analytic_velocity_measured")
        if measured:
            ax.axhline(measured, color=line.get_color(), ls="--", lw=0.8, label=f"analytic, {method.upper()} eps")
    uniform = runs.result("block_flow_sph", "analytic_velocity_uniform") or runs.result(
        "block_flow_fvm", "analytic_velocity_uniform")
    if uniform:
        ax.axhline(uniform, color="k", ls=":", label="analytic, eps = 0.779")
    if not found:
        return None
    ax.set_xlabel("t [s]")
    ax.set_ylabel("u [m/s]")
    ax.legend(fontsize=8)
    ax.set_title("Flow through a porous block")
    return fig


def fig_layer_eps(runs):
    fig, ax = plt.subplots(figsize=(6, 4))
    found = False
    for method, marker in (("sph", "o"), ("fvm", "s")):
        eps = runs.result(f"block_flow_{method}", "layer_fluid_fractions")
        if not eps:
            continue
        found = True
        ax.plot(eps, range(1, len(eps) + 1), marker + "-", label=f"DEM-{method.upper()}")
    if not found:
        return None
    ax.axvline(0.779, color="k", ls=":", label="lattice 0.779")
    ax.set_xlabel("fluid fraction")
    ax.set_ylabel("layer of spheres")
    ax.legend()
    return fig


def fig_pressure_init(runs):
    p = runs.table("block_settling_sph", "profiles/pressure_init.csv")
    if p is None:
        return None
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(p["p_block"], p["z"], label="block in fluid")
    ax.plot(p["p_fluid_only"], p["z"], label="only fluid")
    ax.plot(p["p_hydrostatic"], p["z"], "k:", label="hydrostatic")
    ax.set_xlabel("p [Pa]")
    ax.set_ylabel("z [m]")
    ax.legend()
    ax.set_title("Pressure after initialisation (DEM-SPH)")
    return fig


def fig_block_settling(runs):
    fig, ax = plt.subplots(figsize=(6, 4))
    found = False
    for method in ("sph", "fvm"):
        s = runs.table(f"block_settling_{method}", "series.csv")
        if s is None:
            continue
        found = True
        ax.plot(s["t"], [abs(v) for v in s["v_block"]], label=f"DEM-{method.upper()}")
    a = runs.table("block_settling_sph", "profiles/settling_analytic.csv")
    if a:
        ax.plot(a["t"], a["v_uniform"], "k:", label="analytic, eps = 0.779")
        ax.plot(a["t"], a["v_measured"], "k--", label="analytic, SPH eps")
    if not found:
        return None
    ax.set_xlabel("t [s]")
    ax.set_ylabel("|v| [m/s]")
    ax.legend(fontsize=8)
    ax.set_title("Settling velocity of the porous block")
    return fig


def fig_layer_eps_time(runs):
    p = runs.table("block_settling_fvm", "profiles/layer_eps_vs_time.csv")
    if p is None:
        return None
    fig, ax = plt.subplots(figsize=(6, 4))
    for key, values in p.items():
        if key != "t":
            ax.plot(p["t"], values, lw=0.9, label=key)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("fluid fraction")
    ax.legend(fontsize=6, ncol=2)
    ax.set_title("Layer fluid fraction during settling (DEM-FVM)")
    return fig


def fig_pressure_levels(runs):
    fig, ax = plt.subplots(figsize=(6, 4))
    found = False
    for method in ("sph", "fvm"):
        s = runs.table(f"block_settling_{method}", "series.csv")
        if s is None:
            continue
        found = True
        diff = [a - b for a, b in zip(s["p_level1"], s["p_level2"])]
        ax.plot(s["t"], diff, lw=0.9, label=f"diff. DEM-{method.upper()}")
    analytic = runs.result("block_settling_sph", "pressure_difference_analytic")
    if analytic:
        ax.axhline(analytic, color="k", ls="--", label="analytic")
    if not found:
        return None
    ax.set_xlabel("t [s]")
    ax.set_ylabel("p(level 1) - p(level 2) [Pa]")
    ax.legend()
    return fig


def rows(runs):
    """(quantity, paper, laden SPH, laden FVM, analytic) for each number the paper states."""
    out = []
    for d in DIAMETERS_MM:
        out.append((f"fluid fraction at a d = {d} mm sphere", PAPER_EPS[d],
                    runs.result(f"single_d{d}_oneway_sph", "fluid_fraction_at_particle"),
                    runs.result(f"single_d{d}_oneway_fvm", "fluid_fraction_at_particle"), None))
        out.append((f"terminal velocity, d = {d} mm, one-way [m/s]", None,
                    runs.result(f"single_d{d}_oneway_sph", "terminal_velocity"),
                    runs.result(f"single_d{d}_oneway_fvm", "terminal_velocity"),
                    runs.result(f"single_d{d}_oneway_sph", "analytic_terminal_velocity")))
    out.append(("porous block flow velocity [m/s]", "0.896 (SPH), 0.953 (FVM)",
                runs.result("block_flow_sph", "steady_velocity"), runs.result("block_flow_fvm", "steady_velocity"),
                runs.result("block_flow_sph", "analytic_velocity_uniform")))
    out.append(("analytic block flow velocity, eps = 0.779 [m/s]", 0.856, None, None,
                runs.result("block_flow_sph", "analytic_velocity_uniform")))
    out.append(("block settling: time to bottom [s]", 3.14, runs.result("block_settling_sph", "time_to_bottom"),
                runs.result("block_settling_fvm", "time_to_bottom"),
                runs.result("block_settling_sph", "analytic_time_to_bottom_measured")))
    out.append(("bottom pressure after initialisation [Pa]", 2780,
                runs.result("block_settling_sph", "bottom_pressure_init"), None, None))
    out.append(("bottom pressure increase from the block [Pa]", "82 (expected 115)",
                runs.result("block_settling_sph", "bottom_pressure_increase_init"), None,
                runs.result("block_settling_sph", "bottom_pressure_increase_expected")))
    out.append(("pressure difference, levels 1-2 [Pa]", "within 5% of analytic",
                runs.result("block_settling_sph", "pressure_difference_mean"),
                runs.result("block_settling_fvm", "pressure_difference_mean"),
                runs.result("block_settling_sph", "pressure_difference_analytic")))
    out.append(("settling velocity [m/s]", "about 2% above analytic (SPH eps)",
                runs.result("block_settling_sph", "settling_velocity"),
                runs.result("block_settling_fvm", "settling_velocity"),
                runs.result("block_settling_sph", "analytic_settling_velocity_measured")))
    return out


def fmt(v):
    if v is None:
        return "not run"
    if isinstance(v, float):
        return f"{v:.4g}"
    return str(v)


def difference(row):
    _, paper, sph, fvm, analytic = row
    ref = analytic if isinstance(analytic, (int, float)) else paper if isinstance(paper, (int, float)) else None
    parts = []
    for label, v in (("SPH", sph), ("FVM", fvm)):
        if isinstance(v, (int, float)) and isinstance(ref, (int, float)) and ref:
            parts.append(f"{label} {100 * (v - ref) / ref:+.1f}%")
    return ", ".join(parts)


def main():
    if len(sys.argv) < 2:
        print(__doc__)
        return 2
    report = pathlib.Path(sys.argv[1])
    quick = "--quick" in sys.argv
    runs = Runs(report / "runs")
    figures = [
        ("Poiseuille flow at 1.2, 6 and 30 ms", fig_poiseuille),
        ("Periodic lattice of cylinders: cut lines 1 and 2", fig_cylinder),
        ("Single particle sedimentation", fig_single_particle),
        ("Flow through a porous block", fig_block_flow),
        ("Fluid fraction per layer of spheres", fig_layer_eps),
        ("Pressure against depth after initialisation", fig_pressure_init),
        ("Settling velocity of the porous block", fig_block_settling),
        ("Layer fluid fraction over time (DEM-FVM)", fig_layer_eps_time),
        ("Pressure difference between levels 1 and 2", fig_pressure_levels),
    ]
    table = rows(runs)
    with open(report / "summary.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["quantity", "paper", "laden_sph", "laden_fvm", "analytic", "difference"])
        for row in table:
            w.writerow([*(fmt(v) if v is not None else "" for v in row), difference(row)])
    parts = [f"<h1>laden: the paper's cases{' (quick tier)' if quick else ''}</h1>",
             "<p>Every number and curve below comes from the runs in <code>runs/</code>.</p>",
             "<table border=1 cellpadding=4><tr><th>quantity</th><th>paper</th><th>laden SPH</th>"
             "<th>laden FVM</th><th>analytic</th><th>difference</th></tr>"]
    for row in table:
        parts.append("<tr>" + "".join(f"<td>{html.escape(fmt(v))}</td>" for v in row) +
                     f"<td>{html.escape(difference(row))}</td></tr>")
    parts.append("</table>")
    for title, make in figures:
        fig = make(runs)
        parts.append(f"<h2>{html.escape(title)}</h2>")
        if fig is None:
            parts.append("<p>not run</p>")
        else:
            parts.append(f'<img src="data:image/png;base64,{figure_png(fig)}"/>')
    discussion = report / "discussion.html"
    if discussion.exists():
        parts.append(discussion.read_text())
    (report / "index.html").write_text("<!doctype html><meta charset=utf-8><title>laden paper report</title>"
                                       + "\n".join(parts))
    print(f"wrote {report / 'index.html'} and {report / 'summary.csv'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""The figures of the paper's results, drawn from the runs the way the paper
draws them (one function per figure; each returns a matplotlib figure, or None
when none of its runs exists)."""
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from paper_runs import is_number  # noqa: E402

DIAMETERS_MM = (2, 4, 8)


def poiseuille(runs):
    fig, ax = plt.subplots(figsize=(6, 4))
    found = False
    for t in ("0.0012", "0.006", "0.03"):
        p = runs.table("poiseuille", f"profiles/u_t{t}.csv")
        if p is None:
            continue
        found = True
        y_mm = [y * 1e3 for y in p["y"]]
        ax.plot(y_mm, [u * 1e5 for u in p["u"]], "o", ms=3, label=f"SPH, t = {float(t) * 1e3:g} ms")
        ax.plot(y_mm, [u * 1e5 for u in p["u_exact"]], "k-", lw=0.8)
    if not found:
        return None
    ax.set_xlabel("y [mm]")
    ax.set_ylabel("u [1e-5 m/s]")
    ax.legend(title="lines: series solution", fontsize=8)
    return fig


def cylinder(runs):
    fig, ax = plt.subplots(figsize=(6, 4))
    found = False
    for kernel, colour in (("cubic", "C0"), ("quintic", "C1")):
        for cut, style in ((1, "-"), (2, "--")):
            p = runs.table(f"cylinder_{kernel}", f"profiles/cut{cut}.csv")
            if p is None:
                continue
            found = True
            ax.plot(p["y"], [u * 1e5 for u in p["u"]], style, color=colour, label=f"{kernel} spline, cut line {cut}")
    if not found:
        return None
    ax.set_xlabel("y [m]")
    ax.set_ylabel("u [1e-5 m/s]")
    ax.legend(fontsize=8, title="FEM reference of the paper: not available")
    return fig


def single_particle(runs):
    """|v| against height, the five curves of the paper, FVM cell faces as horizontal lines."""
    fig, axes = plt.subplots(1, 3, figsize=(13, 4.8))
    found = False
    for d, ax in zip(DIAMETERS_MM, axes):
        for method, colour in (("sph", "C0"), ("fvm", "C3")):
            for mode, style in (("oneway", "-"), ("twoway", "--")):
                s = runs.table(f"single_d{d}_{mode}_{method}", "series.csv")
                if s is None:
                    continue
                found = True
                ax.plot([abs(v) for v in s["v_z"]], s["z"], style, color=colour, lw=1.1,
                        label=f"DEM-{method.upper()} {mode.replace('way', '-way')}")
        analytic = runs.result(f"single_d{d}_oneway_sph", "analytic_terminal_velocity")
        if is_number(analytic):
            ax.axvline(abs(analytic), color="k", ls=":", label="analytic (SPH eps)")
        faces = runs.table(f"single_d{d}_oneway_fvm", "profiles/cell_faces.csv")
        for z in (faces or {}).get("z_face", []):
            ax.axhline(z, color="0.75", lw=0.6)
        ax.set_title(f"d = {d} mm")
        ax.set_xlabel("settling velocity |v| [m/s]")
    if not found:
        return None
    axes[0].set_ylabel("height z [m] (grey: FVM cell faces)")
    axes[0].legend(fontsize=7)
    return fig


def block_flow(runs):
    fig, ax = plt.subplots(figsize=(6, 4))
    found = False
    for method, colour in (("sph", "C0"), ("fvm", "C3")):
        name = f"block_flow_{method}"
        s = runs.table(name, "series.csv")
        if s is None:
            continue
        found = True
        ax.plot(s["t"], [abs(u) for u in s["u_plane"]], color=colour, label=f"DEM-{method.upper()}")
        measured = runs.result(name, "analytic_velocity_measured")
        if is_number(measured):
            ax.axhline(abs(measured), color=colour, ls="--", lw=0.8, label=f"analytic, DEM-{method.upper()} eps")
    uniform = runs.result("block_flow_sph", "analytic_velocity_uniform")
    if not is_number(uniform):
        uniform = runs.result("block_flow_fvm", "analytic_velocity_uniform")
    if is_number(uniform):
        ax.axhline(abs(uniform), color="k", ls=":", label="analytic, eps = 0.779")
    if not found:
        return None
    ax.set_xlabel("t [s]")
    ax.set_ylabel("velocity at the plane x'O'y' [m/s]")
    ax.legend(fontsize=8)
    return fig


def layer_fractions(runs):
    fig, ax = plt.subplots(figsize=(6, 4))
    found = False
    for method, marker in (("sph", "o"), ("fvm", "s")):
        eps = runs.result(f"block_flow_{method}", "layer_fluid_fractions")
        if not eps:
            continue
        found = True
        ax.plot(range(1, len(eps) + 1), eps, marker + "-", label=f"DEM-{method.upper()}")
    if not found:
        return None
    ax.axhline(0.779, color="k", ls=":", label="lattice, 0.779")
    ax.set_xlabel("layer of solid particles (from the bottom)")
    ax.set_ylabel("fluid fraction")
    ax.legend()
    return fig


def block_extent(runs, name):
    """(bottom, top) of the block at release, or None."""
    s = runs.table(name, "series.csv")
    d = runs.parameter(name, "solids.diameter")
    if s is None or not is_number(d):
        return None
    bottom = s["z_block"][0]
    spacing, layers = 0.00533, 10  # the paper's lattice (cases/paper/porous_block_settling.toml)
    return bottom, bottom + (layers - 1) * spacing + d


SPH_SETTLING = ("block_settling_sph_delta", "block_settling_sph")  # the case default (delta-SPH) first, else the paper's model


def first_run(runs, names):
    return next((n for n in names if runs.has(n)), None)


def densities(runs):
    """Superficial density and physical density (rho_bar / eps) per height slab at release."""
    name = first_run(runs, SPH_SETTLING)
    if name is None:
        return None
    release = runs.parameter(name, "coupling.release_time")
    frame = runs.fluid_frame(name, release) if is_number(release) else None
    if not frame or "density" not in frame or "eps" not in frame:
        return None
    z = frame["points"][2::3]
    slab = 0.00533
    sums = {}
    for zi, rho, eps in zip(z, frame["density"], frame["eps"]):
        k = int(zi // slab)
        a = sums.setdefault(k, [0, 0.0, 0.0])
        a[0] += 1
        a[1] += rho
        a[2] += rho / eps
    keys = sorted(sums)
    height = [(k + 0.5) * slab for k in keys]
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.plot([sums[k][1] / sums[k][0] for k in keys], height, label="superficial density")
    ax.plot([sums[k][2] / sums[k][0] for k in keys], height, label="physical density (superficial / eps)")
    extent = block_extent(runs, name)
    if extent:
        for zb in extent:
            ax.axhline(zb, color="0.6", lw=0.7)
    ax.set_xlabel("density [kg/m^3]")
    ax.set_ylabel(f"z [m] (t = {frame['time']:g} s; grey: block)")
    ax.legend(fontsize=8, title=name.replace("block_settling_", "run: "))
    return fig


def pressure_init(runs):
    name = first_run(runs, SPH_SETTLING)
    p = runs.table(name, "profiles/pressure_init.csv") if name else None
    if p is None:
        return None
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.plot(p["p_block"], p["z"], label="block in fluid")
    ax.plot(p["p_fluid_only"], p["z"], label="only fluid")
    ax.plot(p["p_hydrostatic"], p["z"], "k:", label="hydrostatic")
    extent = block_extent(runs, name)
    if extent:
        for zb in extent:
            ax.axhline(zb, color="0.6", lw=0.7)
    ax.set_xlabel("p [Pa]")
    ax.set_ylabel("z [m] (grey: block)")
    ax.legend(title=name.replace("block_settling_", "run: "))
    return fig


def block_settling(runs, variants=(("block_settling_sph", "DEM-SPH, paper's model", "C0"), ("block_settling_sph_delta",
                                   "DEM-SPH, delta-SPH", "C2"), ("block_settling_fvm", "DEM-FVM", "C3"))):
    fig, ax = plt.subplots(figsize=(6, 4))
    found = False
    for name, label, colour in variants:
        s = runs.table(name, "series.csv")
        if s is None:
            continue
        found = True
        release = runs.parameter(name, "coupling.release_time")
        t0 = release if is_number(release) else 0.0
        pairs = [(t - t0, abs(v)) for t, v in zip(s["t"], s["v_block"]) if t >= t0]
        ax.plot([a for a, _ in pairs], [b for _, b in pairs], color=colour, lw=1.0, label=label)
    source = first_run(runs, [v[0] for v in variants])
    a = runs.table(source, "profiles/settling_analytic.csv") if source else None
    if a:
        ax.plot(a["t"], a["v_uniform"], "k:", label="analytic, eps = 0.779")
        if any(math.isfinite(v) for v in a["v_measured"]):
            label = next(v[1] for v in variants if v[0] == source)
            ax.plot(a["t"], a["v_measured"], "k--", label=f"analytic, {label} layer eps")
    if not found:
        return None
    ax.set_xlabel("time after release [s]")
    ax.set_ylabel("settling velocity |v| [m/s]")
    ax.legend(fontsize=8)
    return fig


def layer_fraction_time(runs, name="block_settling_fvm"):
    p = runs.table(name, "profiles/layer_eps_vs_time.csv")
    if p is None:
        return None
    fig, ax = plt.subplots(figsize=(6, 4))
    for key, values in p.items():
        if key != "t":
            ax.plot(p["t"], values, lw=0.9, label=key.replace("_", " "))
    ax.set_xlabel("t [s]")
    ax.set_ylabel("fluid fraction of the layer")
    ax.legend(fontsize=6, ncol=2)
    return fig


def pressure_levels(runs, names=("block_settling_sph", "block_settling_sph_delta", "block_settling_fvm")):
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    found = False
    for name, colour in zip(names, ("C0", "C3", "C2")):
        s = runs.table(name, "series.csv")
        if s is None:
            continue
        found = True
        label = name.replace("block_settling_", "").replace("_", " ").upper()
        ax.plot(s["t"], s["p_level1"], color=colour, lw=0.6, alpha=0.6, label=f"level 1, {label}")
        ax.plot(s["t"], s["p_level2"], color=colour, lw=0.6, ls=":", label=f"level 2, {label}")
        ax.plot(s["t"], [a - b for a, b in zip(s["p_level1"], s["p_level2"])], color=colour, lw=1.1,
                label=f"diff. {label}")
    source = first_run(runs, names)
    analytic = runs.result(source, "pressure_difference_analytic") if source else None
    if is_number(analytic):
        ax.axhline(analytic, color="k", ls="--", label="analytic difference")
    if not found:
        return None
    ax.set_xlabel("t [s]")
    ax.set_ylabel("p [Pa]")
    ax.legend(fontsize=6, ncol=2)
    return fig


def side_by_side(runs, make, variants, titles):
    """One panel per variant, drawn by `make(runs, variant)` into its own figure, pasted side by side."""
    panels = [make(runs, v) for v in variants]
    if all(p is None for p in panels):
        return None
    fig, axes = plt.subplots(1, len(panels), figsize=(6.2 * len(panels), 4.2), sharey=True)
    for ax, panel, title in zip(axes, panels, titles):
        ax.set_title(title)
        if panel is None:
            ax.text(0.5, 0.5, "not run", ha="center", va="center", transform=ax.transAxes)
            continue
        source = panel.axes[0]
        for line in source.get_lines():
            ax.plot(line.get_xdata(), line.get_ydata(), ls=line.get_linestyle(), color=line.get_color(),
                    lw=line.get_linewidth(), label=line.get_label())
        ax.set_xlabel(source.get_xlabel())
        ax.set_ylabel(source.get_ylabel())
        ax.legend(fontsize=6, ncol=2)
        plt.close(panel)
    return fig

"""The figures of the paper's results, drawn from the runs the way the paper
draws them (one function per figure; each returns a matplotlib figure, or None
when none of its runs exists)."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

from paper_axes import legend_outside, tolerance_band, window  # noqa: E402
from paper_discussion import TOLERANCES  # noqa: E402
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
    ax.set_ylim(0, ax.get_ylim()[1] * 1.3)  # room for the legend above the profiles
    error = runs.result("poiseuille", "max_rel_l2_error")
    ax.legend(title="lines: series solution (Morris et al. 1997)" + (f"; largest relative L2 error {error:.3g}"
                                                                     if is_number(error) else ""),
              fontsize=8, title_fontsize=8, ncol=3, loc="upper center")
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
            if cut == 1 and kernel == "cubic":
                inside = [y for y, u in zip(p["y"], p["u"]) if u == 0.0]
                if inside:
                    ax.axvspan(min(inside), max(inside), color="0.93", lw=0, label="cut line 1 inside the cylinder")
    if not found:
        return None
    ax.set_xlabel("y [m]")
    ax.set_ylabel("u [1e-5 m/s]")
    ax.set_ylim(0, ax.get_ylim()[1] * 1.3)  # room for the legend above the profiles
    means = []
    for kernel in ("cubic", "quintic"):
        v, ref = (runs.result(f"cylinder_{kernel}", k) for k in ("mean_velocity", "reference_mean_velocity"))
        if is_number(v) and is_number(ref) and ref:
            means.append(f"{kernel} {100 * (v / ref - 1):+.1f}%")
    ax.legend(fontsize=7, ncol=2, loc="upper center", title_fontsize=8,
              title="FEM reference of the paper: not available" + (
                  f"\nmean velocity against Sangani and Acrivos: {', '.join(means)}" if means else ""))
    return fig


def single_particle(runs):
    """|v| against height, the five curves of the paper, FVM cell faces as horizontal lines; below, the same
    curves near the terminal velocity, with the tolerance band the discussion judges them by."""
    fig, axes = plt.subplots(2, 3, figsize=(13, 8.4), gridspec_kw=dict(height_ratios=(1.0, 1.0)))
    found = False
    tolerance = TOLERANCES["velocity"][0]
    for d, ax, zoom in zip(DIAMETERS_MM, axes[0], axes[1]):
        for method, colour in (("sph", "C0"), ("fvm", "C3")):
            for mode, style in (("oneway", "-"), ("twoway", "--")):
                s = runs.table(f"single_d{d}_{mode}_{method}", "series.csv")
                if s is None:
                    continue
                found = True
                for a in (ax, zoom):
                    a.plot([abs(v) for v in s["v_z"]], s["z"], style, color=colour, lw=1.1,
                           label=f"DEM-{method.upper()} {mode.replace('way', '-way')}")
        analytic = runs.result(f"single_d{d}_oneway_sph", "analytic_terminal_velocity")
        own = runs.result(f"single_d{d}_oneway_fvm", "analytic_terminal_velocity")
        for a in (ax, zoom):
            if is_number(analytic):
                a.axvline(abs(analytic), color="k", ls=":", label="analytic (SPH eps)")
            if is_number(own):
                a.axvline(abs(own), color="C3", ls=":", lw=0.8, label="analytic (FVM eps)")
        for value, colour, label in ((analytic, "k", "SPH"), (own, "C3", "FVM")):
            tolerance_band(zoom, abs(value) if is_number(value) else value, tolerance, colour=colour, vertical=True,
                           label=f"analytic ({label} eps) +-{100 * tolerance:g}%")
        references = [abs(v) for v in (analytic, own) if is_number(v)]
        if references:
            zoom.set_xlim(min(references) * 0.94, max(references) * 1.05)
            zoom.set_ylim(0.0, ax.get_ylim()[1])
        zoom.xaxis.set_major_locator(MaxNLocator(5))
        faces = runs.table(f"single_d{d}_oneway_fvm", "profiles/cell_faces.csv")
        for z in (faces or {}).get("z_face", []):
            for a in (ax, zoom):
                a.axhline(z, color="0.75", lw=0.6)
        ax.set_title(f"d = {d} mm")
        zoom.set_title(f"d = {d} mm, near the terminal velocity", fontsize=10)
        for a in (ax, zoom):
            a.set_xlabel("settling velocity |v| [m/s]")
    if not found:
        return None
    for a in axes[:, 0]:
        a.set_ylabel("height z [m] (grey: FVM cell faces)")
    axes[0, 0].legend(fontsize=7, loc="lower left")
    axes[1, 0].legend(fontsize=7, loc="lower left")
    return fig


def block_flow(runs):
    """Velocity at the plane x'O'y' against time; right, the steady window (where the steady velocity is
    averaged) scaled to the analytic velocities, with the tolerance band of the discussion."""
    fig, (ax, zoom) = plt.subplots(1, 2, figsize=(12, 4.2), gridspec_kw=dict(width_ratios=(1.0, 1.0)))
    found = False
    tolerance = TOLERANCES["velocity"][0]
    levels = []
    for method, colour in (("sph", "C0"), ("fvm", "C3")):
        name = f"block_flow_{method}"
        s = runs.table(name, "series.csv")
        if s is None:
            continue
        found = True
        speed = [abs(u) for u in s["u_plane"]]
        ax.plot(s["t"], speed, color=colour, label=f"DEM-{method.upper()}")
        start = runs.result(name, "window_start")
        if is_number(start):
            t, v = window(s["t"], speed, start, s["t"][-1])
            zoom.plot(t, v, color=colour, label=f"DEM-{method.upper()} ({name}), steady window")
            ax.axvspan(start, s["t"][-1], color=colour, alpha=0.08, lw=0)
            levels += v
        measured = runs.result(name, "analytic_velocity_measured")
        if is_number(measured):
            ax.axhline(abs(measured), color=colour, ls="--", lw=0.8, label=f"analytic, DEM-{method.upper()} eps")
            if is_number(start):
                span, m = (start, s["t"][-1]), abs(measured)
                zoom.plot(span, (m, m), color=colour, ls="--", lw=0.8,
                          label=f"analytic, DEM-{method.upper()} eps, +-{100 * tolerance:g}%")
                zoom.fill_between(span, m * (1 - tolerance), m * (1 + tolerance), color=colour, alpha=0.12, lw=0)
            levels.append(abs(measured) * (1 + tolerance))
            levels.append(abs(measured) * (1 - tolerance))
    uniform = runs.result("block_flow_sph", "analytic_velocity_uniform")
    if not is_number(uniform):
        uniform = runs.result("block_flow_fvm", "analytic_velocity_uniform")
    if is_number(uniform):
        for a in (ax, zoom):
            a.axhline(abs(uniform), color="k", ls=":", label="analytic, eps = 0.779")
        levels.append(abs(uniform))
    if not found:
        return None
    if levels:
        lo, hi = min(levels), max(levels)
        zoom.set_ylim(lo - 0.15 * (hi - lo), hi + 0.15 * (hi - lo))
    ax.set_title("the whole run (shaded: steady windows)", fontsize=10)
    zoom.set_title("steady windows", fontsize=10)
    for a in (ax, zoom):
        a.set_xlabel("t [s]")
    ax.set_ylabel("velocity at the plane x'O'y' [m/s]")
    ax.legend(fontsize=7, loc="lower right")
    legend_outside(zoom)
    return fig


def layer_fractions(runs):
    fig, ax = plt.subplots(figsize=(6, 4))
    found = False
    for method, marker in (("sph", "o"), ("fvm", "s")):
        eps = runs.result(f"block_flow_{method}", "layer_fluid_fractions")
        if not eps:
            continue
        found = True
        ax.plot(range(1, len(eps) + 1), eps, marker + "-", label=f"DEM-{method.upper()} (block_flow_{method})")
    if not found:
        return None
    ax.axhline(0.779, color="k", ls=":", label="lattice, 0.779")
    ax.set_xticks(range(1, 11))
    ax.set_xlabel("layer of solid particles (from the bottom)")
    ax.set_ylabel("fluid fraction")
    ax.legend(loc="upper center")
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
RUN_LABELS = {
    "block_settling_sph": "DEM-SPH, the paper's model (artificial viscosity 0.05)",
    "block_settling_sph_delta": "DEM-SPH with delta-SPH (the case default)",
    "block_settling_fvm": "DEM-FVM, transfer-grid porosity",
    "block_settling_fvm_smoothed": "DEM-FVM, smoothed porosity",
}


def run_label(name):
    """What a settling run is, and its folder name."""
    return f"{RUN_LABELS.get(name, name)}\nrun {name}"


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
    lattice = runs.result(name, "lattice_fluid_fraction")
    if is_number(lattice):
        ax.axvline(1000.0 * lattice, color="k", ls=":", lw=0.8, label=f"1000 kg/m^3 x lattice eps {lattice:.3f}")
    ax.set_xlabel("density [kg/m^3]")
    ax.set_ylabel(f"z [m] (t = {frame['time']:g} s; grey: block)")
    ax.legend(fontsize=8, title=run_label(name), title_fontsize=8, loc="lower center")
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
    rise, expected = (runs.result(name, k)
                      for k in ("bottom_pressure_increase_init", "bottom_pressure_increase_expected"))
    if is_number(rise) and is_number(expected):
        ax.annotate(f"lowest slab: the block raises p by {rise:.1f} Pa\n(raised-level value {expected:.1f} Pa)",
                    xy=(p["p_block"][0], p["z"][0]), xytext=(0.04, 0.06), textcoords="axes fraction", ha="left",
                    fontsize=8, arrowprops=dict(arrowstyle="->", color="0.4"))
    ax.set_xlabel("p [Pa]")
    ax.set_ylabel("z [m] (grey: block)")
    ax.legend(title=run_label(name), fontsize=8, title_fontsize=8, loc="upper right")
    return fig

"""The figures of the porous block settling case (the paper's section "Porous
block settling" and the two fixes beyond it). Each is scaled to what it is
for: the settling velocity and the level pressures in the run's steady window
(the averaging window of its summary, results.window), with the tolerance the
discussion judges them by as a band; the start of the run (the SPH fluid
settling from t = 0, the release) and the FVM spikes in a panel of their own."""
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import FuncFormatter, NullLocator  # noqa: E402

from paper_axes import legend_outside, note_clipped, robust_limits, tolerance_band, window  # noqa: E402
from paper_discussion import TOLERANCES  # noqa: E402
from paper_figures import RUN_LABELS  # noqa: E402
from paper_runs import is_number  # noqa: E402

COLOURS = {"block_settling_sph": "C0", "block_settling_sph_delta": "C2", "block_settling_fvm": "C3",
           "block_settling_fvm_smoothed": "C1"}
ALL_SETTLING = ("block_settling_sph", "block_settling_sph_delta", "block_settling_fvm")


VARIANT = {"block_settling_sph": "paper's model", "block_settling_sph_delta": "delta-SPH",
           "block_settling_fvm": "transfer grid", "block_settling_fvm_smoothed": "smoothed"}


def short(name):
    return RUN_LABELS.get(name, name).split(" (")[0]


def runs_title(names):
    """Legend title naming each variant's run folder."""
    return "\n".join(f"{VARIANT.get(n, n)}: run {n}" for n in names)


def release(runs, name):
    t = runs.parameter(name, "coupling.release_time")
    return t if is_number(t) else 0.0


def steady_window(runs, name):
    """(start, end) of the run's averaging window, or None."""
    w = runs.result(name, "window")
    if isinstance(w, list) and len(w) == 2 and all(is_number(x) for x in w) and w[1] > w[0]:
        return tuple(w)
    return None


def spiky(name):
    return "fvm" in name and "smoothed" not in name


def block_settling(runs, names=ALL_SETTLING, title_whole="from release"):
    """|v| of the block after release; right, each run's steady window scaled to the analytic velocities at
    the run's layer eps, with the +-2% the discussion judges the settling velocity by."""
    fig, (ax, zoom) = plt.subplots(1, 2, figsize=(12.5, 5.6), layout="constrained")
    found = False
    tolerance = TOLERANCES["velocity"][0]
    levels = []
    uniform_drawn = False
    for name in names:
        s = runs.table(name, "series.csv")
        if s is None:
            continue
        found = True
        colour, t0 = COLOURS.get(name, "C7"), release(runs, name)
        pairs = [(t - t0, abs(v)) for t, v in zip(s["t"], s["v_block"]) if t >= t0]
        t, v = [a for a, _ in pairs], [b for _, b in pairs]
        ax.plot(t, v, color=colour, lw=1.0, label=short(name))
        w = steady_window(runs, name)
        if w:
            tw, vw = window(t, v, w[0] - t0, w[1] - t0)
            zoom.plot(tw, vw, color=colour, lw=1.0, label=f"{short(name)} (run {name})")
            ax.axvspan(w[0] - t0, w[1] - t0, color=colour, alpha=0.07, lw=0)
            levels += vw
        a = runs.table(name, "profiles/settling_analytic.csv")
        if a:
            if not uniform_drawn:
                ax.plot(a["t"], a["v_uniform"], "k:", lw=1.0, label="analytic, eps = 0.779")
                uniform_drawn = True
            if any(math.isfinite(x) for x in a["v_measured"]):
                ax.plot(a["t"], a["v_measured"], "--", color=colour, lw=0.8, label=f"analytic, {short(name)} layer eps")
        measured = runs.result(name, "analytic_settling_velocity_measured")
        span = (w[0] - t0, w[1] - t0) if w else None
        if is_number(measured) and w:
            zoom.plot(span, (measured, measured), color=colour, ls="--", lw=0.8,
                      label=f"analytic at its layer eps, +-{100 * tolerance:g}%")
            zoom.fill_between(span, measured * (1 - tolerance), measured * (1 + tolerance), color=colour, alpha=0.12,
                              lw=0)
            levels += [measured * (1 - 1.5 * tolerance), measured * (1 + 1.5 * tolerance)]
        mean = runs.result(name, "settling_velocity")
        if is_number(mean) and w:
            zoom.plot(span, (mean, mean), color=colour, ls="-.", lw=1.2,
                      label=f"its mean over the window, {mean:.4g} m/s")
    if not found:
        return None
    limits = robust_limits([levels], 0.0, 1.0, 0.05)
    if limits:
        zoom.set_ylim(*limits)
    ax.set_title(f"the whole run, {title_whole} (shaded: steady windows)", fontsize=10)
    zoom.set_title("steady windows (where the settling velocity is averaged)", fontsize=10)
    for a in (ax, zoom):
        a.set_xlabel("time after release [s]")
        a.set_ylabel("settling velocity |v| [m/s]")
    for a in (ax, zoom):
        a.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=2)
    return fig


def fvm_settling_fixes(runs):
    return block_settling(runs, ("block_settling_fvm", "block_settling_fvm_smoothed"))


def layer_fraction_time(runs, name="block_settling_fvm", legend=True):
    p = runs.table(name, "profiles/layer_eps_vs_time.csv")
    if p is None:
        return None
    fig, ax = plt.subplots(figsize=(8, 4.2))
    colours = plt.get_cmap("viridis")
    layers = [k for k in p if k != "t"]
    for i, key in enumerate(layers):
        ax.plot(p["t"], p[key], lw=0.9, color=colours(i / max(len(layers) - 1, 1)), label=key.replace("_", " "))
    ax.axhline(0.779, color="k", ls=":", lw=0.8, label="lattice, 0.779")
    ax.axvline(release(runs, name), color="0.5", ls="--", lw=0.8, label="release")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("fluid fraction of the layer")
    ax.set_title(f"{RUN_LABELS.get(name, name)} (run {name}); layer 1 at the bottom", fontsize=10)
    if legend:
        legend_outside(ax)
    return fig


def cumulative_mean(values):
    """The mean from the first value to each one: where the mean a summary reports settles."""
    out, total = [], 0.0
    for i, v in enumerate(values):
        total += v
        out.append(total / (i + 1))
    return out


def level_panel(ax, runs, names, tolerance):
    """p1, p2 and p1 - p2 of the runs in their steady windows, each run's analytic difference and its
    tolerance band; a spiky run (FVM transfer grid) as its mean since the window start over its faint raw
    trace, clipped. Returns whether anything was drawn."""
    scale, clipped, drawn_any, analytic_drawn = [], False, False, set()
    for name in names:
        s, w = runs.table(name, "series.csv"), steady_window(runs, name)
        if s is None or not w:
            continue
        drawn_any = True
        colour, label = COLOURS.get(name, "C7"), VARIANT.get(name, name)
        diff = [a - b for a, b in zip(s["p_level1"], s["p_level2"])]
        for key, values, style, width in (("level 1", s["p_level1"], "-", 0.8), ("level 2", s["p_level2"], ":", 0.9),
                                          ("difference p1 - p2", diff, "-", 1.6)):
            t, v = window(s["t"], values, *w)
            if spiky(name):
                ax.plot(t, v, color=colour, lw=0.4, alpha=0.25)
                v, clipped = cumulative_mean(v), True
            ax.plot(t, v, color=colour, ls=style, lw=width,
                    label=f"{key}, {label}" + (" (mean since window start)" if spiky(name) else ""))
            scale.append(v)
        analytic = runs.result(name, "pressure_difference_analytic")
        if is_number(analytic):
            first = round(analytic, 1) not in analytic_drawn
            analytic_drawn.add(round(analytic, 1))
            ax.plot(w, (analytic, analytic), color="k", ls="--", lw=0.9,
                    label=f"analytic difference, {analytic:.0f} Pa" if first else None)
            ax.fill_between(w, analytic * (1 - tolerance), analytic * (1 + tolerance), color=colour, alpha=0.15,
                            lw=0, label=(f"analytic +-{100 * tolerance:g}% (the discussion's tolerance)"
                                         if first else None))
            scale.append([analytic * (1 - 2 * tolerance), analytic * (1 + 2 * tolerance)])
    limits = robust_limits(scale)
    if limits:
        ax.set_ylim(*limits)
        beyond = any(not limits[0] <= x <= limits[1] for v in scale for x in v if math.isfinite(x))
        if beyond and not clipped:
            note_clipped(ax, "a few samples beyond the 1-99% range clipped (the whole run: below)")
    if clipped:
        note_clipped(ax, "faint: the raw FVM trace, clipped (its spikes: the whole run, below)")
    return drawn_any


def pressure_levels(runs, names=ALL_SETTLING):
    """The level pressures and their difference scaled to each method's steady window (SPH runs, FVM run),
    with the analytic difference and the +-5% of the discussion; below, the whole run's difference with the
    start-up transient at t = 0 and the FVM spikes."""
    groups = (("DEM-SPH", [n for n in names if "sph" in n]), ("DEM-FVM", [n for n in names if "fvm" in n]))
    if not any(runs.has(n) for n in names):
        return None
    fig, axes = plt.subplots(3, 1, figsize=(12, 12), layout="constrained")
    tolerance = TOLERANCES["pressure_difference"][0]
    for ax, (method, members) in zip(axes, groups):
        if not level_panel(ax, runs, members, tolerance):
            ax.text(0.5, 0.5, "not run", ha="center", va="center", transform=ax.transAxes)
        ax.set_title(f"{method}: levels 1 and 2 and their difference in the steady window (where the mean is "
                     "taken)", fontsize=10)
    whole, extremes, analytic = axes[2], [], None
    for name in names:
        s = runs.table(name, "series.csv")
        if s is None:
            continue
        colour = COLOURS.get(name, "C7")
        diff = [a - b for a, b in zip(s["p_level1"], s["p_level2"])]
        whole.plot(s["t"], diff, color=colour, lw=0.7, label=f"difference, {VARIANT.get(name, name)}")
        extremes += [abs(v) for v in diff if math.isfinite(v)]
        if is_number(runs.result(name, "pressure_difference_analytic")):
            analytic = abs(runs.result(name, "pressure_difference_analytic"))
        w = steady_window(runs, name)
        if w:
            whole.axvspan(*w, color=colour, alpha=0.08, lw=0)
        whole.axvline(release(runs, name), color=colour, ls="-.", lw=0.8, label=f"release, {VARIANT.get(name, name)}")
    whole.set_title("difference over the whole run: the start-up transient at t = 0, the release and the FVM "
                    "spikes (shaded: steady windows)", fontsize=10)
    for ax, members in zip(axes, (groups[0][1], groups[1][1], names)):
        ax.set_xlabel("t [s]")
        ax.set_ylabel("p [Pa]")
    if analytic and extremes and max(extremes) > 10 * analytic:
        # the start-up transient is decades above the steady difference: linear up to twice the analytic value,
        # logarithmic beyond, so both read
        whole.set_yscale("symlog", linthresh=2 * analytic, linscale=4)
        decades = [10.0 ** k for k in range(int(math.log10(2 * analytic)) + 1, int(math.log10(max(extremes))) + 2)]
        ticks = sorted({0.0, round(analytic), -round(analytic), *decades, *(-d for d in decades)})
        whole.set_yticks(ticks)
        whole.yaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:,.0f}"))
        whole.yaxis.set_minor_locator(NullLocator())
        whole.set_ylabel(f"p [Pa] (linear within +-{2 * analytic:.0f} Pa,\nlogarithmic beyond)")
    for ax, members in zip(axes, (groups[0][1], groups[1][1], names)):
        legend_outside(ax, title=runs_title([n for n in members if runs.has(n)]), title_fontsize=7)
    return fig


def sph_pressure_difference_fix(runs):
    """The SPH pressure difference in the steady window, the paper's model beside delta-SPH, on one scale,
    each with the tolerance the discussion judges its mean by and its relative standard deviation; an inset
    shows the delta-SPH run at its own scale."""
    variants = (("block_settling_sph", TOLERANCES["pressure_difference"][0]),
                ("block_settling_sph_delta", TOLERANCES["fix"][0]))
    if not any(runs.has(n) for n, _ in variants):
        return None
    fig, axes = plt.subplots(1, 2, figsize=(12.5, 5.4), sharey=True, layout="constrained")
    scale = []
    for ax, (name, tolerance) in zip(axes, variants):
        ax.set_title(f"{RUN_LABELS[name]}\nrun {name}", fontsize=10)
        s = runs.table(name, "series.csv")
        w = steady_window(runs, name)
        if s is None or not w:
            ax.text(0.5, 0.5, "not run", ha="center", va="center", transform=ax.transAxes)
            continue
        t, v = window(s["t"], [a - b for a, b in zip(s["p_level1"], s["p_level2"])], *w)
        fluctuation = runs.result(name, "pressure_difference_fluctuation")
        mean, analytic = (runs.result(name, k) for k in ("pressure_difference_mean", "pressure_difference_analytic"))
        targets = [ax]
        if name.endswith("_delta") and is_number(analytic):
            inset = ax.inset_axes([0.08, 0.62, 0.5, 0.33])
            inset.set_ylim(analytic * (1 - 3 * tolerance), analytic * (1 + 3 * tolerance))
            inset.set_title("the same at its own scale", fontsize=7)
            inset.tick_params(labelsize=6)
            targets.append(inset)
        for a in targets:
            a.plot(t, v, color=COLOURS[name], lw=1.0, label="difference p1 - p2" + (
                f", relative std {fluctuation:.2g}" if is_number(fluctuation) else ""))
            if is_number(mean):
                a.axhline(mean, color=COLOURS[name], ls="-.", lw=0.9, label=f"its mean, {mean:.0f} Pa")
            if is_number(analytic):
                a.axhline(analytic, color="k", ls="--", lw=0.9, label=f"analytic, {analytic:.0f} Pa")
                tolerance_band(a, analytic, tolerance, label=f"analytic +-{100 * tolerance:g}% (the discussion's "
                               "tolerance)")
        if is_number(analytic):
            scale.append([analytic * 0.9, analytic * 1.1])
        scale.append(v)
        ax.set_xlabel("t [s] (the steady window)")
        ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2)
    axes[0].set_ylabel("p [Pa]")
    limits = robust_limits(scale, 0.0, 1.0)
    if limits:
        axes[0].set_ylim(*limits)
    return fig


def copy_line(line, source, ax):
    """Draw a line of another axes into ax: data lines as they are, axhline / axvline (axes coordinates
    along one direction) as new ones."""
    style = dict(ls=line.get_linestyle(), color=line.get_color(), lw=line.get_linewidth(), label=line.get_label())
    x, y = list(line.get_xdata()), list(line.get_ydata())
    if line.get_transform() == source.transData:
        ax.plot(x, y, **style)
    elif len(set(y)) == 1 and x == [0, 1]:
        ax.axhline(y[0], **style)
    elif len(set(x)) == 1 and y == [0, 1]:
        ax.axvline(x[0], **style)


def side_by_side(runs, make, variants, titles):
    """One panel per variant, drawn by `make(runs, variant)` into its own figure, pasted side by side on one
    y scale, with one legend right of the panels."""
    panels = [make(runs, v) for v in variants]
    if all(p is None for p in panels):
        return None
    fig, axes = plt.subplots(1, len(panels), figsize=(6.2 * len(panels), 4.4), sharey=True)
    drawn = []
    for ax, panel, title in zip(axes, panels, titles):
        ax.set_title(title, fontsize=10)
        if panel is None:
            ax.text(0.5, 0.5, "not run", ha="center", va="center", transform=ax.transAxes)
            continue
        source = panel.axes[0]
        for line in source.get_lines():
            copy_line(line, source, ax)
        ax.set_xlabel(source.get_xlabel())
        ax.set_ylabel(source.get_ylabel())
        drawn.append(ax)
        plt.close(panel)
    handles, labels = drawn[0].get_legend_handles_labels()
    axes[-1].legend(handles, labels, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0, fontsize=7)
    return fig

"""Axis helpers of the paper report's figures: each figure is scaled to what it
is for (the steady window of a run, not its start-up transient), with the
tolerance the discussion judges it by drawn as a band, and legends kept off
the data."""
import math


def finite(values):
    return [v for v in values if isinstance(v, (int, float)) and math.isfinite(v)]


def window(times, values, start, end):
    """(times, values) with start <= t <= end."""
    pairs = [(t, v) for t, v in zip(times, values) if start <= t <= end and math.isfinite(v)]
    return [t for t, _ in pairs], [v for _, v in pairs]


def percentile(values, q):
    """The q-quantile (0..1) of the values, linear between order statistics."""
    v = sorted(finite(values))
    if not v:
        return math.nan
    at = q * (len(v) - 1)
    lo = int(math.floor(at))
    hi = min(lo + 1, len(v) - 1)
    return v[lo] + (v[hi] - v[lo]) * (at - lo)


def robust_limits(groups, low=0.01, high=0.99, pad=0.12, include=()):
    """(bottom, top) that holds the low..high quantiles of each group of values
    and the numbers in `include`, padded by `pad` of the span; None when empty.
    Spikes beyond the quantiles are clipped, and the figure says so."""
    lows = [percentile(g, low) for g in groups if finite(g)]
    highs = [percentile(g, high) for g in groups if finite(g)]
    extra = finite(include)
    lo, hi = min(lows + extra, default=math.nan), max(highs + extra, default=math.nan)
    if not (math.isfinite(lo) and math.isfinite(hi)):
        return None
    span = hi - lo if hi > lo else max(abs(hi), 1.0) * 0.1
    return lo - pad * span, hi + pad * span


def tolerance_band(ax, value, tolerance, colour="k", label=None, vertical=False):
    """The band value * (1 +- tolerance) the discussion judges a number by."""
    if not (isinstance(value, (int, float)) and math.isfinite(value)):
        return
    lo, hi = sorted((value * (1 - tolerance), value * (1 + tolerance)))
    span = ax.axvspan if vertical else ax.axhspan
    span(lo, hi, color=colour, alpha=0.12, lw=0,
         label=label if label is not None else f"tolerance of the discussion, +-{100 * tolerance:g}%")


def legend_outside(ax, fontsize=7, **kwargs):
    """A legend right of the axes, where it covers no data."""
    handles, labels = ax.get_legend_handles_labels()
    if handles:
        ax.legend(handles, labels, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0,
                  fontsize=fontsize, **kwargs)


def note_clipped(ax, text="spikes beyond the axis clipped: see the whole run below"):
    ax.text(0.99, 0.02, text, transform=ax.transAxes, ha="right", va="bottom", fontsize=7, color="0.35")

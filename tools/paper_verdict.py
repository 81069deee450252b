"""The wording rules of the paper report's discussion, in one place: a relative
difference and the tolerance it is judged by become one verdict phrase, so
every verdict word the discussion prints follows from a stated tolerance.

    verdict(0.004, 0.02, "the analytic velocity")
        -> "agrees with the analytic velocity within 2% (+0.4%)"
    verdict(0.362, 0.10, "the raised-level value")
        -> "is 36.2% above the raised-level value (outside the 10% tolerance)"
    verdict(None, 0.02, "the analytic velocity")
        -> "cannot be compared with the analytic velocity (not run or failed)"

rel is (value - reference) / |reference|: positive means above.
"""
import math


def tolerance_text(tolerance):
    """2% / 0.5% / 10%: the tolerance as the reader sees it."""
    return f"{100 * tolerance:g}%"


def signed_percent(rel, digits=1):
    return f"{100 * rel:+.{digits}f}%"


def _magnitude(rel, tolerance):
    """|rel| in percent with enough digits that a difference outside the
    tolerance never prints as the tolerance itself (2.004% against 2%)."""
    for digits in (1, 2, 3):
        shown = round(100 * abs(rel), digits)
        if shown > 100 * tolerance:
            return f"{100 * abs(rel):.{digits}f}%"
    return f"{100 * abs(rel):.4g}%"


def verdict(rel, tolerance, reference):
    """The phrase that judges a relative difference against a tolerance."""
    if not isinstance(tolerance, (int, float)) or not math.isfinite(tolerance) or tolerance < 0:
        raise ValueError(f"tolerance = {tolerance!r}, expected a number >= 0")
    if not isinstance(rel, (int, float)) or isinstance(rel, bool) or not math.isfinite(rel):
        return f"cannot be compared with {reference} (not run or failed)"
    if abs(rel) <= tolerance:
        return f"agrees with {reference} within {tolerance_text(tolerance)} ({signed_percent(rel)})"
    side = "above" if rel > 0 else "below"
    return f"is {_magnitude(rel, tolerance)} {side} {reference} (outside the {tolerance_text(tolerance)} tolerance)"


def relative(value, reference):
    """(value - reference) / |reference|, or None when either is missing or the reference is 0."""
    numbers = all(isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)
                  for x in (value, reference))
    if not numbers or reference == 0:
        return None
    return (value - reference) / abs(reference)


def target(value, limit, sense, what):
    """The phrase that judges a value against a one-sided target: sense "below"
    (value < limit) or "above" (value > limit); what names the limit as text,
    e.g. target(0.0014, 0.005, "below", "0.5%") -> "meets its target (below 0.5%)"."""
    if sense not in ("below", "above"):
        raise ValueError(f"sense = {sense!r}, expected 'below' or 'above'")
    if not isinstance(value, (int, float)) or isinstance(value, bool) or not math.isfinite(value):
        return f"cannot be judged against its target ({sense} {what}; not run or failed)"
    met = value < limit if sense == "below" else value > limit
    return f"{'meets' if met else 'misses'} its target ({sense} {what})"

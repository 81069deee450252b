#!/usr/bin/env python3
"""Checks the numbers of a `laden paper` report (REPORT/summary.csv) against
the stated tolerances of a checks file, prints one table line per check and
per unchecked row, and exits 1 when a check fails or a checked number is
missing (2 on bad input).

Checks file (TOML):
  [[check]]
  row = "block_flow_velocity"     # id column of summary.csv
  column = "laden_fvm"            # laden_sph | laden_fvm | analytic
  reference = "analytic"          # another column of the row, "own" (the reference the
                                  # report's difference uses for that method), or a number
  tolerance = 0.03                # |value - reference| <= tolerance (* |reference| when relative)
  kind = "relative"               # relative | absolute | below | above (value < or > reference; tolerance 0)
  reason = "why this tolerance"
  [[unchecked]]
  row = "time_to_bottom"
  reason = "why not (yet)"

Usage: paper_check.py REPORT_DIR CHECKS.toml
"""
import csv
import math
import pathlib
import sys
import tomllib

COLUMNS = ("paper", "laden_sph", "laden_fvm", "analytic")
KINDS = ("relative", "absolute", "below", "above")


def number(text):
    try:
        v = float(text)
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None


def load_checks(path):
    data = tomllib.loads(pathlib.Path(path).read_text())
    checks = data.get("check", [])
    for i, c in enumerate(checks):
        for key in ("row", "column", "reference", "tolerance", "reason"):
            if key not in c:
                raise ValueError(f"{path}: check {i + 1} ({c.get('row', '?')}): missing key '{key}'")
        if c["column"] not in COLUMNS:
            raise ValueError(f"{path}: check {c['row']}: column = '{c['column']}', expected one of {COLUMNS}")
        if c.get("kind", "relative") not in KINDS:
            raise ValueError(f"{path}: check {c['row']}: kind = '{c['kind']}', expected one of {KINDS}")
        if not isinstance(c["tolerance"], (int, float)) or c["tolerance"] < 0:
            raise ValueError(f"{path}: check {c['row']}: tolerance = {c['tolerance']!r}, expected a number >= 0")
    return checks, data.get("unchecked", [])


def evaluate(check, rows):
    """(value, reference, deviation, passed, note) of one check."""
    r = rows.get(check["row"])
    if r is None:
        return None, None, None, False, "row not in summary.csv"
    value = number(r[check["column"]])
    ref = check["reference"]
    if ref == "own":
        ref = check["column"].replace("laden_", "") + "_reference"
    reference = number(r.get(ref)) if isinstance(ref, str) else float(ref)
    if value is None:
        return None, reference, None, False, f"{check['column']} is '{r[check['column']]}'"
    if reference is None:
        return value, None, None, False, f"reference {ref} is '{r.get(ref)}'"
    kind = check.get("kind", "relative")
    if kind == "below":
        return value, reference, value - reference, value < reference, ""
    if kind == "above":
        return value, reference, value - reference, value > reference, ""
    relative = kind == "relative"
    deviation = abs(value - reference) / abs(reference) if relative and reference != 0 else abs(value - reference)
    return value, reference, deviation, deviation <= check["tolerance"], ""


def main():
    if len(sys.argv) != 3:
        print(__doc__)
        return 2
    summary = pathlib.Path(sys.argv[1]) / "summary.csv"
    if not summary.exists():
        print(f"paper_check: {summary} does not exist (run `laden paper` first)")
        return 1
    try:
        checks, unchecked = load_checks(sys.argv[2])
    except (ValueError, tomllib.TOMLDecodeError) as e:
        print(f"paper_check: {e}")
        return 2
    with open(summary, newline="") as f:
        rows = {r["id"]: r for r in csv.DictReader(f)}
    line = "{:<38} {:<10} {:>11} {:>11} {:>9} {:>9}  {:<5} {}"
    print(line.format("row", "column", "value", "reference", "deviation", "tolerance", "", "reason"))
    failures = 0
    for c in checks:
        value, reference, deviation, passed, note = evaluate(c, rows)
        failures += not passed
        kind = c.get("kind", "relative")
        relative = kind == "relative"
        show = (lambda x: "-" if x is None else f"{x:.5g}")
        dev = "-" if deviation is None else (f"{100 * deviation:.2f}%" if relative else f"{deviation:.3g}")
        tol = {"relative": f"{100 * c['tolerance']:.2f}%", "absolute": f"{c['tolerance']:.3g}",
               "below": "< ref", "above": "> ref"}[kind]
        print(line.format(c["row"], c["column"].replace("laden_", ""), show(value), show(reference), dev, tol,
                          "ok" if passed else "FAIL", note or c["reason"]))
    for u in unchecked:
        print(line.format(u.get("row", "?"), u.get("column", "").replace("laden_", ""), "", "", "", "", "skip",
                          u.get("reason", "")))
    print(f"{len(checks) - failures} of {len(checks)} checks passed, {len(unchecked)} rows unchecked")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

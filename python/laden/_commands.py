"""laden.check and laden.run: the program's `check` and `run` commands, in-process."""
from __future__ import annotations

import numbers
import os
from collections.abc import Mapping

from . import _laden
from ._errors import Interrupted, NumericalFailure, RunFailed
from ._results import Run, read_run


def toml_value(value) -> str:
    """A Python value as the TOML text of a --set override."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        text = repr(float(value))  # shortest text that reads back to the same double
        return {"inf": "inf", "-inf": "-inf", "nan": "nan"}.get(text, text)
    if isinstance(value, str):
        return '"' + value.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(value, (list, tuple)) or hasattr(value, "tolist"):
        items = value.tolist() if hasattr(value, "tolist") else value
        if not isinstance(items, list):  # a numpy scalar
            return toml_value(items)
        return "[" + ", ".join(toml_value(item) for item in items) + "]"
    raise TypeError(f"cannot give {value!r} ({type(value).__name__}) as a case value")


def override_list(overrides) -> list[str]:
    """`set` as the program's --set arguments: a mapping key -> value (a Python
    value, written as TOML), or an iterable of "key.path=value" strings."""
    if overrides is None:
        return []
    if isinstance(overrides, Mapping):
        return [f"{key}={toml_value(value)}" for key, value in overrides.items()]
    if isinstance(overrides, str):
        return [overrides]
    return [str(item) for item in overrides]


def check(case, set=None) -> dict:
    """Validates `case` (a TOML file) with the overrides `set` as `laden check`
    does, writing nothing. Returns what it reports: case, fluid_method,
    end_time, memory (total_bytes, items, text), parameters (every key in
    force, as summary.json's) and resolved_toml. Raises InputError for what
    `laden check` refuses."""
    return _laden.check(os.fspath(case), override_list(set))


def run(case, set=None, out=None, threads=None, restart=None, quiet=True) -> Run:
    """Runs `case` to its end time as `laden run` does, in this process, and
    returns the Run read from its folder `out` (default out/<case name>).
    threads: OpenMP threads of this run (default: as OMP_NUM_THREADS or all
    cores); restart: a checkpoint.bin to continue from; quiet: no log lines
    on stdout (log.txt has them).

    Raises InputError before anything is written for bad input;
    NumericalFailure, Interrupted or RunFailed once the run has started, each
    with the summary's reason as message and the Run as its `run` attribute."""
    if threads is not None and (not isinstance(threads, numbers.Integral) or threads < 1):
        raise _laden.InputError(f"threads = {threads!r}: expected a positive integer")
    exit_code, folder = _laden.run(os.fspath(case), override_list(set), os.fspath(out) if out is not None else "",
                                   int(threads or 0), os.fspath(restart) if restart is not None else "", bool(quiet))
    result = read_run(folder)
    if exit_code == _laden.EXIT_OK:
        return result
    reason = result.summary.get("reason", f"exit code {exit_code}")
    if exit_code == _laden.EXIT_NUMERICAL_FAILURE:
        error = NumericalFailure(reason)
    elif exit_code > 128:
        error = Interrupted(reason)
    else:
        error = RunFailed(reason)
    error.run = result
    error.exit_code = exit_code
    raise error

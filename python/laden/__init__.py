"""laden from Python: check and run cases in-process, read run folders.

    import laden
    laden.check("case.toml", set={"solids.diameter": 0.004})   # what `laden check` reports
    run = laden.run("case.toml", set={...}, out="out/x", threads=2)
    run.summary["state_digest"], run.series["t"], run.monitors["probe"]["u_z"]
    laden.read_run("out/x")                                     # the same, from the folder

A case runs through the program's own entry point (as `laden run`), with the
GIL released. Its exit conditions are exceptions: bad input (exit code 2)
raises InputError (a ValueError), a numerical failure (exit 3)
NumericalFailure (a RuntimeError), SIGINT or SIGTERM during the run
Interrupted (a KeyboardInterrupt), any other failure after the start
RunFailed (a RuntimeError). Each carries the program's message.
"""
from ._laden import __version__
from ._errors import InputError, NumericalFailure, Interrupted, RunFailed
from ._results import Run, read_run
from ._commands import check, run

__all__ = ["check", "run", "read_run", "Run", "InputError", "NumericalFailure", "Interrupted", "RunFailed",
           "__version__"]

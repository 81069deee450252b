"""The program's exit conditions as exceptions (docs/architecture.md, "Failures and exit codes")."""
from ._laden import InputError, NumericalFailure  # exit code 2 (ValueError), 3 (RuntimeError)


class Interrupted(KeyboardInterrupt):
    """SIGINT or SIGTERM stopped the run after its step (exit code 130, 143).

    The run folder holds a checkpoint to continue from (`restart=`) and a
    summary with status "interrupted"; `run` is what it holds."""


class RunFailed(RuntimeError):
    """Any other failure after the run started (exit code 1: an internal error)."""

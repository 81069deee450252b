"""A run from Python releases the GIL, and SIGINT stops it as it stops
`laden run`: after its step, with a checkpoint and an "interrupted" summary,
raised as laden.Interrupted (a KeyboardInterrupt)."""
import os
import signal
import subprocess
import sys
import textwrap
import threading
import time

import laden
from conftest import write_case

# A sphere resting on the floor for a long simulated time: thousands of DEM
# steps, about a second or more of wall time.
REST_CASE = """
[case]
name = "rest"
end_time = {end_time}
series_interval = 0.01
output_interval = 0
[domain]
lo = [0.0, 0.0, 0.0]
hi = [0.05, 0.05, 0.05]
[fluid]
method = "none"
[solids]
diameter = 0.004
density = 1200.0
[dem]
kn = 2000.0
[[solids.spheres]]
position = [0.025, 0.025, 0.002]
"""


def test_gil_is_released_during_a_run(tmp_path):
    case = write_case(tmp_path, "rest", REST_CASE.format(end_time=20.0))
    outcome = {}

    def work():
        start = time.monotonic()
        outcome["run"] = laden.run(case, out=tmp_path / "out", threads=1)
        outcome["seconds"] = time.monotonic() - start

    worker = threading.Thread(target=work)
    ticks, last, longest = 0, time.monotonic(), 0.0  # from before start(), which may wait for the GIL too
    worker.start()
    while worker.is_alive():
        time.sleep(0.01)  # needs the GIL back to wake up
        now = time.monotonic()
        longest, last, ticks = max(longest, now - last), now, ticks + 1
    worker.join()
    assert outcome["run"].status == "completed"
    assert outcome["seconds"] > 0.5, "the run is too short to tell"
    # Held through the run, the GIL would stop this thread for all of it.
    assert longest < 0.5 * outcome["seconds"], f"main thread stalled {longest:.2f} s of {outcome['seconds']:.2f} s"
    assert ticks > 10


def test_sigint_raises_interrupted_and_leaves_a_checkpoint(tmp_path):
    case = write_case(tmp_path, "rest", REST_CASE.format(end_time=1000.0))
    out = tmp_path / "out"
    script = textwrap.dedent(f"""
        import signal, laden
        try:
            laden.run({str(case)!r}, out={str(out)!r}, threads=1)
            print("completed")
        except laden.Interrupted as e:
            assert isinstance(e, KeyboardInterrupt)
            # Python's own handler is back once the run has returned.
            assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
            print("interrupted", e.exit_code, e.run.status, e.run.summary["signal"], "|", e)
    """)
    child = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             text=True, env={**os.environ, "OMP_NUM_THREADS": "1"})
    series = out / "series.csv"
    deadline = time.monotonic() + 30
    while time.monotonic() < deadline and (not series.exists() or len(series.read_text().splitlines()) < 3):
        time.sleep(0.05)
    try:
        child.send_signal(signal.SIGINT)
        stdout, stderr = child.communicate(timeout=60)
    finally:
        child.kill()  # (gone already, unless the signal did not stop it)
    assert child.returncode == 0, stderr
    # (The run's own log line, "interrupted by SIGINT; checkpoint ...", comes first.)
    line = next((line for line in stdout.splitlines() if line.startswith("interrupted 130")), stdout)
    assert line.split()[:4] == ["interrupted", "130", "interrupted", "SIGINT"], stdout
    assert "| SIGINT at t =" in line
    assert (out / "checkpoint.bin").is_file()
    # The checkpoint continues the run, here to a nearer end time.
    resumed = laden.run(case, set={"case.end_time": laden.read_run(out).summary["time"] + 0.05},
                        out=tmp_path / "resumed", restart=out / "checkpoint.bin", threads=1)
    assert resumed.status == "completed" and resumed.summary["restarted_from"] == str(out / "checkpoint.bin")

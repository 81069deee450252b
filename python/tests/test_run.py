"""laden.run and laden.read_run: the run is the program's (same digest and
series as `laden run`), its series and monitors arrive as numpy arrays, and
the free-falling sphere follows z0 - g t^2 / 2 (kinematics, not the code)."""
import numpy as np

import laden
from conftest import run_program

G = 9.81
Z0 = 0.15


def test_run_gives_the_program_s_state_digest_and_series(tmp_path, fall_case, laden_binary):
    run = laden.run(fall_case, out=tmp_path / "python", threads=1)
    program = run_program(laden_binary, "run", fall_case, "--out", tmp_path / "program", "--threads", 1)
    assert program.returncode == 0, program.stderr
    by_program = laden.read_run(tmp_path / "program")
    assert run.status == "completed"
    assert run.state_digest and run.state_digest == by_program.state_digest
    assert run.series.keys() == by_program.series.keys()
    for name, column in run.series.items():
        np.testing.assert_array_equal(column, by_program.series[name], err_msg=name)


def test_coupled_run_gives_the_program_s_state_digest(tmp_path, source_dir, laden_binary):
    # The paper's single particle in the FVM fluid, released at 0.02 s.
    case = source_dir / "cases/paper/single_particle.toml"
    overrides = {"fluid.method": "fvm", "case.end_time": 0.05, "coupling.release_time": 0.02}
    run = laden.run(case, set=overrides, out=tmp_path / "python", threads=1)
    program = run_program(laden_binary, "run", case, "--out", tmp_path / "program", "--threads", 1,
                          *[arg for key, value in overrides.items() for arg in ("--set", f"{key}={value}")])
    assert program.returncode == 0, program.stderr
    assert run.state_digest == laden.read_run(tmp_path / "program").state_digest
    assert run.summary["parameters"]["fluid.method"] == "fvm"
    assert run.summary["parameters"]["coupling.release_time"] == 0.02


def test_series_has_a_row_per_interval_up_to_the_end_time(tmp_path, fall_case):
    run = laden.run(fall_case, out=tmp_path / "out", threads=1)
    t = run.series["t"]
    assert isinstance(t, np.ndarray) and t.dtype == np.float64
    # t = 0 and every 0.01 s to the end time 0.1 s: 11 rows.
    assert len(t) == 11
    assert t[0] == 0.0
    assert t[-1] == run.summary["parameters"]["case.end_time"] == 0.1
    assert all(len(column) == len(t) for column in run.series.values())


def test_monitor_follows_free_fall(tmp_path, fall_case):
    run = laden.run(fall_case, out=tmp_path / "out", threads=1)
    sphere = run.monitors["sphere"]
    t = sphere["t"]
    assert len(t) == 11
    # Constant acceleration, no contact (the sphere stays 0.1 m above the
    # floor): z = z0 - g t^2 / 2, v = -g t; the CSV keeps 10 digits.
    np.testing.assert_allclose(sphere["z_mean"], Z0 - 0.5 * G * t**2, rtol=1e-7, atol=1e-9)
    np.testing.assert_allclose(sphere["vz_mean"], -G * t, rtol=1e-7, atol=1e-9)
    assert sphere["n"][-1] == 1


def test_read_run_returns_the_arrays_of_run(tmp_path, fall_case):
    run = laden.run(fall_case, out=tmp_path / "out", threads=1)
    again = laden.read_run(tmp_path / "out")
    assert again.summary == run.summary
    assert again.series.keys() == run.series.keys() and len(run.series) > 1
    for name in run.series:
        np.testing.assert_array_equal(again.series[name], run.series[name])
    assert again.monitors.keys() == run.monitors.keys() == {"sphere"}
    for name in run.monitors["sphere"]:
        np.testing.assert_array_equal(again.monitors["sphere"][name], run.monitors["sphere"][name])


def test_threads_hold_for_one_run_only(tmp_path, fall_case):
    import os
    before = laden.run(fall_case, out=tmp_path / "a").summary["threads"]
    assert laden.run(fall_case, out=tmp_path / "b", threads=2).summary["threads"] == 2
    assert laden.run(fall_case, out=tmp_path / "c").summary["threads"] == before == int(os.environ["OMP_NUM_THREADS"])

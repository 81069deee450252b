"""The program's exit conditions as Python exceptions carrying its message:
bad input (exit 2) InputError, a numerical failure (exit 3) NumericalFailure."""
import pytest

import laden


def test_bad_value_raises_input_error_naming_key_and_value(tmp_path, fall_case):
    with pytest.raises(laden.InputError) as error:
        laden.run(fall_case, set={"solids.diameter": -0.004}, out=tmp_path / "out")
    assert isinstance(error.value, ValueError)
    message = str(error.value)
    assert "solids.diameter" in message and "-0.004" in message
    assert not (tmp_path / "out").exists()  # bad input: nothing written


def test_check_raises_input_error_like_the_run(fall_case):
    with pytest.raises(laden.InputError, match="solids.diameter"):
        laden.check(fall_case, set={"solids.diameter": -0.004})
    with pytest.raises(laden.InputError, match="case.end_tme"):
        laden.check(fall_case, set=["case.end_tme=1"])


def test_bad_threads_raise_input_error(tmp_path, fall_case):
    with pytest.raises(laden.InputError, match="threads"):
        laden.run(fall_case, out=tmp_path / "out", threads=0)


def test_missing_case_raises_input_error(tmp_path):
    with pytest.raises(laden.InputError):
        laden.check(tmp_path / "no_such_case.toml")


def test_numerical_failure_raises_with_the_reason(tmp_path, leak_case):
    with pytest.raises(laden.NumericalFailure) as error:
        laden.run(leak_case, out=tmp_path / "out", threads=1)
    assert isinstance(error.value, RuntimeError)
    assert "left the domain" in str(error.value)
    assert error.value.exit_code == 3
    failed = error.value.run
    assert failed.status == "failed" and failed.summary["failure"] == "numerical"
    assert failed.summary["reason"] == str(error.value)
    assert (tmp_path / "out" / "checkpoint.bin").is_file()
    assert len(failed.series["t"]) > 0  # the series up to the failure

"""`set=` values written as the TOML text of --set overrides."""
import numpy as np
import pytest

from laden._commands import override_list, toml_value


@pytest.mark.parametrize("value, text", [
    (True, "true"), (False, "false"), (3, "3"), (np.int64(7), "7"), (0.004, "0.004"), (1e-5, "1e-05"),
    (np.float64(0.1), "0.1"), (float("inf"), "inf"), ("sph", '"sph"'), ('a"b', '"a\\"b"'),
    ([0.0, 0.0, -9.81], "[0.0, 0.0, -9.81]"), (np.array([1.0, 2.0]), "[1.0, 2.0]"),
    ([[0, 1, 2], [3, 4, 5]], "[[0, 1, 2], [3, 4, 5]]"),
])
def test_values_as_toml(value, text):
    assert toml_value(value) == text


def test_override_forms():
    assert override_list(None) == []
    assert override_list({"a.b": 1, "c": "x"}) == ["a.b=1", 'c="x"']
    assert override_list(["a.b=1"]) == ["a.b=1"]
    assert override_list("a.b=1") == ["a.b=1"]
    with pytest.raises(TypeError):
        toml_value(object())

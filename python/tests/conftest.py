"""Shared fixtures of the Python module's tests: the laden program and source
folder of this build (set by ctest: LADEN_BINARY, LADEN_SOURCE_DIR), and tiny
cases written into each test's tmp_path."""
import os
import subprocess
import textwrap
from pathlib import Path

import pytest

# A sphere falling from rest with no fluid, away from the walls for the whole
# run: z(t) = z0 - g t^2 / 2, v_z(t) = -g t. Rows every 0.01 s to t = 0.1 s.
FALL_CASE = """
[case]
name = "fall"
end_time = 0.1
series_interval = 0.01
output_interval = 0.05
[domain]
lo = [0.0, 0.0, 0.0]
hi = [0.05, 0.05, 0.2]
[fluid]
method = "none"
[solids]
diameter = 0.004
density = 1200.0
gravity = [0.0, 0.0, -9.81]
[dem]
kn = 2000.0
[[solids.spheres]]
position = [0.025, 0.025, 0.15]
[[monitors]]
name = "sphere"
kind = "solids"
interval = 0.01
"""

# tests/cli/numerical_failure.sh's case: the floor is open, the sphere falls
# out of the domain (a numerical failure, exit code 3) before t = 0.5 s.
LEAK_CASE = """
[case]
name = "leak"
end_time = 0.5
checkpoint_interval = 0.05
[domain]
lo = [0.0, 0.0, 0.0]
hi = [0.05, 0.05, 0.05]
[[walls]]
face = "zlo"
fluid = "open"
[fluid]
method = "none"
[solids]
diameter = 0.004
density = 1200.0
[dem]
kn = 2000.0
[[solids.spheres]]
position = [0.025, 0.025, 0.02]
"""


@pytest.fixture
def laden_binary() -> Path:
    return Path(os.environ["LADEN_BINARY"])


@pytest.fixture
def source_dir() -> Path:
    return Path(os.environ["LADEN_SOURCE_DIR"])


def write_case(folder: Path, name: str, text: str) -> Path:
    file = folder / f"{name}.toml"
    file.write_text(textwrap.dedent(text))
    return file


@pytest.fixture
def fall_case(tmp_path) -> Path:
    return write_case(tmp_path, "fall", FALL_CASE)


@pytest.fixture
def leak_case(tmp_path) -> Path:
    return write_case(tmp_path, "leak", LEAK_CASE)


def run_program(laden_binary: Path, *arguments) -> subprocess.CompletedProcess:
    """The laden program itself, for comparison."""
    return subprocess.run([str(laden_binary), *map(str, arguments)], capture_output=True, text=True,
                          env={**os.environ, "OMP_NUM_THREADS": "1"})

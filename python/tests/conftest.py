"""Shared fixtures: the command-line binary, built from this checkout, to compare against."""

from __future__ import annotations

import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]

SMALL_SWEEP = """\
vehicle:
  battery:
    position_m: [0.5, 1.1, 1.9]
road: { kind: sine_squared, height_m: 0.12, count: 2, obstacle_length_m: 10, length_m: 20 }
speed_kmh: [30, 60]
"""


@pytest.fixture(scope="session")
def halfcar_bin() -> pathlib.Path:
    """The `halfcar` binary: HALFCAR_BIN when set (the test script's), else built once with cargo
    in the profile HALFCAR_CARGO_PROFILE names (`release` by default)."""
    given = os.environ.get("HALFCAR_BIN")
    if given:
        # The test script names the binary its Rust tests built: no second build.
        path = pathlib.Path(given)
        assert path.exists(), path
        return path
    profile = os.environ.get("HALFCAR_CARGO_PROFILE", "release")
    subprocess.run(
        ["cargo", "build", "--profile", profile, "--quiet", "-p", "halfcar-cli"],
        cwd=ROOT,
        check=True,
    )
    # Where cargo put it: CARGO_TARGET_DIR when set (relative to the checkout), else target/.
    target = ROOT / os.environ.get("CARGO_TARGET_DIR", "target")
    path = target / profile / "halfcar"
    assert path.exists()
    return path


@pytest.fixture
def small_sweep(tmp_path: pathlib.Path) -> pathlib.Path:
    path = tmp_path / "small.yaml"
    path.write_text(SMALL_SWEEP)
    return path


def run_cli(binary: pathlib.Path, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run([os.fspath(binary), *args], capture_output=True, text=True)

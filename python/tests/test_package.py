"""The package as shipped: its typing stub matches the native module, and the plots render."""

from __future__ import annotations

import pathlib
import subprocess
import sys

import pytest

import halfcar


ALLOWLIST = pathlib.Path(__file__).with_name("stubtest-allowlist.txt")


def test_the_stub_matches_the_native_module():
    result = subprocess.run(
        [sys.executable, "-m", "mypy.stubtest", "halfcar._halfcar", "--allowlist", str(ALLOWLIST)],
        capture_output=True,
        text=True,
    )
    assert result.returncode == 0, result.stdout + result.stderr


def test_the_version_is_the_crates_version():
    assert halfcar.__version__.count(".") == 2


@pytest.fixture(scope="module")
def sweep_results():
    return halfcar.run(
        {
            "road": [
                {"name": "humps", "height_m": 0.12, "count": 2, "obstacle_length_m": 10, "length_m": 20},
                {"name": "waves", "kind": "sine", "amplitude_m": 0.02, "wavelength_m": 5, "length_m": 20},
            ],
            "vehicle": {"battery": {"position_m": [0.1, 1.1, 2.1]}},
            "speed_kmh": [30, 60],
        }
    )


def test_plots_render_to_png(sweep_results, tmp_path):
    pytest.importorskip("matplotlib")
    from halfcar import plot

    sim = halfcar.simulate({"road": {"length_m": 10, "obstacle_length_m": 5, "count": 1}, "speed_kmh": 36})
    figures = {
        "rms": plot.rms_vs_position(sweep_results),
        "optimum": plot.optimum(sweep_results),
        "history": plot.history(sim),
    }
    assert len(figures["rms"].axes) == 2  # one panel per road
    for name, fig in figures.items():
        path = tmp_path / f"{name}.png"
        fig.savefig(path, dpi=60)
        assert path.stat().st_size > 5000


def test_plot_is_an_attribute_of_the_package_once_imported():
    pytest.importorskip("matplotlib")
    code = "import halfcar; print(callable(halfcar.plot.rms_vs_position))"
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert result.stdout.strip() == "True", result.stderr
    with pytest.raises(AttributeError, match="no attribute 'plott'"):
        halfcar.plott  # noqa: B018


def test_results_repr_is_one_short_line(sweep_results):
    text = repr(sweep_results)
    assert text == "Results(12 cases, 0 failed, 4 optima, %.2f s)" % sweep_results.wall_time_s


def test_to_xarray_has_a_dimension_per_swept_key_and_the_cases_values(sweep_results):
    ds = sweep_results.to_xarray()
    assert list(ds.sizes) == ["road.name", "vehicle.battery.position_m", "speed_kmh"]
    assert dict(ds.sizes) == {"road.name": 2, "vehicle.battery.position_m": 3, "speed_kmh": 2}
    for _, row in sweep_results.cases.iterrows():
        value = ds["seat_acc_rms_m_s2"].sel(
            {
                "road.name": row["road.name"],
                "vehicle.battery.position_m": row["vehicle.battery.position_m"],
                "speed_kmh": row["speed_kmh"],
            }
        )
        assert float(value) == row["seat_acc_rms_m_s2"]
    assert set(ds.data_vars) == set(sweep_results.cases.columns) - set(sweep_results.swept_keys)


def test_a_single_case_becomes_a_dataset_of_scalars():
    ds = halfcar.run({"speed_kmh": 40, "road": {"kind": "sine", "length_m": 10}}).to_xarray()
    assert dict(ds.sizes) == {}
    assert float(ds["seat_acc_rms_m_s2"]) > 0

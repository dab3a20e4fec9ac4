"""Hostile input, as a user might hand it over: every attempt is a clean error, never a crash."""

from __future__ import annotations

import pytest

import halfcar


def test_a_dict_that_contains_itself_is_a_config_error():
    config: dict = {}
    config["vehicle"] = config
    with pytest.raises(halfcar.ConfigError, match="contain itself"):
        halfcar.run(config)


def test_a_list_that_contains_itself_is_a_config_error():
    speeds: list = [30]
    speeds.append(speeds)
    with pytest.raises(halfcar.ConfigError, match="levels deep"):
        halfcar.run({"speed_kmh": speeds})


@pytest.mark.parametrize("depth", [100, 10_000])
@pytest.mark.parametrize("kind", ["dict", "list"])
def test_a_config_nested_far_too_deep_is_a_config_error(kind, depth):
    nested: object = 1.0
    for _ in range(depth):
        nested = {"a": nested} if kind == "dict" else [nested]
    with pytest.raises(halfcar.ConfigError, match="levels deep"):
        halfcar.run({"vehicle": nested})


def test_a_million_threads_is_refused_at_once():
    with pytest.raises(ValueError, match="from 1 to 1024"):
        halfcar.run({"speed_kmh": 30, "road": {"length_m": 5, "obstacle_length_m": 5, "count": 1}}, threads=10**6)


def test_the_package_exports_only_its_own_names():
    public = {name for name in dir(halfcar) if not name.startswith("_")}
    assert "Any" not in public
    assert set(halfcar.__all__) - {"__version__"} <= public


ONE_HUMP = {"speed_kmh": 30, "road": {"length_m": 5, "obstacle_length_m": 5, "count": 1}}


@pytest.mark.parametrize("call", ["run", "simulate", "frf", "modes", "equilibrium", "road", "road_profile"])
def test_a_broken_design_group_is_refused_by_every_call_as_the_command_line_refuses_it(call):
    config = dict(ONE_HUMP, design={"variables": {"vehicle.battery.x_m": {"min": 0.0}}, "objectives": ["seat_acc_rms_m_s2"]})
    with pytest.raises(halfcar.ConfigError, match=r"design\.variables"):
        getattr(halfcar, call)(config)

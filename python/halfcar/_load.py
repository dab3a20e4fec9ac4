"""Turning the three accepted forms of a configuration into a validated native study."""

from __future__ import annotations

import os
from typing import Any, Mapping, Union

from . import _halfcar

Config = Union[str, "os.PathLike[str]", Mapping[str, Any]]


def _looks_like_path(text: str) -> bool:
    return "\n" not in text and (os.path.exists(text) or text.endswith((".yaml", ".yml")))


def load(config: Config) -> _halfcar.Study:
    """A path, a YAML string or a dict, through the study layer's loader and validation, as the command line's."""
    if isinstance(config, Mapping):
        return _halfcar.load_dict(dict(config))
    if isinstance(config, os.PathLike):
        return _halfcar.load_path(os.fspath(config))
    if isinstance(config, str):
        if _looks_like_path(config):
            return _halfcar.load_path(config)
        return _halfcar.load_yaml(config)
    raise TypeError(
        f"config must be a path, a YAML string or a dict, not {type(config).__name__}"
    )


def portable(config: Config) -> Union[str, Mapping[str, Any]]:
    """The configuration in a form another machine can load: a file is sent as its text."""
    if isinstance(config, Mapping):
        return dict(config)
    if isinstance(config, os.PathLike) or (isinstance(config, str) and _looks_like_path(config)):
        with open(os.fspath(config), encoding="utf-8") as f:
            return f.read()
    return config

"""halfcar's exceptions: one tree under :class:`HalfcarError`."""

from __future__ import annotations

from typing import Optional


class HalfcarError(Exception):
    """The root of every error halfcar raises."""


class ConfigError(HalfcarError, ValueError):
    """A configuration that cannot run.

    The message names the key path and, for YAML, the line and column; ``path``, ``line`` and
    ``column`` carry them separately (``None`` where unknown).
    """

    def __init__(
        self,
        message: str,
        path: Optional[str] = None,
        line: Optional[int] = None,
        column: Optional[int] = None,
    ) -> None:
        super().__init__(message)
        self.path = path
        self.line = line
        self.column = column


class SimulationError(HalfcarError):
    """A single simulated case failed numerically (``status``: ``diverged``, ``max_steps``, ...).

    In a sweep a failing case is a row with its status instead, never an exception.
    """

    def __init__(self, message: str, status: str) -> None:
        super().__init__(message)
        self.status = status

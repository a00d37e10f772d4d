"""Racelines: optimize one for a track, or evaluate any line's speed profile and lap time, with
the speed profile `slipstream raceline` and `slipstream laptime` use (docs/raceline.md)."""

from dataclasses import dataclass
from typing import Optional

import numpy as np

from . import _core

DEFAULT_VEHICLE = "builtin:dallara-av21"


@dataclass(frozen=True)
class Line:
    """A closed line sampled every `spacing` metres with its speed profile (SI units; the map
    frame; heading is ENU yaw). The arrays have one value per point."""

    s: np.ndarray
    x: np.ndarray
    y: np.ndarray
    heading: np.ndarray
    curvature: np.ndarray
    speed: np.ndarray
    acceleration: np.ndarray
    track_s: np.ndarray  # the centerline arc length beside each point
    track_d: np.ndarray  # the lateral offset from the centerline, > 0 left
    lap_time: float
    length: float
    max_abs_curvature: float
    min_edge_distance: float  # m from the nearest track limit (< 0 outside)
    length_weight: Optional[float] = None  # the blend weight found (optimize only)
    solve_time: Optional[float] = None  # s (optimize only)

    @property
    def points(self) -> np.ndarray:
        """The line's points as an (n, 2) array."""
        return np.column_stack((self.x, self.y))


def optimize(track, *, vehicle=DEFAULT_VEHICLE, objective="lap-time", step=3.0, margin=0.5,
             length_weight=0.0, vehicle_width=None, spacing=1.0, ignore_banking=False,
             friction_exponent=2.0) -> Line:
    """The `slipstream raceline` line: objective "lap-time" (the fastest blend of minimum
    curvature and shortest path) or "min-curvature" (with `length_weight`, one fixed blend)."""
    return Line(**_core.optimize_raceline(
        track, vehicle=vehicle, objective=objective, step=step, margin=margin,
        length_weight=length_weight, vehicle_width=vehicle_width or 0.0, spacing=spacing,
        ignore_banking=ignore_banking, friction_exponent=friction_exponent))


def evaluate(track, points, *, vehicle=DEFAULT_VEHICLE, spacing=1.0, ignore_banking=False,
             friction_exponent=2.0) -> Line:
    """Any closed line ((n, 2) points in driving order, the first not repeated) re-splined every
    `spacing` m with its speed profile, as `slipstream laptime` evaluates it."""
    points = points.points if isinstance(points, Line) else np.asarray(points, dtype=float)
    return Line(**_core.evaluate_line(
        track, points, vehicle=vehicle, spacing=spacing, ignore_banking=ignore_banking,
        friction_exponent=friction_exponent))

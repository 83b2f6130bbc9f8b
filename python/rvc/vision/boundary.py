"""Object boundaries in an organised cloud: contour, side lines and corners."""

from __future__ import annotations

import numpy as np

from rvc import _vision as _v
from rvc._vision import Boundary, Plane
from rvc.vision.cloud import OrganizedCloud

__all__ = ["Boundary", "fit_boundary"]


def fit_boundary(
    cloud: OrganizedCloud,
    mask: np.ndarray,
    *,
    plane: Plane | None = None,
    line_threshold: float = 0.003,
    epsilon: float = 0.03,
    trim: float = 0.15,
    min_points: int = 6,
    close_radius: int = 1,
    max_parallel_deg: float = 20.0,
    seed: int = 0,
) -> Boundary:
    """Boundary of the object in ``mask`` (H, W): the largest outer contour (after a closing of
    radius ``close_radius`` that fills dropouts), lifted to 3D through the cloud (projected on
    ``plane`` if given), simplified to a polygon (tolerance ``epsilon`` times its length), each
    side's middle part (``trim`` dropped at both ends) fitted with a RANSAC 3D line, and
    corners where consecutive sides meet."""
    return _v.fit_boundary(
        cloud.xyz,
        cloud.valid,
        mask,
        plane,
        line_threshold,
        epsilon,
        trim,
        min_points,
        close_radius,
        max_parallel_deg,
        seed,
    )

"""Camera poses: errors between an estimate and the truth.

Conventions (OpenCV's): a :class:`Pose` maps world to camera, ``x_cam = R x_world + t``;
camera x to the right, y down, z forward; pixel centres at integer coordinates. Every
camera function takes its arguments in the order ``(..., K, pose)``.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from rvc._camera import Pose
from rvc.geometry import rotation_error_deg

__all__ = ["PoseErrors", "pose_errors", "rotation_error_deg"]


class PoseErrors(NamedTuple):
    """Rotation error (degrees) and camera-centre error relative to the true camera's distance."""

    rotation_deg: float
    center_relative: float


def pose_errors(estimate: Pose, truth: Pose) -> PoseErrors:
    """The rotation error in degrees and the camera-centre error relative to the distance
    of the true camera from the world origin."""
    d = np.linalg.norm(truth.center)
    center = float(np.linalg.norm(estimate.center - truth.center) / d)
    return PoseErrors(rotation_error_deg(estimate.R, truth.R), center)

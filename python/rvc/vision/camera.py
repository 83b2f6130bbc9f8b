"""Cameras: poses from 2D-3D correspondences (Fiore's linear method, Levenberg-Marquardt
refinement, RANSAC), projection, intrinsics from a chessboard or a 35 mm-equivalent focal
length, and camera placement helpers.

Conventions (OpenCV's): a :class:`Pose` maps world to camera, ``x_cam = R x_world + t``;
camera x to the right, y down, z forward; pixel centres at integer coordinates.
"""

from __future__ import annotations

from typing import Optional, Sequence, Tuple

import numpy as np

from rvc._rvc import InvalidInputError
from rvc._rvc.vision import (
    ChessboardCalibration,
    Intrinsics,
    PnpRansacResult,
    Pose,
    Refinement,
    Similarity,
    align_similarity,
    calibrate_chessboard,
    coplanar,
    detect_markers,
    find_chessboard,
    marker_image,
    pnp_fiore,
    pnp_ransac,
    project,
    refine_pose,
    reprojection_error,
)

__all__ = [
    "Pose", "Refinement", "PnpRansacResult", "Similarity", "ChessboardCalibration",
    "pnp_fiore", "refine_pose", "pnp_ransac", "project", "reprojection_error", "coplanar",
    "align_similarity", "find_chessboard", "calibrate_chessboard",
    "intrinsics_from_35mm", "look_at", "rotation_error_deg", "pose_errors",
    "marker_image", "detect_markers", "marker_corners", "marker_pose",
]

SENSOR_WIDTH_35MM = 36.0  # mm: the long side of a full-frame ("35 mm") sensor


def intrinsics_from_35mm(focal_35mm: float, width: int, height: int) -> Intrinsics:
    """Pinhole intrinsics from an EXIF-style focal length in 35 mm equivalent.

    The long side of the image spans the 36 mm of a full-frame sensor, so
    ``fx = fy = focal_35mm * max(width, height) / 36``; the principal point is the image
    centre ``((width - 1) / 2, (height - 1) / 2)`` in OpenCV's pixel convention.
    """
    f = float(focal_35mm)
    if not np.isfinite(f) or f <= 0:
        raise InvalidInputError(f"focal_35mm={focal_35mm} must be finite and positive")
    if int(width) != width or int(height) != height or width < 1 or height < 1:
        raise InvalidInputError(f"image size {width} x {height} must be positive integers")
    fx = f * max(width, height) / SENSOR_WIDTH_35MM
    return Intrinsics(fx, fx, (width - 1) / 2.0, (height - 1) / 2.0)


def look_at(eye: Sequence[float], target: Sequence[float], up: Sequence[float] = (0.0, 0.0, 1.0)) -> Pose:
    """The world-to-camera pose of a camera at `eye` looking at `target`, image y down and
    the world's `up` pointing up in the image."""
    e = np.asarray(eye, dtype=float)
    g = np.asarray(target, dtype=float)
    u = np.asarray(up, dtype=float)
    if e.shape != (3,) or g.shape != (3,) or u.shape != (3,):
        raise InvalidInputError("eye, target and up must be 3-vectors")
    if not (np.isfinite(e).all() and np.isfinite(g).all() and np.isfinite(u).all()):
        raise InvalidInputError("eye, target and up must be finite")
    z = g - e
    if np.linalg.norm(z) == 0:
        raise InvalidInputError(f"eye and target coincide at {e.tolist()}")
    z /= np.linalg.norm(z)
    x = np.cross(z, u)
    if np.linalg.norm(x) < 1e-9 * max(1.0, np.linalg.norm(u)):
        raise InvalidInputError(f"the viewing direction {z.tolist()} is parallel to up={u.tolist()}")
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    R = np.stack([x, y, z])  # rows: camera axes in world coordinates
    return Pose(R, -R @ e)


def rotation_error_deg(Ra: np.ndarray, Rb: np.ndarray) -> float:
    """Angle in degrees of the rotation Ra^T Rb, from |Ra - Rb|_F = 2 sqrt(2) sin(angle / 2),
    which unlike the arccos of the trace stays accurate for tiny angles."""
    d = np.linalg.norm(np.asarray(Ra, dtype=float) - np.asarray(Rb, dtype=float))
    return float(np.degrees(2.0 * np.arcsin(min(1.0, d / (2.0 * np.sqrt(2.0))))))


def pose_errors(estimate: Pose, truth: Pose) -> Tuple[float, float]:
    """(rotation error in degrees, camera-centre error relative to the distance of the true
    camera from the world origin)."""
    d = np.linalg.norm(truth.center)
    return rotation_error_deg(estimate.R, truth.R), float(np.linalg.norm(estimate.center - truth.center) / d)


def marker_corners(side: float) -> np.ndarray:
    """The 3D corners (4, 3) of a square marker of `side` in its own frame, in the order
    :func:`detect_markers` gives them: x to the right of the marker image, y up, z out of
    the marker towards the viewer, origin at the centre."""
    h = float(side) / 2.0
    return np.array([[-h, h, 0.0], [h, h, 0.0], [h, -h, 0.0], [-h, -h, 0.0]])


def marker_pose(corners: np.ndarray, side: float, K, *, refine: bool = True,
                normal_hint: Optional[Sequence[float]] = None) -> Pose:
    """Marker-to-camera pose from its 4 detected corners (4, 2): Fiore's method on the
    coplanar corners, then Levenberg-Marquardt on their reprojection error.

    A small or distant square has two poses that explain its corners almost equally well
    (the plane tilted either way about the line of sight). With `refine`, the mirrored
    start (the normal reflected about the ray to the marker's centre) is refined too; the
    pose returned is the one with the smaller reprojection error or, given `normal_hint`
    (the direction, in camera coordinates, that the marker's z axis is known to be near,
    e.g. up for markers lying on a table), the one whose normal is closer to it."""
    c = np.asarray(corners, dtype=float).reshape(4, 2)
    X = marker_corners(side)
    pose = pnp_fiore(X, c, K)
    if not refine:
        return pose
    candidates = [refine_pose(X, c, K, pose)]
    best = candidates[0]
    v = best.t / np.linalg.norm(best.t)
    n = best.R[:, 2]
    mirrored = 2.0 * (n @ v) * v - n
    axis = np.cross(n, mirrored)
    s_, c_ = np.linalg.norm(axis), float(np.clip(n @ mirrored, -1.0, 1.0))
    if s_ > 1e-9:
        k = axis / s_
        Kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
        Q = np.eye(3) + s_ * Kx + (1 - c_) * Kx @ Kx  # Rodrigues: n onto its mirror image
        try:
            candidates.append(refine_pose(X, c, K, Pose(Q @ best.R, best.t)))
        except InvalidInputError:  # the mirrored start puts a corner behind the camera
            pass
    if normal_hint is not None:
        h = np.asarray(normal_hint, dtype=float)
        if h.shape != (3,) or not np.isfinite(h).all() or np.linalg.norm(h) == 0:
            raise InvalidInputError(f"normal_hint must be a finite non-zero 3-vector, got {h.tolist()}")
        return max(candidates, key=lambda r: r.R[:, 2] @ h / np.linalg.norm(h)).pose
    return min(candidates, key=lambda r: r.rms_px).pose

"""Vision: RGB-D back-projection, organised meshes, PCA canonical frames, robust plane and
line fitting, object boundaries with corners, cloud/mesh files, 2D image analysis
(:mod:`rvc.vision.morph`, :func:`regionprops`, polynomial size calibration), and cameras:
pose from 2D-3D correspondences (:func:`pnp_fiore`, :func:`pnp_ransac`, :func:`refine_pose`),
rendering of textured models (:mod:`rvc.vision.models`), SIFT matching, chessboard
calibration and the reference-model pipeline (:mod:`rvc.vision.reference`).

Arrays, not objects: a cloud is an (N, 3) array or an organised (H, W, 3) array with a
validity mask; a mesh is vertices (N, 3) and faces (M, 3); an image is (H, W[, C]).
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from typing import List, Optional, Sequence, Tuple, Union

import numpy as np

from rvc._rvc import InvalidInputError
from rvc._rvc import vision as _v
from rvc._rvc.vision import Boundary, Frame, Intrinsics, Line, Plane, detect_sift, label, match_descriptors, render_mesh
from rvc.vision import morph
from rvc.vision.camera import (
    ChessboardCalibration,
    PnpRansacResult,
    Pose,
    Refinement,
    Similarity,
    align_similarity,
    calibrate_chessboard,
    coplanar,
    detect_markers,
    find_chessboard,
    intrinsics_from_35mm,
    look_at,
    marker_corners,
    marker_image,
    marker_pose,
    pnp_fiore,
    pnp_ransac,
    pose_errors,
    project,
    refine_pose,
    reprojection_error,
    rotation_error_deg,
)
from rvc.vision.regions import PolynomialCalibration, fit_calibration, regionprops, to_skimage

__all__ = [
    "Intrinsics", "OrganizedCloud", "Mesh", "Frame", "Plane", "Line", "Boundary",
    "as_intrinsics", "cloud_from_depth", "mesh_from_organized", "canonical_frame", "canonicalize",
    "fit_plane", "fit_planes", "fit_line", "fit_boundary", "intersect_lines", "label",
    "read_cloud", "write_cloud", "read_mesh", "write_mesh",
    "morph", "regionprops", "to_skimage", "PolynomialCalibration", "fit_calibration",
    "Pose", "Refinement", "PnpRansacResult", "Similarity", "ChessboardCalibration",
    "pnp_fiore", "refine_pose", "pnp_ransac", "project", "reprojection_error", "coplanar", "align_similarity",
    "find_chessboard", "calibrate_chessboard", "intrinsics_from_35mm", "look_at", "rotation_error_deg",
    "pose_errors", "render_mesh", "detect_sift", "match_descriptors",
    "marker_image", "detect_markers", "marker_corners", "marker_pose",
]

IntrinsicsLike = Union[Intrinsics, np.ndarray, Sequence[Sequence[float]]]


def as_intrinsics(K: IntrinsicsLike) -> Intrinsics:
    """An :class:`Intrinsics` from itself or a 3 x 3 camera matrix (zero skew)."""
    if isinstance(K, Intrinsics):
        return K
    try:
        M = np.asarray(K, dtype=float)
    except (TypeError, ValueError) as e:
        raise InvalidInputError(f"K must be an Intrinsics or a 3 x 3 matrix: {e}") from None
    if M.shape != (3, 3):
        raise InvalidInputError(f"K must be an Intrinsics or a 3 x 3 matrix, got shape {M.shape}")
    if not np.allclose(M[2], [0, 0, 1]) or M[0, 1] != 0 or M[1, 0] != 0:
        raise InvalidInputError(f"K must be [[fx, 0, cx], [0, fy, cy], [0, 0, 1]], got {M.tolist()}")
    return Intrinsics(M[0, 0], M[1, 1], M[0, 2], M[1, 2])


@dataclass
class OrganizedCloud:
    """A back-projected depth image.

    xyz: (H, W, 3) float32 camera coordinates (metres), NaN where invalid; valid: (H, W)
    bool; rgb: (H, W, 3) uint8 or None; K: the intrinsics used.
    """

    xyz: np.ndarray
    valid: np.ndarray
    rgb: Optional[np.ndarray]
    K: Intrinsics
    count: int

    @property
    def shape(self) -> Tuple[int, int]:
        return self.valid.shape

    def valid_points(self) -> Tuple[np.ndarray, np.ndarray]:
        """(points (N, 3) float64, pixel indices (N,) as v * W + u), in row-major pixel order."""
        return _v.gather_valid(self.xyz, self.valid)

    @property
    def points(self) -> np.ndarray:
        """The valid points, (N, 3) float64."""
        return self.valid_points()[0]

    @property
    def colors(self) -> Optional[np.ndarray]:
        """Colours of the valid points, (N, 3) uint8, or None."""
        return None if self.rgb is None else self.rgb[self.valid]

    def select(self, mask: np.ndarray) -> np.ndarray:
        """Points (N, 3) float64 of the valid pixels where ``mask`` (H, W) is set."""
        mask = np.asarray(mask)
        if mask.shape != self.valid.shape:
            raise InvalidInputError(f"mask has shape {mask.shape}, the cloud is {self.valid.shape}")
        return self.xyz[self.valid & (mask != 0)].astype(np.float64)


@dataclass
class Mesh:
    """vertices (N, 3) float32, faces (M, 3) int32 (counter-clockwise seen from the camera),
    colors (N, 3) uint8 or None, pixel (N,) int64: the pixel index of each vertex (or None)."""

    vertices: np.ndarray
    faces: np.ndarray
    colors: Optional[np.ndarray] = None
    pixel: Optional[np.ndarray] = None

    def normals(self) -> np.ndarray:
        """Unit face normals (M, 3)."""
        v = self.vertices.astype(np.float64)
        a, b, c = v[self.faces[:, 0]], v[self.faces[:, 1]], v[self.faces[:, 2]]
        n = np.cross(b - a, c - a)
        return n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300)


def cloud_from_depth(
    depth: np.ndarray,
    K: IntrinsicsLike,
    *,
    zmin: float = 0.0,
    zmax: float = np.inf,
    rgb: Optional[np.ndarray] = None,
    depth_scale: Optional[float] = None,
) -> OrganizedCloud:
    """Back-project a depth image: x = (u - cx) z / fx, y = (v - cy) z / fy, z = depth * scale.

    ``depth`` is (H, W): float metres, or uint16 millimetres (``depth_scale`` defaults to
    0.001 for uint16 and 1 otherwise). Pixels with z <= 0, NaN, or z outside [zmin, zmax]
    are invalid. ``rgb`` (H, W, 3) uint8 is carried along for colours.
    """
    Ki = as_intrinsics(K)
    d = np.asarray(depth)
    if depth_scale is None:
        depth_scale = 0.001 if d.dtype == np.uint16 else 1.0
    if rgb is not None:
        rgb = np.asarray(rgb)
        if rgb.shape != d.shape + (3,):
            raise InvalidInputError(f"rgb must have shape {d.shape + (3,)}, got {rgb.shape}")
        if rgb.dtype != np.uint8:
            raise InvalidInputError(f"rgb must be uint8, got dtype {rgb.dtype}")
    xyz, valid, count = _v.back_project(d, Ki, float(zmin), float(zmax), float(depth_scale))
    return OrganizedCloud(xyz, valid, rgb, Ki, count)


def mesh_from_organized(
    cloud: OrganizedCloud, *, max_edge: Optional[float] = None, max_depth_jump: float = 0.05
) -> Mesh:
    """Triangulate an organised cloud: each 2 x 2 pixel cell with four valid corners gives two
    triangles, with three valid corners one; no face touches an invalid pixel.

    A triangle is dropped when an edge is longer than ``max_edge`` (metres, None: no limit)
    or its depth jump exceeds ``max_depth_jump`` times the nearer depth (an occlusion edge).
    Vertices are the valid pixels in row-major order.
    """
    v, f, pix = _v.mesh_from_organized(cloud.xyz, cloud.valid, 0.0 if max_edge is None else float(max_edge),
                                       float(max_depth_jump))
    colors = None if cloud.rgb is None else cloud.rgb.reshape(-1, 3)[pix]
    return Mesh(v, f, colors, pix)


def canonical_frame(points: np.ndarray) -> Frame:
    """Centroid, principal axes (columns, by decreasing variance, right-handed) and covariance
    eigenvalues of (N, 3) points, in double precision.

    The first two axes point towards the heavier tail (positive third central moment), the
    third is their cross product; so the same shape under any rigid motion gets the same
    canonical pose. Where the skewness along an axis vanishes (a symmetric shape) the farthest
    point along it decides. Needs >= 3 finite points spanning at least a plane.
    """
    return _v.canonical_frame(points)


def canonicalize(points: np.ndarray) -> Tuple[np.ndarray, Frame]:
    """Points in their canonical frame, (axes^T (p - centroid)), and the frame."""
    p = np.asarray(points, dtype=np.float64)
    f = _v.canonical_frame(p)
    return (p - f.centroid) @ f.axes, f


def fit_plane(points: np.ndarray, *, threshold: float, max_iterations: int = 1000, seed: int = 0,
              probability: float = 0.999, refine_iterations: int = 5, backend: str = "rvc") -> Plane:
    """RANSAC plane (3-point hypotheses, adaptive stopping) refined by total least squares on
    the inliers, re-selected until stable. Deterministic for a given ``seed``.

    ``backend="pcl"`` draws the hypotheses with PCL's SACSegmentation (which uses its own
    fixed seed) before the same refinement. The normal faces the origin (d >= 0).
    """
    return _v.fit_plane(points, threshold=threshold, max_iterations=max_iterations, seed=seed,
                        probability=probability, refine_iterations=refine_iterations, backend=backend)


def fit_planes(points: np.ndarray, count: int, *, threshold: float, min_inliers: int = 100,
               max_iterations: int = 1000, seed: int = 0, probability: float = 0.999,
               refine_iterations: int = 5) -> List[Plane]:
    """Repeated extraction: the largest plane, then the largest of what remains, ... (at most
    ``count``, each with at least ``min_inliers``); inliers index the original points."""
    return _v.fit_planes(points, count, threshold=threshold, min_inliers=min_inliers,
                         max_iterations=max_iterations, seed=seed, probability=probability,
                         refine_iterations=refine_iterations)


def fit_line(points: np.ndarray, *, threshold: float, max_iterations: int = 1000, seed: int = 0,
             probability: float = 0.999, refine_iterations: int = 5) -> Line:
    """RANSAC 3D line (2-point hypotheses) refined to the principal axis of its inliers."""
    return _v.fit_line(points, threshold=threshold, max_iterations=max_iterations, seed=seed,
                       probability=probability, refine_iterations=refine_iterations)


def intersect_lines(a: Line, b: Line, max_parallel_deg: float = 20.0) -> Optional[np.ndarray]:
    """The point nearest both lines (midpoint of the common perpendicular), None if near parallel."""
    return _v.intersect_lines(a, b, max_parallel_deg)


def fit_boundary(cloud: OrganizedCloud, mask: np.ndarray, *, plane: Optional[Plane] = None,
                 line_threshold: float = 0.003, epsilon: float = 0.03, trim: float = 0.15,
                 min_points: int = 6, close_radius: int = 1, max_parallel_deg: float = 20.0,
                 seed: int = 0) -> Boundary:
    """Boundary of the object in ``mask`` (H, W): the largest outer contour (after a closing of
    radius ``close_radius`` that fills dropouts), lifted to 3D through the cloud (projected on
    ``plane`` if given), simplified to a polygon (tolerance ``epsilon`` times its length), each
    side's middle part (``trim`` dropped at both ends) fitted with a RANSAC 3D line, and
    corners where consecutive sides meet."""
    return _v.fit_boundary(cloud.xyz, cloud.valid, mask, plane, line_threshold, epsilon, trim, min_points,
                           close_radius, max_parallel_deg, seed)


def _path(path: Union[str, os.PathLike]) -> str:
    return os.fspath(path)


def write_cloud(path: Union[str, os.PathLike], points: np.ndarray, colors: Optional[np.ndarray] = None, *,
                binary: bool = True) -> None:
    """Write (N, 3) points (and (N, 3) uint8 or [0, 1] float colours) as .ply or .pcd, through PCL."""
    _v.write_cloud(_path(path), points, colors, binary)


def read_cloud(path: Union[str, os.PathLike]) -> Tuple[np.ndarray, Optional[np.ndarray]]:
    """(points (N, 3) float32, colours (N, 3) uint8 or None) from a .ply or .pcd file."""
    return _v.read_cloud(_path(path))


def write_mesh(path: Union[str, os.PathLike], mesh: Mesh, *, binary: bool = True) -> None:
    """Write a mesh as .ply (binary or ASCII, with vertex colours) or .obj (ASCII), through PCL."""
    _v.write_mesh(_path(path), mesh.vertices, mesh.faces, mesh.colors, binary)


def read_mesh(path: Union[str, os.PathLike]) -> Mesh:
    """A mesh from .ply or .obj (polygons fanned into triangles)."""
    v, f, c = _v.read_mesh(_path(path))
    return Mesh(v, f, c)

"""The 3D analysis pipeline of an RGB-D frame: table plane, object masks, each object's
cloud, main orientation (3D line fitting and PCA), top-face plane, boundary lines and corners.

Every step is a public rvc.vision call; this module only chains them with parameters.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from rvc._repr import short_repr
from rvc.errors import InvalidInputError
from rvc.vision import (
    Boundary,
    Frame,
    IntrinsicsLike,
    Line,
    OrganizedCloud,
    Plane,
    canonical_frame,
    cloud_from_depth,
    fit_boundary,
    fit_plane,
    label,
)


@dataclass
class PipelineParams:
    """Thresholds of :func:`analyze` (metres and pixels)."""

    zmin: float = 0.2
    zmax: float = 2.0
    table_threshold: float = 0.006  # RANSAC inlier distance of the table plane
    min_height: float = 0.012  # above the table: object
    min_saturation: float = 0.0  # colour test on the RGB image (0: range only)
    min_area: int = 400  # pixels of an object's mask
    face_threshold: float = 0.004  # inlier distance of the top face plane
    line_threshold: float = 0.003  # inlier distance of the boundary lines
    epsilon: float = 0.03  # polygon tolerance (fraction of the contour length)
    seed: int = 0


@short_repr
@dataclass
class ObjectAnalysis:
    """One object: its 2D mask, cloud, top face and boundary, in camera coordinates."""

    label: int
    mask: np.ndarray  # (H, W) bool, the object's pixels
    points: np.ndarray  # (N, 3) its valid points
    face: Plane  # plane of the top face (inliers index its points)
    face_mask: np.ndarray  # (H, W) bool, the top face's pixels
    frame: Frame  # PCA of the top face's points
    boundary: Boundary  # contour, side lines, corners of the top face
    main_line: Line | None  # the longest boundary side: main orientation by line fitting
    height: float  # top face above the table (at its centroid)

    @property
    def corners(self) -> np.ndarray:
        return self.boundary.corners

    @property
    def main_axis_pca(self) -> np.ndarray:
        return self.frame.axes[:, 0]

    @property
    def main_axis_line(self) -> np.ndarray | None:
        return None if self.main_line is None else self.main_line.direction


@short_repr
@dataclass
class SceneAnalysis:
    cloud: OrganizedCloud
    table: Plane
    height: np.ndarray  # (H, W) signed height above the table (NaN where invalid)
    mask: np.ndarray  # (H, W) bool, every object pixel
    labels: np.ndarray  # (H, W) int32 components of `mask` (0: background)
    objects: list[ObjectAnalysis] = field(default_factory=list)


def saturation(rgb: np.ndarray) -> np.ndarray:
    """HSV saturation (max - min) / max of an (H, W, 3) uint8 image, in [0, 1]."""
    c = rgb.astype(np.float32)
    hi, lo = c.max(axis=2), c.min(axis=2)
    return np.where(hi > 0, (hi - lo) / np.maximum(hi, 1), 0.0)


def analyze(
    rgb: np.ndarray | None, depth: np.ndarray, K: IntrinsicsLike, params: PipelineParams | None = None
) -> SceneAnalysis:
    """Run the pipeline on one RGB-D frame (depth in metres, or uint16 millimetres)."""
    p = params or PipelineParams()
    cloud = cloud_from_depth(depth, K, zmin=p.zmin, zmax=p.zmax, rgb=rgb)
    if cloud.count < 3:
        raise InvalidInputError(f"the depth image has {cloud.count} valid pixels in [{p.zmin}, {p.zmax}] m")
    points, pixels = cloud.valid_points()
    table = fit_plane(points, threshold=p.table_threshold, seed=p.seed)
    H, W = cloud.shape
    height = np.full(H * W, np.nan)
    height[pixels] = table.distance(points)
    height = height.reshape(H, W)
    with np.errstate(invalid="ignore"):
        mask = cloud.valid & (height > p.min_height)
    if rgb is not None and p.min_saturation > 0:
        mask &= saturation(rgb) >= p.min_saturation
    found = label(mask, 8)
    labels, count = found.labels, found.count
    result = SceneAnalysis(cloud, table, height, mask, labels)
    areas = np.bincount(labels.ravel(), minlength=count + 1)
    for k in range(1, count + 1):
        if areas[k] < p.min_area:
            continue
        for face_mask in top_faces(cloud, labels == k, table, p):
            obj = analyze_face(cloud, labels == k, face_mask, table, p)
            if obj is not None:
                obj.label = k
                result.objects.append(obj)
    return result


def top_faces(
    cloud: OrganizedCloud,
    mask: np.ndarray,
    table: Plane,
    params: PipelineParams | None = None,
    *,
    max_planes: int = 8,
    max_tilt_deg: float = 10.0,
) -> list[np.ndarray]:
    """Masks of the faces parallel to the table in ``mask`` (several touching objects give one
    component but one face each): planes are extracted one after another; those within
    ``max_tilt_deg`` of the table's orientation are split into connected parts of at least
    ``min_area`` pixels, the others (side faces) are set aside."""
    p = params or PipelineParams()
    H, W = cloud.shape
    remaining = cloud.valid & mask
    faces = []
    for i in range(max_planes):
        flat = np.flatnonzero(remaining.ravel())
        if len(flat) < p.min_area:
            break
        pts = cloud.xyz.reshape(-1, 3)[flat].astype(np.float64)
        plane = fit_plane(pts, threshold=p.face_threshold, seed=p.seed + i)
        inl = np.zeros(H * W, bool)
        inl[flat[plane.inliers]] = True
        inl = inl.reshape(H, W)
        remaining &= ~inl
        if len(plane.inliers) < p.min_area:
            break
        if axis_angle_deg(plane.normal, table.normal) > max_tilt_deg:
            continue
        found = label(inl, 8)
        parts, n = found.labels, found.count
        sizes = np.bincount(parts.ravel(), minlength=n + 1)
        faces.extend(parts == j for j in range(1, n + 1) if sizes[j] >= p.min_area)
    return faces


def analyze_face(
    cloud: OrganizedCloud, mask: np.ndarray, face_mask: np.ndarray, table: Plane, params: PipelineParams | None = None
) -> ObjectAnalysis | None:
    """Plane, PCA, boundary lines and corners of one top face (``face_mask``) of the object in ``mask``."""
    p = params or PipelineParams()
    points = cloud.xyz[cloud.valid & mask].astype(np.float64)
    face_points = cloud.xyz[face_mask & cloud.valid].astype(np.float64)
    if len(face_points) < 10:
        return None
    face = fit_plane(face_points, threshold=p.face_threshold, seed=p.seed)
    frame = canonical_frame(face_points)
    boundary = fit_boundary(
        cloud, face_mask, plane=face, line_threshold=p.line_threshold, epsilon=p.epsilon, seed=p.seed
    )
    main = max(boundary.lines, key=lambda ln: ln.s_max - ln.s_min) if boundary.lines else None
    return ObjectAnalysis(
        0, mask, points, face, face_mask, frame, boundary, main, float(table.distance(frame.centroid[None])[0])
    )


def analyze_object(
    cloud: OrganizedCloud, mask: np.ndarray, table: Plane, params: PipelineParams | None = None
) -> ObjectAnalysis | None:
    """The object in ``mask`` analysed through its largest top face; None if it has none."""
    faces = top_faces(cloud, mask, table, params)
    if not faces:
        return None
    return analyze_face(cloud, mask, max(faces, key=lambda f: int(f.sum())), table, params)


def axis_angle_deg(a: np.ndarray, b: np.ndarray) -> float:
    """Angle between two lines (directions up to sign), degrees."""
    a = np.asarray(a, float) / np.linalg.norm(a)
    b = np.asarray(b, float) / np.linalg.norm(b)
    return float(np.degrees(np.arccos(min(1.0, abs(float(a @ b))))))


def analyze_many(
    frames, K: IntrinsicsLike, params: PipelineParams | None = None, *, client=None, progress=True, stream=None
) -> list[SceneAnalysis]:
    """:func:`analyze` of many RGB-D frames of one camera, in their order. `frames` holds
    (rgb or None, depth) pairs or objects with ``.rgb`` and ``.depth``.

    With `client` (a ``dask.distributed.Client``, install ``rvc[dask]``) every frame is
    one task (:func:`rvc.batch.run_many`): its rgb and depth go out (7 bytes per pixel
    with float32 depth), the SceneAnalysis comes back (its cloud, height and masks: 13.4 MB
    for a 640 x 480 frame, 44 bytes per pixel); the results equal the serial run's."""
    from rvc.batch import run_many
    from rvc.progress import track

    pairs = []
    for k, f in enumerate(frames):
        if hasattr(f, "depth"):
            pairs.append((getattr(f, "rgb", None), f.depth))
        elif isinstance(f, (tuple, list)) and len(f) == 2:
            pairs.append((f[0], f[1]))
        else:
            raise InvalidInputError(f"frames[{k}] must be an (rgb, depth) pair or have .rgb and .depth")
    with track(progress, len(pairs), "rvc analyze frames", stream) as bar:
        return run_many(
            analyze,
            [(rgb, depth, K, params) for rgb, depth in pairs],
            client=client,
            done=lambda i: bar.update(f"frame {i}"),
        )

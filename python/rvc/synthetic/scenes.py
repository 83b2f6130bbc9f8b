"""Synthetic RGB-D frames of boxes and books on a table, with exact ground truth.

A pinhole camera (OpenCV axes: x right, y down, z forward) looks at a table whose top is the
rectangle ``|x| <= w/2, |y| <= h/2`` at world ``z = 0`` (a 3 cm slab under it). Outside the table,
rays hit a floor at ``z = -0.75``. Boxes rest on the table and rotate about world ``z`` only.
Every pixel is ray cast in one vectorised pass (slab method per object), so a 640x480 frame with a
handful of objects renders in a fraction of a second.

Conventions
-----------
* Depth is the camera-frame ``z`` of the hit point (not the ray length), so the back-projection
  ``x = (u - cx) z / fx, y = (v - cy) z / fy`` reproduces the hit point; ``u`` is the column,
  ``v`` the row, pixel centres lie at integer coordinates.
* Labels: ``-1`` nothing or floor, ``0`` table, ``i + 1`` for ``scene.boxes[i]``.
* Box corners: bottom face first, then top face, each counter-clockwise seen from above (+z),
  starting at local ``(+lx/2, +ly/2)``: ``(+,+), (-,+), (-,-), (+,-)``.

The module depends on numpy and the standard library only.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from rvc._repr import short_repr
from rvc.geometry import inverse_transform, look_at, rot_z
from rvc.synthetic._polygons import separated

__all__ = [
    "FLOOR_Z",
    "TABLE_THICKNESS",
    "Box",
    "Camera",
    "RGBDFrame",
    "Scene",
    "backproject",
    "tabletop_scene",
]

TABLE_THICKNESS = 0.03  # metres of table slab under the top surface z = 0
FLOOR_Z = -0.75  # world z of the floor
EDGE_JUMP = 0.02  # depth step (metres) between 4-neighbours that counts as a discontinuity

_TABLE_COLOR = np.array([0.80, 0.74, 0.64])  # light wood
_BOX_PALETTE = np.array(
    [
        [0.85, 0.15, 0.12],  # red
        [0.10, 0.55, 0.20],  # green
        [0.12, 0.28, 0.80],  # blue
        [0.95, 0.55, 0.05],  # orange
        [0.55, 0.15, 0.65],  # purple
        [0.05, 0.60, 0.65],  # teal
    ]
)
_BOOK_PALETTE = np.array(
    [
        [0.10, 0.20, 0.55],  # navy
        [0.65, 0.08, 0.10],  # deep red
        [0.08, 0.42, 0.22],  # dark green
        [0.90, 0.45, 0.05],  # orange
    ]
)
_LOCAL_SIGNS = np.array([[1.0, 1.0], [-1.0, 1.0], [-1.0, -1.0], [1.0, -1.0]])  # CCW from (+, +)


def _frozen_array(value: object, shape: tuple[int, ...], name: str) -> np.ndarray:
    """A read-only float64 copy of ``value`` with the given shape."""
    arr = np.array(value, dtype=float)
    if arr.shape != shape:
        raise ValueError(f"{name} must have shape {shape}, got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite")
    arr.setflags(write=False)
    return arr


@short_repr
@dataclass(frozen=True, eq=False)
class Box:
    """An axis-aligned-in-z box (or book-like slab).

    Parameters
    ----------
    center : numpy.ndarray
        (3,) world coordinates of the box centre in metres. A box resting on the table has
        ``center[2] = size[2] / 2``.
    size : numpy.ndarray
        (3,) full side lengths ``(lx, ly, lz)`` along the box's own x, y, z axes.
    yaw : float
        Rotation about world z in radians; the box's z axis is world z.
    color : numpy.ndarray
        (3,) RGB in [0, 1].
    name : str
        A label for the box; it also seeds the texture pattern of textured boxes.
    textured : bool
        Draw book-like dark "text" lines on the top face.
    """

    center: np.ndarray
    size: np.ndarray
    yaw: float
    color: np.ndarray
    name: str = "box"
    textured: bool = False

    def __post_init__(self) -> None:
        object.__setattr__(self, "center", _frozen_array(self.center, (3,), "center"))
        object.__setattr__(self, "size", _frozen_array(self.size, (3,), "size"))
        object.__setattr__(self, "color", _frozen_array(self.color, (3,), "color"))
        object.__setattr__(self, "yaw", float(self.yaw))
        if np.any(self.size <= 0):
            raise ValueError("size must be positive")
        if np.any(self.color < 0) or np.any(self.color > 1):
            raise ValueError("color must lie in [0, 1]")

    def rotation(self) -> np.ndarray:
        """Box-to-world rotation (3, 3): a rotation by ``yaw`` about world z."""
        return rot_z(self.yaw)

    def to_local(self, p_world: np.ndarray) -> np.ndarray:
        """World points (..., 3) in box coordinates (origin at the centre)."""
        return (np.asarray(p_world, dtype=float) - self.center) @ self.rotation()

    def corners(self) -> np.ndarray:
        """The 8 corners (8, 3) in world coordinates.

        Rows 0-3 are the bottom face, rows 4-7 the top face; each face lists local
        ``(+lx/2, +ly/2), (-lx/2, +ly/2), (-lx/2, -ly/2), (+lx/2, -ly/2)``, which is
        counter-clockwise seen from above (+z).
        """
        half = self.size / 2
        xy = _LOCAL_SIGNS * half[:2]
        local = np.vstack([np.column_stack([xy, np.full(4, -half[2])]), np.column_stack([xy, np.full(4, half[2])])])
        return local @ self.rotation().T + self.center

    def top_corners(self) -> np.ndarray:
        """The 4 corners (4, 3) of the top face, counter-clockwise seen from above (+z).

        The first corner is local ``(+lx/2, +ly/2, +lz/2)``, then ``(-, +)``, ``(-, -)``, ``(+, -)``.
        """
        return self.corners()[4:]

    def main_axis(self) -> np.ndarray:
        """Unit world direction (3,) of the longer horizontal side (local x when ``lx >= ly``).

        The sign is that of the corresponding column of :meth:`rotation`; as a line direction
        it is defined up to sign.
        """
        axis = 0 if self.size[0] >= self.size[1] else 1
        return self.rotation()[:, axis].copy()


@short_repr
@dataclass(frozen=True, eq=False)
class Camera:
    """A pinhole camera without distortion.

    Parameters
    ----------
    fx, fy, cx, cy : float
        Intrinsics in pixels; ``u = fx x / z + cx`` (column), ``v = fy y / z + cy`` (row).
    width, height : int
        Image size in pixels.
    T_world_cam : numpy.ndarray
        (4, 4) camera-to-world transform; camera axes follow OpenCV (x right, y down, z forward).
    """

    fx: float
    fy: float
    cx: float
    cy: float
    width: int
    height: int
    T_world_cam: np.ndarray

    def __post_init__(self) -> None:
        for name in ("fx", "fy", "cx", "cy"):
            object.__setattr__(self, name, float(getattr(self, name)))
        object.__setattr__(self, "width", int(self.width))
        object.__setattr__(self, "height", int(self.height))
        if self.fx <= 0 or self.fy <= 0 or self.width <= 0 or self.height <= 0:
            raise ValueError("focal lengths and image size must be positive")
        T = _frozen_array(self.T_world_cam, (4, 4), "T_world_cam")
        R = T[:3, :3]
        if not np.allclose(R.T @ R, np.eye(3), atol=1e-9) or np.linalg.det(R) < 0:
            raise ValueError("T_world_cam must hold a rotation")
        object.__setattr__(self, "T_world_cam", T)

    def K(self) -> np.ndarray:
        """The intrinsic matrix (3, 3)."""
        return np.array([[self.fx, 0.0, self.cx], [0.0, self.fy, self.cy], [0.0, 0.0, 1.0]])

    @property
    def position(self) -> np.ndarray:
        """Optical centre (3,) in world coordinates."""
        return self.T_world_cam[:3, 3].copy()

    def to_camera(self, p_world: np.ndarray) -> np.ndarray:
        """World points (..., 3) in camera coordinates (..., 3)."""
        R, t = self.T_world_cam[:3, :3], self.T_world_cam[:3, 3]
        return (np.asarray(p_world, dtype=float) - t) @ R

    def to_world(self, p_cam: np.ndarray) -> np.ndarray:
        """Camera points (..., 3) in world coordinates (..., 3)."""
        R, t = self.T_world_cam[:3, :3], self.T_world_cam[:3, 3]
        return np.asarray(p_cam, dtype=float) @ R.T + t

    def project(self, p_world: np.ndarray) -> np.ndarray:
        """Pixel coordinates (..., 2) as ``(u, v)`` = (column, row) of world points (..., 3).

        Points at or behind the optical centre give non-finite coordinates.
        """
        pc = self.to_camera(p_world)
        with np.errstate(divide="ignore", invalid="ignore"):
            z = np.where(pc[..., 2] > 0, pc[..., 2], np.nan)
            u = self.fx * pc[..., 0] / z + self.cx
            v = self.fy * pc[..., 1] / z + self.cy
        return np.stack([u, v], axis=-1)

    @staticmethod
    def looking_at(
        eye: Sequence[float] | np.ndarray,
        target: Sequence[float] | np.ndarray,
        *,
        fx: float = 525.0,
        fy: float = 525.0,
        width: int = 640,
        height: int = 480,
        cx: float | None = None,
        cy: float | None = None,
        up: Sequence[float] | np.ndarray = (0.0, 0.0, 1.0),
    ) -> Camera:
        """A camera at ``eye`` whose optical axis passes through ``target``: its
        ``T_world_cam`` is the inverse of :func:`rvc.geometry.look_at`.

        Parameters
        ----------
        eye, target : array_like
            (3,) world positions of the optical centre and of the point imaged at ``(cx, cy)``.
        fx, fy : float
            Focal lengths in pixels.
        width, height : int
            Image size in pixels.
        cx, cy : float, optional
            Principal point; defaults to the image centre ``((width - 1) / 2, (height - 1) / 2)``.
        up : array_like
            World direction that appears upwards (towards smaller ``v``) in the image.

        Returns
        -------
        Camera

        Raises
        ------
        rvc.InvalidInputError
            If ``eye == target`` or the viewing direction is parallel to ``up``.
        """
        T = inverse_transform(look_at(eye, target, up))
        cx = (width - 1) / 2 if cx is None else cx
        cy = (height - 1) / 2 if cy is None else cy
        return Camera(fx, fy, cx, cy, width, height, T)


@short_repr
@dataclass(frozen=True, eq=False)
class Scene:
    """Boxes on a table seen by a camera.

    Parameters
    ----------
    boxes : tuple of Box
        The objects; ``boxes[i]`` gets label ``i + 1``.
    camera : Camera
        The viewing camera.
    table_size : tuple of float
        ``(w, h)``: the table top is ``|x| <= w/2, |y| <= h/2`` at ``z = 0``, over a slab of
        thickness :data:`TABLE_THICKNESS`. Beyond it, rays reach the floor at :data:`FLOOR_Z`.
    table_color : numpy.ndarray
        (3,) RGB in [0, 1] of the table.
    """

    boxes: tuple[Box, ...]
    camera: Camera
    table_size: tuple[float, float] = (1.2, 0.8)
    table_color: np.ndarray = field(default_factory=lambda: _TABLE_COLOR.copy())

    def __post_init__(self) -> None:
        object.__setattr__(self, "boxes", tuple(self.boxes))
        w, h = (float(s) for s in self.table_size)
        if w <= 0 or h <= 0:
            raise ValueError("table_size must be positive")
        object.__setattr__(self, "table_size", (w, h))
        object.__setattr__(self, "table_color", _frozen_array(self.table_color, (3,), "table_color"))

    def table_box(self) -> Box:
        """The table slab as a :class:`Box` (top face at ``z = 0``)."""
        w, h = self.table_size
        return Box((0.0, 0.0, -TABLE_THICKNESS / 2), (w, h, TABLE_THICKNESS), 0.0, self.table_color, "table")


@short_repr
@dataclass(eq=False)
class RGBDFrame:
    """A rendered frame.

    Attributes
    ----------
    rgb : numpy.ndarray
        (H, W, 3) uint8 colour image.
    depth : numpy.ndarray
        (H, W) float32 camera-frame z in metres, 0 where invalid.
    labels : numpy.ndarray
        (H, W) int32 noise-free object id: -1 nothing or floor, 0 table, ``i + 1`` for
        ``scene.boxes[i]``. Not affected by dropout.
    valid : numpy.ndarray
        (H, W) bool, ``depth > 0``.
    scene : Scene
        The rendered scene.
    normals : numpy.ndarray, optional
        (H, W, 3) noise-free unit world normals of the surfaces hit, 0 where nothing was hit.
    """

    rgb: np.ndarray
    depth: np.ndarray
    labels: np.ndarray
    valid: np.ndarray
    scene: Scene
    normals: np.ndarray | None = None

    def depth_mm(self) -> np.ndarray:
        """Depth as (H, W) uint16 millimetres, rounded, 0 where invalid (saturated at 65535)."""
        mm = np.round(np.where(self.valid, self.depth.astype(np.float64), 0.0) * 1000.0)
        return np.clip(mm, 0, np.iinfo(np.uint16).max).astype(np.uint16)


def backproject(depth: np.ndarray, camera: Camera) -> np.ndarray:
    """Camera-frame points (H, W, 3) of a depth image (H, W); pixels with depth 0 give 0.

    ``x = (u - cx) z / fx``, ``y = (v - cy) z / fy``, with ``u`` the column and ``v`` the row.
    """
    z = np.asarray(depth, dtype=np.float64)
    h, w = z.shape
    u = np.arange(w, dtype=np.float64)[None, :]
    v = np.arange(h, dtype=np.float64)[:, None]
    return np.stack([(u - camera.cx) * z / camera.fx, (v - camera.cy) * z / camera.fy, z], axis=-1)


# --------------------------------------------------------------------------------------------- scenes


def _footprint(center: np.ndarray, size: np.ndarray, yaw: float) -> np.ndarray:
    """Corners (4, 2) of a box's footprint on the table."""
    return (_LOCAL_SIGNS * (np.asarray(size[:2]) / 2)) @ rot_z(yaw)[:2, :2].T + np.asarray(center[:2])


def _place(
    rng: np.random.Generator,
    size: np.ndarray,
    placed: list[np.ndarray],
    region: tuple[float, float],
    gap: float,
    center_range: tuple[float, float] | None = None,
) -> tuple[np.ndarray, float] | None:
    """A random centre and yaw whose footprint lies in ``|x| <= region[0], |y| <= region[1]``."""
    cr = region if center_range is None else center_range
    for _ in range(200):
        yaw = float(rng.uniform(-np.pi, np.pi))
        c = np.array([rng.uniform(-cr[0], cr[0]), rng.uniform(-cr[1], cr[1]), size[2] / 2])
        fp = _footprint(c, size, yaw)
        if np.any(np.abs(fp[:, 0]) > region[0]) or np.any(np.abs(fp[:, 1]) > region[1]):
            continue
        if all(separated(fp, other, gap) for other in placed):
            return c, yaw
    return None


def _sample_objects(rng: np.random.Generator, kind: str) -> list[Box] | None:
    region = (0.34, 0.24)
    boxes: list[Box] = []
    placed: list[np.ndarray] = []
    if kind == "boxes":
        colors = rng.permutation(len(_BOX_PALETTE))[:3]
        for k, (lo, hi) in enumerate([(0.18, 0.25), (0.13, 0.18), (0.11, 0.14)]):
            lx = rng.uniform(lo, hi)
            size = np.array([lx, rng.uniform(0.08, max(0.08, lx / 1.3)), rng.uniform(0.04, 0.15)])
            spot = _place(rng, size, placed, region, gap=0.04)
            if spot is None:
                return None
            boxes.append(Box(spot[0], size, spot[1], _BOX_PALETTE[colors[k]], name=f"box{k}"))
            placed.append(_footprint(spot[0], size, spot[1]))
        return boxes
    size = np.array([0.24, 0.17, 0.03]) + rng.uniform(-0.005, 0.005, 3) * np.array([1.0, 1.0, 0.6])
    spot = _place(rng, size, placed, region, gap=0.0, center_range=(0.06, 0.06))
    if spot is None:
        return None
    color = _BOOK_PALETTE[rng.integers(len(_BOOK_PALETTE))]
    boxes.append(Box(spot[0], size, spot[1], color, name="book", textured=True))
    placed.append(_footprint(spot[0], size, spot[1]))
    if rng.random() < 0.5:
        side = rng.uniform(0.06, 0.09)
        small = np.array([side * rng.uniform(1.0, 1.3), side, rng.uniform(0.04, 0.08)])
        spot = _place(rng, small, placed, region, gap=0.06)
        if spot is None:
            return None
        distinct = _BOX_PALETTE[np.linalg.norm(_BOX_PALETTE - color, axis=1) > 0.5]
        boxes.append(Box(spot[0], small, spot[1], distinct[rng.integers(len(distinct))], name="box0"))
    return boxes


def _sample_camera(rng: np.random.Generator) -> Camera:
    height = rng.uniform(0.72, 0.85)
    tilt = math.radians(rng.uniform(27.0, 35.0))
    azimuth = rng.uniform(-np.pi, np.pi)
    target = np.array([rng.uniform(-0.02, 0.02), rng.uniform(-0.02, 0.02), 0.0])
    d = height * math.tan(tilt)
    eye = target + np.array([d * math.cos(azimuth), d * math.sin(azimuth), height])
    return Camera.looking_at(eye, target)


def _view_ok(scene: Scene, margin: float = 8.0, angle_range: tuple[float, float] = (15.0, 50.0)) -> bool:
    """Every box fully in the image, its top face unoccluded and seen at a moderate angle."""
    from rvc.synthetic.raycast import cast_rays

    cam = scene.camera
    eye = cam.position
    for i, box in enumerate(scene.boxes):
        uv = cam.project(box.corners())
        if not np.all(np.isfinite(uv)):
            return False
        if (
            np.any(uv < margin)
            or np.any(uv[:, 0] > cam.width - 1 - margin)
            or np.any(uv[:, 1] > cam.height - 1 - margin)
        ):
            return False
        top_center = box.center + np.array([0.0, 0.0, box.size[2] / 2])
        ray = top_center - eye
        angle = math.degrees(math.acos(-ray[2] / np.linalg.norm(ray)))
        if not angle_range[0] <= angle <= angle_range[1]:
            return False
        # Sample the top face (slightly inside) and check that the box is the first thing hit.
        g = np.linspace(-0.49, 0.49, 7)
        gx, gy = np.meshgrid(g * box.size[0], g * box.size[1])
        local = np.column_stack([gx.ravel(), gy.ravel(), np.full(gx.size, box.size[2] / 2)])
        pts = local @ box.rotation().T + box.center
        pc = cam.to_camera(pts)
        dirs = cam.to_world(pc / pc[:, 2:3]) - eye  # scaled so the ray parameter is camera z
        _, obj, _ = cast_rays(scene, eye, dirs)
        if np.any(obj != i + 1):
            return False
    return True


def tabletop_scene(seed: int = 0, *, kind: str = "boxes") -> Scene:
    """A seeded random table-top scene.

    Parameters
    ----------
    seed : int
        Seed of the layout and the camera pose.
    kind : {"boxes", "book"}
        ``"boxes"``: three boxes of different sizes (sides 0.08-0.25 m, heights 0.04-0.15 m) at
        non-overlapping positions (at least 4 cm apart) and random yaws, well inside the table.
        ``"book"``: one textured book-like slab of about 0.24 x 0.17 x 0.03 m near the table centre,
        and, for about half the seeds, a small box further away.

    Returns
    -------
    Scene
        A scene whose camera, 0.72-0.85 m above the table and aimed at its centre from 27-35 degrees
        off vertical, sees every box completely, with unoccluded top faces viewed 15-50 degrees
        from vertical.
    """
    if kind not in ("boxes", "book"):
        raise ValueError(f"kind must be 'boxes' or 'book', got {kind!r}")
    rng = np.random.default_rng([int(seed), 0 if kind == "boxes" else 1])
    for _ in range(500):
        boxes = _sample_objects(rng, kind)
        if boxes is None:
            continue
        scene = Scene(tuple(boxes), _sample_camera(rng))
        if _view_ok(scene):
            return scene
    raise RuntimeError("could not sample a valid scene")  # pragma: no cover


def __getattr__(name: str):
    if name == "render":  # the ray caster lives in rvc.synthetic.raycast
        from rvc.synthetic.raycast import render

        return render
    raise AttributeError(f"module 'rvc.synthetic.scenes' has no attribute {name!r}")

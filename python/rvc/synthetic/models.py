"""Textured 3D models and views of them rendered at known camera poses: the ground truth
for pose estimation, calibration and reconstruction.

The textures are real photos shipped inside scikit-image (no download); the renderer is
:func:`rvc.camera.render_mesh` (C++ z-buffer rasteriser with perspective-correct texture
lookup, Lambertian shading with a light at the camera, supersampling).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from rvc._camera import Intrinsics, Pose, render_mesh
from rvc._repr import short_repr
from rvc.errors import InvalidInputError
from rvc.geometry import look_at
from rvc.progress import ProgressLike, track

__all__ = [
    "TexturedMesh",
    "View",
    "textured_box",
    "with_floor",
    "chessboard_board",
    "render",
    "orbit_poses",
    "render_views",
]

BOX_PHOTOS = ("astronaut", "coffee", "chelsea", "rocket", "stereo_motorcycle", "immunohistochemistry")


@short_repr
@dataclass
class TexturedMesh:
    """vertices (N, 3) float64, faces (M, 3) int64, uv (N, 2) in [0, 1] (v down the texture
    rows), texture (h, w, 3) uint8. `size` gives the extent of the model, for tolerances."""

    vertices: np.ndarray
    faces: np.ndarray
    uv: np.ndarray
    texture: np.ndarray
    name: str = "mesh"

    @property
    def size(self) -> float:
        return float(np.linalg.norm(self.vertices.max(axis=0) - self.vertices.min(axis=0)))


@short_repr
@dataclass
class View:
    """A rendered view: image (H, W, 3) uint8, depth (H, W) float32 (inf off the model), the
    intrinsics and the true world-to-camera pose."""

    image: np.ndarray
    depth: np.ndarray
    K: Intrinsics
    pose: Pose
    name: str = ""
    meta: dict = field(default_factory=dict)


def _photo(name: str, side: int) -> np.ndarray:
    import skimage.data
    from skimage.transform import resize

    img = getattr(skimage.data, name)()
    if isinstance(img, tuple):  # stereo_motorcycle: (left, right, disparity)
        img = img[0]
    if img.ndim == 2:
        img = np.stack([img] * 3, axis=-1)
    img = img[..., :3]
    h, w = img.shape[:2]
    c = min(h, w)  # centre square crop
    img = img[(h - c) // 2 : (h - c) // 2 + c, (w - c) // 2 : (w - c) // 2 + c]
    return (resize(img, (side, side), anti_aliasing=True, preserve_range=True) + 0.5).astype(np.uint8)


def _grid_face(origin, du, dv, n: int, uv0, uv1):
    """A planar quad origin + a du + b dv, (a, b) in [0, 1]^2, as an n x n grid of quads."""
    a, b = np.meshgrid(np.linspace(0, 1, n + 1), np.linspace(0, 1, n + 1))
    a, b = a.ravel(), b.ravel()
    verts = origin + a[:, None] * du + b[:, None] * dv
    uv = np.stack([uv0[0] + a * (uv1[0] - uv0[0]), uv0[1] + b * (uv1[1] - uv0[1])], axis=1)
    idx = np.arange((n + 1) ** 2).reshape(n + 1, n + 1)
    q0, q1, q2, q3 = idx[:-1, :-1].ravel(), idx[:-1, 1:].ravel(), idx[1:, 1:].ravel(), idx[1:, :-1].ravel()
    faces = np.concatenate([np.stack([q0, q1, q2], 1), np.stack([q0, q2, q3], 1)])
    return verts, uv, faces


def _assemble(parts, texture, name) -> TexturedMesh:
    V, UV, F, offset = [], [], [], 0
    for verts, uv, faces in parts:
        V.append(verts)
        UV.append(uv)
        F.append(faces + offset)
        offset += len(verts)
    return TexturedMesh(np.concatenate(V), np.concatenate(F).astype(np.int64), np.concatenate(UV), texture, name)


def textured_box(
    size: Sequence[float] = (0.24, 0.18, 0.12),
    *,
    photos: Sequence[str] = BOX_PHOTOS,
    texture_side: int = 512,
    subdivisions: int = 8,
) -> TexturedMesh:
    """A box centred at the origin with a different photo from scikit-image on each face
    (atlas of 3 x 2 squares), each face an n x n grid of quads (so the vertices are also a
    dense set of model points). Seen from outside, the photos read upright on the four
    sides (world z up) and unmirrored on all six faces."""
    if len(photos) != 6:
        raise InvalidInputError(f"a box needs 6 photos, got {len(photos)}")
    sx, sy, sz = (float(s) / 2 for s in size)
    if not min(sx, sy, sz) > 0:
        raise InvalidInputError(f"box size {list(size)} must be positive")
    side = int(texture_side)
    atlas = np.zeros((2 * side, 3 * side, 3), np.uint8)
    cells = []
    for k, name in enumerate(photos):
        r, c = divmod(k, 3)
        atlas[r * side : (r + 1) * side, c * side : (c + 1) * side] = _photo(name, side)
        inset = 0.5 / side
        cells.append(((c + inset) / 3, (r + inset) / 2, (c + 1 - inset) / 3, (r + 1 - inset) / 2))
    P = np.array
    # (origin, du: image right, dv: image down) for an observer outside each face.
    faces = [
        (P([-sx, -sy, sz]), P([2 * sx, 0, 0]), P([0, 0, -2 * sz])),  # front, y = -sy
        (P([sx, -sy, sz]), P([0, 2 * sy, 0]), P([0, 0, -2 * sz])),  # right, x = +sx
        (P([sx, sy, sz]), P([-2 * sx, 0, 0]), P([0, 0, -2 * sz])),  # back, y = +sy
        (P([-sx, sy, sz]), P([0, -2 * sy, 0]), P([0, 0, -2 * sz])),  # left, x = -sx
        (P([-sx, sy, sz]), P([2 * sx, 0, 0]), P([0, -2 * sy, 0])),  # top, z = +sz
        (P([-sx, -sy, -sz]), P([2 * sx, 0, 0]), P([0, 2 * sy, 0])),  # bottom, z = -sz
    ]
    parts = []
    for (o, du, dv), (u0, v0, u1, v1) in zip(faces, cells):
        parts.append(_grid_face(o, du, dv, subdivisions, (u0, v0), (u1, v1)))
    return _assemble(parts, atlas, "textured box")


FLOOR_PHOTOS = ("gravel", "grass", "moon", "camera")


def with_floor(
    mesh: TexturedMesh, *, z: float | None = None, half_size: float = 0.5, photos: Sequence[str] = FLOOR_PHOTOS
) -> TexturedMesh:
    """`mesh` standing on a square floor (side 2 half_size, at height z, by default the
    mesh's lowest point) covered by a 2 x 2 mosaic of four different scikit-image photos:
    a background rich in features and, unlike a tiled texture, without repeats that would
    make poses ambiguous."""
    if len(photos) != 4:
        raise InvalidInputError(f"the floor needs 4 photos, got {len(photos)}")
    side = 512
    floor = np.zeros((2 * side, 2 * side, 3), np.uint8)
    for k, name in enumerate(photos):
        r, c = divmod(k, 2)
        floor[r * side : (r + 1) * side, c * side : (c + 1) * side] = _photo(name, side)
    th, tw = mesh.texture.shape[:2]
    fh, fw = floor.shape[:2]
    W = max(tw, fw)
    atlas = np.zeros((th + fh, W, 3), np.uint8)
    atlas[:th, :tw] = mesh.texture
    atlas[th:, :fw] = floor
    uv = mesh.uv * [tw / W, th / (th + fh)]
    z0 = float(mesh.vertices[:, 2].min()) if z is None else float(z)
    h = float(half_size)
    inset_u, inset_v = 0.5 / W, 0.5 / (th + fh)
    fverts, fuv, ffaces = _grid_face(
        np.array([-h, h, z0]),
        np.array([2 * h, 0, 0]),
        np.array([0, -2 * h, 0]),
        16,
        (inset_u, th / (th + fh) + inset_v),
        (fw / W - inset_u, 1.0 - inset_v),
    )
    return TexturedMesh(
        np.vstack([mesh.vertices, fverts]),
        np.vstack([mesh.faces, ffaces + len(mesh.vertices)]),
        np.vstack([uv, fuv]),
        atlas,
        f"{mesh.name} on a floor",
    )


def chessboard_board(
    cols: int = 9, rows: int = 6, square: float = 0.025, *, margin: int = 1, pixels_per_square: int = 40
) -> TexturedMesh:
    """A flat chessboard with `cols` x `rows` inner corners in the plane z = 0, inner corner
    (i, j) at (i * square, j * square, 0), surrounded by a white margin of `margin` squares."""
    n_x, n_y = cols + 1, rows + 1  # squares
    p = int(pixels_per_square)
    tot_x, tot_y = n_x + 2 * margin, n_y + 2 * margin
    tex = np.full((tot_y * p, tot_x * p), 255, np.uint8)
    for j in range(n_y):
        for i in range(n_x):
            if (i + j) % 2 == 0:
                tex[(j + margin) * p : (j + margin + 1) * p, (i + margin) * p : (i + margin + 1) * p] = 0
    tex = np.stack([tex] * 3, axis=-1)
    x0 = -(1 + margin) * square
    y0 = -(1 + margin) * square
    verts, uv, faces = _grid_face(
        np.array([x0, y0, 0.0]),
        np.array([tot_x * square, 0, 0]),
        np.array([0, tot_y * square, 0]),
        4,
        (0.0, 0.0),
        (1.0, 1.0),
    )
    return TexturedMesh(verts, faces.astype(np.int64), uv, tex, f"{cols} x {rows} chessboard")


def render(
    mesh: TexturedMesh,
    K: Intrinsics,
    pose: Pose,
    width: int,
    height: int,
    *,
    supersample: int = 3,
    ambient: float = 0.35,
    background: tuple[int, int, int] = (0, 0, 0),
    name: str = "",
) -> View:
    """The view of `mesh` from `pose` (see :func:`rvc.camera.render_mesh`)."""
    r = render_mesh(
        mesh.vertices,
        mesh.faces,
        K,
        pose,
        width=width,
        height=height,
        uv=mesh.uv,
        texture=mesh.texture,
        supersample=supersample,
        ambient=ambient,
        background=list(background),
    )
    return View(r.image, r.depth, K, pose, name)


def orbit_poses(
    count: int,
    *,
    distance: float,
    elevation_deg: Sequence[float] = (30.0,),
    azimuth_range_deg: tuple[float, float] = (0.0, 360.0),
    target=(0.0, 0.0, 0.0),
    jitter_deg: float = 0.0,
    seed: int = 0,
) -> list[Pose]:
    """`count` cameras on a sphere of radius `distance` around `target`, looking at it, at
    evenly spaced azimuths (cycling through the elevations), optionally jittered."""
    rng = np.random.default_rng(seed)
    a0, a1 = azimuth_range_deg
    full = abs((a1 - a0) % 360.0) < 1e-9
    az = np.linspace(a0, a1, count, endpoint=not full) if count > 1 else np.array([a0])
    poses = []
    for k, a in enumerate(az):
        e = elevation_deg[k % len(elevation_deg)]
        if jitter_deg:
            a = a + rng.uniform(-jitter_deg, jitter_deg)
            e = e + rng.uniform(-jitter_deg, jitter_deg)
        ar, er = np.radians(a), np.radians(e)
        eye = np.asarray(target) + distance * np.array([np.cos(er) * np.cos(ar), np.cos(er) * np.sin(ar), np.sin(er)])
        poses.append(Pose.from_matrix(look_at(eye, target)))
    return poses


def render_views(
    mesh: TexturedMesh,
    K: Intrinsics,
    poses: Sequence[Pose],
    width: int,
    height: int,
    progress: ProgressLike = None,
    **kwargs,
) -> list[View]:
    """Renders one view per pose (``progress`` as in :mod:`rvc.progress`)."""
    views = []
    with track(progress, len(poses), "rvc render") as bar:
        for k, p in enumerate(poses):
            bar.update(f"view {k}")
            views.append(render(mesh, K, p, width, height, name=f"view_{k:03d}", **kwargs))
    return views

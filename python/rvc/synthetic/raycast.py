"""Rendering of tabletop scenes by exact ray casting: each pixel's ray meets the floor plane and
the boxes (slab test) analytically, which gives depth, the label of what it hit and its normal
per pixel without sampling error; colours are Lambertian with a directional light, book-like
boxes get a printed cover texture, and the noise model (quadratic depth noise, dropout at
depth edges and at random, image noise) follows a structured-light sensor.

:func:`render` is also :func:`rvc.synthetic.scenes.render`.
"""

from __future__ import annotations

import zlib

import numpy as np

from rvc.synthetic.scenes import EDGE_JUMP, FLOOR_Z, Box, Camera, RGBDFrame, Scene

__all__ = ["render", "cast_rays"]

_LIGHT_DIR = np.array([0.3, -0.4, 1.0]) / np.linalg.norm([0.3, -0.4, 1.0])  # towards the light
_AMBIENT = 0.35
_RGB_NOISE = 0.01  # std of the image noise, in [0, 1] units
_FLOOR_COLOR = np.array([0.30, 0.30, 0.32])
_BACKGROUND_COLOR = np.array([0.0, 0.0, 0.0])


# --------------------------------------------------------------------------------------------- ray casting


def _pixel_rays(camera: Camera) -> tuple[np.ndarray, np.ndarray]:
    """Origin (3,) and world directions (H*W, 3) scaled so that the ray parameter is camera z."""
    u = np.arange(camera.width, dtype=np.float64)
    v = np.arange(camera.height, dtype=np.float64)
    uu, vv = np.meshgrid(u, v)
    d_cam = np.stack([(uu - camera.cx) / camera.fx, (vv - camera.cy) / camera.fy, np.ones_like(uu)], axis=-1)
    R = camera.T_world_cam[:3, :3]
    return camera.T_world_cam[:3, 3].copy(), d_cam.reshape(-1, 3) @ R.T


def _intersect_box(origin: np.ndarray, dirs: np.ndarray, box: Box) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Slab intersection of rays with a box.

    Parameters
    ----------
    origin : numpy.ndarray
        (3,) common ray origin in world coordinates.
    dirs : numpy.ndarray
        (N, 3) ray directions in world coordinates.
    box : Box
        The box.

    Returns
    -------
    t : numpy.ndarray
        (N,) entry parameter, ``inf`` where the ray misses (or starts inside the box).
    axis : numpy.ndarray
        (N,) local axis (0, 1, 2) of the entry face.
    sign : numpy.ndarray
        (N,) +1 or -1: the entry face's outward normal is ``sign * e_axis`` in box coordinates.
    """
    R = box.rotation()
    half = box.size / 2
    o = (origin - box.center) @ R
    d_local = dirs @ R
    tiny = 1e-15
    near, far, signs = [], [], []
    for k in range(3):
        d = np.ascontiguousarray(d_local[:, k])
        d = np.where(np.abs(d) < tiny, np.where(d < 0, -tiny, tiny), d)
        inv = 1.0 / d
        t1 = (-half[k] - o[k]) * inv
        t2 = (half[k] - o[k]) * inv
        near.append(np.minimum(t1, t2))
        far.append(np.maximum(t1, t2))
        signs.append(d < 0)  # entering through the + face when travelling towards -
    t_near = np.maximum(np.maximum(near[0], near[1]), near[2])
    t_far = np.minimum(np.minimum(far[0], far[1]), far[2])
    axis = np.where(near[2] >= t_near, 2, np.where(near[1] >= t_near, 1, 0))
    entering_plus = np.where(axis == 2, signs[2], np.where(axis == 1, signs[1], signs[0]))
    sign = np.where(entering_plus, 1.0, -1.0)
    hit = (t_near <= t_far) & (t_near > 1e-9)
    return np.where(hit, t_near, np.inf), axis, sign


def cast_rays(scene: Scene, origin: np.ndarray, dirs: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Nearest hits of rays with the scene.

    Returns
    -------
    t : numpy.ndarray
        (N,) ray parameter of the nearest hit, ``inf`` for none.
    obj : numpy.ndarray
        (N,) int: -2 nothing, -1 floor, 0 table, ``i + 1`` for ``scene.boxes[i]``.
    normal : numpy.ndarray
        (N, 3) unit world normal at the hit, 0 for none.
    """
    n = dirs.shape[0]
    dz = np.ascontiguousarray(dirs[:, 2])
    down = dz < 0
    t_best = np.where(down, (FLOOR_Z - origin[2]) / np.where(down, dz, -1.0), np.inf)
    t_best = np.where(t_best > 1e-9, t_best, np.inf)
    obj = np.where(np.isfinite(t_best), -1, -2).astype(np.int32)
    normal = np.zeros((n, 3))
    normal[obj == -1] = (0.0, 0.0, 1.0)

    for k, box in enumerate((scene.table_box(), *scene.boxes)):
        t, axis, sign = _intersect_box(origin, dirs, box)
        closer = t < t_best
        if not np.any(closer):
            continue
        t_best[closer] = t[closer]
        obj[closer] = k
        n_local = np.zeros((int(closer.sum()), 3))
        n_local[np.arange(n_local.shape[0]), axis[closer]] = sign[closer]
        normal[closer] = n_local @ box.rotation().T
    return t_best, obj, normal


# --------------------------------------------------------------------------------------------- texture


def _book_ink(box: Box, p_local: np.ndarray) -> np.ndarray:
    """Ink coverage in [0, 1] of the book-like top-face texture at local points (N, 3).

    A title block and lines of "words" run across the main axis; a margin of plain cover keeps
    them away from the edges.
    """
    lx, ly = box.size[0], box.size[1]
    s = p_local[:, 0] / lx + 0.5  # [0, 1] along local x
    q = p_local[:, 1] / ly + 0.5  # [0, 1] along local y
    a, b = (s, q) if lx >= ly else (q, s)  # a along the main axis, b across it

    rng = np.random.default_rng(zlib.crc32(box.name.encode()))
    n_cells, n_lines = 40, 10
    margin = 0.14
    line_pattern = np.zeros((n_lines, n_cells), dtype=bool)
    for i in range(n_lines):
        pos, end = 0, n_cells if i < n_lines - 1 else int(n_cells * rng.uniform(0.3, 0.7))
        while pos < end:
            length = int(rng.integers(2, 8))
            line_pattern[i, pos : min(pos + length, end)] = True
            pos += length + 1
    title_pattern = np.zeros(n_cells, dtype=bool)
    split = int(rng.integers(12, 24))
    title_pattern[4:split] = True
    title_pattern[split + 2 : n_cells - 4] = True

    bb = (b - margin) / (1 - 2 * margin)
    cell = np.clip((bb * n_cells).astype(np.int64), 0, n_cells - 1)
    inside_b = (bb >= 0) & (bb < 1)

    ink = np.zeros(a.shape[0])
    title = (a >= 0.16) & (a < 0.28) & inside_b
    ink[title] = title_pattern[cell[title]]

    a0, a1 = 0.36, 1 - margin
    la = (a - a0) / (a1 - a0) * n_lines
    line = np.clip(la.astype(np.int64), 0, n_lines - 1)
    in_line = (la >= 0) & (la < n_lines) & ((la - np.floor(la)) < 0.45) & inside_b
    ink[in_line] = line_pattern[line[in_line], cell[in_line]]
    return ink


# --------------------------------------------------------------------------------------------- rendering


def render(
    scene: Scene,
    *,
    noise: float = 1.0e-3,
    dropout: float = 0.01,
    edge_dropout: float = 0.5,
    zmax: float | None = None,
    seed: int = 0,
    light_gradient: float = 0.4,
) -> RGBDFrame:
    """Ray cast an RGB-D frame of a scene.

    Parameters
    ----------
    scene : Scene
        What to render.
    noise : float
        Depth noise scale: Gaussian with std ``noise * (z / 1 m)**2`` metres.
    dropout : float
        Probability that any pixel's depth is invalid.
    edge_dropout : float
        Probability that a pixel at a depth discontinuity (a 4-neighbour's noise-free depth differs
        by more than 2 cm, or the neighbour sees nothing) is invalid.
    zmax : float, optional
        Pixels whose noise-free depth exceeds ``zmax`` are invalid.
    seed : int
        Seed of the ``numpy.random.default_rng`` that draws depth noise, dropout and image noise.
    light_gradient : float
        Strength of a smooth illumination ramp across the image (0 disables it).

    Returns
    -------
    RGBDFrame
        Depth and validity with noise and dropout; labels and normals are noise-free.
    """
    if noise < 0 or not 0 <= dropout <= 1 or not 0 <= edge_dropout <= 1:
        raise ValueError("noise must be >= 0, dropout and edge_dropout in [0, 1]")
    cam = scene.camera
    h, w = cam.height, cam.width
    origin, dirs = _pixel_rays(cam)
    t, obj, normal = cast_rays(scene, origin, dirs)
    hit = obj > -2

    # Colour: base albedo, book texture, Lambertian shading, illumination ramp, noise.
    palette = np.vstack([_BACKGROUND_COLOR, _FLOOR_COLOR, scene.table_color, *[b.color for b in scene.boxes]])
    albedo = palette[obj + 2]
    for i, box in enumerate(scene.boxes):
        if not box.textured:
            continue
        top = (obj == i + 1) & (normal @ np.array([0.0, 0.0, 1.0]) > 0.5)
        if not np.any(top):
            continue
        p_local = box.to_local(origin + t[top, None] * dirs[top])
        ink = _book_ink(box, p_local)[:, None]
        albedo[top] = albedo[top] * (1 - ink) + 0.25 * albedo[top] * ink

    shade = _AMBIENT + (1 - _AMBIENT) * np.clip(normal @ _LIGHT_DIR, 0.0, None)
    shade = np.where(hit, shade, 1.0)
    uu, vv = np.meshgrid(np.linspace(0.0, 1.0, w), np.linspace(0.0, 1.0, h))
    ramp = 0.6 * uu + 0.4 * vv
    gain = (1.0 + light_gradient * (0.5 - ramp)).reshape(-1)

    rng = np.random.default_rng(seed)
    depth_noise = rng.standard_normal(h * w)
    drop_u = rng.random(h * w)
    edge_u = rng.random(h * w)
    rgb_noise = rng.standard_normal((h * w, 3))

    color = albedo * (shade * gain)[:, None] + _RGB_NOISE * rgb_noise
    rgb = np.clip(np.round(color * 255.0), 0, 255).astype(np.uint8).reshape(h, w, 3)

    # Depth: camera z (the ray parameter), noise, dropout.
    z_true = np.where(hit, t, 0.0).reshape(h, w)
    jump = np.zeros((h, w), dtype=bool)
    dv = np.abs(np.diff(z_true, axis=0)) > EDGE_JUMP
    du = np.abs(np.diff(z_true, axis=1)) > EDGE_JUMP
    jump[1:] |= dv
    jump[:-1] |= dv
    jump[:, 1:] |= du
    jump[:, :-1] |= du
    jump = jump.reshape(-1)

    z_flat = z_true.reshape(-1)
    z = z_flat + noise * z_flat**2 * depth_noise
    valid = hit & (z > 0) & (drop_u >= dropout) & ~(jump & (edge_u < edge_dropout))
    if zmax is not None:
        valid &= z_flat <= zmax
    depth = np.where(valid, z, 0.0).astype(np.float32).reshape(h, w)
    valid = (depth > 0).reshape(h, w)

    labels = np.where(obj == -2, -1, obj).astype(np.int32).reshape(h, w)
    return RGBDFrame(rgb, depth, labels, valid, scene, normal.reshape(h, w, 3))

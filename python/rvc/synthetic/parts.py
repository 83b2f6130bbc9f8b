"""Synthetic grey-scale top views of small parts (coins, USB sticks, washers, bolts) with exact ground truth.

Bright parts lie on a darker table under uneven light, as input for 2D morphological analysis.

Rendering model
---------------
* Geometry is in millimetres on the table plane, seen from straight above at ``mm_per_px`` mm per pixel.
  Image coordinates are ``(x, y)`` = (column, row) with pixel centres at integers. A part's local frame has
  ``u`` along its long axis, ``angle_deg`` counter-clockwise from +x with y pointing up (image rows point
  down), and ``v`` 90 degrees further; the part's ``center`` is the middle of its extent along ``u``.
* Shapes and brightness (grey levels under unit light):

  - coin: a disk of brightness 170-210, slightly darker towards the rim, with a faint embossed ring near
    the rim and a concentric relief inside it;
  - usb: a rounded-rectangle plastic body (~150) and a narrower rectangular metal connector (~200) at the
    ``+u`` end; ``length`` is the overall length (body plus connector), ``width`` the body width;
  - washer: an annulus of the ISO 7089 outer and inner diameters (165-195); the hole shows the table;
  - bolt (ISO 4017-like, lying on its side): a hex head ``head_height`` long along ``u`` and ``head_width``
    wide, then a shank ``diameter`` wide and ``length`` long (the head excluded) towards ``+u``, so
    ``angle_deg`` points from head to tip. The last ``thread_length = min(length, 2 d + 6)`` carries a
    brightness ripple with the ISO coarse pitch; the shank is shaded like a cylinder.

* Anti-aliasing: each part is evaluated at ``supersample x supersample`` sub-pixel positions per pixel and
  averaged; the table (brightness 50-60) fills the uncovered fraction.
* Light: a smooth field ``(1 + a ramp) (1 + 3 a spot)`` with ``a = illumination`` multiplies everything
  (parts too). ``ramp`` is linear in a random direction, -1 and +1 at the extreme corners; ``spot`` is a
  broad Gaussian (peak 1, std 0.25-0.4 of the larger side) on the ramp's bright side. With the default
  ``a = 0.35`` the field runs from about 0.7 to 2.1-2.7, so the table in the hot spot (up to ~150) can be
  brighter than a dim part on the dark side (~100): a global threshold of the raw image loses or merges parts
  in most scenes, while a top-hat with a disk that fits in no part (radius 60 px at 0.25 mm/px) removes the
  table and keeps every part.
* Then a separable Gaussian blur of std ``blur`` px, additive Gaussian noise of std ``noise`` grey levels,
  rounding and clipping to uint8.
* Ground truth: ``labels`` is ``k`` where the analytic shape of part ``k`` contains the pixel centre (no
  supersampling, no blur), 0 elsewhere, washer holes included.
* Placement: rejection sampling with ``numpy.random.default_rng(seed)``; the convex outlines of randomly
  placed parts are at least ``gap_mm`` apart and at least 10 px from the image border.

The module depends on numpy and the standard library only.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Union

import numpy as np

from rvc._repr import short_repr
from rvc.errors import InvalidInputError
from rvc.synthetic._polygons import separated

__all__ = [
    "BOLT_HEADS",
    "WASHERS_ISO7089",
    "Part",
    "PartSpec",
    "PartsImage",
    "calibration_set",
    "coins_and_usb",
    "render_parts",
    "washers_and_bolts",
]

WASHERS_ISO7089: dict[str, tuple[float, float, float]] = {  # name -> (inner d1, outer d2, thickness h), mm
    "M3": (3.2, 7.0, 0.5),
    "M4": (4.3, 9.0, 0.8),
    "M5": (5.3, 10.0, 1.0),
    "M6": (6.4, 12.0, 1.6),
    "M8": (8.4, 16.0, 1.6),
    "M10": (10.5, 20.0, 2.0),
    "M12": (13.0, 24.0, 2.5),
    "M14": (15.0, 28.0, 2.5),
    "M16": (17.0, 30.0, 3.0),
    "M20": (21.0, 37.0, 3.0),
}
BOLT_HEADS: dict[str, tuple[float, float]] = {  # name -> (width across flats s, head height k), mm (ISO 4017)
    "M3": (5.5, 2.0),
    "M4": (7.0, 2.8),
    "M5": (8.0, 3.5),
    "M6": (10.0, 4.0),
    "M8": (13.0, 5.3),
    "M10": (16.0, 6.4),
}
_COARSE_PITCH = {"M3": 0.5, "M4": 0.7, "M5": 0.8, "M6": 1.0, "M8": 1.25, "M10": 1.5}
_CALIBRATION_BOLTS = {
    "M3": (10, 16, 20),
    "M4": (10, 16, 20, 25),
    "M5": (16, 20, 25, 30),
    "M6": (16, 20, 25, 30, 40),
    "M8": (20, 25, 30, 40),
    "M10": (25, 30, 40, 50),
}
_USB_DEFAULT = {"length": 52.0, "width": 14.0, "connector_length": 12.0, "connector_width": 12.0}
_LEVELS = {"coin": (170.0, 210.0), "usb": (140.0, 160.0), "washer": (165.0, 195.0), "bolt": (160.0, 190.0)}
_TABLE_LEVEL = (50.0, 60.0)
_SPOT_GAIN = 3.0  # the hot spot's peak gain is 1 + _SPOT_GAIN * illumination
_MARGIN_PX = 10
_ATTEMPTS = 300

SizeLike = Union[None, str, tuple[str, float], Mapping[str, float]]


@dataclass
class PartSpec:
    """What :func:`render_parts` should draw.

    Parameters
    ----------
    kind : str
        ``"coin"``, ``"usb"``, ``"washer"`` or ``"bolt"``.
    size : str, tuple or dict, optional
        coin: ``{"diameter": mm}`` (default 23.25); usb: any of ``length`` (overall), ``width``,
        ``connector_length``, ``connector_width`` in mm (defaults 52, 14, 12, 12); washer: an ISO 7089 name
        of :data:`WASHERS_ISO7089` such as ``"M6"``; bolt: ``"M5x20"`` or ``("M5", 20)``, a thread of
        :data:`BOLT_HEADS` and the length under the head in mm.
    center : tuple of float, optional
        ``(x, y)`` in pixels; ``None`` draws a random position.
    angle_deg : float, optional
        Direction of the long axis; ``None`` draws a random one, or 0 with a given ``center``. Round parts
        always get 0.
    name : str, optional
        Defaults to ``"coin"``, ``"USB stick"``, ``"washer M6"``, ``"bolt M5x20"``.
    """

    kind: str
    size: SizeLike = None
    center: tuple[float, float] | None = None
    angle_deg: float | None = None
    name: str | None = None


@short_repr
@dataclass
class Part:
    """A rendered part: ``kind``, ``center`` ``(x, y)`` px, ``angle_deg``, ``size_mm``, ``label`` and ``name``.

    ``size_mm`` holds coin ``diameter``; usb ``length``, ``width``, ``connector_length``,
    ``connector_width``; washer ``outer_diameter``, ``inner_diameter``, ``thickness``; bolt ``length``,
    ``diameter``, ``head_width``, ``head_height``, ``thread_length``.
    """

    kind: str
    center: tuple[float, float]
    angle_deg: float
    size_mm: dict[str, float]
    label: int
    name: str


@short_repr
@dataclass(eq=False)
class PartsImage:
    """A rendered image: ``image`` (H, W) uint8, ``labels`` (H, W) int32 ground truth, the parts, scale, seed."""

    image: np.ndarray
    labels: np.ndarray
    parts: list[Part]
    mm_per_px: float
    seed: int


def _mm_dict(kind: str, size: Any, defaults: dict[str, float]) -> dict[str, float]:
    if size is None:
        size = {}
    if not isinstance(size, Mapping) or not set(size) <= set(defaults):
        raise InvalidInputError(f"{kind} size must be a dict with keys from {sorted(defaults)}, got {size!r}")
    mm = {**defaults, **{k: float(v) for k, v in size.items()}}
    if not all(v > 0 and math.isfinite(v) for v in mm.values()):
        raise InvalidInputError(f"{kind} sizes must be positive, got {mm}")
    return mm


def _resolve(spec: PartSpec) -> tuple[dict[str, float], str]:
    """Sizes in mm and the default name of a spec."""
    kind, size = spec.kind, spec.size
    if kind == "coin":
        return _mm_dict(kind, size, {"diameter": 23.25}), "coin"
    if kind == "usb":
        mm = _mm_dict(kind, size, _USB_DEFAULT)
        if mm["connector_width"] > mm["width"] or mm["connector_length"] >= mm["length"]:
            raise InvalidInputError(f"usb connector must be narrower and shorter than the stick, got {mm}")
        return mm, "USB stick"
    if kind == "washer":
        if not isinstance(size, str) or size not in WASHERS_ISO7089:
            raise InvalidInputError(f"unknown washer size {size!r}; expected one of {list(WASHERS_ISO7089)}")
        d1, d2, h = WASHERS_ISO7089[size]
        return {"outer_diameter": d2, "inner_diameter": d1, "thickness": h}, f"washer {size}"
    if kind == "bolt":
        try:
            thread, length = size.split("x", 1) if isinstance(size, str) else size
            length = float(length)
        except (TypeError, ValueError):
            thread, length = None, 0.0
        if not (isinstance(thread, str) and thread in BOLT_HEADS and length > 0):
            raise InvalidInputError(f"unknown bolt {size!r}; expected e.g. 'M5x20' with a thread of {list(BOLT_HEADS)}")
        s, k = BOLT_HEADS[thread]
        d = float(thread[1:])
        mm = {"length": length, "diameter": d, "head_width": s, "head_height": k}
        return {**mm, "thread_length": min(length, 2 * d + 6)}, f"bolt {thread}x{length:g}"
    raise InvalidInputError(f"unknown part kind {kind!r}; expected 'coin', 'usb', 'washer' or 'bolt'")


def _outline(kind: str, mm: dict[str, float]) -> np.ndarray:
    """A convex polygon (n, 2) in local ``(u, v)`` mm that contains the part."""
    if kind in ("coin", "washer"):
        r = mm.get("diameter", mm.get("outer_diameter", 0.0)) / 2 / math.cos(math.pi / 24)
        t = np.arange(24) * (2 * math.pi / 24)
        return r * np.column_stack([np.cos(t), np.sin(t)])
    if kind == "usb":
        a, b = mm["length"] / 2, mm["width"] / 2
        return np.array([[-a, -b], [a, -b], [a, b], [-a, b]])
    a, k, hs, hd = (mm["length"] + mm["head_height"]) / 2, mm["head_height"], mm["head_width"] / 2, mm["diameter"] / 2
    return np.array([[-a, -hs], [k - a, -hs], [a, -hd], [a, hd], [k - a, hs], [-a, hs]])


def _to_px(center: tuple[float, float], angle_deg: float, uv: np.ndarray, mpp: float) -> np.ndarray:
    c, s = math.cos(math.radians(angle_deg)), math.sin(math.radians(angle_deg))
    u, v = uv[:, 0], uv[:, 1]
    return np.column_stack([center[0] + (u * c - v * s) / mpp, center[1] - (u * s + v * c) / mpp])


def _fits(poly: np.ndarray, placed: list[np.ndarray], shape: tuple[int, int], margin: float, gap: float) -> bool:
    h, w = shape
    if poly.min() < margin or poly[:, 0].max() > w - 1 - margin or poly[:, 1].max() > h - 1 - margin:
        return False
    c, r = poly.mean(axis=0), np.linalg.norm(poly - poly.mean(axis=0), axis=1).max()
    for q in placed:
        qc, qr = q.mean(axis=0), np.linalg.norm(q - q.mean(axis=0), axis=1).max()
        if np.linalg.norm(c - qc) < r + qr + gap and not separated(poly, q, gap):
            return False
    return True


def _area(kind: str, mm: dict[str, float]) -> float:
    return float(np.ptp(_outline(kind, mm), axis=0).prod())


def _layout(
    rng: np.random.Generator,
    items: Sequence[tuple[str, dict[str, float], float | None]],
    placed: list[np.ndarray],
    shape: tuple[int, int],
    mpp: float,
    gap_mm: float,
) -> tuple[list, int | None]:
    """Random collision-free poses ``(center, angle_deg)`` of ``(kind, size_mm, angle)`` items, largest first.

    Returns the poses and None, or the index of the first item that found no room after many attempts.
    """
    poses: list = [None] * len(items)
    for i in sorted(range(len(items)), key=lambda i: -_area(*items[i][:2])):
        kind, mm, angle = items[i]
        local = _outline(kind, mm)
        for _ in range(_ATTEMPTS):
            a = 0.0 if kind in ("coin", "washer") else float(rng.uniform(0, 360) if angle is None else angle)
            center = (float(rng.uniform(0, shape[1] - 1)), float(rng.uniform(0, shape[0] - 1)))
            poly = _to_px(center, a, local, mpp)
            if _fits(poly, placed, shape, _MARGIN_PX, gap_mm / mpp):
                poses[i] = (center, a)
                placed.append(poly)
                break
        else:
            return poses, i
    return poses, None


def _shade(part: Part, u: np.ndarray, v: np.ndarray, level: float) -> tuple[np.ndarray, np.ndarray]:
    """Inside mask and brightness of a part at local coordinates ``(u, v)`` mm."""
    mm = part.size_mm
    if part.kind in ("coin", "washer"):
        r = np.hypot(u, v)
        if part.kind == "coin":
            q = r / (mm["diameter"] / 2)
            ring = np.exp(-(((q - 0.88) / 0.03) ** 2)) - np.exp(-(((q - 0.83) / 0.03) ** 2))
            relief = np.where(q < 0.78, np.sin(2 * math.pi * r / 1.6), 0.0)
            return q <= 1, level * (1 - 0.12 * q**2) + 14 * ring + 3 * relief
        r1, r2 = mm["inner_diameter"] / 2, mm["outer_diameter"] / 2
        return (r >= r1) & (r <= r2), level * (1 - 0.15 * ((2 * r - r1 - r2) / (r2 - r1)) ** 2)
    av = np.abs(v)
    if part.kind == "usb":
        length, width, cl, cw = mm["length"], mm["width"], mm["connector_length"], mm["connector_width"]
        rc = min(2.0, width / 4)
        qx, qy = np.abs(u + cl / 2) - ((length - cl) / 2 - rc), av - (width / 2 - rc)
        body = np.hypot(np.maximum(qx, 0), np.maximum(qy, 0)) + np.minimum(np.maximum(qx, qy), 0) <= rc
        conn = (u >= length / 2 - cl) & (u <= length / 2) & (av <= cw / 2)
        slots = conn & (np.abs(u - length / 2 + cl / 2) <= cl / 6) & (np.abs(av - cw / 4) <= cw / 10)
        albedo = np.where(conn, level + 50 - 60 * slots, level * (1 - 0.1 * (2 * v / width) ** 2))
        return body | conn, albedo
    length, d, s, k, b = (mm[key] for key in ("length", "diameter", "head_width", "head_height", "thread_length"))
    a = (length + k) / 2
    head = (u >= -a) & (u <= k - a) & (av <= s / 2)
    shank = (u > k - a) & (u <= a) & (av <= d / 2)
    pitch = _COARSE_PITCH[f"M{d:g}"]
    cyl = 0.8 + 0.2 * np.sqrt(np.clip(1 - (2 * v / d) ** 2, 0, 1))
    ripple = np.where(u >= a - b, 1 + 0.18 * np.cos(2 * math.pi * (u - a) / pitch), 1.0)
    albedo = np.where(head, level * np.where(av <= s / 4, 1.05, 0.85), level * cyl * ripple)
    return head | shank, albedo


def _local(part: Part, x: np.ndarray, y: np.ndarray, mpp: float) -> tuple[np.ndarray, np.ndarray]:
    c, s = math.cos(math.radians(part.angle_deg)), math.sin(math.radians(part.angle_deg))
    dx, dy = (x - part.center[0]) * mpp, (part.center[1] - y) * mpp
    return dx * c + dy * s, dy * c - dx * s


def _blur(img: np.ndarray, sigma: float) -> np.ndarray:
    """Gaussian blur of std ``sigma`` px (kernel radius 3 sigma, mirrored borders)."""
    if sigma <= 0:
        return img
    from skimage.filters import gaussian

    return gaussian(img, sigma, mode="mirror", truncate=3.0, preserve_range=True)


def _light(rng: np.random.Generator, h: int, w: int, amplitude: float) -> np.ndarray:
    """Light field (H, W): ``(1 + a ramp) (1 + 3 a spot)``, ramp in [-1, 1], spot a Gaussian on its bright side."""
    x, y = np.arange(w, dtype=float)[None, :] - (w - 1) / 2, np.arange(h, dtype=float)[:, None] - (h - 1) / 2
    t = rng.uniform(0, 2 * math.pi)
    ramp = x * math.cos(t) + y * math.sin(t)
    spot_x, spot_y = (0.3 * np.array([math.cos(t), math.sin(t)]) + rng.normal(0, 0.1, 2)) * (w, h)
    sigma = rng.uniform(0.25, 0.4) * max(h, w)
    spot = np.exp(-((x - spot_x) ** 2 + (y - spot_y) ** 2) / (2 * sigma**2))
    return (1 + amplitude * ramp / np.abs(ramp).max()) * (1 + _SPOT_GAIN * amplitude * spot)


def _check_frame(shape: Sequence[int], mm_per_px: float) -> tuple[tuple[int, int], float]:
    try:
        h, w = (int(n) if int(n) == n else 0 for n in shape)
    except (TypeError, ValueError):
        h = w = 0
    if min(h, w) <= 2 * _MARGIN_PX:
        raise InvalidInputError(f"shape must be two integers > {2 * _MARGIN_PX}, got {shape!r}")
    if not (math.isfinite(mm_per_px) and mm_per_px > 0):
        raise InvalidInputError(f"mm_per_px must be positive, got {mm_per_px}")
    return (h, w), float(mm_per_px)


def _as_spec(p: PartSpec | Mapping[str, Any]) -> PartSpec:
    if isinstance(p, PartSpec):
        return p
    try:
        return PartSpec(**p)
    except TypeError as e:
        raise InvalidInputError(f"a part must be a PartSpec or a dict of its fields, got {p!r}: {e}") from None


def render_parts(
    parts: Sequence[PartSpec | Mapping[str, Any]],
    *,
    shape: tuple[int, int] = (480, 640),
    mm_per_px: float = 0.25,
    seed: int = 0,
    noise: float = 4.0,
    illumination: float = 0.35,
    blur: float = 0.7,
    supersample: int = 4,
    gap_mm: float = 3.0,
) -> PartsImage:
    """Render parts on the table (see the module docstring for the model).

    Parameters
    ----------
    parts : sequence of PartSpec or dict
        What to draw; a dict holds :class:`PartSpec` fields. ``parts[i]`` gets label ``i + 1``. Parts with a
        ``center`` are drawn there (they must lie in the image and not overlap); the others are placed at
        random, the largest first, ``gap_mm`` from every other part and 10 px from the border.
    shape : tuple of int
        Image ``(H, W)``, each above 20 px.
    mm_per_px : float
        Scale of the top view.
    seed : int
        Seed of the ``numpy.random.default_rng`` that draws the placement, brightness, light and noise.
    noise, illumination, blur : float
        Noise std in grey levels; light field amplitude in [0, 1); blur std in pixels.
    supersample : int
        Sub-pixel samples per pixel along each axis.

    Raises
    ------
    InvalidInputError
        Unknown kind or size, bad shape, scale or option, given positions that overlap or leave the image,
        or a part that finds no room.
    """
    shape, mpp = _check_frame(shape, mm_per_px)
    if not (noise >= 0 and 0 <= illumination < 1 and blur >= 0 and int(supersample) == supersample >= 1):
        raise InvalidInputError(
            f"need noise >= 0, 0 <= illumination < 1, blur >= 0 and an integer supersample "
            f">= 1, got {noise}, {illumination}, {blur}, {supersample}"
        )
    specs = [_as_spec(p) for p in parts]
    resolved = [_resolve(s) for s in specs]
    poses: list = [None] * len(specs)
    placed: list[np.ndarray] = []
    for i, (spec, (mm, _)) in enumerate(zip(specs, resolved)):
        if spec.center is not None:
            a = 0.0 if spec.kind in ("coin", "washer") else float(spec.angle_deg or 0.0)
            poses[i] = ((float(spec.center[0]), float(spec.center[1])), a)
            poly = _to_px(poses[i][0], a, _outline(spec.kind, mm), mpp)
            if not _fits(poly, placed, shape, 0.0, 0.0):
                raise InvalidInputError(f"part {i + 1} at {poses[i][0]} leaves the image or overlaps another part")
            placed.append(poly)
    rng = np.random.default_rng(seed)
    free = [i for i, s in enumerate(specs) if s.center is None]
    found, failed = _layout(
        rng, [(specs[i].kind, resolved[i][0], specs[i].angle_deg) for i in free], placed, shape, mpp, gap_mm
    )
    if failed is not None:
        raise InvalidInputError(
            f"could not place part {free[failed] + 1} ({resolved[free[failed]][1]}) without "
            f"overlap in a {shape[0]} x {shape[1]} image at {mpp} mm/px after {_ATTEMPTS} attempts"
        )
    for i, pose in zip(free, found):
        poses[i] = pose
    out = [Part(s.kind, *poses[i], mm, i + 1, s.name or name) for i, (s, (mm, name)) in enumerate(zip(specs, resolved))]

    h, w = shape
    n = int(supersample)
    offsets = (np.arange(n) + 0.5) / n - 0.5
    cover, paint, labels = np.zeros(shape), np.zeros(shape), np.zeros(shape, dtype=np.int32)
    for part in out:
        level = rng.uniform(*_LEVELS[part.kind])
        poly = _to_px(part.center, part.angle_deg, _outline(part.kind, part.size_mm), mpp)
        x0, y0 = (max(int(math.floor(c)) - 1, 0) for c in poly.min(axis=0))
        x1, y1 = (min(int(math.ceil(c)) + 2, m) for c, m in zip(poly.max(axis=0), (w, h)))
        xs, ys = np.arange(x0, x1, dtype=float), np.arange(y0, y1, dtype=float)
        sx, sy = (xs[:, None] + offsets).ravel(), (ys[:, None] + offsets).ravel()
        inside, albedo = _shade(part, *_local(part, sx[None, :], sy[:, None], mpp), level)
        block = (y1 - y0, n, x1 - x0, n)
        cover[y0:y1, x0:x1] += inside.reshape(block).mean(axis=(1, 3))
        paint[y0:y1, x0:x1] += np.where(inside, albedo, 0.0).reshape(block).mean(axis=(1, 3))
        at_centres, _ = _shade(part, *_local(part, xs[None, :], ys[:, None], mpp), level)
        labels[y0:y1, x0:x1][at_centres] = part.label

    table = rng.uniform(*_TABLE_LEVEL)
    img = _blur((paint + table * np.clip(1 - cover, 0, 1)) * _light(rng, h, w, illumination), blur)
    img = img + noise * rng.standard_normal(shape)
    return PartsImage(np.clip(np.round(img), 0, 255).astype(np.uint8), labels, out, mpp, seed)


def coins_and_usb(seed: int = 0, shape: tuple[int, int] = (480, 640), **render_options: Any) -> PartsImage:
    """Three small coins (one diameter in 18-20 mm), three large coins (25-28 mm) and a USB stick.

    The stick has a 38-42 x 13-15 mm body and an 11-13 x 11.5-12.5 mm connector and lies at a random angle.
    ``render_options`` go to :func:`render_parts`.
    """
    rng = np.random.default_rng([int(seed), 1])
    small, large = round(rng.uniform(18, 20), 2), round(rng.uniform(25, 28), 2)
    body, width, cl = rng.uniform(38, 42), rng.uniform(13, 15), rng.uniform(11, 13)
    usb = {
        "length": body + cl,
        "width": width,
        "connector_length": cl,
        "connector_width": min(rng.uniform(11.5, 12.5), width - 1),
    }
    sizes = [(small, "small coin")] * 3 + [(large, "large coin")] * 3
    coins = [PartSpec("coin", {"diameter": d}, name=n) for d, n in sizes]
    return render_parts([*coins, PartSpec("usb", usb)], shape=shape, seed=seed, **render_options)


def washers_and_bolts(
    seed: int = 0,
    shape: tuple[int, int] = (480, 640),
    washers: Sequence[str] = ("M4", "M6", "M8", "M10"),
    bolts: Sequence[tuple[str, float]] = (("M4", 20), ("M5", 25), ("M6", 30)),
    **render_options: Any,
) -> PartsImage:
    """ISO 7089 washers (names) and ISO 4017-like bolts ``(thread, length)`` at random positions and angles."""
    specs = [PartSpec("washer", n) for n in washers] + [PartSpec("bolt", tuple(b)) for b in bolts]
    return render_parts(specs, shape=shape, seed=seed, **render_options)


def calibration_set(
    kind: str,
    seed: int = 0,
    *,
    shape: tuple[int, int] = (480, 640),
    mm_per_px: float = 0.25,
    repeats: int = 1,
    gap_mm: float = 3.0,
    **render_options: Any,
) -> list[PartsImage]:
    """Images of known parts for fitting size calibration polynomials.

    ``kind="washer"``: the 10 ISO 7089 sizes M3..M20. ``kind="bolt"``: 24 bolts, M3..M10 (6 diameters) with
    lengths 10-50 mm (7 lengths). Each part appears ``repeats`` times. The parts, sorted by size, are dealt
    round-robin over the fewest images in which random placement finds room for all of them; image ``i`` is
    rendered with seed ``1000 seed + i``. ``render_options`` go to :func:`render_parts`.
    """
    if kind == "washer":
        specs = [PartSpec("washer", n) for n in WASHERS_ISO7089]
    elif kind == "bolt":
        specs = [PartSpec("bolt", (t, length)) for t, lengths in _CALIBRATION_BOLTS.items() for length in lengths]
    else:
        raise InvalidInputError(f"unknown calibration kind {kind!r}; expected 'washer' or 'bolt'")
    if int(repeats) != repeats or repeats < 1:
        raise InvalidInputError(f"repeats must be a positive integer, got {repeats}")
    shape, mpp = _check_frame(shape, mm_per_px)
    rng = np.random.default_rng([int(seed), 2])
    items = sorted(((s, _resolve(s)[0]) for s in specs * int(repeats)), key=lambda t: -_area(t[0].kind, t[1]))
    count = 1
    while True:
        images: list[list[PartSpec]] = []
        for group in (items[i::count] for i in range(count)):
            poses, failed = _layout(rng, [(s.kind, mm, None) for s, mm in group], [], shape, mpp, gap_mm)
            if failed is not None:
                if len(group) == 1:
                    raise InvalidInputError(
                        f"{_resolve(group[0][0])[1]} does not fit in a {shape[0]} x {shape[1]} image at {mpp} mm/px"
                    )
                break
            images.append([PartSpec(s.kind, s.size, *pose) for (s, _), pose in zip(group, poses)])
        if len(images) == count:
            return [
                render_parts(p, shape=shape, mm_per_px=mpp, seed=1000 * int(seed) + i, **render_options)
                for i, p in enumerate(images)
            ]
        count += 1

"""The report's two 2D pipelines: coins and a USB stick, washers and bolts.

Both start with the same segmentation (:func:`segment`): the background estimated by an
opening with a disk larger than the objects is subtracted (white top-hat), the result is
binarised by Otsu's method, closed with a small disk, its holes are filled, the shapes are
smoothed by an opening and components under ``min_area`` pixels are dropped; the labels
then get MATLAB-style region properties (:func:`rvc.vision.regionprops`).

- :func:`analyze_coins`: Circularity separates coins (round) from anything else (the USB
  stick); the mean of the major and minor axis lengths, a diameter, splits the coins into
  small and large (by a given size, or by the split of largest between-class variance).
- :func:`analyze_washers_bolts`: Circularity separates washers (filled: disks) from bolts;
  a washer's inner diameter comes from its outer diameter in pixels through a calibration
  polynomial (quintic); each bolt is aligned with its Orientation, its head found as the
  wider end, and the remaining shank (the threaded part) measured: its major and minor axis
  lengths give the length and the diameter through calibration polynomials (cubics).
  :func:`calibrate_parts` fits them on images of parts of known size.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from rvc._repr import short_repr
from rvc.errors import InvalidInputError
from rvc.image import morphology as morph
from rvc.image import regions
from rvc.image.regions import regionprops
from rvc.image.size_calibration import PolynomialCalibration, fit_calibration

__all__ = [
    "SegmentParams",
    "Segmentation",
    "segment",
    "CoinParams",
    "Analysis",
    "analyze_coins",
    "PartsParams",
    "PartsCalibration",
    "calibrate_parts",
    "analyze_washers_bolts",
    "analyze_many",
    "bolt_shank",
    "CLASS_COLORS",
    "plot_analysis",
]

CLASS_COLORS: dict[str, tuple[int, int, int]] = {
    "small coin": (66, 135, 245),
    "large coin": (245, 160, 40),
    "coin": (66, 135, 245),
    "USB stick": (60, 200, 90),
    "other": (200, 60, 60),
    "washer": (40, 200, 220),
    "bolt": (230, 70, 200),
}


@dataclass(frozen=True)
class SegmentParams:
    """Disk radii in pixels. ``background_radius`` must exceed the objects' half-width
    (the report used 65 at its resolution; 40 suits ``skimage.data.coins()``)."""

    background_radius: int = 40
    close_radius: int = 3
    smooth_radius: int = 5  # opening after hole filling; 0: none
    min_area: int = 50
    threshold: str | float = "otsu"
    threshold_scale: float = 1.0  # multiplies Otsu's threshold (below 1 keeps dim parts of objects)

    def validate(self) -> None:
        if not (isinstance(self.threshold_scale, (int, float)) and 0 < self.threshold_scale < 10):
            raise InvalidInputError(f"threshold_scale must be in (0, 10), got {self.threshold_scale!r}")
        for name in ("background_radius", "close_radius", "smooth_radius", "min_area"):
            value = getattr(self, name)
            least = 1 if name == "background_radius" else 0
            if not isinstance(value, (int, np.integer)) or value < least:
                raise InvalidInputError(f"{name} must be an integer >= {least}, got {value!r}")


@short_repr
@dataclass
class Segmentation:
    """Every stage of :func:`segment`, for plots: the input, the estimated background, the
    flattened image, the threshold and the masks after each step, the labels (1..count)
    and their region properties."""

    image: np.ndarray
    background: np.ndarray
    flat: np.ndarray
    threshold: float
    binary: np.ndarray
    filled: np.ndarray
    mask: np.ndarray
    labels: np.ndarray
    count: int
    props: dict[str, np.ndarray]


def _grey(image: np.ndarray) -> np.ndarray:
    image = np.asarray(image)
    if image.ndim == 3 and image.shape[2] in (3, 4):
        raise InvalidInputError(f"the pipelines take a grey-scale (H, W) image, got shape {image.shape}")
    return image


def segment(image: np.ndarray, params: SegmentParams = SegmentParams()) -> Segmentation:
    """Top-hat, binarise, close, fill holes, smooth, area-open, label, measure."""
    params.validate()
    image = _grey(image)
    background = morph.open(image, params.background_radius)
    flat = image - background  # the white top-hat; background <= image, so no wrap-around
    t = morph.otsu_threshold(flat) * params.threshold_scale if params.threshold == "otsu" else params.threshold
    binarized = morph.binarize_with_threshold(flat, t)
    binary, t = binarized.mask, binarized.threshold
    mask = morph.close(binary, params.close_radius) if params.close_radius else binary
    filled = regions.fill_holes(mask)
    mask = morph.open(filled, params.smooth_radius) if params.smooth_radius else filled
    mask = regions.area_open(mask, params.min_area)
    found = regions.label(mask)
    labels, count = found.labels, found.count
    props = regionprops(labels, image)
    return Segmentation(image, background, flat, t, binary, filled, mask, labels, count, props)


@short_repr
@dataclass
class Analysis:
    """A classified segmentation: one class name and one display name per region (label
    k + 1 at index k), measurements per region (NaN where not applicable) and an RGB
    overlay of the classes on the image."""

    segmentation: Segmentation
    classes: list[str]
    names: list[str]
    measurements: dict[str, np.ndarray]
    overlay: np.ndarray

    @property
    def labels(self) -> np.ndarray:
        return self.segmentation.labels

    def count(self, cls: str) -> int:
        return sum(c == cls for c in self.classes)


def overlay(image: np.ndarray, labels: np.ndarray, classes: Sequence[str], alpha: float = 0.45) -> np.ndarray:
    """The grey image in RGB with each region tinted by its class colour and outlined."""
    grey = np.asarray(image, dtype=float)
    lo, hi = float(grey.min()), float(grey.max())
    grey = (grey - lo) / (hi - lo if hi > lo else 1.0) * 255.0
    rgb = np.repeat(grey[..., None], 3, axis=2)
    palette = np.array([(0, 0, 0)] + [CLASS_COLORS.get(c, CLASS_COLORS["other"]) for c in classes], dtype=float)
    inside = labels > 0
    rgb[inside] = (1 - alpha) * rgb[inside] + alpha * palette[labels[inside]]
    edge = inside & ~morph.erode(labels.astype(np.uint16), 1).astype(bool)
    edge |= inside & (morph.dilate(labels.astype(np.uint16), 1) != labels)
    rgb[edge] = palette[labels[edge]]
    return np.clip(rgb, 0, 255).astype(np.uint8)


def _two_class_split(values: np.ndarray) -> float:
    """The threshold between two groups of ``values`` of largest between-class variance."""
    v = np.sort(values[np.isfinite(values)])
    if v.size < 2:
        return float(v[0]) if v.size else float("nan")
    best, split = -1.0, 0.5 * (v[0] + v[-1])
    for i in range(1, v.size):
        a, b = v[:i], v[i:]
        between = a.size * b.size * (a.mean() - b.mean()) ** 2
        if between > best:
            best, split = between, 0.5 * (v[i - 1] + v[i])
    return float(split)


@dataclass(frozen=True)
class CoinParams(SegmentParams):
    """``min_circularity``: coins above, the stick (or any other shape) below.
    ``size_split_px``: diameter (mean axis length, pixels) between small and large coins;
    None splits the coins found where the between-class variance is largest. The
    threshold is 0.85 times Otsu's: the worn, darker coins of ``skimage.data.coins()`` are
    then segmented whole (at 1.0 parts of two are lost, below 0.75 background specks
    join in)."""

    threshold_scale: float = 0.85
    min_circularity: float = 0.8
    size_split_px: float | None = None


def analyze_coins(image: np.ndarray, params: CoinParams = CoinParams()) -> Analysis:
    """Coins (small and large) and a USB stick: segmentation, then classification by
    Circularity and by the mean of the axis lengths."""
    seg = segment(image, params)
    p = seg.props
    diameter = 0.5 * (p["MajorAxisLength"] + p["MinorAxisLength"])
    is_coin = p["Circularity"] >= params.min_circularity
    coins = diameter[is_coin]
    split = params.size_split_px if params.size_split_px is not None else _two_class_split(coins)
    classes = []
    for k in range(seg.count):
        if not is_coin[k]:
            classes.append("USB stick" if p["Circularity"][k] > 0.3 and p["Solidity"][k] > 0.85 else "other")
        elif coins.size >= 2 or params.size_split_px is not None:
            classes.append("large coin" if diameter[k] > split else "small coin")
        else:
            classes.append("coin")
    measurements = {
        "diameter_px": np.where(is_coin, diameter, np.nan),
        "length_px": np.where(is_coin, np.nan, p["MajorAxisLength"]),
        "size_split_px": np.full(seg.count, split),
    }
    return Analysis(seg, classes, list(classes), measurements, overlay(seg.image, seg.labels, classes))


# ---- washers and bolts -------------------------------------------------------------------


@dataclass(frozen=True)
class PartsParams(SegmentParams):
    """``min_circularity``: washers (filled disks) above, bolts below. ``head_ratio``: the
    width, relative to the shank's, above which a slice across the bolt belongs to the
    head."""

    background_radius: int = 80
    min_circularity: float = 0.8
    head_ratio: float = 1.2


def bolt_shank(
    labels: np.ndarray, k: int, orientation_deg: float, centroid: Sequence[float], head_ratio: float = 1.2
) -> tuple[np.ndarray, float]:
    """The pixels of region ``k`` beyond the bolt's head, as a mask, and the axis direction
    (degrees, counter-clockwise, y up) from head to tip.

    The region's pixels are expressed along the major axis (``u``) and across it; the
    width profile along ``u`` (extent across the axis per unit slice) is wider at the head, which decides
    the direction; slices nearer the head end than the last slice wider than ``head_ratio``
    times the shank's median width are the head."""
    ys, xs = np.nonzero(labels == k)
    if xs.size == 0:
        raise InvalidInputError(f"region {k} is empty")
    t = np.deg2rad(orientation_deg)
    dx, dy = xs - centroid[0], ys - centroid[1]
    u = dx * np.cos(t) - dy * np.sin(t)
    w = dx * np.sin(t) + dy * np.cos(t)
    bins = np.floor(u - u.min()).astype(int)
    n = int(bins.max()) + 1
    # Extent across the axis per unit slice (pixel counts alias along diagonals).
    lo, hi = np.full(n, np.inf), np.full(n, -np.inf)
    np.minimum.at(lo, bins, w)
    np.maximum.at(hi, bins, w)
    width = np.where(np.isfinite(lo), hi - lo + 1.0, 0.0)
    shank_width = np.median(width[n // 4 : n - n // 4]) if n >= 4 else width.mean()
    end = max(1, n // 8)
    direction = orientation_deg
    if width[:end].mean() < width[n - end :].mean():  # the head is at +u: flip so it is at the start
        width, bins, direction = width[::-1], n - 1 - bins, orientation_deg + 180.0
    wide = np.flatnonzero(width[: n // 2] > head_ratio * shank_width)
    cut = int(wide.max()) + 1 if wide.size else 0
    mask = np.zeros(labels.shape, bool)
    keep = bins >= cut
    mask[ys[keep], xs[keep]] = True
    direction = (direction + 180.0) % 360.0 - 180.0
    return mask, direction


def _measure_parts(seg: Segmentation, params: PartsParams) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    p = seg.props
    is_washer = p["Circularity"] >= params.min_circularity
    outer = 0.5 * (p["MajorAxisLength"] + p["MinorAxisLength"])
    shank_major = np.full(seg.count, np.nan)
    shank_minor = np.full(seg.count, np.nan)
    direction = np.full(seg.count, np.nan)
    for k in np.flatnonzero(~is_washer):
        mask, direction[k] = bolt_shank(
            seg.labels, int(k) + 1, p["Orientation"][k], p["Centroid"][k], params.head_ratio
        )
        sp = regionprops(mask)
        shank_major[k], shank_minor[k] = sp["MajorAxisLength"][0], sp["MinorAxisLength"][0]
    return is_washer, {
        "outer_px": np.where(is_washer, outer, np.nan),
        "shank_major_px": shank_major,
        "shank_minor_px": shank_minor,
        "direction_deg": direction,
    }


@short_repr
@dataclass(frozen=True)
class PartsCalibration:
    """Pixel measurements to millimetres: washer outer diameter (px) -> inner diameter,
    bolt shank major axis (px) -> length, shank minor axis (px) -> diameter."""

    washer_inner: PolynomialCalibration
    bolt_length: PolynomialCalibration
    bolt_diameter: PolynomialCalibration
    washer_samples: tuple[np.ndarray, np.ndarray] = field(repr=False, default=None)
    bolt_samples: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray] = field(repr=False, default=None)


def _ground_truth_of(seg: Segmentation, truth_labels: np.ndarray) -> np.ndarray:
    """For each segmented region, the ground-truth label covering most of it (0: none)."""
    pairs = seg.labels.astype(np.int64) * (int(truth_labels.max()) + 1) + truth_labels
    counts = np.bincount(pairs[seg.labels > 0].ravel())
    best = np.zeros(seg.count, dtype=int)
    top = np.zeros(seg.count)
    for code in np.flatnonzero(counts):
        k, g = divmod(int(code), int(truth_labels.max()) + 1)
        if g and counts[code] > top[k - 1]:
            best[k - 1], top[k - 1] = g, counts[code]
    return best


def calibrate_parts(
    washer_images: Sequence,
    bolt_images: Sequence,
    params: PartsParams = PartsParams(),
    *,
    washer_degree: int = 5,
    bolt_degree: int = 3,
) -> PartsCalibration:
    """Fits the three polynomials on rendered images of known parts
    (:func:`rvc.synthetic.parts.calibration_set`): each segmented region is matched to the
    part that covers most of it and measured as :func:`analyze_washers_bolts` does."""
    wx, wy, bl, bd, bmaj, bmin = [], [], [], [], [], []
    for images, kind in ((washer_images, "washer"), (bolt_images, "bolt")):
        for im in images:
            seg = segment(im.image, params)
            is_washer, m = _measure_parts(seg, params)
            truth = _ground_truth_of(seg, im.labels)
            for k in range(seg.count):
                if truth[k] == 0:
                    continue
                part = im.parts[truth[k] - 1]
                if part.kind != kind or is_washer[k] != (kind == "washer"):
                    raise InvalidInputError(
                        f"calibration image: {part.name} was classified as {'washer' if is_washer[k] else 'bolt'}"
                    )
                if kind == "washer":
                    wx.append(m["outer_px"][k])
                    wy.append(part.size_mm["inner_diameter"])
                else:
                    bmaj.append(m["shank_major_px"][k])
                    bmin.append(m["shank_minor_px"][k])
                    bl.append(part.size_mm["length"])
                    bd.append(part.size_mm["diameter"])
    wx, wy, bmaj, bmin, bl, bd = map(np.asarray, (wx, wy, bmaj, bmin, bl, bd))
    return PartsCalibration(
        fit_calibration(wx, wy, washer_degree),
        fit_calibration(bmaj, bl, bolt_degree),
        fit_calibration(bmin, bd, bolt_degree),
        (wx, wy),
        (bmaj, bmin, bl, bd),
    )


def _nearest(value: float, table: dict[str, float]) -> str:
    return min(table, key=lambda name: abs(table[name] - value))


def analyze_washers_bolts(
    image: np.ndarray, calibration: PartsCalibration, params: PartsParams = PartsParams()
) -> Analysis:
    """Washers and bolts: classification by Circularity, sizes through ``calibration``, and
    names of the nearest standard size (ISO 7089 washers, metric threads)."""
    from rvc.synthetic.parts import WASHERS_ISO7089  # the standard sizes, for display names

    seg = segment(image, params)
    is_washer, m = _measure_parts(seg, params)
    inner = np.where(is_washer, calibration.washer_inner(m["outer_px"]), np.nan)
    length = np.where(is_washer, np.nan, calibration.bolt_length(m["shank_major_px"]))
    diameter = np.where(is_washer, np.nan, calibration.bolt_diameter(m["shank_minor_px"]))
    washers = {name: d1 for name, (d1, _, _) in WASHERS_ISO7089.items()}
    threads = {f"M{d}": float(d) for d in (3, 4, 5, 6, 8, 10, 12, 16, 20)}
    classes, names = [], []
    for k in range(seg.count):
        if is_washer[k]:
            classes.append("washer")
            names.append(f"washer {_nearest(inner[k], washers)} (d {inner[k]:.1f} mm)")
        else:
            classes.append("bolt")
            names.append(f"bolt {_nearest(diameter[k], threads)}x{length[k]:.0f}")
    measurements = dict(m, inner_diameter_mm=inner, length_mm=length, diameter_mm=diameter)
    return Analysis(seg, classes, names, measurements, overlay(seg.image, seg.labels, classes))


def plot_analysis(ax, analysis: Analysis, *, fontsize: float = 7.0) -> None:
    """Draws the overlay with each region's name at its centroid on a matplotlib axis."""
    ax.imshow(analysis.overlay)
    for k, name in enumerate(analysis.names):
        x, y = analysis.segmentation.props["Centroid"][k]
        ax.text(
            x,
            y,
            name,
            color="white",
            fontsize=fontsize,
            ha="center",
            va="center",
            bbox={"boxstyle": "round,pad=0.15", "fc": "black", "alpha": 0.55, "lw": 0},
        )
    ax.set_axis_off()


def _read_grey(data) -> np.ndarray:
    """An image given as array, or as the bytes of an image file (decoded here, grey)."""
    if isinstance(data, (bytes, bytearray)):
        import io

        from PIL import Image

        with Image.open(io.BytesIO(data)) as im:
            return np.asarray(im.convert("L") if im.mode not in ("L", "I;16", "I", "F") else im)
    return np.asarray(data)


def _analyze_one(kind: str, data, params, calibration) -> Analysis:
    image = _read_grey(data)
    if kind == "coins":
        return analyze_coins(image, params or CoinParams())
    return analyze_washers_bolts(image, calibration, params or PartsParams())


def analyze_many(
    images: Sequence,
    kind: str = "coins",
    *,
    params: CoinParams | PartsParams | None = None,
    calibration: PartsCalibration | None = None,
    client=None,
    progress=True,
    stream=None,
) -> list[Analysis]:
    """:func:`analyze_coins` (``kind="coins"``) or :func:`analyze_washers_bolts`
    (``kind="washers_bolts"``, with `calibration`) of many images, in their order.

    `images` holds file paths (read here as bytes, decoded as grey where the task runs, so
    remote workers need not see the files) or grey (H, W) arrays. With `client` (a
    ``dask.distributed.Client``, install ``rvc[dask]``) every image is one task
    (:func:`rvc.batch.run_many`): the file's bytes go out, the Analysis (its images and
    region table: 4 MB for a 640 x 480 image) comes back; the results equal the serial run's."""
    import os

    from rvc.batch import run_many
    from rvc.progress import track

    if kind not in ("coins", "washers_bolts"):
        raise InvalidInputError(f"kind={kind!r} must be 'coins' or 'washers_bolts'")
    if kind == "washers_bolts" and not isinstance(calibration, PartsCalibration):
        raise InvalidInputError("kind='washers_bolts' needs calibration= (a PartsCalibration: calibrate_parts)")
    want = CoinParams if kind == "coins" else PartsParams
    if params is not None and not isinstance(params, want):
        raise InvalidInputError(f"params for kind={kind!r} must be a {want.__name__}, got {type(params).__name__}")
    data = []
    for k, item in enumerate(images):
        if isinstance(item, (str, os.PathLike)):
            try:
                with open(item, "rb") as fh:
                    data.append(fh.read())
            except OSError as e:
                raise InvalidInputError(f"images[{k}]: cannot read {os.fspath(item)!r}: {e.strerror}") from None
        else:
            data.append(_grey(item))
    with track(progress, len(data), f"rvc analyze {kind}", stream) as bar:
        return run_many(
            _analyze_one,
            [(kind, d, params, calibration) for d in data],
            client=client,
            done=lambda i: bar.update(f"image {i}"),
        )

"""Report section 2.4: image analysis with morphological operators, on the real coins photo
shipped with scikit-image and on parts rendered by rvc.synthetic.parts (ground truth known)."""

from __future__ import annotations

from dataclasses import asdict, dataclass
from functools import cache

import numpy as np

from rvc.image import analysis2d as a2
from rvc.image import morphology as morph
from rvc.image import regions
from rvc.report import Figure, Section
from rvc.synthetic import parts

COINS_PARAMS = a2.CoinParams()
RENDERED_COINS_PARAMS = a2.CoinParams(background_radius=65)  # the report's size: coins up to 112 px across
PARTS_PARAMS = a2.PartsParams()
SEED = 0


@cache
def _coins():
    import skimage.data

    image = skimage.data.coins()
    return image, a2.analyze_coins(image, COINS_PARAMS)


@cache
def _rendered_coins():
    im = parts.coins_and_usb(SEED)
    return im, a2.analyze_coins(im.image, RENDERED_COINS_PARAMS)


@cache
def _calibration():
    return a2.calibrate_parts(parts.calibration_set("washer"), parts.calibration_set("bolt"), PARTS_PARAMS)


@cache
def _washers_bolts():
    im = parts.washers_and_bolts(SEED)
    return im, a2.analyze_washers_bolts(im.image, _calibration(), PARTS_PARAMS)


def _params(p) -> dict:
    return {k: v for k, v in asdict(p).items() if v is not None}


def _shapes(ax, analysis: a2.Analysis, title: str) -> None:
    ax.imshow(analysis.segmentation.mask, cmap="gray")
    ax.set_title(title, fontsize=9)
    ax.set_axis_off()


def _grey(ax, image, title: str) -> None:
    ax.imshow(image, cmap="gray", vmin=0, vmax=255)
    ax.set_title(title, fontsize=9)
    ax.set_axis_off()


def _truth_errors(im, analysis):
    """Per matched part: (part, region index) pairs using the ground-truth labels."""
    truth = a2._ground_truth_of(analysis.segmentation, im.labels)
    return [(im.parts[g - 1], k) for k, g in enumerate(truth) if g]


@dataclass(frozen=True)
class _Shapes:
    labels: np.ndarray
    props: dict
    classes: list[str]

    @property
    def euler(self) -> list[int]:
        return [int(v) for v in self.props["EulerNumber"]]

    def of(self, cls: str) -> list[int]:
        return [i for i, c in enumerate(self.classes) if c == cls]


def _shape_measures(analysis: a2.Analysis) -> _Shapes:
    """The regions of ``analysis`` on the closed mask before hole filling (holes kept), with
    their region properties."""
    seg = analysis.segmentation
    closed = morph.close(seg.binary, PARTS_PARAMS.close_radius) if PARTS_PARAMS.close_radius else seg.binary
    labels = np.where(closed, seg.labels, 0)
    return _Shapes(labels, regions.regionprops(labels), list(analysis.classes))


def morphology() -> Section:
    sec = Section(
        "Image analysis with morphological operators",
        "rvc.image.morphology and rvc.image.regionprops: the background is estimated by an opening with an exact "
        "disk larger than the objects and subtracted (white top-hat), the result binarised by Otsu's method, "
        "closed, hole-filled, smoothed by a small opening and cleaned by area opening; labelled regions get "
        "MATLAB's region properties (among them Feret diameters, Extrema and Euler numbers: figure I.3). "
        "Example 1 classifies coins against a USB stick by Circularity and small "
        "against large coins by the mean axis length, on scikit-image's real coins photo and on a rendered "
        "image; example 2 separates washers from bolts by Circularity and measures them through calibration "
        "polynomials fitted on rendered parts of known size.",
    )
    image, coins = _coins()
    rim, rcoins = _rendered_coins()

    def f23():
        import matplotlib.pyplot as plt

        fig, axes = plt.subplots(2, 2, figsize=(9.6, 7.4), constrained_layout=True)
        _grey(axes[0, 0], image, "skimage.data.coins()")
        _shapes(axes[0, 1], coins, f"extracted shapes: {coins.segmentation.count} regions")
        _grey(axes[1, 0], rim.image, "rendered coins and USB stick (uneven light, noise)")
        _shapes(axes[1, 1], rcoins, f"extracted shapes: {rcoins.segmentation.count} regions")
        fig.suptitle("Figure 2.3")
        return fig

    sec.figures.append(
        Figure(
            "2.3",
            "Original image (left) vs extracted shapes (right): the real coins photo (top) and a rendered "
            "image of coins and a USB stick (bottom)",
            {
                "coins photo": _params(COINS_PARAMS),
                "rendered": _params(RENDERED_COINS_PARAMS),
                "Otsu threshold (photo)": round(coins.segmentation.threshold, 1),
            },
            f23,
        )
    )

    matched = _truth_errors(rim, rcoins)
    correct = sum(rcoins.classes[k] == part.name for part, k in matched)
    diam_err = max(
        abs(rcoins.measurements["diameter_px"][k] * rim.mm_per_px - part.size_mm["diameter"])
        for part, k in matched
        if part.kind == "coin"
    )

    def f24():
        import matplotlib.pyplot as plt

        fig, axes = plt.subplots(1, 2, figsize=(11, 4.4), constrained_layout=True)
        a2.plot_analysis(axes[0], coins, fontsize=6)
        axes[0].set_title(
            f"coins photo: {coins.count('small coin')} small, {coins.count('large coin')} large "
            f"(split at {coins.measurements['size_split_px'][0]:.1f} px)",
            fontsize=9,
        )
        a2.plot_analysis(axes[1], rcoins, fontsize=7)
        axes[1].set_title(f"rendered: {correct}/{len(rim.parts)} classified as the ground truth", fontsize=9)
        fig.suptitle("Figure 2.4")
        return fig

    sec.figures.append(
        Figure(
            "2.4",
            "Labelled image: classes by Circularity (coin vs USB stick) and mean axis length (small vs large "
            "coin), names at the centroids",
            {
                "min circularity (coin)": COINS_PARAMS.min_circularity,
                "rendered: parts correctly classified": f"{correct}/{len(rim.parts)}",
                "rendered: largest coin-diameter error [mm]": round(float(diam_err), 2),
            },
            f24,
        )
    )

    def stages():
        import matplotlib.pyplot as plt

        s = coins.segmentation
        fig, axes = plt.subplots(2, 3, figsize=(11, 6.4), constrained_layout=True)
        panels = [
            (s.image, "input"),
            (s.background, f"background: opening, disk r={COINS_PARAMS.background_radius}"),
            (s.flat, "top-hat: input - background"),
            (s.binary, f"Otsu x {COINS_PARAMS.threshold_scale}: t = {s.threshold:.1f}"),
            (s.filled, f"closed (r={COINS_PARAMS.close_radius}), holes filled"),
            (s.mask, f"opened (r={COINS_PARAMS.smooth_radius}), area >= {COINS_PARAMS.min_area}"),
        ]
        for ax, (img, title) in zip(axes.ravel(), panels):
            ax.imshow(img, cmap="gray")
            ax.set_title(title, fontsize=9)
            ax.set_axis_off()
        fig.suptitle("Figure I.1")
        return fig

    sec.figures.append(Figure("I.1", "The segmentation stages on the coins photo", _params(COINS_PARAMS), stages))

    wim, wres = _washers_bolts()
    cal = _calibration()
    wmatched = _truth_errors(wim, wres)
    m = wres.measurements
    inner_err = max(
        abs(m["inner_diameter_mm"][k] - p.size_mm["inner_diameter"]) for p, k in wmatched if p.kind == "washer"
    )
    len_err = max(abs(m["length_mm"][k] - p.size_mm["length"]) for p, k in wmatched if p.kind == "bolt")
    dia_err = max(abs(m["diameter_mm"][k] - p.size_mm["diameter"]) for p, k in wmatched if p.kind == "bolt")
    wcorrect = sum(wres.classes[k] == p.kind for p, k in wmatched)

    def f25():
        import matplotlib.pyplot as plt

        fig, axes = plt.subplots(1, 3, figsize=(13, 3.9), constrained_layout=True)
        _grey(axes[0], wim.image, "rendered washers and bolts")
        _shapes(axes[1], wres, "extracted shapes")
        a2.plot_analysis(axes[2], wres, fontsize=6)
        axes[2].set_title("labels with measured sizes", fontsize=9)
        fig.suptitle("Figure 2.5")
        return fig

    sec.figures.append(
        Figure(
            "2.5",
            "Original image (left) vs extracted shapes (middle) vs labels (right): washers named by the "
            "inner diameter from the quintic calibration, bolts by the diameter and length of the shank "
            "beyond the head (aligned by Orientation) from the cubic calibrations",
            {
                **_params(PARTS_PARAMS),
                "parts correctly classified": f"{wcorrect}/{len(wim.parts)}",
                "largest error vs ground truth [mm]": {
                    "washer inner diameter": round(float(inner_err), 2),
                    "bolt length": round(float(len_err), 2),
                    "bolt diameter": round(float(dia_err), 2),
                },
            },
            f25,
        )
    )

    def calibration_fig():
        import matplotlib.pyplot as plt

        fig, axes = plt.subplots(1, 3, figsize=(12, 3.6), constrained_layout=True)
        wx, wy = cal.washer_samples
        bmaj, bmin, bl, bd = cal.bolt_samples
        for ax, x, y, poly, xl, yl in [
            (axes[0], wx, wy, cal.washer_inner, "outer diameter [px]", "inner diameter [mm]"),
            (axes[1], bmaj, bl, cal.bolt_length, "shank major axis [px]", "bolt length [mm]"),
            (axes[2], bmin, bd, cal.bolt_diameter, "shank minor axis [px]", "bolt diameter [mm]"),
        ]:
            xs = np.linspace(*poly.domain, 200)
            ax.plot(xs, poly(xs), "-", color="tab:blue", label=f"degree {poly.degree}")
            ax.plot(x, y, "o", ms=4, color="tab:orange", label="calibration parts")
            ax.set_xlabel(xl)
            ax.set_ylabel(yl)
            ax.set_title(f"rms {poly.rms:.2f} mm, max {poly.max_error:.2f} mm", fontsize=9)
            ax.legend(fontsize=7)
        fig.suptitle("Figure I.2")
        return fig

    sec.figures.append(
        Figure(
            "I.2",
            "Calibration polynomials fitted on rendered parts of known size (ISO 7089 washers M3-M20; bolts "
            "M3-M10, 10-50 mm)",
            {"washer samples": int(len(cal.washer_samples[0])), "bolt samples": int(len(cal.bolt_samples[0]))},
            calibration_fig,
        )
    )
    shape = _shape_measures(wres)

    def shape_fig():
        import matplotlib.pyplot as plt

        p = shape.props
        fig, ax = plt.subplots(figsize=(8.4, 5.6), constrained_layout=True)
        ax.imshow(shape.labels > 0, cmap="gray", alpha=0.6)
        for k in range(len(p["Area"])):
            (x1, y1), (x2, y2) = p["MaxFeretCoordinates"][k]
            ax.plot([x1, x2], [y1, y2], "-", color="tab:red", lw=1.4)
            (x1, y1), (x2, y2) = p["MinFeretCoordinates"][k]
            ax.plot([x1, x2], [y1, y2], "-", color="tab:cyan", lw=1.4)
            ax.plot(*p["Extrema"][k].T, "o", ms=2.5, color="tab:orange")
            x, y = p["Centroid"][k]
            box = {"fc": "white", "ec": "none", "pad": 1}
            ax.text(x, y, f"E={p['EulerNumber'][k]:.0f}", fontsize=7, ha="center", va="center", bbox=box)
        ax.plot([], [], "-", color="tab:red", label="MaxFeretDiameter")
        ax.plot([], [], "-", color="tab:cyan", label="MinFeretDiameter")
        ax.plot([], [], "o", ms=3, color="tab:orange", label="Extrema")
        ax.legend(fontsize=7, loc="upper left")
        ax.set_title("closed mask before hole filling: Feret diameters, extrema, Euler numbers E", fontsize=9)
        ax.set_axis_off()
        fig.suptitle("Figure I.3")
        return fig

    sec.figures.append(
        Figure(
            "I.3",
            "Shape properties of the washers and bolts, measured on the closed mask before hole filling: the "
            "maximum and minimum Feret diameters over the hull of the pixel corners (MATLAB's MaxFeretProperties, "
            "MinFeretProperties), the eight Extrema and the Euler number at 8-connectivity (a washer is one object "
            "with one hole: 0; a bolt 1); ConvexArea is MATLAB's poly2mask count of the edge-midpoint hull",
            {
                "Euler number": {c: sorted(set(shape.euler[i] for i in shape.of(c))) for c in ("washer", "bolt")},
                "MaxFeretDiameter [px]": [round(float(v), 1) for v in shape.props["MaxFeretDiameter"]],
                "MinFeretDiameter [px]": [round(float(v), 1) for v in shape.props["MinFeretDiameter"]],
                "MaxFeretAngle [deg]": [round(float(v), 1) for v in shape.props["MaxFeretAngle"]],
                "Solidity (Area / MATLAB's ConvexArea)": [round(float(v), 3) for v in shape.props["Solidity"]],
            },
            shape_fig,
        )
    )

    return sec

"""Region properties of label images with MATLAB's ``regionprops`` definitions, and
polynomial size calibration.

Coordinates are 0-based: x is the column, y the row, pixel centres at integers, so every
position is MATLAB's minus one. Table columns (one row per label 1..max(labels); a label
with no pixel has Area 0 and NaN elsewhere, as in MATLAB):

=================  ===========================================================================
Label              the region's label value
Area               pixel count
Centroid           (n, 2) mean (x, y)
BoundingBox        (n, 4) (x0, y0, width, height), x0 and y0 on the pixel edge (min - 0.5)
MajorAxisLength    ellipse with the region's normalised second central moments, each
MinorAxisLength    including the 1/12 of a unit pixel: 4 sqrt(lambda_i + 1/12) (exact for
                   rectangles: 2 w / sqrt(3))
Eccentricity       sqrt(1 - (minor / major)^2)
Orientation        degrees in (-90, 90] from the x axis to the major axis, counter-clockwise
                   with y pointing up (as the image is viewed)
Perimeter          length of the traced 8-connected outer boundary through pixel centres,
                   0.980 per axis step, 1.406 per diagonal step, -0.091 per change between
                   the two (MATLAB's weights); holes are not counted
Circularity        4 pi Area / Perimeter^2 * (1 - 0.5 / r)^2 with r = Perimeter / (2 pi) + 0.5
                   (MATLAB's correction; a digitised disk gives about 0.98, a square 0.78)
EquivDiameter      sqrt(4 Area / pi)
ConvexArea         pixel centres inside or on the convex hull of the region's pixel diamonds
                   (points at the midpoints of each boundary pixel's edges)
Solidity           Area / ConvexArea
FilledArea         Area after filling the region's holes (other labels inside count)
Extent             Area / bounding-box area
MeanIntensity, MinIntensity, MaxIntensity, WeightedCentroid   with an ``intensity`` image
=================  ===========================================================================

Mapping to scikit-image's ``regionprops`` (``to_skimage`` applies it):

- ``area``, ``area_convex``, ``area_filled``, ``solidity``, ``extent``,
  ``equivalent_diameter_area`` are the same quantities;
- ``centroid`` is (row, col) = Centroid reversed;
- ``bbox`` is (min_row, min_col, max_row + 1, max_col + 1) = (y0 + 0.5, x0 + 0.5,
  y0 + 0.5 + height, x0 + 0.5 + width);
- ``axis_major_length`` / ``axis_minor_length`` omit the 1/12 term:
  sqrt(MajorAxisLength^2 - 4/3);
- ``eccentricity`` is computed from those axes, so it differs slightly for small regions;
- ``orientation`` is in radians from the row axis: Orientation = degrees(orientation) + 90,
  wrapped into (-90, 90];
- ``perimeter`` (scikit-image) is a different estimator (4-connected boundary pixels with
  weights), with no MATLAB counterpart; Circularity has none either.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Dict, Optional

import numpy as np

from rvc._rvc import InvalidInputError
from rvc._rvc import vision as _v

__all__ = ["regionprops", "to_skimage", "PolynomialCalibration", "fit_calibration"]


def regionprops(labels: np.ndarray, intensity: Optional[np.ndarray] = None) -> Dict[str, np.ndarray]:
    """The property table of ``labels`` ((H, W) integers >= 0 or bool; 0 is background)
    as a dict of numpy arrays, one row per label 1..max(labels). With ``intensity``
    ((H, W) numeric) the intensity columns are added."""
    return _v.regionprops(labels, intensity)


def to_skimage(props: Dict[str, np.ndarray]) -> Dict[str, np.ndarray]:
    """The table in scikit-image's names and conventions (see the module docstring)."""
    x0, y0, w, h = (props["BoundingBox"][:, i] for i in range(4))
    major = np.sqrt(np.maximum(props["MajorAxisLength"] ** 2 - 4.0 / 3.0, 0.0))
    minor = np.sqrt(np.maximum(props["MinorAxisLength"] ** 2 - 4.0 / 3.0, 0.0))
    with np.errstate(invalid="ignore", divide="ignore"):
        ecc = np.sqrt(np.maximum(1.0 - (minor / major) ** 2, 0.0))
    orient = np.deg2rad(props["Orientation"] - 90.0)
    orient = np.where(orient < -np.pi / 2 - 1e-12, orient + np.pi, orient)
    return {
        "label": props["Label"],
        "area": props["Area"],
        "centroid": props["Centroid"][:, ::-1],
        "bbox": np.stack([y0 + 0.5, x0 + 0.5, y0 + 0.5 + h, x0 + 0.5 + w], axis=1),
        "axis_major_length": major,
        "axis_minor_length": minor,
        "eccentricity": ecc,
        "orientation": orient,
        "area_convex": props["ConvexArea"],
        "area_filled": props["FilledArea"],
        "solidity": props["Solidity"],
        "extent": props["Extent"],
        "equivalent_diameter_area": props["EquivDiameter"],
    }


@dataclass(frozen=True)
class PolynomialCalibration:
    """A polynomial from pixel measurements to physical sizes, fitted by least squares on
    an interval mapped to [-1, 1] (well conditioned for high degrees).

    ``calibration(pixels)`` applies it; ``rms`` and ``max_error`` are the residuals on the
    fitting data, ``domain`` the measured range (extrapolation beyond it is allowed but
    unreliable for high degrees).
    """

    degree: int
    coefficients: np.ndarray  # of the polynomial in the mapped variable, lowest order first
    domain: tuple
    rms: float
    max_error: float

    def __call__(self, pixels) -> np.ndarray:
        x = np.asarray(pixels, dtype=float)
        return np.polynomial.polynomial.polyval(self._map(x), self.coefficients)

    def _map(self, x: np.ndarray) -> np.ndarray:
        lo, hi = self.domain
        return (2.0 * x - (lo + hi)) / (hi - lo)


def fit_calibration(pixels, sizes, degree: int) -> PolynomialCalibration:
    """Fits ``sizes ~ p(pixels)`` with a polynomial of ``degree`` (e.g. 5 for washers'
    inner diameters against their outer size in pixels, 3 for bolt lengths). Needs at
    least degree + 1 distinct measurements, all finite."""
    x = np.asarray(pixels, dtype=float).ravel()
    y = np.asarray(sizes, dtype=float).ravel()
    if isinstance(degree, bool) or not isinstance(degree, (int, np.integer)) or degree < 0:
        raise InvalidInputError(f"degree must be an integer >= 0, got {degree!r}")
    if x.shape != y.shape:
        raise InvalidInputError(f"pixels and sizes differ in length: {x.size} and {y.size}")
    if not (np.isfinite(x).all() and np.isfinite(y).all()):
        raise InvalidInputError("pixels and sizes must be finite")
    distinct = np.unique(x).size
    if distinct < degree + 1:
        raise InvalidInputError(f"a degree-{degree} calibration needs >= {degree + 1} distinct measurements, "
                                f"got {distinct}")
    lo, hi = float(x.min()), float(x.max())
    if hi == lo:
        hi = lo + 1.0
    t = (2.0 * x - (lo + hi)) / (hi - lo)
    V = np.polynomial.polynomial.polyvander(t, degree)
    coef, *_ = np.linalg.lstsq(V, y, rcond=None)
    residual = V @ coef - y
    return PolynomialCalibration(int(degree), coef, (lo, hi), float(np.sqrt(np.mean(residual ** 2))),
                                 float(np.max(np.abs(residual))))

"""Morphology of 2D images with an exact disk, Otsu thresholds and binarisation.

Images are (H, W) numpy arrays of bool, uint8, uint16, float32 or float64; results keep
the input's dtype (masks come back as bool). A colour image, an empty one, NaN pixels or
another dtype raise :class:`rvc.InvalidInputError`.

The structuring element is the exact disk {(dx, dy): dx^2 + dy^2 <= r^2}, the same set as
scikit-image's ``disk(r)`` and MATLAB's ``strel('disk', r, 0)``. MATLAB's default
``strel('disk', r)`` (N = 4) is not that disk: it is decomposed into periodic line
elements for speed, which gives a polygon (an octagon-like shape) that contains the exact
disk and is up to a few pixels wider along the diagonals, so MATLAB's default openings
remove slightly more. Use ``strel('disk', r, 0)`` in MATLAB to compare results pixel for
pixel. Pixels outside the image are ignored (MATLAB's padding for imerode and imdilate):
an erosion does not eat objects that touch the border.

Cost: each erosion or dilation takes about 3 r + 1 vectorised min/max passes per pixel
(incremental row spans of the disk), not the disk's pi r^2 pixels.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rvc import _image as _v
from rvc.errors import InvalidInputError

__all__ = [
    "disk",
    "erode",
    "dilate",
    "open",
    "close",
    "tophat",
    "bottomhat",
    "otsu_threshold",
    "binarize",
    "Binarization",
    "binarize_with_threshold",
]


def disk(radius: int) -> np.ndarray:
    """The exact disk of ``radius`` as a (2r+1, 2r+1) bool array."""
    return _v.disk(_radius(radius, minimum=0))


def _radius(radius, minimum: int = 1) -> int:
    if isinstance(radius, (bool, np.bool_)) or not isinstance(radius, (int, np.integer, float, np.floating)):
        raise InvalidInputError(f"radius must be an integer, got {radius!r}")
    if not float(radius).is_integer():
        raise InvalidInputError(f"radius must be an integer, got {radius}")
    if radius < minimum:
        raise InvalidInputError(f"radius must be >= {minimum}, got {radius}")
    return int(radius)


def erode(image: np.ndarray, radius: int) -> np.ndarray:
    """Minimum over the disk of ``radius`` around each pixel."""
    return _v.morphology(image, "erode", _radius(radius))


def dilate(image: np.ndarray, radius: int) -> np.ndarray:
    """Maximum over the disk of ``radius`` around each pixel."""
    return _v.morphology(image, "dilate", _radius(radius))


def open(image: np.ndarray, radius: int) -> np.ndarray:  # noqa: A001 - the operator's name
    """Opening, dilate(erode(image)): removes bright details smaller than the disk."""
    return _v.morphology(image, "open", _radius(radius))


def close(image: np.ndarray, radius: int) -> np.ndarray:
    """Closing, erode(dilate(image)): fills dark gaps smaller than the disk."""
    return _v.morphology(image, "close", _radius(radius))


def tophat(image: np.ndarray, radius: int) -> np.ndarray:
    """White top-hat, image - open(image): bright objects smaller than the disk on a
    background flattened of its slow illumination changes."""
    return _v.morphology(image, "tophat", _radius(radius))


def bottomhat(image: np.ndarray, radius: int) -> np.ndarray:
    """Black top-hat, close(image) - image: dark objects smaller than the disk."""
    return _v.morphology(image, "bottomhat", _radius(radius))


def otsu_threshold(image: np.ndarray) -> float:
    """Otsu's threshold t (foreground is image > t). Integer images use one histogram bin
    per level, floating-point ones 256 bins between their minimum and maximum, t being a
    bin centre (scikit-image's ``threshold_otsu``)."""
    return _v.otsu_threshold(image)


@dataclass(frozen=True)
class Binarization:
    """A foreground mask and the threshold that made it (``mask = image > threshold``)."""

    mask: np.ndarray
    threshold: float

    def __repr__(self) -> str:
        return f"Binarization(shape={self.mask.shape}, threshold={self.threshold:g}, foreground={int(self.mask.sum())})"


def binarize(image: np.ndarray, method: str | float = "otsu") -> np.ndarray:
    """Foreground mask ``image > t`` with t from Otsu's method (``method="otsu"``) or the
    number given as ``method``."""
    return binarize_with_threshold(image, method).mask


def binarize_with_threshold(image: np.ndarray, method: str | float = "otsu") -> Binarization:
    """:func:`binarize` with the threshold used."""
    if isinstance(method, str):
        if method != "otsu":
            raise InvalidInputError(f"binarize: method must be 'otsu' or a number, got {method!r}")
        t = otsu_threshold(image)
    else:
        t = float(method)
        if not np.isfinite(t):
            raise InvalidInputError(f"binarize: threshold must be finite, got {t}")
    image = np.asarray(image)
    if image.ndim != 2:
        otsu_threshold(image)  # raises the uniform shape error
    mask = image > t
    return Binarization(mask, t)

"""Morphology of 2D images with an exact disk, hole filling, area opening, Otsu
binarisation and labelling.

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

from typing import Tuple, Union

import numpy as np

from rvc._rvc import InvalidInputError
from rvc._rvc import vision as _v

__all__ = [
    "disk", "erode", "dilate", "open", "close", "tophat", "bottomhat", "fill_holes", "area_open",
    "otsu_threshold", "binarize", "label",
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


def fill_holes(mask: np.ndarray) -> np.ndarray:
    """``mask`` (nonzero = set) with its holes set: the background pixels that are not
    4-connected to the image border (MATLAB ``imfill(bw, 'holes')``)."""
    return _v.fill_holes(mask)


def area_open(mask: np.ndarray, min_area: int, connectivity: int = 8) -> np.ndarray:
    """``mask`` without its connected components of fewer than ``min_area`` pixels
    (MATLAB ``bwareaopen``); components of exactly ``min_area`` pixels are kept."""
    return _v.area_open(mask, int(min_area), int(connectivity))


def otsu_threshold(image: np.ndarray) -> float:
    """Otsu's threshold t (foreground is image > t). Integer images use one histogram bin
    per level, floating-point ones 256 bins between their minimum and maximum, t being a
    bin centre (scikit-image's ``threshold_otsu``)."""
    return _v.otsu_threshold(image)


def binarize(image: np.ndarray, method: Union[str, float] = "otsu", *,
             return_threshold: bool = False) -> Union[np.ndarray, Tuple[np.ndarray, float]]:
    """Foreground mask ``image > t`` with t from Otsu's method (``method="otsu"``) or the
    number given as ``method``."""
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
    return (mask, t) if return_threshold else mask


def label(mask: np.ndarray, connectivity: int = 8) -> Tuple[np.ndarray, int]:
    """Connected components of ``mask``: (labels (H, W) int32 with 1..count in row-major
    order of their first pixel, 0 background; count). MATLAB's ``bwlabel`` numbers in
    column-major order instead; the sets are the same."""
    if connectivity not in (4, 8):
        raise InvalidInputError(f"label: connectivity must be 4 or 8, got {connectivity}")
    mask = np.asarray(mask)
    if mask.size == 0:
        raise InvalidInputError(f"label: the mask is empty, shape {mask.shape}")
    return _v.label(mask, connectivity)

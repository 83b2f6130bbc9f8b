"""2D image analysis: morphology with an exact disk (:mod:`rvc.image.morphology`), Otsu
thresholds, hole filling, area opening, labelling and region properties with MATLAB's
definitions (:mod:`rvc.image.regions`), polynomial size calibration
(:mod:`rvc.image.size_calibration`) and the coin and washer/bolt pipelines
(:mod:`rvc.image.analysis2d`).

Images are (H, W) numpy arrays; the C++ core does the work (``rvc._image``, OpenCV only
for contours, no PCL).
"""

from rvc.image.morphology import (
    Binarization,
    binarize,
    binarize_with_threshold,
    bottomhat,
    close,
    dilate,
    disk,
    erode,
    open,
    otsu_threshold,
    tophat,
)
from rvc.image.regions import Labels, area_open, fill_holes, label, regionprops, to_skimage
from rvc.image.size_calibration import PolynomialCalibration, fit_calibration

__all__ = [
    "Binarization",
    "binarize",
    "binarize_with_threshold",
    "bottomhat",
    "close",
    "dilate",
    "disk",
    "erode",
    "open",
    "otsu_threshold",
    "tophat",
    "Labels",
    "area_open",
    "fill_holes",
    "label",
    "regionprops",
    "to_skimage",
    "PolynomialCalibration",
    "fit_calibration",
]

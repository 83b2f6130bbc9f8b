"""2D image analysis: morphology against a direct implementation and scikit-image, region
properties against closed forms and scikit-image through the documented mapping."""

import math

import numpy as np
import pytest
import rvc
from rvc.image import fit_calibration

DTYPES = [np.bool_, np.uint8, np.uint16, np.float32, np.float64]


def direct(image, radius, op):
    """Min or max over the exact disk, ignoring pixels outside the image."""
    H, W = image.shape
    out = np.empty_like(image)
    offsets = [
        (dy, dx)
        for dy in range(-radius, radius + 1)
        for dx in range(-radius, radius + 1)
        if dx * dx + dy * dy <= radius * radius
    ]
    for y in range(H):
        for x in range(W):
            vals = [image[y + dy, x + dx] for dy, dx in offsets if 0 <= y + dy < H and 0 <= x + dx < W]
            out[y, x] = op(vals)
    return out


def random_image(rng, dtype, shape=(23, 31)):
    if dtype is np.bool_:
        return rng.random(shape) < 0.6
    return (rng.random(shape) * 1000).astype(dtype)


def nested_rings(n, size=101):
    yy, xx = np.mgrid[0:size, 0:size]
    r = np.hypot(xx - size // 2, yy - size // 2)
    mask = np.zeros((size, size), bool)
    for k in range(n):
        mask |= (r >= 45 - 10 * k) & (r < 48 - 10 * k)
    return mask, r


def ellipse(shape, cx, cy, a, b, angle_deg):
    """Pixels whose centres lie in the ellipse, angle counter-clockwise with y up."""
    yy, xx = np.mgrid[0 : shape[0], 0 : shape[1]]
    t = math.radians(angle_deg)
    dx, dy = xx - cx, -(yy - cy)
    u = dx * math.cos(t) + dy * math.sin(t)
    w = -dx * math.sin(t) + dy * math.cos(t)
    return (u / a) ** 2 + (w / b) ** 2 <= 1


def shapes_image():
    labels = np.zeros((220, 260), np.int32)
    labels[ellipse(labels.shape, 60, 60, 45, 18, 30)] = 1
    labels[ellipse(labels.shape, 180, 60, 25, 25, 0)] = 2
    labels[140:190, 20:110] = 3
    labels[ellipse(labels.shape, 190, 160, 40, 15, -60)] = 4
    tri = np.tril(np.ones((40, 40), bool))
    labels[100:140, 120:160][tri] = 5
    return labels


def test_calibration_recovers_polynomial():
    x = np.linspace(20, 160, 12)
    true = np.polynomial.Polynomial([1.0, 0.2, -3e-3, 4e-5, -2e-7, 3e-10])
    cal = fit_calibration(x, true(x), 5)
    np.testing.assert_allclose(cal(x), true(x), atol=1e-8)
    assert cal.rms < 1e-9 and cal.domain == (20.0, 160.0)
    rng = np.random.default_rng(0)
    noisy = fit_calibration(x, 0.5 * x + rng.normal(0, 0.1, x.size), 1)
    assert noisy(100.0) == pytest.approx(50.0, abs=0.2)
    with pytest.raises(rvc.InvalidInputError, match="needs >= 6 distinct"):
        fit_calibration([1, 2, 3, 4, 5], [1, 2, 3, 4, 5], 5)
    with pytest.raises(rvc.InvalidInputError, match="finite"):
        fit_calibration([1, 2, np.nan], [1, 2, 3], 1)


# ---- bad input -----------------------------------------------------------------------------

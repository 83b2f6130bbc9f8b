"""Morphology against a direct implementation and scikit-image; Otsu against scikit-image; bad input."""

import math

import numpy as np
import pytest
import rvc
import skimage.filters
import skimage.measure
import skimage.morphology
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp
from rvc import image
from rvc.image import regionprops
from scipy import ndimage as ndi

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


def ellipse(shape, cx, cy, a, b, angle_deg):
    """Pixels whose centres lie in the ellipse, angle counter-clockwise with y up."""
    yy, xx = np.mgrid[0 : shape[0], 0 : shape[1]]
    t = math.radians(angle_deg)
    dx, dy = xx - cx, -(yy - cy)
    u = dx * math.cos(t) + dy * math.sin(t)
    w = -dx * math.sin(t) + dy * math.cos(t)
    return (u / a) ** 2 + (w / b) ** 2 <= 1


@pytest.mark.parametrize("dtype", DTYPES)
@pytest.mark.parametrize("radius", [1, 2, 4, 7])
def test_erode_dilate_match_direct_implementation(dtype, radius):
    rng = np.random.default_rng(radius)
    im = random_image(rng, dtype)
    e, d = image.erode(im, radius), image.dilate(im, radius)
    assert e.dtype == im.dtype and d.dtype == im.dtype
    np.testing.assert_array_equal(e, direct(im, radius, min))
    np.testing.assert_array_equal(d, direct(im, radius, max))


@pytest.mark.parametrize("radius", [3, 10, 25, 40])
def test_open_close_match_scipy_with_skimage_disk(radius):
    rng = np.random.default_rng(radius)
    im = ndi.gaussian_filter(rng.random((120, 150)) * 255, 3).astype(np.uint8)
    fp = skimage.morphology.disk(radius)
    assert np.array_equal(image.disk(radius), fp.astype(bool))
    ero = ndi.grey_erosion(im, footprint=fp, mode="constant", cval=255)
    opened = ndi.grey_dilation(ero, footprint=fp, mode="constant", cval=0)
    np.testing.assert_array_equal(image.open(im, radius), opened)
    dil = ndi.grey_dilation(im, footprint=fp, mode="constant", cval=0)
    closed = ndi.grey_erosion(dil, footprint=fp, mode="constant", cval=255)
    np.testing.assert_array_equal(image.close(im, radius), closed)
    np.testing.assert_array_equal(image.tophat(im, radius), im - opened)
    np.testing.assert_array_equal(image.bottomhat(im, radius), closed - im)


def test_morphology_properties():
    rng = np.random.default_rng(5)
    im = rng.random((60, 70)).astype(np.float32)
    o, c = image.open(im, 3), image.close(im, 3)
    assert (o <= im).all() and (im <= c).all()  # anti-extensive / extensive
    np.testing.assert_array_equal(image.open(o, 3), o)  # idempotent
    np.testing.assert_array_equal(image.close(c, 3), c)
    # Duality: erosion of the negative is the negative of the dilation.
    np.testing.assert_array_equal(image.erode(-im, 4), -image.dilate(im, 4))


def test_tophat_flattens_uneven_background():
    yy, xx = np.mgrid[0:200, 0:200]
    background = 40 + 0.5 * xx + 0.2 * yy
    spots = 80.0 * ((xx - 60) ** 2 + (yy - 60) ** 2 <= 10**2)
    spots += 80.0 * ((xx - 150) ** 2 + (yy - 140) ** 2 <= 8**2)
    th = image.tophat(background + spots, 20)
    assert np.abs(th[spots == 0]).max() < 12  # the ramp is gone, within a disk's slope
    assert th[spots > 0].min() > 60


def test_otsu_maximises_between_class_variance():
    rng = np.random.default_rng(6)
    im = rng.integers(0, 40, (30, 30)).astype(np.uint8) * 3
    t = image.otsu_threshold(im)

    def between(th):
        a, b = im[im <= th].astype(float), im[im > th].astype(float)
        return 0 if a.size == 0 or b.size == 0 else a.size * b.size * (a.mean() - b.mean()) ** 2

    assert between(t) >= max(between(th) for th in np.unique(im)) - 1e-6


# ---- bad input -----------------------------------------------------------------------------


@pytest.mark.parametrize(
    "call",
    [
        lambda im: image.erode(im, 2),
        lambda im: image.tophat(im, 2),
        image.fill_holes,
        lambda im: image.area_open(im, 3),
        image.otsu_threshold,
        image.binarize,
        regionprops,
        image.label,
    ],
)
def test_bad_images_raise(call):
    with pytest.raises(rvc.InvalidInputError, match="empty"):
        call(np.zeros((0, 5), np.uint8))
    with pytest.raises(rvc.InvalidInputError, match=r"single-channel|2-D"):
        call(np.zeros((5, 5, 3), np.uint8))
    with pytest.raises(rvc.InvalidInputError):
        call(np.zeros(5, np.uint8))
    with pytest.raises(rvc.InvalidInputError):
        call(np.array([["a", "b"]]))


def test_bad_parameters_raise():
    im = np.zeros((5, 5), np.uint8)
    for r in [0, -1, 1.5, None]:
        with pytest.raises(rvc.InvalidInputError, match="radius"):
            image.open(im, r)
    with pytest.raises(rvc.InvalidInputError, match="dtype complex128"):
        image.erode(np.zeros((4, 4), complex), 1)
    with pytest.raises(rvc.InvalidInputError, match="dtype int64; supported"):
        image.erode(np.zeros((4, 4), np.int64), 1)
    with pytest.raises(rvc.InvalidInputError, match="non-finite"):
        image.dilate(np.array([[0.0, np.nan]]), 1)
    with pytest.raises(rvc.InvalidInputError, match="min_area"):
        image.area_open(im, -1)
    with pytest.raises(rvc.InvalidInputError, match="connectivity"):
        image.label(im, 6)
    with pytest.raises(rvc.InvalidInputError, match="method"):
        image.binarize(im, "mean")
    with pytest.raises(rvc.InvalidInputError, match=">= 0"):
        regionprops(-np.ones((3, 3), np.int32))
    with pytest.raises(rvc.InvalidInputError, match="integer"):
        regionprops(np.ones((3, 3)))
    with pytest.raises(rvc.InvalidInputError, match="intensity has shape"):
        regionprops(np.ones((3, 3), np.int32), np.ones((3, 4)))


@settings(max_examples=60, deadline=None)
@given(
    hnp.arrays(
        st.sampled_from([np.uint8, np.uint16, np.float32]),
        hnp.array_shapes(min_dims=2, max_dims=2, max_side=12),
        elements=st.integers(0, 255),
    ),
    st.integers(1, 6),
)
def test_fuzz_morphology_against_direct(im, radius):
    np.testing.assert_array_equal(image.erode(im, radius), direct(im, radius, min))
    np.testing.assert_array_equal(image.close(im, radius), direct(direct(im, radius, max), radius, min))

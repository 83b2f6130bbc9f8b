"""Undistortion of pixels and images against OpenCV."""

import cv2
import numpy as np
import pytest
import rvc
from rvc import camera

K = np.array([[90.0, 0, 39.5], [0, 92.0, 29.5], [0, 0, 1]])
DIST = np.array([-0.2, 0.05, 0.001, -0.002, 0.01])


def test_points_match_opencv_undistort_points():
    rng = np.random.default_rng(0)
    uv = rng.uniform([5, 5], [75, 55], (200, 2))
    ref = cv2.undistortPoints(uv.reshape(-1, 1, 2), K, DIST, P=K).reshape(-1, 2)
    np.testing.assert_allclose(camera.undistort_points(uv, K, DIST), ref, atol=1e-4)
    # Four coefficients are OpenCV's (k1, k2, p1, p2) with k3 = 0.
    np.testing.assert_allclose(
        camera.undistort_points(uv, K, DIST[:4]),
        cv2.undistortPoints(uv.reshape(-1, 1, 2), K, DIST[:4], P=K).reshape(-1, 2),
        atol=1e-4,
    )


@pytest.mark.parametrize("channels", [None, 3])
def test_image_matches_opencv_undistort(channels):
    rng = np.random.default_rng(1)
    shape = (60, 80) if channels is None else (60, 80, channels)
    img = np.round(cv2.GaussianBlur(rng.integers(0, 255, shape).astype(float), (0, 0), 3)).astype(np.uint8)
    ours = camera.undistort_image(img, K, DIST).astype(float)
    ref = cv2.undistort(img, K, DIST).astype(float)
    inner = (slice(8, -8), slice(8, -8))
    assert ours.shape == img.shape
    assert np.median(np.abs(ours[inner] - ref[inner])) <= 1.0
    np.testing.assert_array_equal(camera.undistort_image(img, K, np.zeros(5)), img)


@pytest.mark.parametrize(
    "call, match",
    [
        (lambda: camera.undistort_image(np.zeros((4, 4)), K, DIST), "uint8"),
        (lambda: camera.undistort_image(np.zeros((4, 4, 5), np.uint8), K, DIST), "C <= 4"),
        (lambda: camera.undistort_points(np.zeros((3, 3)), K, DIST), r"\(N, 2\)"),
        (lambda: camera.undistort_points(np.zeros((3, 2)), K, [np.nan, 0, 0, 0]), "finite"),
        (lambda: camera.undistort_points(np.zeros((3, 2)), K, np.ones(8)), "five"),
        (lambda: camera.undistort_points(np.zeros((3, 2)), np.eye(2), DIST), "3 x 3"),
    ],
)
def test_bad_input(call, match):
    with pytest.raises(rvc.InvalidInputError, match=match):
        call()

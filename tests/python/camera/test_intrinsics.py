"""Camera pose: Fiore's linear method against the ground truth and OpenCV, refinement,
RANSAC, projection and the intrinsics helpers."""

import cv2
import numpy as np
import pytest
import rvc
from hypothesis import strategies as st
from rvc import vision
from scipy.spatial.transform import Rotation

K = np.array([[800.0, 0.0, 320.5], [0.0, 790.0, 240.5], [0.0, 0.0, 1.0]])


def scene(n, rng, *, planar=False, noise_px=0.0, distance=6.0, spread=1.0):
    """n model points in a cube (or a tilted square) of half-side `spread`, seen by a random
    camera `distance` away; returns (X, x, R, t)."""
    X = rng.uniform(-spread, spread, (n, 3))
    if planar:
        X[:, 2] = 0.0
        X = X @ Rotation.from_rotvec(rng.normal(size=3) * 0.5).as_matrix().T
    R = Rotation.random(random_state=rng.integers(1 << 31)).as_matrix()
    t = np.array([0.0, 0.0, distance]) + rng.normal(size=3) * 0.2
    c = X @ R.T + t
    x = c[:, :2] / c[:, 2:] * [K[0, 0], K[1, 1]] + K[:2, 2]
    return X, x + rng.normal(size=x.shape) * noise_px, R, t


def opencv_pose(X, x, flags):
    ok, rvec, tvec = cv2.solvePnP(X, x, K, None, flags=flags)
    assert ok
    return cv2.Rodrigues(rvec)[0], tvec.ravel()


finite = st.floats(-1e3, 1e3, allow_nan=False)


def test_intrinsics_from_35mm():
    k = vision.intrinsics_from_35mm(36.0, 1024, 768)  # 36 mm across 36 mm: fx equals the width
    assert (k.fx, k.fy, k.cx, k.cy) == (1024.0, 1024.0, 511.5, 383.5)
    portrait = vision.intrinsics_from_35mm(24.0, 600, 900)
    assert portrait.fx == pytest.approx(24.0 * 900 / 36.0)
    # The horizontal field of view of a 36 mm wide sensor behind a 24 mm lens.
    wide = vision.intrinsics_from_35mm(24.0, 3000, 2000)
    assert 2 * np.degrees(np.arctan(1500 / wide.fx)) == pytest.approx(2 * np.degrees(np.arctan(18 / 24)))
    with pytest.raises(rvc.InvalidInputError, match="focal_35mm"):
        vision.intrinsics_from_35mm(-5, 100, 100)

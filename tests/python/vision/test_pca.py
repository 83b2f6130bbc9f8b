"""PCA canonical frames against numpy and under rigid motions; bad input."""

from __future__ import annotations

import numpy as np
import pytest
import rvc
from hypothesis import strategies as st
from rvc import vision
from rvc.geometry import random_rotation


def skewed_shape(rng, n=5000):
    """A shape with distinct variances and nonzero skewness along every axis."""
    p = rng.normal(size=(n, 3)) * [0.3, 0.15, 0.05]
    return p + [0.4, 0.2, 0.06] * rng.exponential(size=(n, 3)) * [0.3, 0.2, 0.1]


finite = st.floats(-1e3, 1e3)


def test_eigenvalues_agree_with_numpy_eigh():
    rng = np.random.default_rng(0)
    p = skewed_shape(rng) + [10.0, -4.0, 2.5]
    f = vision.canonical_frame(p)
    cov = np.cov(p.T, bias=True)
    w, V = np.linalg.eigh(cov)
    np.testing.assert_allclose(f.eigenvalues, w[::-1], rtol=1e-12)
    np.testing.assert_allclose(f.covariance, cov, rtol=1e-11, atol=1e-15)
    np.testing.assert_allclose(f.centroid, p.mean(axis=0), rtol=1e-14)
    for k in range(3):  # same axes up to sign
        assert abs(abs(f.axes[:, k] @ V[:, 2 - k]) - 1) < 1e-10
    np.testing.assert_allclose(f.axes.T @ f.axes, np.eye(3), atol=1e-14)
    assert np.linalg.det(f.axes) == pytest.approx(1.0, abs=1e-14)


def test_covariance_keeps_its_digits_far_from_the_origin():
    # One-pass float covariance (PCL's) loses the small eigenvalue here; double about a shift does not.
    rng = np.random.default_rng(1)
    p = skewed_shape(rng, 20000) * [1, 1, 0.05] + [1000.0, 2000.0, -500.0]
    f = vision.canonical_frame(p)
    w = np.linalg.eigvalsh(np.cov(p.T, bias=True))
    np.testing.assert_allclose(f.eigenvalues, w[::-1], rtol=1e-9)


def test_canonical_pose_is_invariant_under_rigid_motions():
    rng = np.random.default_rng(2)
    p = skewed_shape(rng)
    ref, f0 = vision.canonicalize(p)
    assert (f0.skewness > 0).all()
    for _ in range(100):
        R, t = random_rotation(rng), rng.uniform(-5, 5, 3)
        q, f = vision.canonicalize(p @ R.T + t)
        np.testing.assert_allclose(q, ref, atol=1e-9)
        np.testing.assert_allclose(f.axes, R @ f0.axes, atol=1e-9)
        np.testing.assert_allclose(f.centroid, R @ f0.centroid + t, atol=1e-9)


def test_a_symmetric_shape_gets_a_deterministic_sign():
    # A box grid: zero skewness, the farthest point decides; the transform still maps the shape.
    g = np.stack(np.meshgrid(np.linspace(-2, 2, 9), np.linspace(-1, 1, 7), np.linspace(-0.5, 0.5, 5)), -1)
    p = g.reshape(-1, 3)
    p = np.vstack([p, [[2.5, 1.2, 0.0]]])  # one farther point breaks the tie
    q, f = vision.canonicalize(p)
    assert q[-1, 0] > 0 and q[-1, 1] > 0
    T = f.transform
    np.testing.assert_allclose(q @ T[:3, :3].T + T[:3, 3], p, atol=1e-12)


@pytest.mark.parametrize(
    "points, match",
    [
        (np.zeros((2, 3)), "at least 3"),
        (np.array([[0, 0, 0], [1, 1, 1], [2, 2, 2.0], [3, 3, 3]]), "less than a plane"),
        (np.array([[0, 0, 0], [1, 0, 0], [0, 1, np.nan]]), "point 2 is not finite"),
        (np.zeros((4, 2)), "shape"),
        (np.array([[1e200, 0, 0], [0, 1, 0], [0, 0, 1]]), "too large"),
    ],
)
def test_pca_bad_input(points, match):
    with pytest.raises(rvc.InvalidInputError, match=match):
        vision.canonical_frame(points)


def test_third_moment_of_an_elongated_symmetric_cloud_is_not_rounding_noise():
    # 500:1 elongated, mirrored across the second axis: its third central moment there is 0.
    # Expanding it from raw xyz moments would leave eps sqrt(n) sd0^3 of rounding, far above
    # sd1^3; projecting each point first leaves none of that.
    rng = np.random.default_rng(5)
    A = rng.normal(size=(100_000, 3)) * [1.0, 0.02, 0.002]
    A[:, 0] = np.abs(A[:, 0]) ** 1.5
    B = A * [1.0, -1.0, 1.0]
    R = random_rotation(np.random.default_rng(6))  # the axes mix every coordinate
    P = np.r_[A, B] @ R.T + [3.0, -1.0, 2.0]
    f = vision.canonical_frame(P)
    c = P - P.mean(axis=0)
    sd1 = np.sqrt(f.eigenvalues[1])
    assert abs(f.skewness[1]) < 1e-9 * sd1**3
    np.testing.assert_allclose(f.skewness[0], np.mean((c @ f.axes[:, 0]) ** 3), rtol=1e-9)

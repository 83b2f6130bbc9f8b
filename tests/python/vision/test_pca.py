"""PCA canonical frames, RANSAC planes and lines, boundaries and corners: oracles and properties."""

from __future__ import annotations

import numpy as np
import pytest
import rvc
from hypothesis import strategies as st
from rvc import vision


def random_rotation(rng):
    q, r = np.linalg.qr(rng.normal(size=(3, 3)))
    q *= np.sign(np.diag(r))
    if np.linalg.det(q) < 0:
        q[:, 0] = -q[:, 0]
    return q


def skewed_shape(rng, n=5000):
    """A shape with distinct variances and nonzero skewness along every axis."""
    p = rng.normal(size=(n, 3)) * [0.3, 0.15, 0.05]
    return p + [0.4, 0.2, 0.06] * rng.exponential(size=(n, 3)) * [0.3, 0.2, 0.1]


def noisy_plane(rng, n=20000, outliers=0.3, noise=0.001):
    ni = int(n * (1 - outliers))
    R = random_rotation(rng)
    inl = np.c_[rng.uniform(-0.5, 0.5, (ni, 2)), rng.normal(0, noise, ni)]
    out = rng.uniform(-0.5, 0.5, (n - ni, 3))
    t = np.array([0.1, -0.2, 1.2])
    return np.r_[inl, out] @ R.T + t, R[:, 2], t, ni


def angle_deg(a, b):
    return np.degrees(np.arccos(min(1.0, abs(float(np.dot(a, b)) / np.linalg.norm(a) / np.linalg.norm(b)))))


finite = st.floats(-1e3, 1e3)


def rectangle_cloud(H=120, W=160, noise=0.0):
    """A camera facing a tilted rectangle on a far background: returns cloud, mask, corners."""
    K = vision.Intrinsics(200.0, 200.0, (W - 1) / 2, (H - 1) / 2)
    n = np.array([0.0, -0.3, -1.0]) / np.linalg.norm([0.0, -0.3, -1.0])
    d0 = 1.0
    v, u = np.mgrid[0:H, 0:W]
    rays = np.stack([(u - K.cx) / K.fx, (v - K.cy) / K.fy, np.ones_like(u, float)], -1)
    z = d0 / -(rays @ n)  # n . (z ray) + d0 = 0
    P = rays * z[..., None]
    # In-plane axes: a rectangle 0.2 x 0.12 rotated by 25 degrees in the plane.
    e1 = np.cross(n, [0, 1.0, 0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(n, e1)
    c0 = np.array([0.0, 0.0, d0 / -n[2]])  # where the optical axis meets the plane
    th = np.radians(25)
    a1, a2 = np.cos(th) * e1 + np.sin(th) * e2, -np.sin(th) * e1 + np.cos(th) * e2
    rel = P - c0
    s1, s2 = rel @ a1, rel @ a2
    inside = (np.abs(s1) <= 0.10) & (np.abs(s2) <= 0.06)
    depth = np.where(inside, z, 3.0).astype(np.float32)
    rng = np.random.default_rng(0)
    depth += (rng.normal(0, noise, depth.shape)).astype(np.float32)
    corners = np.array([c0 + sa * 0.10 * a1 + sb * 0.06 * a2 for sa, sb in [(1, 1), (-1, 1), (-1, -1), (1, -1)]])
    cloud = vision.cloud_from_depth(depth, K, zmax=2.0)
    return cloud, inside, corners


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

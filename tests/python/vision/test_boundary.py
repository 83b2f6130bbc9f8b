"""Boundaries of masks in organised clouds: side lines and corners of a rectangle; bad masks."""

from __future__ import annotations

import numpy as np
import pytest
import rvc
from rvc import vision


def angle_deg(a, b):
    return np.degrees(np.arccos(min(1.0, abs(float(np.dot(a, b)) / np.linalg.norm(a) / np.linalg.norm(b)))))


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


def test_boundary_lines_and_corners_of_a_rectangle():
    cloud, mask, corners = rectangle_cloud(noise=0.0005)
    assert not (mask[0].any() or mask[-1].any() or mask[:, 0].any() or mask[:, -1].any())
    plane = vision.fit_plane(cloud.select(mask), threshold=0.003)
    b = vision.fit_boundary(cloud, mask, plane=plane)
    assert len(b.lines) == 4 and len(b.corners) == 4
    err = np.linalg.norm(b.corners[:, None] - corners[None], axis=2).min(axis=1)
    assert err.max() < 0.004  # pixels here are about 5 mm
    assert (np.abs(plane.distance(b.corners)) < 1e-9).all()
    # Each side is parallel to one rectangle edge (to the staircase of 20 to 40 contour pixels).
    edges = np.roll(corners, -1, axis=0) - corners
    for ln in b.lines:
        assert min(angle_deg(ln.direction, e) for e in edges) < 1.5
    assert b.contour.shape[1] == 2 and mask[b.contour[:, 1], b.contour[:, 0]].all()


def test_boundary_of_an_empty_mask_is_empty_and_bad_masks_raise():
    cloud, mask, _ = rectangle_cloud()
    b = vision.fit_boundary(cloud, np.zeros_like(mask))
    assert len(b.contour) == 0 and len(b.lines) == 0 and b.corners.shape == (0, 3)
    with pytest.raises(rvc.InvalidInputError, match="shape"):
        vision.fit_boundary(cloud, mask[:-1])
    with pytest.raises(rvc.InvalidInputError, match="trim"):
        vision.fit_boundary(cloud, mask, trim=0.7)

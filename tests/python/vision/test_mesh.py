"""Organised meshes: triangles per cell, holes and discontinuities, colours."""

from __future__ import annotations

import numpy as np
import pytest
from rvc import vision

K = vision.Intrinsics(525.0, 520.0, 319.5, 239.5)


def surface(H=40, W=50, tilt=0.2):
    v, u = np.mgrid[0:H, 0:W]
    return (1.0 + tilt * u / W + 0.05 * np.sin(v / 7.0)).astype(np.float32)


def test_mesh_of_a_hole_free_surface_has_two_triangles_per_cell():
    c = vision.cloud_from_depth(surface(), K)
    m = vision.mesh_from_organized(c)
    H, W = c.shape
    assert len(m.faces) == 2 * (H - 1) * (W - 1)
    assert len(m.vertices) == H * W
    # Every face is counter-clockwise seen from the camera: its normal points towards the origin.
    centre = m.vertices[m.faces].mean(axis=1)
    assert (np.einsum("ij,ij->i", m.normals(), -centre) > 0).all()


def test_mesh_skips_invalid_pixels_and_discontinuities():
    depth = surface()
    rng = np.random.default_rng(3)
    holes = rng.random(depth.shape) < 0.05
    depth[:, 30:] += 0.5  # an occlusion edge between columns 29 and 30
    depth[holes] = 0
    c = vision.cloud_from_depth(depth, K)
    m = vision.mesh_from_organized(c)
    u = m.pixel % c.shape[1]
    assert not holes.ravel()[m.pixel].any()
    fu = u[m.faces]
    assert not ((fu.min(axis=1) <= 29) & (fu.max(axis=1) >= 30)).any(), "a face bridges the depth jump"
    # Oracle: count the faces a direct loop over 2 x 2 cells would make.
    ok = c.valid
    H, W = ok.shape
    expected = 0
    for r in range(H - 1):
        for col in range(W - 1):
            if col == 29:
                continue
            n = int(ok[r, col]) + int(ok[r, col + 1]) + int(ok[r + 1, col]) + int(ok[r + 1, col + 1])
            expected += 2 if n == 4 else 1 if n == 3 else 0
    assert len(m.faces) == expected
    bridged = vision.mesh_from_organized(c, max_depth_jump=0)
    assert len(bridged.faces) > len(m.faces)
    short = vision.mesh_from_organized(c, max_edge=1e-4)
    assert len(short.faces) == 0


def test_mesh_colours_are_the_pixels_colours():
    depth = surface(6, 7)
    rgb = np.random.default_rng(4).integers(0, 255, (6, 7, 3)).astype(np.uint8)
    c = vision.cloud_from_depth(depth, K, rgb=rgb)
    m = vision.mesh_from_organized(c)
    np.testing.assert_array_equal(m.colors, rgb.reshape(-1, 3)[m.pixel])


@pytest.mark.parametrize("name, binary", [("m.ply", True), ("m.ply", False), ("m.obj", False)])
def test_mesh_files_round_trip(tmp_path, name, binary):
    c = vision.cloud_from_depth(surface(8, 9), K, rgb=np.full((8, 9, 3), 77, np.uint8))
    m = vision.mesh_from_organized(c)
    vision.write_mesh(tmp_path / name, m, binary=binary)
    back = vision.read_mesh(tmp_path / name)
    np.testing.assert_allclose(back.vertices, m.vertices, rtol=1e-6)
    np.testing.assert_array_equal(back.faces, m.faces)
    if name.endswith(".ply"):
        np.testing.assert_array_equal(back.colors, m.colors)

"""Back-projection and organised meshes against closed forms; cloud and mesh files round-trip."""

from __future__ import annotations

import numpy as np
import pytest
import rvc
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp
from rvc import vision

K = vision.Intrinsics(525.0, 520.0, 319.5, 239.5)


def closed_form(depth, K, zmin, zmax):
    H, W = depth.shape
    v, u = np.mgrid[0:H, 0:W]
    z = depth.astype(np.float64)
    ok = np.isfinite(z) & (z > 0) & (z >= zmin) & (z <= zmax)
    return np.stack([(u - K.cx) * z / K.fx, (v - K.cy) * z / K.fy, z], axis=-1), ok


def test_back_projection_matches_the_closed_form():
    rng = np.random.default_rng(1)
    depth = rng.uniform(0.3, 2.0, (48, 64)).astype(np.float32)
    depth[rng.random(depth.shape) < 0.1] = 0
    depth[3, 4] = np.nan
    depth[5, 6] = -1
    c = vision.cloud_from_depth(depth, K, zmin=0.5, zmax=1.5)
    xyz, ok = closed_form(depth, K, 0.5, 1.5)
    np.testing.assert_array_equal(c.valid, ok)
    assert c.count == ok.sum()
    np.testing.assert_allclose(c.xyz[ok], xyz[ok], rtol=3e-7, atol=1e-7)
    assert np.isnan(c.xyz[~ok]).all()
    pts, pix = c.valid_points()
    np.testing.assert_array_equal(pix, np.flatnonzero(ok.ravel()))
    np.testing.assert_allclose(pts, xyz[ok], rtol=3e-7, atol=1e-7)
    assert pts.dtype == np.float64 and pts.shape == (ok.sum(), 3)


def test_uint16_millimetres_agree_with_float_metres():
    rng = np.random.default_rng(2)
    mm = rng.integers(0, 3000, (30, 40)).astype(np.uint16)
    a = vision.cloud_from_depth(mm, K, zmin=0.4, zmax=2.5)
    b = vision.cloud_from_depth(mm.astype(np.float32) / 1000, K, zmin=0.4, zmax=2.5)
    np.testing.assert_array_equal(a.valid, b.valid)
    np.testing.assert_allclose(a.xyz[a.valid], b.xyz[b.valid], rtol=1e-6)
    c = vision.cloud_from_depth(mm, K.K, zmin=400, zmax=2500, depth_scale=1.0)  # millimetres throughout
    np.testing.assert_array_equal(c.valid, a.valid)


def test_colours_follow_the_valid_pixels():
    depth = np.ones((4, 5), np.float32)
    depth[1, 2] = 0
    rgb = np.arange(60, dtype=np.uint8).reshape(4, 5, 3)
    c = vision.cloud_from_depth(depth, K, rgb=rgb)
    np.testing.assert_array_equal(c.colors, rgb[depth > 0])


@pytest.mark.parametrize(
    "bad, match",
    [
        (dict(depth=np.zeros((0, 5), np.float32)), "empty"),
        (dict(depth=np.ones((3, 4, 2), np.float32)), "2-D"),
        (dict(depth=np.array([["a"]])), "numeric"),
        (dict(zmin=2.0, zmax=1.0), "zmin"),
        (dict(zmin=np.nan), "NaN"),
        (dict(depth_scale=0.0), "depth_scale"),
        (dict(rgb=np.zeros((4, 4, 3), np.uint8)), "rgb"),
        (dict(rgb=np.zeros((4, 5, 3), np.float32)), "uint8"),
    ],
)
def test_bad_depth_input_raises(bad, match):
    args = dict(depth=np.ones((4, 5), np.float32), K=K, zmin=0.0, zmax=10.0)
    args.update(bad)
    depth = args.pop("depth")
    Kx = args.pop("K")
    with pytest.raises(rvc.InvalidInputError, match=match):
        vision.cloud_from_depth(depth, Kx, **args)


def test_zero_focal_length_and_bad_matrix_raise():
    with pytest.raises(rvc.InvalidInputError, match="fx=0"):
        vision.Intrinsics(0.0, 500.0, 1.0, 1.0)
    with pytest.raises(rvc.InvalidInputError, match="fy=nan"):
        vision.Intrinsics(500.0, np.nan, 1.0, 1.0)
    with pytest.raises(rvc.InvalidInputError, match="3 x 3"):
        vision.cloud_from_depth(np.ones((2, 2)), np.eye(4))


def test_all_invalid_depth_gives_an_empty_cloud():
    c = vision.cloud_from_depth(np.zeros((6, 7), np.float32), K)
    assert c.count == 0 and c.points.shape == (0, 3)
    m = vision.mesh_from_organized(c)
    assert m.vertices.shape == (0, 3) and m.faces.shape == (0, 3)


@given(hnp.arrays(np.float32, hnp.array_shapes(min_dims=2, max_dims=2, max_side=12),
                  elements=st.one_of(st.floats(-1e3, 1e3, width=32), st.sampled_from([np.nan, np.inf, -np.inf]))))
def test_fuzz_back_projection_and_mesh(depth):
    c = vision.cloud_from_depth(depth, K, zmin=0.1, zmax=100)
    _, ok = closed_form(depth, K, 0.1, 100)
    np.testing.assert_array_equal(c.valid, ok)
    m = vision.mesh_from_organized(c)
    assert len(m.vertices) == ok.sum()
    if len(m.faces):
        assert m.faces.min() >= 0 and m.faces.max() < len(m.vertices)
        assert ok.ravel()[m.pixel[m.faces]].all()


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


@pytest.mark.parametrize("ext", ["ply", "pcd"])
@pytest.mark.parametrize("binary", [True, False])
@pytest.mark.parametrize("coloured", [True, False])
def test_cloud_files_round_trip(tmp_path, ext, binary, coloured):
    rng = np.random.default_rng(5)
    pts = rng.normal(size=(200, 3)).astype(np.float32)
    colors = rng.integers(0, 256, (200, 3)).astype(np.uint8) if coloured else None
    path = tmp_path / f"c.{ext}"
    vision.write_cloud(path, pts, colors, binary=binary)
    back, bc = vision.read_cloud(path)
    np.testing.assert_allclose(back, pts, rtol=1e-6, atol=1e-6)  # ASCII keeps about 7-8 digits
    if coloured:
        np.testing.assert_array_equal(bc, colors)
    else:
        assert bc is None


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


def test_file_errors_are_clear(tmp_path):
    with pytest.raises(rvc.InvalidInputError, match="no such file"):
        vision.read_cloud(tmp_path / "missing.ply")
    with pytest.raises(rvc.InvalidInputError, match=r"\.ply or \.pcd"):
        vision.write_cloud(tmp_path / "x.xyz", np.zeros((3, 3)))
    with pytest.raises(rvc.InvalidInputError, match="non-finite"):
        vision.write_cloud(tmp_path / "x.ply", np.array([[0, 0, np.nan]]))
    with pytest.raises(rvc.InvalidInputError, match="colors must have shape"):
        vision.write_cloud(tmp_path / "x.ply", np.zeros((3, 3)), np.zeros((2, 3), np.uint8))
    with pytest.raises(rvc.InvalidInputError, match="outside"):
        vision.write_mesh(tmp_path / "x.ply", vision.Mesh(np.zeros((3, 3), np.float32), np.array([[0, 1, 5]])))
    for name in ["junk.pcd", "junk.ply"]:
        (tmp_path / name).write_text("not a cloud file\n")
        with pytest.raises(rvc.InvalidInputError, match="not a"):
            vision.read_cloud(tmp_path / name)
    (tmp_path / "empty.obj").write_text("")
    with pytest.raises(rvc.InvalidInputError):
        vision.read_mesh(tmp_path / "empty.obj")

"""Voxel fusion against a numpy grouping, and its 63-bit limit."""

import numpy as np
import pytest
import rvc
from hypothesis import given
from hypothesis import strategies as st
from rvc import camera


def grouped_means(P, N, C, voxel):
    cell = np.floor(P / voxel).astype(np.int64)
    _, inv, counts = np.unique(cell, axis=0, return_inverse=True, return_counts=True)
    inv = inv.ravel()

    def mean(values):
        out = np.zeros((len(counts), values.shape[1]))
        np.add.at(out, inv, values)
        return out / counts[:, None]

    n = mean(N)
    return mean(P), n / np.linalg.norm(n, axis=1, keepdims=True), mean(C.astype(float))


@given(seed=st.integers(0, 2**32 - 1), voxel=st.floats(0.01, 2.0))
def test_means_match_a_numpy_grouping(seed, voxel):
    rng = np.random.default_rng(seed)
    P = rng.normal(size=(300, 3))
    N = rng.normal(size=(300, 3))
    C = rng.integers(0, 256, (300, 3)).astype(np.uint8)
    f = camera.fuse_voxels(P, N, C, voxel=voxel)
    p, n, c = grouped_means(P, N, C, voxel)
    np.testing.assert_allclose(f.points, p, atol=1e-12)
    np.testing.assert_allclose(f.normals, n, atol=1e-12)
    assert np.max(np.abs(f.colors - c)) <= 0.5 + 1e-9
    assert len(f) == len(p) and camera.fuse_voxels(P, N, voxel=voxel).colors is None


def test_a_grid_beyond_63_bits_is_refused_with_its_span():
    P = np.array([[0.0, 0, 0], [1e6, 1e6, 1e6]])
    N = np.tile([0.0, 0, 1], (2, 1))
    assert len(camera.fuse_voxels(P, N, voxel=1.0)) == 2
    with pytest.raises(rvc.InvalidInputError, match="spans 1000000001 x"):
        camera.fuse_voxels(P, N, voxel=1e-3)
    with pytest.raises(rvc.InvalidInputError, match="voxel"):
        camera.fuse_voxels(P, N, voxel=0.0)
    with pytest.raises(rvc.InvalidInputError, match="not finite"):
        camera.fuse_voxels(np.array([[np.nan, 0, 0]]), N[:1], voxel=1.0)
    with pytest.raises(rvc.InvalidInputError, match="rows"):
        camera.fuse_voxels(P, N[:1], voxel=1.0)

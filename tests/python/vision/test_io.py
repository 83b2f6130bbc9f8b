"""Cloud and mesh files round-trip through PCL; clear errors."""

from __future__ import annotations

import numpy as np
import pytest
import rvc
from rvc import vision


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

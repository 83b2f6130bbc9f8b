"""Cloud and mesh files (.ply, .pcd, .obj) through PCL."""

from __future__ import annotations

import os
from typing import NamedTuple

import numpy as np

from rvc import _vision as _v
from rvc.vision.mesh import Mesh

__all__ = ["Cloud", "read_cloud", "write_cloud", "read_mesh", "write_mesh"]


def _path(path: str | os.PathLike) -> str:
    return os.fspath(path)


def write_cloud(
    path: str | os.PathLike, points: np.ndarray, colors: np.ndarray | None = None, *, binary: bool = True
) -> None:
    """Write (N, 3) points (and (N, 3) uint8 or [0, 1] float colours) as .ply or .pcd, through PCL."""
    _v.write_cloud(_path(path), points, colors, binary)


class Cloud(NamedTuple):
    """Points read from a file: (N, 3) float32, and their colours (N, 3) uint8 or None."""

    points: np.ndarray
    colors: np.ndarray | None


def read_cloud(path: str | os.PathLike) -> Cloud:
    """The points (N, 3) float32 and colours (N, 3) uint8 (or None) of a .ply or .pcd file."""
    return Cloud(*_v.read_cloud(_path(path)))


def write_mesh(path: str | os.PathLike, mesh: Mesh, *, binary: bool = True) -> None:
    """Write a mesh as .ply (binary or ASCII, with vertex colours) or .obj (ASCII), through PCL."""
    _v.write_mesh(_path(path), mesh.vertices, mesh.faces, mesh.colors, binary)


def read_mesh(path: str | os.PathLike) -> Mesh:
    """A mesh from .ply or .obj (polygons fanned into triangles)."""
    v, f, c = _v.read_mesh(_path(path))
    return Mesh(v, f, c)

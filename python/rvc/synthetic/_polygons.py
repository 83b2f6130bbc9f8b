"""Convex polygons in the plane, for laying out synthetic objects without overlap."""

from __future__ import annotations

import numpy as np


def separated(p: np.ndarray, q: np.ndarray, gap: float) -> bool:
    """Whether convex polygons p, q (n, 2) are at least ``gap`` apart along one of their
    edge normals (the separating-axis test)."""
    for poly in (p, q):
        edges = np.roll(poly, -1, axis=0) - poly
        normals = np.column_stack([edges[:, 1], -edges[:, 0]]) / np.linalg.norm(edges, axis=1)[:, None]
        pp, qq = p @ normals.T, q @ normals.T
        if np.any((pp.min(axis=0) >= qq.max(axis=0) + gap) | (qq.min(axis=0) >= pp.max(axis=0) + gap)):
            return True
    return False

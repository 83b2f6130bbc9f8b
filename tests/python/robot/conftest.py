"""Robot descriptions from the example-robot-data package (a test dependency: its URDFs ship
in the wheel, nothing is downloaded)."""

from __future__ import annotations

import importlib.metadata
from pathlib import Path

import numpy as np
import pytest


def robot_data() -> Path:
    """The package's robots/ folder."""
    dist = importlib.metadata.distribution("example-robot-data")
    root = Path(dist.locate_file("cmeel.prefix/share/example-robot-data/robots"))
    assert root.is_dir(), f"example-robot-data has no robots folder at {root}"
    return root


@pytest.fixture(scope="session")
def robots() -> Path:
    return robot_data()


def _fd_jacobian(r, q, h=1e-6):
    """[v; w] of the TCP by central differences of fk: the Jacobian's oracle."""
    J = np.zeros((6, r.dof))
    F = r.fk(q)
    for i in range(r.dof):
        e = np.zeros(r.dof)
        e[i] = h
        Fp, Fm = r.fk(q + e), r.fk(q - e)
        J[:3, i] = (Fp[:3, 3] - Fm[:3, 3]) / (2 * h)
        W = (Fp[:3, :3] - Fm[:3, :3]) / (2 * h) @ F[:3, :3].T
        J[3:, i] = [W[2, 1], W[0, 2], W[1, 0]]
    return J


@pytest.fixture(scope="session")
def fd_jacobian():
    return _fd_jacobian

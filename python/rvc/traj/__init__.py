"""Joint-space trajectories.

Every planner returns a :class:`Trajectory` (a piecewise polynomial, 1..N dof):

>>> from rvc import traj
>>> tr = traj.trapezoidal(0.0, 10.0, amax=2.0, vmax=3.0)
>>> s = tr.sample()            # s.t, s.q, s.qd, s.qdd, s.qddd
>>> round(tr.duration, 4)
4.8333
"""

from rvc._rvc.traj import (
    Sample,
    Trajectory,
    concatenate,
    cubic_spline,
    multipoint_trapezoidal,
    polynomial,
    smoothing_spline,
    trapezoidal,
)
from rvc.traj.plot import plot_trajectory

__all__ = [
    "Sample",
    "Trajectory",
    "concatenate",
    "cubic_spline",
    "multipoint_trapezoidal",
    "plot_trajectory",
    "polynomial",
    "smoothing_spline",
    "trapezoidal",
]

"""Joint-space trajectories.

Every planner returns a :class:`Trajectory` (a piecewise polynomial, 1..N dof):

>>> from rvc import traj
>>> tr = traj.trapezoidal(0.0, 10.0, amax=2.0, vmax=3.0)
>>> s = tr.sample()            # s.t, s.q, s.qd, s.qdd, s.qddd
>>> round(tr.duration, 4)
4.8333
"""

from rvc._signature import checked
from rvc._traj import (
    CartesianSample,
    CartesianTrajectory,
    OrientationSample,
    OrientationSpline,
    Path,
    Sample,
    Trajectory,
    arc,
    arc_through,
    bspline,
    bspline_fit,
    cartesian,
    compose,
    concatenate,
    cubic_spline,
    double_s,
    line,
    multipoint_blend,
    multipoint_double_s,
    multipoint_trapezoidal,
    orientation_spline,
    polynomial,
    smoothing_spline,
    sphere_path,
    time_optimal,
    trapezoidal,
)
from rvc.traj.plot import plot_trajectory

# The planners, with Python's message for a misspelt keyword.
polynomial = checked(polynomial)
trapezoidal = checked(trapezoidal)
multipoint_trapezoidal = checked(multipoint_trapezoidal)
double_s = checked(double_s)
multipoint_double_s = checked(multipoint_double_s)
multipoint_blend = checked(multipoint_blend)
time_optimal = checked(time_optimal)
cubic_spline = checked(cubic_spline)
bspline = checked(bspline)
bspline_fit = checked(bspline_fit)
orientation_spline = checked(orientation_spline)
smoothing_spline = checked(smoothing_spline)
arc = checked(arc)
compose = checked(compose)
sphere_path = checked(sphere_path)
cartesian = checked(cartesian)

__all__ = [
    "CartesianSample",
    "CartesianTrajectory",
    "OrientationSample",
    "OrientationSpline",
    "Path",
    "Sample",
    "Trajectory",
    "arc",
    "arc_through",
    "bspline",
    "bspline_fit",
    "cartesian",
    "compose",
    "concatenate",
    "cubic_spline",
    "double_s",
    "line",
    "multipoint_blend",
    "multipoint_double_s",
    "multipoint_trapezoidal",
    "orientation_spline",
    "plot_trajectory",
    "polynomial",
    "smoothing_spline",
    "sphere_path",
    "time_optimal",
    "trapezoidal",
]

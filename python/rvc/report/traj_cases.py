"""The joint-space cases of the report (Figures 1.1 to 1.17): planner keyword arguments.

The report's captions give the polynomial cases in full. For the trapezoids they give only
the constraint that differs; the rest is fixed here (q0 = 0, q1 = 10, duration 10 s unless
the caption says otherwise), and Figure 1.15's caption omits the acceleration limit, taken
as 0.5 like Figures 1.12 and 1.13 (it then shows the branch where vmax is not reached).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

POLY_ORDERS = (3, 5, 7)


@dataclass(frozen=True)
class Case:
    figure: str
    caption: str
    kind: str  # "polynomial", "trapezoidal" or "multipoint"
    kwargs: dict[str, Any] = field(default_factory=dict)


def _poly(figure: str, caption: str, **kw: Any) -> Case:
    return Case(figure, caption, "polynomial", kw)


def _trap(figure: str, caption: str, **kw: Any) -> Case:
    return Case(figure, caption, "trapezoidal", kw)


POLYNOMIALS: list[Case] = [
    _poly("1.1", "3rd-, 5th-, 7th-order polynomials, q0 < q1, t in [0, ΔT]", q0=0.0, q1=1.0, duration=1.0),
    _poly("1.2", "3rd-, 5th-, 7th-order polynomials, q0 > q1, t in [0, ΔT]", q0=2.0, q1=1.0, duration=1.0),
    _poly("1.3", "3rd-, 5th-, 7th-order polynomials, q0 < q1, t in [t0, t1]", q0=0.0, q1=1.0, t0=1.0, t1=2.0),
    _poly(
        "1.4",
        "3rd-, 5th-, 7th-order polynomials, q0 > q1, t in [t0, t1], nonzero boundary derivatives",
        q0=2.0,
        q1=1.0,
        t0=1.0,
        t1=2.0,
        v0=1.0,
        v1=0.0,
        a0=2.0,
        a1=2.0,
        j0=2.0,
        j1=0.0,
    ),
]

TRAPEZOIDS: list[Case] = [
    _trap("1.5", "Trapezoid with given acceleration time tc = 2 s", q0=0.0, q1=10.0, duration=10.0, tc=2.0),
    _trap("1.6", "tc = 2 s, q0 > q1", q0=10.0, q1=0.0, duration=10.0, tc=2.0),
    _trap("1.7", "tc = 2 s, t0 ≠ 0", q0=0.0, q1=10.0, t0=2.0, duration=10.0, tc=2.0),
    _trap("1.8", "Given cruise velocity vc = 1.5", q0=0.0, q1=10.0, duration=10.0, vmax=1.5),
    _trap("1.9", "vc = vc,lim = 2h/T = 2 (triangular)", q0=0.0, q1=10.0, duration=10.0, vmax=2.0),
    _trap("1.10", "Given acceleration ac = 2", q0=0.0, q1=10.0, duration=10.0, amax=2.0),
    _trap("1.11", "Given ac = vc = 2 (minimum time)", q0=0.0, q1=10.0, amax=2.0, vmax=2.0),
    _trap(
        "1.12", "v0 = 1, v1 = 0.5, amax = 0.5, given duration", q0=0.0, q1=10.0, duration=8.0, amax=0.5, v0=1.0, v1=0.5
    ),
    _trap("1.13", "v0 = 1, v1 = 0.5, vmax = 1.5, amax = 0.5", q0=0.0, q1=10.0, amax=0.5, vmax=1.5, v0=1.0, v1=0.5),
    _trap(
        "1.14",
        "q0 = 5, q1 = -5, v0 = -3, v1 = 2, vmax = 4, amax = 3",
        q0=5.0,
        q1=-5.0,
        amax=3.0,
        vmax=4.0,
        v0=-3.0,
        v1=2.0,
    ),
    _trap(
        "1.15",
        "q0 = 5, q1 = 0, v0 = 0.5, v1 = 1, vmax = 2 (amax = 0.5: vmax not reached)",
        q0=5.0,
        q1=0.0,
        amax=0.5,
        vmax=2.0,
        v0=0.5,
        v1=1.0,
    ),
]

MULTIPOINT_WAYPOINTS = [0.0, 2.0, 6.0, 9.0, 5.0, 6.0]
MULTIPOINT: list[Case] = [
    Case(
        "1.16",
        "Multipoint trapezoids without the velocity heuristic (zero waypoint velocities)",
        "multipoint",
        dict(q=MULTIPOINT_WAYPOINTS, amax=2.0, vmax=2.0, heuristic=False),
    ),
    Case(
        "1.17",
        "Multipoint trapezoids with the velocity heuristic",
        "multipoint",
        dict(q=MULTIPOINT_WAYPOINTS, amax=2.0, vmax=2.0, heuristic=True),
    ),
]


def polynomial_kwargs(case: Case, order: int) -> dict[str, Any]:
    """The case's keywords for one order: derivatives the order cannot impose are dropped."""
    keep = {3: ("v0", "v1"), 5: ("v0", "v1", "a0", "a1"), 7: ("v0", "v1", "a0", "a1", "j0", "j1")}[order]
    kw = {k: v for k, v in case.kwargs.items() if k in ("q0", "q1", "t0", "t1", "duration") or k in keep}
    kw["order"] = order
    return kw


T_SPLINE = [0.0, 2.0, 4.0, 8.0, 10.0]
Q_SPLINE = [10.0, 20.0, 30.0, 0.0, 40.0]

SPLINES: list[Case] = [
    Case(
        "1.18",
        "Cubic pieces through the waypoints with given velocities",
        "spline",
        dict(t=T_SPLINE, q=Q_SPLINE, velocities=[0.0, 0.0, 0.0, 5.2, 0.0]),
    ),
    Case(
        "1.19",
        "Waypoint velocities by Euler's approximation (the heuristic)",
        "spline",
        dict(t=T_SPLINE, q=Q_SPLINE, velocities="heuristic", v0=0.0, vn=0.0),
    ),
    Case(
        "1.20",
        "Continuous accelerations, imposed end velocities (Thomas algorithm on the velocities)",
        "spline",
        dict(t=T_SPLINE, q=Q_SPLINE, v0=0.0, vn=0.0),
    ),
    Case(
        "1.21",
        "Spline computed on the accelerations, q = [10 20 0 30 40], v0 = 5, vn = 2",
        "spline",
        dict(t=T_SPLINE, q=[10.0, 20.0, 0.0, 30.0, 40.0], v0=5.0, vn=2.0),
    ),
]


@dataclass(frozen=True)
class SmoothingCase(Case):
    weights: tuple = ()


INF = float("inf")
SMOOTHING: list[SmoothingCase] = [
    SmoothingCase(
        "1.22",
        "Smoothing cubic splines with weights w1 = [inf 1 1 1 1 1 inf] and w2 = [inf 1 5 1 1 1 inf] "
        "(a larger weight fits its point more closely; inf passes through it)",
        "smoothing",
        dict(t=[0.0, 1.0, 2.0, 4.0, 5.0, 6.5, 8.0], q=[0.0, 1.5, 0.4, 3.0, 2.2, 3.6, 4.0], mu=0.9),
        weights=([INF, 1, 1, 1, 1, 1, INF], [INF, 1, 5, 1, 1, 1, INF]),
    ),
]

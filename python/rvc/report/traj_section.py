"""Report sections 1.1 and 1.2: polynomials, trapezoids and multipoint trapezoids."""

from __future__ import annotations

from typing import Any

import numpy as np

from rvc import traj
from rvc.report import Figure, Section
from rvc.report.traj_cases import (
    MULTIPOINT,
    POLY_ORDERS,
    POLYNOMIALS,
    SMOOTHING,
    SPLINES,
    TRAPEZOIDS,
    polynomial_kwargs,
)


def _mark_waypoints(fig, t, q, label: str = "waypoints") -> None:
    ax = fig.axes[0]
    ax.plot(t, q, "o", color="k", ms=4, label=label, zorder=5)
    ax.legend(loc="best", fontsize="small")


def _peaks(tr: traj.Trajectory) -> dict[str, Any]:
    s = tr.sample(n=4001)
    return {
        "duration [s]": round(tr.duration, 6),
        "max |qd|": round(float(np.max(np.abs(s.qd))), 6),
        "max |qdd|": round(float(np.max(np.abs(s.qdd))), 6),
    }


_DERIVATIVES = ("position", "velocity", "acceleration", "jerk")


def _joins(tr: traj.Trajectory) -> str:
    """A note on the first derivative that steps at the segment joins (measured just left and
    right of every interior break), so that a reader takes the step for what it is: the
    continuity the planner is built to have, not a numerical fault."""
    b = np.asarray(tr.breaks)[1:-1]
    if len(b) == 0:
        return ""
    # Close to the breaks, but well above the resolution of the times there.
    eps = max(1e-6 * max(1.0, tr.duration), 64 * float(np.spacing(np.max(np.abs(b)))))
    for k in (1, 2, 3):
        jump = float(np.max(np.abs(tr(b + eps, k) - tr(b - eps, k))))
        # A step stays as it is when the probes close in; a jump that comes from the curve's
        # own slope across the 2 eps between them halves with eps.
        closer = float(np.max(np.abs(tr(b + eps / 2, k) - tr(b - eps / 2, k))))
        if jump > 1e-6 * max(1.0, float(np.max(np.abs(tr.sample(n=201).q)))) and closer > 0.75 * jump:
            below = " and ".join(
                [", ".join(_DERIVATIVES[: k - 1]), _DERIVATIVES[k - 1]] if k > 1 else [_DERIVATIVES[0]]
            )
            note = (
                f"The {_DERIVATIVES[k]} steps at the joins of the segments (by up to {jump:.3g}): this "
                f"trajectory is continuous in {below} only, by construction, not by a numerical fault."
            )
            if k == 2:
                note += " Its jerk is an impulse at each step, which the sampled jerk (zero between joins) cannot show."
            return note
    return "Position, velocity, acceleration and jerk are continuous at the joins of the segments."


def polynomials() -> Section:
    sec = Section(
        "Polynomial trajectories",
        "Orders 3, 5 and 7 meet velocities, then accelerations, then jerks at both ends "
        "(rvc.traj.polynomial). Each figure overlays the three orders; the cubic takes only "
        "the velocities of the case, the quintic velocities and accelerations.",
    )
    for case in POLYNOMIALS:

        def draw(case=case):
            fig = None
            for order in POLY_ORDERS:
                fig = traj.polynomial(**polynomial_kwargs(case, order)).plot(fig=fig, label=f"order {order}")
            fig.suptitle(f"Figure {case.figure}")
            return fig

        sec.figures.append(Figure(case.figure, case.caption, dict(case.kwargs), draw))
    return sec


def trapezoids() -> Section:
    sec = Section(
        "Trapezoidal velocity profiles",
        "Every constraint case of rvc.traj.trapezoidal: (duration, tc), (duration, vmax), "
        "(duration, amax), (amax, vmax), with zero and nonzero end velocities, q0 > q1 and t0 != 0. "
        "The caption's parameters are completed with q0 = 0, q1 = 10, duration = 10 s where the "
        "report leaves them out.",
    )
    for case in TRAPEZOIDS:
        tr = traj.trapezoidal(**case.kwargs)

        def draw(case=case, tr=tr):
            return tr.plot(title=f"Figure {case.figure}")

        params = dict(case.kwargs)
        params.update(_peaks(tr))
        sec.figures.append(Figure(case.figure, case.caption, params, draw, notes=_joins(tr)))
    return sec


def multipoint() -> Section:
    sec = Section(
        "Multipoint trapezoidal trajectories",
        "rvc.traj.multipoint_trapezoidal: one minimum-time trapezoid per segment; with the "
        "heuristic the waypoint velocity is sign(dq) * vmax where the motion keeps its direction.",
    )
    for case in MULTIPOINT:
        tr = traj.multipoint_trapezoidal(**case.kwargs)

        def draw(case=case, tr=tr):
            fig = tr.plot(title=f"Figure {case.figure}")
            hits, k = [], 0  # break times at which the waypoints are reached, in order
            for b in tr.breaks:
                if k < len(case.kwargs["q"]) and abs(tr(b) - case.kwargs["q"][k]) < 1e-9:
                    hits.append(b)
                    k += 1
            _mark_waypoints(fig, hits, tr(np.array(hits)))
            return fig

        params = dict(case.kwargs)
        params.update(_peaks(tr))
        sec.figures.append(Figure(case.figure, case.caption, params, draw, notes=_joins(tr)))
    return sec


def splines() -> Section:
    sec = Section(
        "Cubic splines",
        "rvc.traj.cubic_spline through t = [0 2 4 8 10]: with given waypoint velocities, with the "
        "report's heuristic velocities, with continuous accelerations (Thomas algorithm on the "
        "velocities), and computed on the accelerations, which gives the same curve.",
    )
    for case in SPLINES:
        kw = case.kwargs
        if case.figure == "1.21":
            tr = traj.cubic_spline(**kw, method="accelerations")
            other = traj.cubic_spline(**kw, method="velocities")
            gap = float(np.max(np.abs(tr(np.linspace(0, 10, 4001)) - other(np.linspace(0, 10, 4001)))))

            def draw(case=case, tr=tr, other=other):
                fig = tr.plot(label="on the accelerations", title=f"Figure {case.figure}")
                other.plot(fig=fig, label="on the velocities (Thomas)", breaks=False)
                for line in fig.axes[0].lines[-1:] + [ax.lines[-1] for ax in fig.axes[1:]]:
                    line.set_linestyle("--")
                _mark_waypoints(fig, case.kwargs["t"], case.kwargs["q"])
                return fig

            notes = f"The two formulations differ by at most {gap:.1e} in position."
        else:
            tr = traj.cubic_spline(**kw)

            def draw(case=case, tr=tr):
                fig = tr.plot(title=f"Figure {case.figure}")
                _mark_waypoints(fig, case.kwargs["t"], case.kwargs["q"])
                return fig

            notes = "Waypoint velocities: " + ", ".join(f"{v:.3g}" for v in tr(np.asarray(kw["t"]), 1)) + "."
        notes = f"{notes} {_joins(tr)}"
        params = dict(kw)
        params.update(_peaks(tr))
        sec.figures.append(Figure(case.figure, case.caption, params, draw, notes=notes))
    return sec


def smoothing() -> Section:
    sec = Section(
        "Smoothing cubic splines",
        "rvc.traj.smoothing_spline minimises mu * sum w_k (q_k - s(t_k))^2 + (1 - mu) * integral s''^2 "
        "with the end velocities imposed (B&M 4.4.5), as one banded system.",
    )
    for case in SMOOTHING:
        kw = case.kwargs
        fits = [traj.smoothing_spline(**kw, weights=w) for w in case.weights]

        def draw(case=case, fits=fits):
            fig = None
            for name, tr in zip(("w1", "w2"), fits):
                fig = traj.Trajectory.plot(tr, fig=fig, label=name, title=f"Figure {case.figure}", breaks=False)
            _mark_waypoints(fig, case.kwargs["t"], case.kwargs["q"], label="data")
            return fig

        t = np.asarray(kw["t"])
        q = np.asarray(kw["q"])
        notes = "; ".join(
            f"{name}: max |s(t_k) - q_k| = {np.max(np.abs(tr(t) - q)):.3f}" for name, tr in zip(("w1", "w2"), fits)
        )
        notes = f"{notes}. {_joins(fits[0])}"
        params = dict(kw)
        params["w1"], params["w2"] = case.weights
        sec.figures.append(Figure(case.figure, case.caption, params, draw, notes=notes))
    return sec

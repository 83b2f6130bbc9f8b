"""Report sections 1.1 and 1.2: polynomials, trapezoids and multipoint trapezoids."""

from __future__ import annotations

from typing import Any, Dict

import numpy as np

from rvc import traj
from rvc.report import Figure, Section
from rvc.report.traj_cases import MULTIPOINT, POLY_ORDERS, POLYNOMIALS, TRAPEZOIDS, polynomial_kwargs


def _peaks(tr: "traj.Trajectory") -> Dict[str, Any]:
    s = tr.sample(n=4001)
    return {
        "duration [s]": round(tr.duration, 6),
        "max |qd|": round(float(np.max(np.abs(s.qd))), 6),
        "max |qdd|": round(float(np.max(np.abs(s.qdd))), 6),
    }


def polynomials() -> Section:
    sec = Section(
        "1.1 Polynomial trajectories",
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
        "1.2 Trapezoidal velocity profiles",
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
        sec.figures.append(Figure(case.figure, case.caption, params, draw))
    return sec


def multipoint() -> Section:
    sec = Section(
        "1.2 Multipoint trapezoidal trajectories",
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
            fig.axes[0].plot(hits, tr(np.array(hits)), "o", color="k", ms=4, label="waypoints")
            fig.axes[0].legend(loc="best", fontsize="small")
            return fig

        params = dict(case.kwargs)
        params.update(_peaks(tr))
        sec.figures.append(Figure(case.figure, case.caption, params, draw))
    return sec

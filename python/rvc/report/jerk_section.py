"""Jerk-limited and time-optimal motion: double-S profiles beside the report's trapezoids,
synchronised axes, a joint path timed by TOPP-RA against a trapezoid along it, and the
cell's cycle times per timing law."""

from __future__ import annotations

from functools import cache

import numpy as np

from rvc import traj
from rvc.report import Figure, Section
from rvc.report.traj_cases import TRAPEZOIDS

JERK_PER_ACCELERATION = 5.0  # jmax = 5 amax per second: the acceleration ramps take 0.2 s
SYNC = dict(
    q0=[0.0, 1.0, -0.5],
    q1=[2.0, 0.2, 1.5],
    vmax=[1.0, 1.0, 0.8],
    amax=[2.0, 1.0, 1.5],
    jmax=[10.0, 4.0, 6.0],
)
PATH_LIMITS = dict(vmax=[1.0, 1.2, 1.5, 2.0, 2.0, 2.5], amax=[2.0, 2.0, 3.0, 4.0, 4.0, 5.0])
CELL_SEED = 0


def _peaks(tr: traj.Trajectory) -> dict[str, float]:
    s = tr.sample(n=4001)
    return {
        "duration [s]": round(tr.duration, 4),
        "max |qdd|": round(float(np.abs(s.qdd).max()), 4),
        "max |qddd|": round(float(np.abs(s.qddd).max()), 4),
    }


def _double_s_of(case) -> tuple[dict, traj.Trajectory, traj.Trajectory]:
    """The trapezoid of `case` and the minimum-time double-S under its peak velocity and
    acceleration, jmax = JERK_PER_ACCELERATION amax, the same ends."""
    kw = dict(case.kwargs)
    trap = traj.trapezoidal(**kw)
    s = trap.sample(n=4001)
    vmax = max(float(np.abs(s.qd).max()), abs(kw.get("v0", 0.0)), abs(kw.get("v1", 0.0)))
    amax = float(np.abs(s.qdd).max())
    params = {
        "q0": kw["q0"],
        "q1": kw["q1"],
        "v0": kw.get("v0", 0.0),
        "v1": kw.get("v1", 0.0),
        "vmax": round(vmax, 4),
        "amax": round(amax, 4),
        "jmax": round(JERK_PER_ACCELERATION * amax, 4),
    }
    ds = traj.double_s(
        kw["q0"],
        kw["q1"],
        vmax=vmax,
        amax=amax,
        jmax=JERK_PER_ACCELERATION * amax,
        v0=kw.get("v0", 0.0),
        v1=kw.get("v1", 0.0),
        t0=kw.get("t0", 0.0),
    )
    return params, trap, ds


def _path():
    """A smooth 6-joint path: a natural cubic spline through seeded waypoints, s in [0, 1]."""
    rng = np.random.default_rng(4)
    q = np.cumsum(rng.normal(0, 0.6, (6, 6)), axis=0)
    return traj.cubic_spline(np.linspace(0.0, 1.0, 6), q, bc="natural")


def _trapezoid_along(path, vmax, amax):
    """The path timed by one trapezoid in s within the joint limits: from the bound on ds/dt
    of the velocity limits and a bound on d2s/dt2, slowed down by time scaling until the
    sampled joint velocities and accelerations hold (not the fastest trapezoid)."""
    s = path.sample(n=4001)
    v_s = float(np.min(vmax / np.maximum(np.abs(s.qd), 1e-12)))
    a_s = float(np.min(amax / (np.abs(s.qdd) * v_s**2 + np.abs(s.qd)).max(axis=0)))
    for _ in range(20):
        timing = traj.trapezoidal(path.t0, path.t1, vmax=v_s, amax=a_s)
        tr = _compose(path, timing)
        k = max(
            float(np.max(np.abs(tr.sample(n=4001).qd) / vmax)),
            float(np.max(np.abs(tr.sample(n=4001).qdd) / amax)) ** 0.5,
        )
        if k <= 1.0:
            return tr
        v_s, a_s = v_s / (1.01 * k), a_s / (1.01 * k) ** 2
    return tr


def _compose(path, timing):
    from rvc.tasks.timing import compose

    return compose(path, timing, timing.duration / 2000)


@cache
def _cells():
    from rvc.tasks import pick_and_place

    out = {}
    for timing in ("trapezoid", "double_s", "time_optimal"):
        out[timing] = pick_and_place.run(pick_and_place.TaskConfig(seed=CELL_SEED, timing=timing, animation_period=0))
    return out


def section() -> Section:
    sec = Section(
        "Jerk-limited and time-optimal motion",
        "rvc.traj.double_s: B&M's seven-segment profile (section 3.4), jerk +-jmax or 0, minimum time or a "
        "given duration, several axes finishing together; rvc.traj.time_optimal: the reachability "
        "formulation of TOPP-RA (Pham and Pham 2018) timing a joint path under per-joint velocity and "
        "acceleration limits. The acceleration of a double-S is continuous; its jerk steps at the segment "
        "joins by design (the jerk is piecewise constant), as the trapezoid's acceleration does.",
    )
    minimum_time = [c for c in TRAPEZOIDS if "amax" in c.kwargs and "vmax" in c.kwargs]
    for number, case in enumerate(minimum_time, 1):
        params, trap, ds = _double_s_of(case)

        def draw(case=case, trap=trap, ds=ds):
            fig = trap.plot(label="trapezoid")
            ds.plot(fig=fig, label="double S")
            fig.suptitle(f"Figure {case.figure}'s case: trapezoid and double S")
            return fig

        params.update({f"double S {k}": v for k, v in _peaks(ds).items()})
        params["trapezoid duration [s]"] = round(trap.duration, 4)
        sec.figures.append(
            Figure(
                f"J.{number}",
                f"Figure {case.figure}'s case ({case.caption}) beside the minimum-time double S under the "
                f"trapezoid's peak velocity and acceleration with jmax = {JERK_PER_ACCELERATION:g} amax per second",
                params,
                draw,
            )
        )

    sync = traj.double_s(SYNC["q0"], SYNC["q1"], vmax=SYNC["vmax"], amax=SYNC["amax"], jmax=SYNC["jmax"])
    alone = [
        traj.double_s(SYNC["q0"][i], SYNC["q1"][i], vmax=SYNC["vmax"][i], amax=SYNC["amax"][i], jmax=SYNC["jmax"][i])
        for i in range(3)
    ]

    def draw_sync():
        fig = sync.plot(labels=[f"axis {i}" for i in range(3)])
        for tr in alone:
            for ax in fig.axes:
                ax.axvline(tr.duration, color="0.6", lw=0.8, ls=":")
        fig.suptitle("Three axes, each limited, finishing together")
        return fig

    sec.figures.append(
        Figure(
            f"J.{len(minimum_time) + 1}",
            "Synchronised double S: the slowest axis sets the duration, the others are re-solved for it (the "
            "same jerk and acceleration limits, a lower cruise velocity); dotted: each axis's own minimum time",
            {**SYNC, "duration [s]": round(sync.duration, 4), "alone [s]": [round(t.duration, 4) for t in alone]},
            draw_sync,
        )
    )

    path = _path()
    vmax, amax = np.array(PATH_LIMITS["vmax"]), np.array(PATH_LIMITS["amax"])
    fast, prof = traj.time_optimal(path, vmax=vmax, amax=amax, grid=1000, profile=True)
    slow = _trapezoid_along(path, vmax, amax)

    def draw_path():
        import matplotlib.pyplot as plt

        fig, axes = plt.subplots(3, 1, figsize=(7.5, 7.5), constrained_layout=True)
        for tr, name, style in ((slow, "trapezoid in s", "--"), (fast, "time_optimal", "-")):
            s = tr.sample(n=3001)
            axes[0].plot(s.t, np.abs(s.qd / vmax).max(axis=1), style, label=name)
            axes[1].plot(s.t, np.abs(s.qdd / amax).max(axis=1), style, label=name)
        axes[0].set(ylabel="max_j |qd_j| / vmax_j", xlabel="t [s]", ylim=(0, 1.1))
        axes[1].set(ylabel="max_j |qdd_j| / amax_j", xlabel="t [s]", ylim=(0, 1.1))
        axes[2].plot(prof["s"], prof["sd"])
        axes[2].set(xlabel="path parameter s", ylabel="ds/dt [1/s]", title="time-optimal timing law")
        for ax in axes[:2]:
            ax.legend(fontsize="small", loc="lower center")
        return fig

    sec.figures.append(
        Figure(
            f"J.{len(minimum_time) + 2}",
            "A smooth 6-joint path timed by rvc.traj.time_optimal against one trapezoid in its parameter within "
            "the same limits (slowed by time scaling until they hold): the time-optimal timing keeps some joint "
            "at a velocity or acceleration limit at almost every instant",
            {
                **PATH_LIMITS,
                "grid": 1000,
                "time_optimal [s]": round(fast.duration, 4),
                "trapezoid [s]": round(slow.duration, 4),
            },
            draw_path,
        )
    )

    cells = _cells()

    def draw_cells():
        import matplotlib.pyplot as plt

        names = list(cells)
        fig, axes = plt.subplots(1, 2, figsize=(9.0, 3.6), constrained_layout=True)
        axes[0].bar(names, [cells[n].cycle_time_s for n in names], color=["0.6", "C0", "C1"])
        axes[0].set(ylabel="cycle time [s]", title="simulated cycle (scan included)")
        ratio = [float(np.max(cells[n].joint_peaks["qddd"] / cells[n].joint_limits["qddd"])) for n in names]
        axes[1].bar(names, ratio, color=["0.6", "C0", "C1"])
        axes[1].axhline(1.0, color="k", lw=0.8)
        axes[1].set(yscale="log", ylabel="max |qddd| / jerk limit", title="jerk read at 1 kHz")
        return fig

    sec.figures.append(
        Figure(
            f"J.{len(minimum_time) + 3}",
            "The pick-and-place cell under each timing law (rvc pick-and-place --timing): cycle time and the "
            "largest joint jerk, read from the commanded trajectories at 1 kHz (an acceleration step counts as "
            "the jerk it is)",
            {
                "seed": CELL_SEED,
                **{f"{n}: cycle [s], placed": (round(r.cycle_time_s, 2), r.cubes_placed) for n, r in cells.items()},
                "joint acceleration, jerk limits": (
                    float(cells["double_s"].joint_limits["qdd"][0]),
                    float(cells["double_s"].joint_limits["qddd"][0]),
                ),
            },
            draw_cells,
        )
    )
    return sec

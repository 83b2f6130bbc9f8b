"""Jerk-limited and time-optimal planning against ruckig and toppra (make bench).

- One double-S per call from Python against ruckig's calculate (both through Python), the
  same limits and ends; the durations are checked equal first.
- time_optimal against toppra (TOPPRA with ParametrizeConstAccel) on the same natural cubic
  spline paths (toppra's own SplineInterpolator with the same knots and end conditions), a
  1,000-interval grid: time per call, durations, and how far each result leaves the limits
  when sampled densely (toppra constrains only its grid points).
"""

from __future__ import annotations

import numpy as np
from rvc import traj


def double_s_bench(best, row) -> None:
    try:
        import ruckig
    except ImportError:
        print("(ruckig not installed: skipped)")
        return
    inp = ruckig.InputParameter(1)
    inp.current_position, inp.current_velocity, inp.current_acceleration = [0.0], [0.5], [0.0]
    inp.target_position, inp.target_velocity, inp.target_acceleration = [3.0], [0.2], [0.0]
    inp.max_velocity, inp.max_acceleration, inp.max_jerk = [1.0], [2.0], [10.0]
    otg, out = ruckig.Ruckig(1), ruckig.Trajectory(1)
    otg.calculate(inp, out)
    ours = traj.double_s(0.0, 3.0, v0=0.5, v1=0.2, vmax=1.0, amax=2.0, jmax=10.0)
    assert abs(ours.duration - out.duration) < 1e-12 * out.duration

    def ruckig_with_inputs():
        inp.current_position, inp.current_velocity = [0.0], [0.5]
        inp.target_position, inp.target_velocity = [3.0], [0.2]
        inp.max_velocity, inp.max_acceleration, inp.max_jerk = [1.0], [2.0], [10.0]
        return otg.calculate(inp, out)

    k = 5000
    row(
        "double-S with end velocities, per call",
        best(lambda: traj.double_s(0.0, 3.0, v0=0.5, v1=0.2, vmax=1.0, amax=2.0, jmax=10.0), repeat=7, number=k),
        {
            "ruckig calculate": best(lambda: otg.calculate(inp, out), repeat=7, number=k),
            "+ setting its inputs": best(ruckig_with_inputs, repeat=7, number=k),
        },
    )


def double_s_evaluation_bench(best, row) -> None:
    """q, qd, qdd of one double-S at 100,000 times, beside a trapezoid of the same call and
    ruckig's per-time at_time (its Python API evaluates one time per call)."""
    ds = traj.double_s(0.0, 1.0, vmax=0.75, amax=2.0, jmax=20.0)
    trap = traj.trapezoidal(0.0, 1.0, vmax=0.75, amax=2.0)
    t = np.linspace(0.0, ds.t1, 100_000)
    peers = {"rvc trapezoid": best(lambda: trap.evaluate(t, up_to=2), repeat=50)}
    try:
        import ruckig

        inp = ruckig.InputParameter(1)
        inp.current_position, inp.target_position = [0.0], [1.0]
        inp.max_velocity, inp.max_acceleration, inp.max_jerk = [0.75], [2.0], [20.0]
        out = ruckig.Trajectory(1)
        ruckig.Ruckig(1).calculate(inp, out)
        assert abs(out.duration - ds.duration) < 1e-12
        np.testing.assert_allclose(out.at_time(0.3 * ds.duration)[0], ds(0.3 * ds.duration), atol=1e-12)
        peers["ruckig at_time loop"] = best(lambda: [out.at_time(x) for x in t[:10_000]], repeat=3) * 10
    except ImportError:
        pass
    row("double-S q,qd,qdd at 1e5 times", best(lambda: ds.evaluate(t, up_to=2), repeat=50), peers)


def _paths(n: int, seed: int = 0):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        q = np.cumsum(rng.normal(0, 0.6, (6, 6)), axis=0)
        yield np.linspace(0.0, 1.0, 6), q, rng.uniform(0.5, 2.0, 6), rng.uniform(1.0, 5.0, 6)


def _excess(t, qd, qdd, vmax, amax) -> tuple[float, float]:
    return float(np.max(np.abs(qd) / vmax) - 1), float(np.max(np.abs(qdd) / amax) - 1)


def time_optimal_bench(best, row) -> None:
    try:
        import toppra
        from toppra import algorithm, constraint
    except ImportError:
        print("(toppra not installed: skipped)")
        return
    toppra.setup_logging("WARNING")
    ratios, ours_t, theirs_t, worst_ours, worst_theirs = [], [], [], [0.0, 0.0], [0.0, 0.0]
    for s, q, vmax, amax in _paths(5):
        path = traj.cubic_spline(s, q, bc="natural")
        grid = np.linspace(0.0, 1.0, 1001)

        def ours(path=path, vmax=vmax, amax=amax):
            return traj.time_optimal(path, vmax=vmax, amax=amax, grid=1000)

        def theirs(s=s, q=q, vmax=vmax, amax=amax, grid=grid):
            p = toppra.SplineInterpolator(s, q, bc_type="natural")
            vel = constraint.JointVelocityConstraint(np.column_stack([-vmax, vmax]))
            acc = constraint.JointAccelerationConstraint(np.column_stack([-amax, amax]))
            return algorithm.TOPPRA([vel, acc], p, gridpoints=grid, parametrizer="ParametrizeConstAccel")

        a = ours()
        b = theirs().compute_trajectory()
        ratios.append(a.duration / b.duration)
        ours_t.append(best(ours, repeat=5))
        theirs_t.append(best(lambda theirs=theirs: theirs().compute_trajectory(), repeat=3))
        sa = a.sample(n=200_001)
        tb = np.linspace(0.0, b.duration, 200_001)
        for worst, ex in (
            (worst_ours, _excess(sa.t, sa.qd, sa.qdd, vmax, amax)),
            (worst_theirs, _excess(tb, b(tb, 1), b(tb, 2), vmax, amax)),
        ):
            worst[0], worst[1] = max(worst[0], ex[0]), max(worst[1], ex[1])
    row(
        "time_optimal, 6 joints, grid 1000, per path",
        float(np.median(ours_t)),
        {"toppra": float(np.median(theirs_t))},
    )
    print(
        f"  durations rvc/toppra {min(ratios):.4f} to {max(ratios):.4f}; densely sampled, the largest excess over "
        f"vmax / amax: rvc {100 * worst_ours[0]:+.2e} % / {100 * worst_ours[1]:+.2e} %, "
        f"toppra {100 * worst_theirs[0]:+.3f} % / {100 * worst_theirs[1]:+.3f} %"
    )


def jerk_bench(best, row) -> None:
    double_s_bench(best, row)
    double_s_evaluation_bench(best, row)
    time_optimal_bench(best, row)

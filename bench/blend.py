"""Parabolic blends through via points against roboticstoolbox's mstraj.

mstraj pads every segment by the blend time (tseg = tacc + |dq| / qdmax) and blends with
quintics; given the same segment times (its tsegment), the two coincide: the segment
lines, and so the times they meet the via points, are the same (rvc's are later by the
first half blend, which mstraj's clock leaves out), and rvc's duration is mstraj's plus the
blend time (mstraj stops at its last arrival, rvc blends to rest about it)."""

from __future__ import annotations

import warnings

import numpy as np
from rvc import traj


def blend_bench(best, row) -> None:
    from roboticstoolbox.tools.trajectory import mstraj

    rng = np.random.default_rng(0)
    via = np.cumsum(rng.uniform(-1, 1, (12, 3)), axis=0)
    vmax, tacc, dt = np.array([1.0, 0.8, 1.2]), 0.3, 1e-3
    ours, d = traj.multipoint_blend(via, vmax=vmax, amax=50.0, blend_time=tacc, details=True)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        theirs = mstraj(via, dt, tacc, tsegment=np.diff(d["times"]))
        padded = mstraj(via, dt, tacc, qdmax=vmax)
    via_times = np.abs(d["times"][1:] - tacc / 2 - theirs.arrive).max()
    print(
        f"{'blend through 12 via points, 3 axes':<48} via times rvc - mstraj(tsegment) {via_times:.1e} s "
        f"(its dt {dt:g} s); "
        f"durations rvc {ours.duration:.4f} s = mstraj {theirs.t[-1]:.4f} s + tacc {tacc} "
        f"(mstraj with qdmax pads each segment: {padded.t[-1]:.4f} s)"
    )
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        row(
            "blend through 12 via points, build + 1 kHz samples",
            best(
                lambda: traj.multipoint_blend(via, vmax=vmax, amax=50.0, blend_time=tacc).sample(
                    np.arange(0.0, ours.duration, dt)
                ),
                repeat=10,
            ),
            {"rtb mstraj": best(lambda: mstraj(via, dt, tacc, qdmax=vmax), repeat=5)},
        )

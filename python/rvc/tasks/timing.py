"""Timing laws of the cell's moves and what they ask of the joints.

Every move is a Cartesian path (a line, or the scan's lines and arc) with its orientation.
``timing`` decides how it becomes a joint trajectory:

- ``"trapezoid"``: a trapezoidal velocity profile along the arc length, IK at the samples, a
  Hermite spline through them (exact q and qd there; the acceleration steps at the samples);
- ``"double_s"``: a double-S profile (B&M 3.4) along the arc length, composed with the
  joint path q(s), a C2 spline through the IK samples: joint accelerations continuous,
  jerk bounded;
- ``"time_optimal"``: the joint path q(s) timed by :func:`rvc.traj.time_optimal` under the
  joints' velocity, acceleration and jerk limits. The scan keeps a double-S timing at its
  Cartesian speed, which its camera frames need.

:func:`joint_peaks` measures the largest |qd|, |qdd|, |qddd| of the commanded trajectories
at the rate a controller reads them (1 kHz): the jerk is the difference of consecutive
accelerations over the period, so an acceleration step counts as the jerk it is.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

import rvc
from rvc import traj

TIMINGS = ("trapezoid", "double_s", "time_optimal")
RATE = 1000.0  # Hz at which joint_peaks reads the trajectories


def quintic_hermite(t: np.ndarray, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray) -> traj.Trajectory:
    """The piecewise quintic through (t, q) with the given velocities and accelerations at
    every sample (q, qd, qdd of shape (n, dof)): C2, exact at the samples."""
    t = np.asarray(t, float)
    h = np.diff(t)[:, None]
    p0, p1, v0, v1, a0, a1 = q[:-1], q[1:], qd[:-1], qd[1:], qdd[:-1], qdd[1:]
    # q = p0 + v0 tau + a0 tau^2 / 2 + c3 tau^3 + c4 tau^4 + c5 tau^5 meeting (p1, v1, a1) at h:
    A = p1 - p0 - v0 * h - a0 * h**2 / 2
    B = v1 - v0 - a0 * h
    C = a1 - a0
    c = np.empty((len(h), q.shape[1], 6))
    c[..., 0], c[..., 1], c[..., 2] = p0, v0, a0 / 2
    c[..., 3] = (10 * A - 4 * B * h + C * h**2 / 2) / h**3
    c[..., 4] = (-15 * A + 7 * B * h - C * h**2) / h**4
    c[..., 5] = (6 * A - 3 * B * h + C * h**2 / 2) / h**5
    return traj.Trajectory(t, c)


def compose(path: traj.Trajectory, timing: traj.Trajectory, period: float) -> traj.Trajectory:
    """q(s(t)) for the joint path q(s) and the timing law s(t), as quintic pieces of about
    `period` s through its exact q, qd = q' s', qdd = q'' s'^2 + q' s''."""
    n = max(3, int(np.ceil(timing.duration / period)) + 1)
    t = np.linspace(timing.t0, timing.t1, n)
    st = timing.sample(t)
    s, sd, sdd = (np.ravel(x) for x in (st.q, st.qd, st.qdd))
    ps = path.sample(np.clip(s, path.t0, path.t1))
    q1, q2 = ps.qd, ps.qdd
    return quintic_hermite(t - t[0], ps.q, q1 * sd[:, None], q2 * sd[:, None] ** 2 + q1 * sdd[:, None])


def joint_peaks(trajectories: Sequence[traj.Trajectory], rate: float = RATE) -> dict[str, np.ndarray]:
    """Largest |qd|, |qdd|, |qddd| per joint over the trajectories read at `rate` Hz."""
    dof = trajectories[0].dof if trajectories else 6
    peak = {k: np.zeros(dof) for k in ("qd", "qdd", "qddd")}
    for tr in trajectories:
        n = max(2, int(np.ceil(tr.duration * rate)) + 1)
        s = tr.sample(np.linspace(tr.t0, tr.t1, n))
        qd, qdd = np.reshape(s.qd, (n, -1)), np.reshape(s.qdd, (n, -1))
        dt = tr.duration / (n - 1) if tr.duration > 0 else 1.0
        peak["qd"] = np.maximum(peak["qd"], np.abs(qd).max(axis=0))
        peak["qdd"] = np.maximum(peak["qdd"], np.abs(qdd).max(axis=0))
        # From rest before the move and back to rest after it: the end accelerations count too.
        steps = np.diff(qdd, axis=0, prepend=0.0, append=0.0) / dt
        peak["qddd"] = np.maximum(peak["qddd"], np.abs(steps).max(axis=0))
    return peak


def slow_down(peaks: dict[str, np.ndarray], limits: dict[str, np.ndarray]) -> float:
    """The time scale k >= 1 that brings the peaks within the limits (speeds / k,
    accelerations / k^2, jerks / k^3), or 1 when they already are."""
    k = 1.0
    for key, power in (("qd", 1), ("qdd", 2), ("qddd", 3)):
        ratio = float(np.max(peaks[key] / limits[key]))
        k = max(k, ratio ** (1 / power))
    return k


def check_timing(timing: str) -> str:
    if timing not in TIMINGS:
        raise rvc.InvalidInputError(f"timing '{timing}' is not one of {', '.join(TIMINGS)}")
    return timing

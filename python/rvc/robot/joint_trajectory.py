"""Joint trajectories that execute a Cartesian trajectory on a UR arm, keeping one IK branch."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

import rvc
from rvc import traj
from rvc._repr import short_repr

_SINGULAR = 1e-6  # |sin q5| below this: the wrist sign is undefined


@short_repr
@dataclass
class JointTrajectoryResult:
    """The joint trajectory and what it went through."""

    trajectory: traj.Trajectory  # Hermite pieces through q_k with qd_k = J^-1 [v; w]
    t: np.ndarray  # sample times (N,)
    q: np.ndarray  # IK solutions at the samples (N, 6)
    qd: np.ndarray  # joint velocities at the samples (N, 6)
    manipulability: np.ndarray  # sqrt(det(J J^T)) (N,)
    min_singular_value: np.ndarray  # smallest singular value of J: the distance to a singularity (N,)
    branch: tuple[int, int, int]  # (shoulder, elbow, wrist) signs kept along the path


def _shoulder_reference(robot: rvc.robot.UniversalRobot, T: np.ndarray) -> np.ndarray:
    """atan2 of the wrist centre + pi/2 for poses (N, 4, 4): q1 lies on either side of it."""
    T06 = np.linalg.inv(robot.base) @ T @ np.linalg.inv(robot.tool)
    p05 = T06[:, :3, 3] - robot.dh[5, 2] * T06[:, :3, 2]
    return np.arctan2(p05[:, 1], p05[:, 0]) + np.pi / 2


def _branch(q: np.ndarray, shoulder_ref: float) -> tuple[int, int, int]:
    """(shoulder, elbow, wrist) signs: which of the two q1 roots, sign(q3), sign(sin q5)."""
    shoulder = np.remainder(q[0] - shoulder_ref + np.pi, 2 * np.pi) - np.pi
    s5 = np.sin(q[4])
    return (
        int(np.sign(shoulder)) or 1,
        int(np.sign(np.sin(q[2]))) or 1,
        int(np.sign(s5)) if abs(s5) > _SINGULAR else 0,
    )


def _same(a: tuple[int, int, int], b: tuple[int, int, int]) -> bool:
    return all(x == y or x == 0 or y == 0 for x, y in zip(a, b))


def _poses(sample) -> np.ndarray:
    T = np.zeros((len(sample.t), 4, 4))
    T[:, :3, :3] = sample.R
    T[:, :3, 3] = sample.p
    T[:, 3, 3] = 1.0
    return T


def joint_trajectory(
    robot: rvc.robot.UniversalRobot,
    cartesian: traj.CartesianTrajectory,
    times: Sequence[float],
    q_start: Sequence[float],
    *,
    qd_max: Sequence[float] | None = None,
    max_step: float = np.pi / 4,
) -> JointTrajectoryResult:
    """IK at each sample time, on the branch nearest q_start at the first sample, never
    switching branch. Joint velocities come from J^-1 [v; w] (w by central differences of
    R(t)), and the result is the Hermite spline through the samples (exact q and qd there).

    Raises rvc.UnreachablePoseError when a sample has no solution on the branch, and
    rvc.InfeasibleTrajectoryError when a joint would jump by more than `max_step` between
    samples or exceed `qd_max` (rad/s per joint), naming the time and the joint.
    """
    t = np.asarray(times, dtype=float)
    if t.ndim != 1 or len(t) < 2 or not np.all(np.isfinite(t)) or np.any(np.diff(t) <= 0):
        raise rvc.InvalidInputError("times must be a finite, strictly increasing array of at least 2 entries")
    if t[0] < cartesian.t0 - 1e-12 or t[-1] > cartesian.t1 + 1e-12:
        raise rvc.InvalidInputError(
            f"times span [{t[0]:g}, {t[-1]:g}] outside the trajectory's [{cartesian.t0:g}, {cartesian.t1:g}]"
        )
    q_prev = np.asarray(q_start, dtype=float)
    if q_prev.shape != (6,) or not np.all(np.isfinite(q_prev)):
        raise rvc.InvalidInputError("q_start must be 6 finite joint angles")
    s = cartesian.sample(t)
    T = _poses(s)
    shoulder_ref = _shoulder_reference(robot, T)
    lo, hi = robot.joint_limits[:, 0], robot.joint_limits[:, 1]
    Q = np.empty((len(t), 6))
    branch = None
    for k in range(len(t)):
        try:
            sols = robot.ik(T[k], q6_free=q_prev[5])
        except rvc.UnreachablePoseError as e:
            raise rvc.UnreachablePoseError(f"at t={t[k]:g}: {e}") from None
        # each joint as the representative nearest the previous sample, within the limits
        cand = sols + 2 * np.pi * np.round((q_prev - sols) / (2 * np.pi))
        cand = np.where((cand >= lo) & (cand <= hi), cand, sols)
        if branch is not None:
            keep = [i for i in range(len(cand)) if _same(_branch(cand[i], shoulder_ref[k]), branch)]
            if not keep:
                raise rvc.UnreachablePoseError(f"at t={t[k]:g} no IK solution is left on the branch {branch}")
            cand = cand[keep]
        i = int(np.argmin(np.linalg.norm(cand - q_prev, axis=1)))
        q = cand[i]
        if k > 0:
            jump = np.abs(q - q_prev)
            j = int(np.argmax(jump))
            if jump[j] > max_step:
                raise rvc.InfeasibleTrajectoryError(
                    f"at t={t[k]:g} joint {j} jumps by {jump[j]:.3g} rad (max_step={max_step:.3g}): "
                    "continuity cannot be kept; sample more densely or avoid the singularity"
                )
        b = _branch(q, shoulder_ref[k])
        branch = b if branch is None else tuple(x or y for x, y in zip(branch, b))
        Q[k] = q
        q_prev = q

    # Joint velocities from the Cartesian twist.
    h = 1e-6 * max(1.0, cartesian.duration)
    tp, tm = np.minimum(t + h, cartesian.t1), np.maximum(t - h, cartesian.t0)
    Rp, Rm = cartesian.sample(tp).R, cartesian.sample(tm).R
    dR = (Rp - Rm) / (tp - tm)[:, None, None]
    W = dR @ np.transpose(s.R, (0, 2, 1))
    w = np.stack([W[:, 2, 1] - W[:, 1, 2], W[:, 0, 2] - W[:, 2, 0], W[:, 1, 0] - W[:, 0, 1]], axis=1) / 2
    twist = np.concatenate([s.v, w], axis=1)
    J = robot.jacobian(Q)
    sv = np.linalg.svd(J, compute_uv=False)
    qd = np.stack([np.linalg.lstsq(J[k], twist[k], rcond=None)[0] for k in range(len(t))])
    if qd_max is not None:
        lim = np.broadcast_to(np.asarray(qd_max, dtype=float), (6,))
        over = np.abs(qd) > lim
        if np.any(over):
            k, j = map(int, np.argwhere(over)[0])
            raise rvc.InfeasibleTrajectoryError(
                f"at t={t[k]:g} joint {j} needs {abs(qd[k, j]):.3g} rad/s, above qd_max={lim[j]:g}"
            )
    tr = traj.cubic_spline(t, Q, velocities=qd)
    return JointTrajectoryResult(tr, t, Q, qd, np.prod(sv, axis=1), sv[:, -1], tuple(branch))


def joint_path(
    robot: rvc.robot.UniversalRobot,
    path: traj.Path,
    q_start: Sequence[float],
    *,
    orientation=None,
    spacing: float = 0.008,
) -> tuple[traj.Trajectory, JointTrajectoryResult]:
    """The joint path q(s) of a Cartesian path, s its arc length in m: IK at arc-length
    samples at most `spacing` apart on one branch (as :func:`joint_trajectory`), and the C2
    cubic spline through them, clamped to the end tangents dq/ds = J^-1 [dp/ds; dw/ds].

    `orientation` is the path's orientation argument of :func:`rvc.traj.cartesian` (a
    rotation, a pair to slerp, ...). The spline is a path for :func:`rvc.traj.time_optimal`
    or for composing with any timing law s(t). Returns (q(s), the samples' result).
    """
    L = float(path.length)
    if not (np.isfinite(spacing) and spacing > 0):
        raise rvc.InvalidInputError(f"spacing={spacing} must be a positive length in m")
    if not L > 0:
        raise rvc.InvalidInputError(f"the path has length {L}: a joint path needs a positive length")
    unit = traj.cubic_spline([0.0, L], [0.0, L], v0=1.0, vn=1.0)  # s = t: dq/dt is dq/ds
    n = max(4, int(np.ceil(L / spacing)) + 1)
    kw = {} if orientation is None else {"orientation": orientation}
    res = joint_trajectory(robot, traj.cartesian(path, unit, **kw), np.linspace(0.0, L, n), q_start)
    return traj.cubic_spline(res.t, res.q, v0=res.qd[0], vn=res.qd[-1]), res

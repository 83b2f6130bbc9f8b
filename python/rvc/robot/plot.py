"""Drawings of serial robots: a stick figure in matplotlib 3-D, and animations of joint
samples written to GIF or MP4."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

import rvc
from rvc._arrays import as_array
from rvc.progress import ProgressLike, track

if TYPE_CHECKING:  # pragma: no cover
    from rvc._robot import SerialRobot

__all__ = ["plot_robot", "animate_robot", "skeleton"]

_TRIAD = ("#d62728", "#2ca02c", "#1f77b4")  # x, y, z


def _skeleton(robot: SerialRobot, q: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The stick figure's vertices (base, each joint axis' point and link origin, TCP), the
    joint axes (points, directions) and the TCP pose."""
    frames = robot.fk_all(q)
    axes = robot.joint_axes(q)
    tcp = robot.fk(q)
    pts = [frames[0, :3, 3]]
    for i in range(robot.dof):
        for p in (axes.points[i], frames[i + 1, :3, 3]):
            if np.linalg.norm(p - pts[-1]) > 1e-9:
                pts.append(p)
    if np.linalg.norm(tcp[:3, 3] - pts[-1]) > 1e-9:
        pts.append(tcp[:3, 3])
    return np.array(pts), axes.points, axes.directions, tcp


def skeleton(robot: SerialRobot, q) -> np.ndarray:
    """The robot's stick figure at joint positions ``q`` (dof,), as the polyline (P, 3) that
    :func:`plot_robot` draws: the base, each joint axis' foot and link frame origin, the TCP
    (world frame, metres). For :func:`rvc.vision.show` (``lines=``)."""
    q = as_array(q, "q", np.float64)
    if q.shape != (robot.dof,):
        raise rvc.InvalidInputError(f"q must have shape ({robot.dof},), got {q.shape}")
    return _skeleton(robot, q)[0]


def _scale(robot: SerialRobot, pts: np.ndarray) -> float:
    extent = np.ptp(pts, axis=0).max() if len(pts) > 1 else 0.0
    return max(float(extent), 0.1)


def _triad(ax, T: np.ndarray, length: float, alpha: float = 1.0) -> None:
    for k in range(3):
        a, b = T[:3, 3], T[:3, 3] + length * T[:3, k]
        ax.plot(*zip(a, b), color=_TRIAD[k], lw=1.5, alpha=alpha)


def _equal_limits(ax, pts: np.ndarray, margin: float = 0.1) -> None:
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    c, r = (lo + hi) / 2, max((hi - lo).max() / 2, 0.05) * (1 + margin)
    ax.set_xlim(c[0] - r, c[0] + r)
    ax.set_ylim(c[1] - r, c[1] + r)
    ax.set_zlim(c[2] - r, c[2] + r)
    ax.set_box_aspect((1, 1, 1))


def plot_robot(
    robot: SerialRobot,
    q,
    *,
    ax=None,
    color: str | None = None,
    frames: bool = True,
    axes: bool = True,
    label: str | None = None,
    limits: np.ndarray | None = None,
):
    """Draw `robot` at joint values `q` and return the matplotlib 3-D axes.

    Links are drawn as a polyline through each joint axis' point and each link frame's
    origin (for a standard-DH robot, the DH frames), joint axes as short dark segments
    (dashed for prismatic joints), and, with `frames`, the base and TCP frames as x, y, z
    triads in red, green, blue. `ax` draws into existing 3-D axes (to overlay several
    configurations); `limits` ((2, 3) lower and upper corner) fixes the box, otherwise it is
    fitted to the drawing with equal scales. Units: the robot's (m).
    """
    import matplotlib.pyplot as plt

    q = as_array(q, "q")
    if q.shape != (robot.dof,):
        raise rvc.InvalidInputError(f"q must have shape ({robot.dof},), got {q.shape}")
    pts, ap, ad, tcp = _skeleton(robot, q)
    if ax is None:
        fig = plt.figure(figsize=(5.6, 5.2))
        ax = fig.add_subplot(projection="3d")
    color = color or "#4a6fa5"
    scale = _scale(robot, pts)
    ax.plot(pts[:, 0], pts[:, 1], pts[:, 2], "-o", color=color, lw=3, ms=3.5, label=label)
    if axes:
        half = 0.06 * scale
        for p, d, kind in zip(ap, ad, robot.joint_types):
            a, b = p - half * d, p + half * d
            ax.plot(*zip(a, b), color="0.15", lw=2.5, ls="--" if kind == "P" else "-")
    if frames:
        _triad(ax, robot.base, 0.12 * scale)
        _triad(ax, tcp, 0.12 * scale)
    if limits is not None:
        _equal_limits(ax, np.asarray(limits, dtype=float), margin=0.0)
    else:
        _equal_limits(ax, np.vstack([pts, robot.base[:3, 3][None]]))
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")
    return ax


def animate_robot(
    robot: SerialRobot,
    times,
    Q,
    path,
    *,
    fps: float = 20.0,
    dpi: int = 80,
    trail: bool = True,
    title: str | None = None,
    progress: ProgressLike = None,
) -> Path:
    """Write `robot` following joint samples `Q` (N, dof) at `times` (N,) to `path` and
    return it.

    The animation plays in real time at `fps` frames per second, each frame showing the
    sample at or just before its time; `trail` draws the path the TCP has taken. A ``.gif``
    path is written with Pillow, ``.mp4`` with ffmpeg (rvc.InvalidInputError if matplotlib
    finds no ffmpeg). The box is fixed to the whole motion, with equal scales.
    """
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt
    from matplotlib import animation

    t = as_array(times, "times")
    Q = as_array(Q, "Q")
    if t.ndim != 1 or len(t) < 1:
        raise rvc.InvalidInputError(f"times must have shape (N,) with N >= 1, got {t.shape}")
    if Q.shape != (len(t), robot.dof):
        raise rvc.InvalidInputError(f"Q must have shape ({len(t)}, {robot.dof}), got {Q.shape}")
    if not (np.all(np.isfinite(t)) and np.all(np.diff(t) >= 0)):
        raise rvc.InvalidInputError("times must be finite and non-decreasing")
    if not (np.isfinite(fps) and 0 < fps <= 120):
        raise rvc.InvalidInputError(f"fps={fps} must lie in (0, 120]")
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix not in (".gif", ".mp4"):
        raise rvc.InvalidInputError(f"path {str(path)!r} must end in .gif or .mp4")
    if suffix == ".mp4" and not animation.writers.is_available("ffmpeg"):
        raise rvc.InvalidInputError("writing .mp4 needs ffmpeg, which matplotlib does not find: write a .gif")
    n_frames = max(1, int(np.floor((t[-1] - t[0]) * fps)) + 1)
    index = np.searchsorted(t, t[0] + np.arange(n_frames) / fps, side="right") - 1
    index = np.clip(index, 0, len(t) - 1)
    # The box of the whole motion.
    every = np.vstack([_skeleton(robot, Q[i])[0] for i in np.unique(index)])
    limits = np.array([every.min(axis=0), every.max(axis=0)])
    tcp = robot.fk(Q[index])[:, :3, 3]

    fig = plt.figure(figsize=(5.0, 4.6))
    ax = fig.add_subplot(projection="3d")

    def draw(k: int):
        ax.cla()
        plot_robot(robot, Q[index[k]], ax=ax, limits=limits)
        if trail and k > 0:
            ax.plot(tcp[: k + 1, 0], tcp[: k + 1, 1], tcp[: k + 1, 2], color="#ff7f0e", lw=1.2)
        ax.set_title(f"{title + ': ' if title else ''}t = {t[index[k]]:.2f} s", fontsize=9)
        return []

    writer = animation.PillowWriter(fps=fps) if suffix == ".gif" else animation.FFMpegWriter(fps=fps)
    path.parent.mkdir(parents=True, exist_ok=True)
    with track(progress, n_frames, f"animating {robot.name or 'robot'}") as bar, writer.saving(fig, str(path), dpi):
        for k in range(n_frames):
            bar.update(f"frame {k + 1}/{n_frames}")
            draw(k)
            writer.grab_frame()
    plt.close(fig)
    return path

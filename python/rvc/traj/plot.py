"""Plots of joint-space trajectories: position, velocity, acceleration, jerk stacked."""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.figure import Figure

    from rvc._traj import Trajectory

_ROWS = (("q", "position"), ("qd", "velocity"), ("qdd", "acceleration"), ("qddd", "jerk"))


def _with_unit(name: str, unit: str | None, power: int) -> str:
    """'velocity [rad/s]' for ('velocity', 'rad', 1); the bare name without a unit."""
    if unit is None:
        return name
    per = "" if power == 0 else "/s" if power == 1 else f"/s^{power}"
    return f"{name} [{unit}{per}]"


def plot_trajectory(
    tr: Trajectory,
    n: int = 1001,
    *,
    fig: Figure | None = None,
    label: str | None = None,
    labels: Sequence[str] | None = None,
    title: str | None = None,
    breaks: bool = True,
    unit: str | None = None,
) -> Figure:
    """Plot q, qd, qdd, qddd of `tr` in four stacked axes and return the figure.

    Pass `fig` (from an earlier call) to overlay several trajectories; `label` names this
    one in the legend (for several dof, `labels` names each axis). Break times are marked
    with thin vertical lines. `unit` (for example "rad" or "m") labels the axes in unit,
    unit/s, unit/s^2 and unit/s^3.
    """
    import matplotlib.pyplot as plt

    if fig is None:
        fig, _ = plt.subplots(4, 1, sharex=True, figsize=(6.4, 7.2), constrained_layout=True)
    axes = fig.axes
    # Sample the pieces densely and include every break so that corners are drawn exactly.
    t = np.union1d(np.linspace(tr.t0, tr.t1, n), tr.breaks)
    s = tr.sample(t)
    for power, (ax, (field, name)) in enumerate(zip(axes, _ROWS)):
        y = np.asarray(getattr(s, field)).reshape(len(t), -1)
        for i in range(y.shape[1]):
            if y.shape[1] > 1:
                lab = labels[i] if labels is not None else f"{label + ' ' if label else ''}q{i}"
            else:
                lab = label
            ax.plot(t, y[:, i], label=lab)
        ax.set_ylabel(_with_unit(name, unit, power))
        ax.grid(True, alpha=0.3)
        if breaks:
            for b in tr.breaks[1:-1]:
                ax.axvline(b, color="0.8", lw=0.6, zorder=0)
    axes[-1].set_xlabel("t [s]")
    if label is not None or (tr.dof > 1):
        axes[0].legend(loc="best", fontsize="small")
    if title:
        fig.suptitle(title)
    return fig


def plot_path(
    path,
    n: int = 800,
    *,
    frames: int = 0,
    frame_length: float | None = None,
    ax=None,
    label: str | None = None,
    frame_fn=None,
    title: str | None = None,
):
    """3-D plot of a Path; with `frames` > 0, that many frames drawn along it.

    Frames are the Frenet frames [t n b] by default, or `frame_fn(s) -> (k, 3, 3)` (columns
    drawn as red, green, blue arrows: x/t, y/n, z/b). Returns the figure.
    """
    import matplotlib.pyplot as plt

    if ax is None:
        fig = plt.figure(figsize=(6.4, 5.6), constrained_layout=True)
        ax = fig.add_subplot(projection="3d")
    s = np.union1d(np.linspace(0.0, path.length, n), path.starts)
    p = path.evaluate(s, up_to=0)[0]
    ax.plot(p[:, 0], p[:, 1], p[:, 2], label=label)
    if frames > 0:
        sf = np.linspace(0.0, path.length, frames)
        pf = path.evaluate(sf, up_to=0)[0]
        F = path.frenet(sf) if frame_fn is None else np.asarray(frame_fn(sf))
        size = frame_length or 0.06 * max(np.ptp(p, axis=0).max(), 1e-9)
        for col, color in enumerate(("tab:red", "tab:green", "tab:blue")):
            d = F[:, :, col] * size
            ax.quiver(pf[:, 0], pf[:, 1], pf[:, 2], d[:, 0], d[:, 1], d[:, 2], color=color, linewidth=0.8)
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")
    lo, hi = p.min(axis=0), p.max(axis=0)
    mid, half = (lo + hi) / 2, max((hi - lo).max() / 2, 1e-9)
    ax.set_xlim(mid[0] - half, mid[0] + half)
    ax.set_ylim(mid[1] - half, mid[1] + half)
    ax.set_zlim(mid[2] - half, mid[2] + half)
    if label:
        ax.legend(loc="best", fontsize="small")
    if title:
        ax.figure.suptitle(title)
    return ax.figure


def plot_cartesian(ct, n: int = 1001, *, fig=None, label: str | None = None, title: str | None = None):
    """Position, velocity, acceleration and jerk (x, y, z) of a CartesianTrajectory against time."""
    import matplotlib.pyplot as plt

    if fig is None:
        fig, _ = plt.subplots(4, 1, sharex=True, figsize=(6.4, 7.2), constrained_layout=True)
    t = np.union1d(np.linspace(ct.t0, ct.t1, n), ct.timing.breaks)
    s = ct.sample(t)
    rows = (("p", "position"), ("v", "velocity"), ("a", "acceleration"), ("j", "jerk"))
    for power, (ax, (field, name)) in enumerate(zip(fig.axes, rows)):
        y = getattr(s, field)
        for i, axis in enumerate("xyz"):
            ax.plot(t, y[:, i], label=f"{label + ' ' if label else ''}{axis}")
        ax.set_ylabel(_with_unit(name, "m", power))
        ax.grid(True, alpha=0.3)
    fig.axes[0].legend(loc="best", fontsize="small", ncol=3)
    fig.axes[-1].set_xlabel("t [s]")
    if title:
        fig.suptitle(title)
    return fig

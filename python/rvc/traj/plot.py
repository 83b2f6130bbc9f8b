"""Plots of joint-space trajectories: position, velocity, acceleration, jerk stacked."""

from __future__ import annotations

from typing import TYPE_CHECKING, Optional, Sequence

import numpy as np

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.figure import Figure

    from rvc._rvc.traj import Trajectory

_ROWS = (("q", "position"), ("qd", "velocity"), ("qdd", "acceleration"), ("qddd", "jerk"))


def plot_trajectory(
    tr: "Trajectory",
    n: int = 1001,
    *,
    fig: Optional["Figure"] = None,
    label: Optional[str] = None,
    labels: Optional[Sequence[str]] = None,
    title: Optional[str] = None,
    breaks: bool = True,
) -> "Figure":
    """Plot q, qd, qdd, qddd of `tr` in four stacked axes and return the figure.

    Pass `fig` (from an earlier call) to overlay several trajectories; `label` names this
    one in the legend (for several dof, `labels` names each axis). Break times are marked
    with thin vertical lines.
    """
    import matplotlib.pyplot as plt

    if fig is None:
        fig, _ = plt.subplots(4, 1, sharex=True, figsize=(6.4, 7.2), constrained_layout=True)
    axes = fig.axes
    # Sample the pieces densely and include every break so that corners are drawn exactly.
    t = np.union1d(np.linspace(tr.t0, tr.t1, n), tr.breaks)
    s = tr.sample(t)
    for ax, (field, name) in zip(axes, _ROWS):
        y = np.asarray(getattr(s, field)).reshape(len(t), -1)
        for i in range(y.shape[1]):
            if y.shape[1] > 1:
                lab = labels[i] if labels is not None else f"{label + ' ' if label else ''}q{i}"
            else:
                lab = label
            ax.plot(t, y[:, i], label=lab)
        ax.set_ylabel(name)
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

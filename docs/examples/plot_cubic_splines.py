"""
Cubic splines through waypoints
===============================

Cubic splines through the same five joint waypoints (:func:`rvc.traj.cubic_spline`), with
different conditions at the ends: zero end velocities (clamped), zero end accelerations
(natural), both at once, and waypoint velocities set by a heuristic instead of by continuity
of the acceleration. A second figure approximates noisy samples with a smoothing spline
(:func:`rvc.traj.smoothing_spline`), whose weights decide which samples it must pass through.
"""

# %%
# End conditions
# --------------
# A cubic spline through n waypoints has two free parameters left once position, velocity and
# acceleration are continuous at the inner waypoints; the end conditions fix them.
#
# * ``bc="clamped"`` (the default) imposes the end velocities ``v0`` and ``vn``;
# * ``bc="natural"`` imposes the end accelerations ``a0`` and ``an`` (default 0);
# * giving ``a0`` and ``an`` with the clamped condition imposes both, which needs two more
#   parameters: a free point is added in the first and in the last segment;
# * ``velocities="heuristic"`` gives each inner waypoint the mean of its neighbouring slopes,
#   or zero where the motion reverses, and joins Hermite cubics: the acceleration is no longer
#   continuous.

import matplotlib.pyplot as plt
import numpy as np
from rvc import traj

t_way = np.array([0.0, 2.0, 4.0, 8.0, 10.0])  # s
q_way = np.array([10.0, 20.0, 30.0, 0.0, 40.0])  # deg

splines = {
    "clamped: v = 0 at the ends": traj.cubic_spline(t_way, q_way, v0=0.0, vn=0.0),
    "natural: a = 0 at the ends": traj.cubic_spline(t_way, q_way, bc="natural"),
    "v = 0 and a = 0 at the ends": traj.cubic_spline(t_way, q_way, v0=0.0, vn=0.0, a0=0.0, an=0.0),
    "heuristic waypoint velocities": traj.cubic_spline(t_way, q_way, velocities="heuristic"),
}

t = np.linspace(t_way[0], t_way[-1], 1001)
fig, axes = plt.subplots(3, 1, sharex=True, figsize=(7.0, 7.5), layout="constrained")
for name, sp in splines.items():
    tt = np.union1d(t, sp.breaks)
    q, qd, qdd = sp.evaluate(tt, up_to=2)
    axes[0].plot(tt, q, label=name)
    axes[1].plot(tt, qd)
    axes[2].plot(tt, qdd)
axes[0].plot(t_way, q_way, "o", color="k", ms=5, label="waypoints", zorder=5)
for ax, ylabel in zip(axes, ("position [deg]", "velocity [deg/s]", "acceleration [deg/s²]")):
    ax.set_ylabel(ylabel)
    ax.grid(True, alpha=0.3)
    for tk in t_way:
        ax.axvline(tk, color="0.85", lw=0.8, zorder=0)
fig.legend(loc="outside lower center", ncol=3, fontsize="small")
axes[-1].set_xlabel("time [s]")
fig.suptitle("Cubic splines through five waypoints with different end conditions")

# %%
# The pieces and the end values
# -----------------------------
# The spline with four end conditions has six pieces instead of four: its two added points
# split the first and the last segment.

for name, sp in splines.items():
    v_end = np.round(sp(t_way[[0, -1]], 1), 3) + 0.0  # + 0.0: no "-0.000"
    a_end = np.round(sp(t_way[[0, -1]], 2), 3) + 0.0
    print(
        f"{name:30s}: {sp.pieces} pieces, end velocities {v_end[0]:+7.3f} {v_end[1]:+7.3f} deg/s, "
        f"end accelerations {a_end[0]:+8.3f} {a_end[1]:+8.3f} deg/s², max |qdd| {np.abs(sp(t, 2)).max():6.2f} deg/s²"
    )

# %%
# Smoothing spline with weights
# -----------------------------
# Seventeen samples of a joint path, each with Gaussian noise of 1.5 deg (seeded). An
# interpolating spline follows the noise and its acceleration swings widely. A smoothing
# spline minimises ``mu * sum w_k (q_k - s(t_k))^2 + (1 - mu) * integral s''(t)^2 dt`` with the
# end velocities imposed (zero here): with ``mu < 1`` it trades closeness to the samples for a
# smaller acceleration. An infinite weight makes it pass through that sample exactly; here the
# first, the middle and the last samples are fixed that way.

rng = np.random.default_rng(1)
t_s = np.linspace(0.0, 8.0, 17)


def true_path(t):
    """The noise-free joint path (deg), at rest at both ends."""
    return 20.0 * (1.0 - np.cos(np.pi * t / 4.0)) + 40.0 * (t / 8.0) ** 2 * (3.0 - 2.0 * t / 8.0)


def true_acceleration(t):
    """Its second derivative (deg/s²)."""
    return 20.0 * (np.pi / 4.0) ** 2 * np.cos(np.pi * t / 4.0) + 40.0 * (6.0 - 12.0 * t / 8.0) / 64.0


q_s = true_path(t_s) + rng.normal(0.0, 1.5, t_s.size)
fixed = [0, 8, 16]
weights = np.ones(t_s.size)
weights[fixed] = np.inf

fits = {
    "interpolating (mu = 1)": traj.smoothing_spline(t_s, q_s, mu=1.0),
    "smoothing, mu = 0.9, w = 1": traj.smoothing_spline(t_s, q_s, mu=0.9),
    "smoothing, mu = 0.9, w = inf at 3 samples": traj.smoothing_spline(t_s, q_s, mu=0.9, weights=weights),
}

t = np.linspace(t_s[0], t_s[-1], 2001)
fig, axes = plt.subplots(2, 1, sharex=True, figsize=(7.0, 6.0), layout="constrained")
axes[0].plot(t, true_path(t), color="0.5", ls="--", lw=1.2, label="noise-free path")
axes[1].plot(t, true_acceleration(t), color="0.5", ls="--", lw=1.2)
for name, sp in fits.items():
    axes[0].plot(t, sp(t), label=name)
    axes[1].plot(t, sp(t, 2), label=name)
axes[0].plot(t_s, q_s, "o", color="k", ms=4, label="noisy samples", zorder=5)
axes[0].plot(t_s[fixed], q_s[fixed], "s", mfc="none", mec="tab:green", ms=10, mew=1.5, label="weight inf", zorder=6)
axes[0].set_ylabel("position [deg]")
axes[1].set_ylabel("acceleration [deg/s²]")
axes[1].set_xlabel("time [s]")
for ax in axes:
    ax.grid(True, alpha=0.3)
axes[0].legend(loc="lower right", fontsize="small")
fig.suptitle("Smoothing splines through noisy samples (σ = 1.5 deg)")

# %%
# How close each fit stays to the samples and to the noise-free path:

for name, sp in fits.items():
    rms_samples = np.sqrt(np.mean((sp(t_s) - q_s) ** 2))
    rms_true = np.sqrt(np.mean((sp(t) - true_path(t)) ** 2))
    gap_fixed = np.abs(sp(t_s[fixed]) - q_s[fixed]).max()
    print(
        f"{name:42s}: RMS to the samples {rms_samples:.3f} deg, to the noise-free path {rms_true:.3f} deg, "
        f"max |qdd| {np.abs(sp(t, 2)).max():5.1f} deg/s², largest gap at the fixed samples {gap_fixed:.1e} deg"
    )

plt.show()

"""
Trapezoid and double-S velocity profiles
========================================

A point-to-point move of one joint, planned twice in minimum time under the same velocity and
acceleration limits: once as a trapezoidal velocity profile (:func:`rvc.traj.trapezoidal`) and
once as a double-S profile (:func:`rvc.traj.double_s`), which also bounds the jerk. The
trapezoid's acceleration steps between 0 and the limit, so its jerk is a train of Dirac
impulses at the corners of the velocity profile; the double-S ramps the acceleration at the
jerk limit, which makes it a little slower but keeps every derivative up to the jerk bounded.
"""

# %%
# The two profiles
# ----------------
# Both start and end at rest. The trapezoid needs only ``vmax`` and ``amax``; the double-S also
# takes ``jmax``. Each result is a piecewise polynomial :class:`rvc.traj.Trajectory`:
# quadratic pieces for the trapezoid, cubic pieces for the double-S.

import matplotlib.pyplot as plt
import numpy as np
from rvc import traj

q0, q1 = 0.0, 1.2  # rad
vmax, amax, jmax = 1.0, 2.0, 10.0  # rad/s, rad/s^2, rad/s^3

trapezoid = traj.trapezoidal(q0, q1, vmax=vmax, amax=amax)
double_s = traj.double_s(q0, q1, vmax=vmax, amax=amax, jmax=jmax)

for name, tr in (("trapezoid", trapezoid), ("double-S", double_s)):
    print(f"{name:9s}: duration {tr.duration:.3f} s, {tr.pieces} pieces of degree {tr.degree}")

# %%
# Position, velocity, acceleration and jerk
# -----------------------------------------
# :meth:`~rvc.traj.Trajectory.sample` evaluates all four at once. The sampled jerk of the
# trapezoid is zero on every piece: its acceleration changes by a jump of ``amax`` at each
# break, a Dirac impulse in the jerk, drawn here as arrows at the break times (their height
# is symbolic). The double-S's jerk is piecewise constant, ``+jmax``, ``0`` or ``-jmax``.
# Outside its time interval a trajectory holds its end position at rest, so the plots start a
# little before ``t0`` to show the first corner.

t = np.linspace(-0.1, max(trapezoid.t1, double_s.t1) + 0.1, 2001)
samples = {
    "trapezoid": trapezoid.sample(np.union1d(t, trapezoid.breaks)),
    "double-S": double_s.sample(np.union1d(t, double_s.breaks)),
}
colors = {"trapezoid": "tab:blue", "double-S": "tab:orange"}

fig, axes = plt.subplots(4, 1, sharex=True, figsize=(7.0, 8.0), layout="constrained")
rows = (
    ("q", "position [rad]"),
    ("qd", "velocity [rad/s]"),
    ("qdd", "acceleration [rad/s²]"),
    ("qddd", "jerk [rad/s³]"),
)
for ax, (field, ylabel) in zip(axes, rows):
    for name, s in samples.items():
        if field == "qddd" and name == "trapezoid":
            continue
        ax.plot(s.t, getattr(s, field), color=colors[name], label=name)
    ax.set_ylabel(ylabel)
    ax.grid(True, alpha=0.3)

# The trapezoid's jerk: one impulse per acceleration step, up for a rise, down for a fall.
jerk_ax = axes[3]
eps = 1e-9
steps = trapezoid(trapezoid.breaks + eps, 2) - trapezoid(trapezoid.breaks - eps, 2)
for tb, da in zip(trapezoid.breaks, steps):
    jerk_ax.annotate(
        "",
        xy=(tb, np.sign(da) * 1.6 * jmax),
        xytext=(tb, 0.0),
        arrowprops=dict(arrowstyle="-|>", color=colors["trapezoid"], lw=1.5),
    )
jerk_ax.text(
    0.5 * (trapezoid.t0 + trapezoid.t1),
    1.4 * jmax,
    "trapezoid: impulses ±amax·δ(t − tₖ)",
    color=colors["trapezoid"],
    ha="center",
    fontsize="small",
)
jerk_ax.set_ylim(-2.0 * jmax, 2.0 * jmax)
axes[0].legend(loc="lower right", fontsize="small")
axes[-1].set_xlabel("time [s]")
fig.suptitle(
    f"Minimum-time moves of {q1 - q0:g} rad\nvmax = {vmax:g} rad/s, amax = {amax:g} rad/s², jmax = {jmax:g} rad/s³"
)

# %%
# The jerk in numbers
# -------------------
# A finite difference of the acceleration shows the impulses: across a corner of the
# trapezoid it grows as ``amax / dt`` as the step ``dt`` shrinks, while for the double-S it
# converges to ``jmax``.

for name, tr in (("trapezoid", trapezoid), ("double-S", double_s)):
    s = tr.sample(n=4001)
    peaks = []
    for dt in (1e-2, 1e-3, 1e-4):
        tt = np.arange(tr.t0, tr.t1, dt)
        peaks.append(np.abs(np.diff(tr(tt, 2))).max() / dt)
    print(
        f"{name:9s}: max |qd| {np.abs(s.qd).max():.3f} rad/s, max |qdd| {np.abs(s.qdd).max():.3f} rad/s², "
        "max |Δqdd|/dt for dt = 1e-2, 1e-3, 1e-4 s: " + ", ".join(f"{p:.0f}" for p in peaks) + " rad/s³"
    )

plt.show()

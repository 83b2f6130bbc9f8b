"""
Orientation splines on SO(3)
============================

A tool turned through five orientations at given times, joined three ways by
:func:`rvc.traj.orientation_spline`: the slerp chain (geodesics at constant angular velocity,
continuous in rotation only), SQUAD (continuous angular velocity) and the cubic on SO(3)
(continuous angular acceleration too). The sample of each gives the rotation ``R(t)``, the
angular velocity ``w`` and the angular acceleration ``dw`` in the base frame, exactly, without
differences; they show where each method is smooth and where it is not.
"""

# %%
# Waypoint orientations
# ---------------------
# A tool pointing down (its z axis along the base's -z), turned about its own axis and tilted
# by up to 35 degrees, at unevenly spaced times. The rotations are given as 3 x 3 matrices;
# ``orientation_spline`` also takes unit quaternions in (x, y, z, w) order.

import matplotlib.pyplot as plt
import numpy as np
from rvc import traj
from rvc.geometry import rot_x, rot_y, rot_z

down = rot_x(np.pi)
d = np.radians
rotations = np.stack(
    [
        down,
        down @ rot_z(d(50)),
        down @ rot_y(d(35)) @ rot_z(d(100)),
        down @ rot_x(d(-30)) @ rot_z(d(60)),
        down @ rot_z(d(-20)),
    ]
)
times = np.array([0.0, 1.0, 2.5, 3.0, 4.5])  # s

methods = ("slerp", "squad", "cubic")
splines = {m: traj.orientation_spline(times, rotations, method=m) for m in methods}
print(f"{len(times)} waypoints over {times[-1] - times[0]:g} s:", ", ".join(f"{s!r}" for s in splines.values()))

# %%
# Angular velocity and acceleration
# ---------------------------------
# The slerp chain turns at a constant rate between waypoints, and that rate jumps at each
# waypoint: its angular acceleration is a Dirac impulse there, not drawn. SQUAD's angular
# velocity is continuous but its acceleration steps at the waypoints. The cubic's
# acceleration is continuous; its natural end conditions start and end it at zero
# acceleration (``w0`` and ``w1`` would impose end rates instead).

t = np.union1d(np.linspace(times[0], times[-1], 3001), times)
fig, axes = plt.subplots(2, 1, sharex=True, figsize=(7.5, 6.0), layout="constrained")
for m, spline in splines.items():
    s = spline.sample(t)
    axes[0].plot(s.t, np.linalg.norm(s.w, axis=1), label=m)
    axes[1].plot(s.t, np.linalg.norm(s.dw, axis=1), label=m)
for ax in axes:
    for tk in times:
        ax.axvline(tk, color="0.8", lw=0.8, zorder=0)
    ax.grid(True, alpha=0.3)
axes[0].set_ylabel("|w| [rad/s]")
axes[1].set_ylabel("|dw/dt| [rad/s²]")
axes[1].set_xlabel("time [s] (grey: waypoint times)")
axes[0].legend(loc="upper right", fontsize="small")
fig.suptitle("Angular velocity and acceleration through five tool orientations")

# %%
# Continuity at the waypoints, in numbers: the largest jump of ``w`` and of ``dw`` across the
# inner waypoints, from samples just before and just after each.

inner = times[1:-1]
for m, spline in splines.items():
    before = spline.sample(np.nextafter(inner, -np.inf))
    after = spline.sample(np.nextafter(inner, np.inf))
    jump_w = np.abs(after.w - before.w).max()
    jump_dw = np.abs(after.dw - before.dw).max()
    print(f"{m:5s}: largest jump of w {jump_w:.1e} rad/s, of dw {jump_dw:.1e} rad/s²")

# %%
# The exact angular velocity against a finite difference
# ------------------------------------------------------
# ``w`` is the angular velocity in the base frame, ``dR/dt = [w]x R``. A central difference of
# the sampled rotations, ``vee(log(R(t + h) R(t - h)^T)) / 2h``, reproduces it to the
# difference's own error, of order ``h²``.


def rotation_vector(R):
    """Rotation vectors (N, 3) of rotations (N, 3, 3) away from pi."""
    angle = np.arccos(np.clip((np.trace(R, axis1=1, axis2=2) - 1.0) / 2.0, -1.0, 1.0))
    axis = np.stack([R[:, 2, 1] - R[:, 1, 2], R[:, 0, 2] - R[:, 2, 0], R[:, 1, 0] - R[:, 0, 1]], axis=1)
    scale = np.where(angle > 1e-12, angle / (2.0 * np.sin(np.maximum(angle, 1e-12))), 0.5)
    return axis * scale[:, None]


h = 1e-4
tc = np.linspace(0.05, 4.45, 400)
cubic = splines["cubic"]
R_plus, R_minus = cubic.sample(tc + h).R, cubic.sample(tc - h).R
w_difference = rotation_vector(R_plus @ np.transpose(R_minus, (0, 2, 1))) / (2.0 * h)
print(f"cubic: largest |w - central difference| {np.abs(cubic.sample(tc).w - w_difference).max():.1e} rad/s")

# %%
# How far the tool tilts
# ----------------------
# The angle between the tool's z axis (the third column of ``R(t)``) and the vertical. The
# waypoints tilt by 0, 0, 35, 30 and 0 degrees. Between them the slerp chain stays on the
# geodesics; SQUAD and the cubic trade that for smoothness, and the cubic, whose rate at every
# waypoint is set by the whole chain, swings past the largest waypoint tilt.

fig, ax = plt.subplots(figsize=(7.5, 3.8), layout="constrained")
for m, spline in splines.items():
    z_axis = spline.sample(t).R[:, :, 2]
    tilt = np.degrees(np.arccos(np.clip(-z_axis[:, 2], -1.0, 1.0)))
    ax.plot(t, tilt, label=m)
    print(f"{m:5s}: largest tilt {tilt.max():.1f} deg")
tilt_way = np.degrees(np.arccos(np.clip(-rotations[:, 2, 2], -1.0, 1.0)))
ax.plot(times, tilt_way, "o", color="k", label="waypoints", zorder=5)
for tk in times:
    ax.axvline(tk, color="0.8", lw=0.8, zorder=0)
ax.set_xlabel("time [s]")
ax.set_ylabel("tilt from vertical [deg]")
ax.grid(True, alpha=0.3)
ax.legend(loc="upper left", fontsize="small")
ax.set_title("Angle between the tool axis and the downward vertical")

plt.show()

"""
A Cartesian path of lines and arcs
==================================

A tool path built from straight lines and a circular arc (:func:`rvc.traj.line`,
:func:`rvc.traj.arc`), joined by :func:`rvc.traj.compose` with every corner between two lines
rounded by a tangent arc of a given blend radius. The path is parametrised by its arc length
``s`` and followed with a trapezoidal timing law ``s(t)`` (:func:`rvc.traj.cartesian`). The
timing law bounds the acceleration along the path; on the arcs the tool also accelerates
towards the centre, by ``v² / r``.
"""

# %%
# The path
# --------
# Up from a pick position, across, a quarter circle in the horizontal plane, across again and
# down to a place position. The arc is tangent to the lines before and after it; the two
# corners between two lines are rounded with a radius of 5 cm, so the composed path has seven
# segments and a continuous tangent.

import matplotlib.pyplot as plt
import numpy as np
from rvc import traj

blend = 0.05  # m
pick, up, turn = [0.4, -0.3, 0.1], [0.4, -0.3, 0.3], [0.4, 0.1, 0.3]
quarter = traj.arc(center=[0.3, 0.1, 0.3], start=turn, normal=[0.0, 0.0, 1.0], angle=np.pi / 2)
after_arc = quarter.evaluate(quarter.length, up_to=0)[0]  # [0.3, 0.2, 0.3]
above, place = [0.1, 0.2, 0.3], [0.1, 0.2, 0.1]
path = traj.compose(
    [traj.line(pick, up), traj.line(up, turn), quarter, traj.line(after_arc, above), traj.line(above, place)],
    blend_radius=blend,
)
print(f"{len(path)} segments: {' '.join(path.kinds)}; length {path.length:.4f} m")
for k, seg in enumerate(path.segments):
    radius = f", radius {seg['radius']:.3f} m" if seg["kind"] == "arc" else ""
    print(f"  segment {k}: {seg['kind']:4s} from s = {path.starts[k]:.4f} m, length {seg['length']:.4f} m{radius}")

# %%
# Drawn in 3D, each segment in the colour of its kind, over the polyline of the unrounded
# corners.

fig = plt.figure(figsize=(7.0, 6.0), layout="constrained")
ax = fig.add_subplot(projection="3d")
corners = np.array([pick, up, turn, after_arc, above, place])
ax.plot(*corners[:3].T, color="0.6", ls="--", lw=1)
ax.plot(*corners[3:].T, color="0.6", ls="--", lw=1, label="unrounded corners")
styles = {"line": dict(color="tab:blue", lw=2.5), "arc": dict(color="tab:orange", lw=2.5)}
shown = set()
for k, seg in enumerate(path.segments):
    s = np.linspace(path.starts[k], path.starts[k + 1], 60)
    p = path.evaluate(s, up_to=0)[0]
    kind = seg["kind"] if seg["kind"] == "line" else ("blend arc" if abs(seg["radius"] - blend) < 1e-9 else "arc")
    style = dict(styles[seg["kind"]], ls=":" if kind == "blend arc" else "-")
    ax.plot(*p.T, **style, label=kind if kind not in shown else None)
    shown.add(kind)
ax.scatter(*np.array([pick, place]).T, color="k", s=25, depthshade=False, label="start, end")
ax.set_xlabel("x [m]", labelpad=8)
ax.set_ylabel("y [m]", labelpad=8)
ax.set_zlabel("z [m]", labelpad=8)
for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
    axis.set_major_locator(plt.MaxNLocator(5))
ax.set_box_aspect(np.ptp(corners, axis=0))
ax.view_init(elev=25, azim=-60)
ax.legend(loc="upper left", fontsize="small")
ax.set_title("Lines, an arc and blended corners")

# %%
# Timing law and speed profile
# ----------------------------
# The timing law is a 1-dof trapezoid from ``s = 0`` to ``s = length``: its ``amax`` and
# ``vmax`` bound the acceleration and the speed along the path. The sampled Cartesian
# trajectory gives position, velocity and acceleration in the base frame. Its acceleration
# splits into the tangential part ``s''(t)`` and the normal part ``s'(t)² / r`` on an arc of
# radius ``r``: at the cruise speed of 0.2 m/s a 5 cm blend adds 0.8 m/s² towards its centre,
# more than the timing law's own limit.

amax, vmax = 0.5, 0.2  # m/s^2, m/s
timing = traj.trapezoidal(0.0, path.length, amax=amax, vmax=vmax)
motion = traj.cartesian(path, timing)
sample = motion.sample(n=3001)

speed = np.linalg.norm(sample.v, axis=1)
tangential = timing(sample.t, 2)
along = path.evaluate(sample.s, up_to=1)[1]  # the unit tangent dp/ds
normal = np.linalg.norm(sample.a - tangential[:, None] * along, axis=1)
t_starts = np.interp(path.starts, sample.s, sample.t)  # the times each segment starts

fig, axes = plt.subplots(3, 1, sharex=True, figsize=(7.0, 7.0), layout="constrained")
axes[0].plot(sample.t, sample.s, color="k")
axes[0].set_ylabel("arc length s [m]")
axes[1].plot(sample.t, speed, color="tab:blue")
axes[1].axhline(vmax, color="0.5", ls="--", lw=1, label=f"vmax = {vmax:g} m/s")
axes[1].set_ylabel("speed |v| [m/s]")
axes[1].legend(loc="lower center", fontsize="small")
axes[2].plot(sample.t, np.linalg.norm(sample.a, axis=1), color="0.3", lw=4, alpha=0.4, label="|a|")
axes[2].plot(sample.t, np.abs(tangential), color="tab:green", label="tangential |s''|")
axes[2].plot(sample.t, normal, color="tab:orange", label="normal s'² / r")
axes[2].axhline(amax, color="0.5", ls="--", lw=1, label=f"amax = {amax:g} m/s²")
axes[2].set_ylabel("acceleration [m/s²]")
axes[2].set_xlabel("time [s]")
axes[2].legend(loc="upper center", fontsize="small", ncol=2)
axes[2].set_ylim(0.0, 1.35)
for k, seg in enumerate(path.segments):
    if seg["kind"] == "arc":
        axes[2].text(
            0.5 * (t_starts[k] + t_starts[k + 1]),
            vmax**2 / seg["radius"] + 0.03,
            f"r = {100 * seg['radius']:.0f} cm",
            ha="center",
            fontsize="small",
        )
for ax in axes:
    ax.grid(True, alpha=0.3)
    for k, kind in enumerate(path.kinds):
        if kind == "arc":
            ax.axvspan(t_starts[k], t_starts[k + 1], color="tab:orange", alpha=0.12, lw=0)
fig.suptitle("Trapezoidal timing along the path (shaded: arcs)")

# %%
# The key numbers of the motion:

print(f"duration {motion.duration:.3f} s, peak speed {speed.max():.3f} m/s")
print(f"peak tangential acceleration {np.abs(tangential).max():.3f} m/s², peak normal {normal.max():.3f} m/s²")
print(f"peak |a| {np.linalg.norm(sample.a, axis=1).max():.3f} m/s² (vmax² / blend = {vmax**2 / blend:.3f} m/s²)")

plt.show()

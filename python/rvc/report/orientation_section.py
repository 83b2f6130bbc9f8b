"""Orientation through waypoint rotations: the slerp chain, SQUAD and the C2 cubic on SO(3)
through the same tool orientations, and a Cartesian path that carries them along its arc
length."""

from __future__ import annotations

import numpy as np

from rvc import traj
from rvc.report import Figure, Section
from rvc.report.traj_cases import T_SPLINE

METHODS = ("slerp", "squad", "cubic")


def _rotation(axis, angle_deg: float) -> np.ndarray:
    a = np.asarray(axis, float) / np.linalg.norm(axis)
    th = np.radians(angle_deg)
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + np.sin(th) * K + (1 - np.cos(th)) * K @ K


# Tool orientations of a gripper pointing down (z of the tool along -z of the base), turned
# about its own axis and tilted towards the part: five waypoints.
DOWN = _rotation([1, 0, 0], 180)
TOOL = np.stack(
    [
        DOWN,
        DOWN @ _rotation([0, 0, 1], 40),
        DOWN @ _rotation([0, 1, 0], 30) @ _rotation([0, 0, 1], 90),
        DOWN @ _rotation([1, 0, 0], -25) @ _rotation([0, 0, 1], 60),
        DOWN @ _rotation([0, 0, 1], 150),
    ]
)


def section() -> Section:
    sec = Section(
        "Orientation through waypoint rotations",
        "rvc.traj.orientation_spline turns a tool through several rotations: the slerp chain (geodesics at "
        "constant rate, C0), SQUAD with control points for unequal intervals (C1), or a cubic in the tangent "
        "space whose knot rates make the angular acceleration continuous (C2 on SO(3), Newton's method on the "
        "block-tridiagonal conditions). Angular velocity w and acceleration dw are exact, in the base frame "
        "(dR/dt = [w]x R), and rvc.traj.cartesian carries a spline along a path's arc length.",
    )
    t = np.asarray(T_SPLINE, float)
    splines = {m: traj.orientation_spline(t, TOOL, method=m) for m in METHODS}

    def draw_methods():
        import matplotlib.pyplot as plt

        fig, axes = plt.subplots(2, 1, sharex=True, figsize=(8.0, 6.0), constrained_layout=True)
        x = np.linspace(t[0], t[-1], 4001)
        for m, sp in splines.items():
            s = sp.sample(x)
            axes[0].plot(x, np.linalg.norm(s.w, axis=1), label=m)
            axes[1].plot(x, np.linalg.norm(s.dw, axis=1), label=m)
        for ax in axes:
            for tk in t:
                ax.axvline(tk, color="0.8", lw=0.8, zorder=0)
        axes[0].set(ylabel="|w| [rad/s]", title="angular velocity and acceleration through five tool orientations")
        axes[1].set(xlabel="t [s]", ylabel="|dw| [rad/s$^2$]")
        axes[0].legend(fontsize="small")
        return fig

    jumps = {}
    for m, sp in splines.items():
        left = sp.sample(np.nextafter(t[1:-1], -np.inf))
        right = sp.sample(np.nextafter(t[1:-1], np.inf))
        jumps[m] = (float(np.abs(left.w - right.w).max()), float(np.abs(left.dw - right.dw).max()))
    sec.figures.append(
        Figure(
            "O.1",
            "Five gripper orientations at the report's spline waypoint times, joined three ways. The slerp chain's "
            "angular velocity steps at every waypoint (grey lines); SQUAD's is continuous but its acceleration "
            "steps; the cubic's acceleration is continuous too, and its natural ends start and stop it at zero "
            "acceleration",
            {
                "times [s]": list(t),
                **{
                    f"{m}: largest step of w, dw at the waypoints": (f"{a:.1e}", f"{b:.1e}")
                    for m, (a, b) in jumps.items()
                },
            },
            draw_methods,
        )
    )

    start, arc_end = [0.5, -0.2, 0.3], [0.5, 0.0, 0.3]
    arc = traj.arc_through(start, [0.6, -0.1, 0.3], arc_end)
    path = traj.compose([traj.line([0.3, -0.2, 0.3], start), arc, traj.line(arc_end, [0.3, 0.0, 0.45])])
    L = path.length
    s_way = np.array([0.0, 0.2, 0.2 + 0.05 * np.pi, 0.2 + 0.1 * np.pi, L])
    rot = np.stack([TOOL[0], TOOL[1], TOOL[2], TOOL[3], TOOL[4]])
    timing = traj.double_s(0.0, L, vmax=0.25, amax=1.0, jmax=8.0)
    ct = traj.cartesian(path, timing, orientation=traj.orientation_spline(s_way, rot))

    def draw_path():
        import matplotlib.pyplot as plt

        fig = plt.figure(figsize=(10.0, 4.6), constrained_layout=True)
        ax = fig.add_subplot(1, 2, 1, projection="3d")
        s = ct.sample(n=2001)
        ax.plot(s.p[:, 0], s.p[:, 1], s.p[:, 2], color="k", lw=1)
        frames = ct.sample(np.linspace(ct.t0, ct.t1, 16))
        for p, R in zip(frames.p, frames.R):
            for k, c in enumerate(("tab:red", "tab:green", "tab:blue")):
                e = p + 0.04 * R[:, k]
                ax.plot([p[0], e[0]], [p[1], e[1]], [p[2], e[2]], color=c, lw=1.2)
        ax.set(xlabel="x [m]", ylabel="y [m]", zlabel="z [m]")
        ax.set_box_aspect(np.ptp(s.p, axis=0) + 0.08)
        ax.set_title("tool frames (x red, y green, z blue)", pad=12)
        ax2 = fig.add_subplot(1, 2, 2)
        for k, name in enumerate("xyz"):
            ax2.plot(s.t, s.w[:, k], label=f"w{name}")
        ax2.set(xlabel="t [s]", ylabel="w [rad/s]", title="angular velocity (base frame)")
        ax2.legend(fontsize="small")
        return fig

    sec.figures.append(
        Figure(
            "O.2",
            "A line, a half circle and a rising line followed with a double-S timing law, the tool carried through "
            "the five orientations of Figure O.1 at the path's arc lengths 0, the arc's start, middle and end, and "
            "the path's end (a C2 cubic in arc length): the angular velocity is s' times the spline's rate, so it "
            "starts and ends at rest with the motion",
            {
                "arc lengths [m]": [round(float(x), 4) for x in s_way],
                "vmax, amax, jmax": (0.25, 1.0, 8.0),
                "duration [s]": round(ct.duration, 4),
            },
            draw_path,
        )
    )
    return sec

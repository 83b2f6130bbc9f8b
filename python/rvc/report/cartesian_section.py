"""Report sections 1.5 and 1.6: a composite 3-D path of lines and arcs compared with
smoothing splines, and geodesics on a sphere with the end-effector frames."""

from __future__ import annotations

import numpy as np

from rvc import traj
from rvc.report import Figure, Section

BLEND = 0.05
AMAX, VMAX = 0.5, 0.2


def reference_path() -> traj.Path:
    """A rectangle in z = 0 with rounded corners, a vertical half circle up to z = 0.2 and
    a second level: the spirit of the report's Figure 1.23."""
    A, B, C, D, E = [0, 0, 0], [0.4, 0, 0], [0.4, 0.3, 0], [0, 0.3, 0], [0, 0.1, 0]
    up = traj.arc(center=[0, 0.1, 0.1], start=E, normal=[-1, 0, 0], angle=np.pi)
    F, G, H = [0, 0.1, 0.2], [0, 0.3, 0.2], [0.4, 0.3, 0.2]
    parts = [traj.line(A, B), traj.line(B, C), traj.line(C, D), traj.line(D, E), up, traj.line(F, G), traj.line(G, H)]
    return traj.compose(parts, blend_radius=BLEND)


def times_at(timing: traj.Trajectory, s_values: np.ndarray) -> np.ndarray:
    """Times at which the monotone timing law reaches each arc length (bisection)."""
    lo = np.full(len(s_values), timing.t0)
    hi = np.full(len(s_values), timing.t1)
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        below = timing(mid) < s_values
        lo, hi = np.where(below, mid, lo), np.where(below, hi, mid)
    t = 0.5 * (lo + hi)
    t[0], t[-1] = timing.t0, timing.t1
    return t


def comparison():
    path = reference_path()
    timing = traj.trapezoidal(0.0, path.length, amax=AMAX, vmax=VMAX)
    ct = traj.cartesian(path, timing)
    s_corner = np.asarray(path.starts)
    s_dense = np.sort(np.r_[s_corner, 0.5 * (s_corner[:-1] + s_corner[1:])])
    fits = {}
    for name, s_pts in (("splines through the junctions", s_corner), ("splines with added midpoints", s_dense)):
        t_pts = times_at(timing, s_pts)
        p_pts = path.evaluate(s_pts, up_to=0)[0]
        sp = traj.smoothing_spline(t_pts, p_pts, mu=1.0, weights=np.full(len(t_pts), np.inf), v0=0.0, vn=0.0)
        fits[name] = (sp, p_pts)
    return path, timing, ct, fits


def section() -> Section:
    sec = Section(
        "Operational-space trajectories",
        "A composite path of lines and arcs (rvc.traj.compose with corners blended by arcs of radius "
        f"{BLEND} m) followed with a trapezoidal timing law s(t) (amax = {AMAX} m/s^2, vmax = {VMAX} m/s), "
        "compared with cubic smoothing splines per axis through points of the path (w = inf, mu = 1), "
        "at the times the primitive trajectory reaches them, with and without added midpoints.",
    )
    path, timing, ct, fits = comparison()
    t = np.linspace(ct.t0, ct.t1, 3001)
    ref = ct.sample(t)
    errors = {name: np.linalg.norm(sp(t) - ref.p, axis=1) for name, (sp, _) in fits.items()}
    params = {
        "segments": " ".join(path.kinds),
        "length [m]": round(path.length, 6),
        "duration [s]": round(ct.duration, 6),
    }

    def fig23():
        return path.plot(frames=40, title="Figure 1.23")

    def fig24():
        fig = path.plot(label="lines and arcs", title="Figure 1.24")
        ax = fig.axes[0]
        for name, (sp, pts) in fits.items():
            q = sp(t)
            ax.plot(q[:, 0], q[:, 1], q[:, 2], "--", label=name)
            ax.plot(pts[:, 0], pts[:, 1], pts[:, 2], "o", ms=3)
        ax.legend(loc="best", fontsize="small")
        return fig

    def fig25():
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(6.4, 3.6), constrained_layout=True)
        for name, e in errors.items():
            ax.plot(t, e * 1e3, label=name)
        ax.set_xlabel("t [s]")
        ax.set_ylabel("|p_spline - p| [mm]")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize="small")
        fig.suptitle("Figure 1.25")
        return fig

    def fig26():
        import matplotlib.pyplot as plt

        fig, axes = plt.subplots(3, 1, sharex=True, figsize=(6.4, 6.4), constrained_layout=True)
        for ax, field, k, name in zip(axes, "vaj", (1, 2, 3), ("|v| [m/s]", "|a| [m/s^2]", "|j| [m/s^3]")):
            ax.plot(t, np.linalg.norm(getattr(ref, field), axis=1), label="lines and arcs")
            for label, (sp, _) in fits.items():
                ax.plot(t, np.linalg.norm(sp(t, derivative=k), axis=1), "--", label=label)
            ax.set_ylabel(name)
            ax.grid(True, alpha=0.3)
        axes[0].legend(fontsize="small")
        axes[-1].set_xlabel("t [s]")
        fig.suptitle("Figure 1.26")
        return fig

    notes = "; ".join(f"{name}: max error {e.max() * 1e3:.2f} mm" for name, e in errors.items())
    sec.figures += [
        Figure(
            "1.23", "3-D path of lines and blended arcs with its Frenet frames (t red, n green, b blue)", params, fig23
        ),
        Figure(
            "1.24",
            "The path of lines and arcs against smoothing splines per axis (w = inf, mu = 1)",
            params,
            fig24,
            notes=notes,
        ),
        Figure(
            "1.25", "Position error of the spline trajectories against the lines and arcs", params, fig25, notes=notes
        ),
        Figure("1.26", "Speed, acceleration and jerk norms: lines and arcs against the splines", params, fig26),
    ]
    return sec


def sphere_section() -> Section:
    sec = Section(
        "Geodesics on a sphere",
        "rvc.traj.sphere_path: great-circle arcs through three points of a sphere, followed with a "
        "trapezoidal timing law; with orientation='normal' the end effector's z axis is the principal "
        "normal, which points to the centre at every sample.",
    )
    rng = np.random.default_rng(7)
    center, radius = np.array([0.0, 0.0, 0.0]), 1.0
    u = rng.normal(size=(3, 3))
    points = center + radius * u / np.linalg.norm(u, axis=1, keepdims=True)
    path = traj.sphere_path(center, radius, points)
    ct = traj.cartesian(path, traj.trapezoidal(0.0, path.length, amax=1.0, vmax=0.5), orientation="normal")
    s = ct.sample(n=2001)
    z_error = float(np.max(np.linalg.norm(s.R[:, :, 2] - (center - s.p) / radius, axis=1)))

    def fig27():
        fig = path.plot(frames=30, frame_length=0.15, title="Figure 1.27")
        ax = fig.axes[0]
        a, b = np.meshgrid(np.linspace(0, 2 * np.pi, 40), np.linspace(0, np.pi, 20))
        ax.plot_wireframe(np.cos(a) * np.sin(b), np.sin(a) * np.sin(b), np.cos(b), color="0.85", linewidth=0.4)
        ax.plot(points[:, 0], points[:, 1], points[:, 2], "ko", ms=4)
        for set_lim in (ax.set_xlim, ax.set_ylim, ax.set_zlim):
            set_lim(-1.05 * radius, 1.05 * radius)
        return fig

    sec.figures.append(
        Figure(
            "1.27",
            "Geodesics between three random points of the unit sphere with their Frenet frames "
            "(t red, n green, b blue)",
            {
                "center": list(center),
                "radius": radius,
                "points": np.round(points, 4).tolist(),
                "length": round(path.length, 6),
            },
            fig27,
            notes=f"max |z - (c - p)/R| over 2001 samples: {z_error:.1e}",
        )
    )
    return sec

"""B-splines of any degree (the report's spline waypoints interpolated by degrees 3, 5 and 7,
noisy samples approximated by least squares with and without smoothing) and linear segments
with parabolic blends near via points."""

from __future__ import annotations

import numpy as np

from rvc import traj
from rvc.report import Figure, Section
from rvc.report.traj_cases import Q_SPLINE, T_SPLINE

NOISY_SEED = 3


def section() -> Section:
    sec = Section(
        "B-splines and blends through via points",
        "rvc.traj.bspline interpolates with a B-spline of any degree up to 7 (B&M chapter 8: the banded "
        "collocation system on the knots, then the polynomial of every knot span), with or without end "
        "conditions; rvc.traj.bspline_fit approximates by weighted least squares on given knots, with an "
        "optional penalty on the ((degree + 1) / 2)-th derivative. Both equal scipy's make_interp_spline and "
        "make_lsq_spline on the same knots.",
    )
    t, q = np.asarray(T_SPLINE, float), np.asarray(Q_SPLINE, float)

    def draw_interp():
        fig = None
        for k in (3, 5, 7):
            fig = traj.bspline(t, q, k, bc="clamped").plot(fig=fig, label=f"degree {k}, clamped")
        ax = fig.axes[0]
        ax.plot(t, q, "o", color="k", ms=4, label="waypoints", zorder=5)
        ax.legend(loc="best", fontsize="small")
        fig.suptitle("Interpolating B-splines through the report's spline waypoints")
        return fig

    sec.figures.append(
        Figure(
            "B.1",
            "The waypoints of Figures 1.18-1.24 interpolated by B-splines of degrees 3, 5 and 7 with clamped ends "
            "(the derivatives 1 .. (degree - 1)/2 zero): each is C^(degree - 1), so the jerk of degree 5 and 7 is "
            "continuous",
            {"t": list(t), "q": list(q), "bc": "clamped"},
            draw_interp,
        )
    )

    rng = np.random.default_rng(NOISY_SEED)
    x = np.sort(rng.uniform(0.0, 10.0, 200))
    y = np.sin(x) + 0.5 * np.sin(3.1 * x) + 0.15 * rng.normal(size=x.size)
    n_ctrl, lam = 14, 0.05
    fits = {
        f"least squares, {n_ctrl} control points": traj.bspline_fit(x, y, 3, n_ctrl=n_ctrl),
        f"+ smoothing {lam:g}": traj.bspline_fit(x, y, 3, n_ctrl=n_ctrl, smoothing=lam),
        "degree 5, least squares": traj.bspline_fit(x, y, 5, n_ctrl=n_ctrl),
    }

    def draw_fit():
        import matplotlib.pyplot as plt

        fig, axes = plt.subplots(2, 1, sharex=True, figsize=(7.0, 6.0), constrained_layout=True)
        axes[0].plot(x, y, ".", color="0.6", ms=3, label="samples")
        xx = np.linspace(x[0], x[-1], 2000)
        for name, tr in fits.items():
            axes[0].plot(xx, tr(xx), label=name)
            axes[1].plot(xx, tr(xx, 2), label=name)
        axes[0].set(ylabel="q")
        axes[1].set(xlabel="t [s]", ylabel="second derivative")
        axes[0].legend(fontsize="small")
        return fig

    sec.figures.append(
        Figure(
            "B.2",
            "200 noisy samples approximated by cubic and quintic least-squares B-splines on 14 control points "
            "(evenly spaced interior knots), and with a penalty on the second derivative, which tames it",
            {
                "seed": NOISY_SEED,
                "n_ctrl": n_ctrl,
                "smoothing": lam,
                **{
                    f"{name}: rms residual": round(float(np.sqrt(np.mean((tr(x) - y) ** 2))), 4)
                    for name, tr in fits.items()
                },
            },
            draw_fit,
        )
    )

    corners = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.0, 0.3]])
    radii = (0.01, 0.025, 0.05)
    blends = {r: traj.multipoint_blend(corners, vmax=0.5, amax=1.0, blend_radius=r, details=True) for r in radii}

    def draw_blend():
        import matplotlib.pyplot as plt

        fig, axes = plt.subplots(1, 2, figsize=(9.0, 4.0), constrained_layout=True)
        axes[0].plot(corners[:, 0], corners[:, 1], "k--", lw=0.8, label="via points")
        for r, (tr, _) in blends.items():
            s = tr.sample(n=3001)
            axes[0].plot(s.q[:, 0], s.q[:, 1], label=f"radius {r:g}")
            axes[1].plot(s.t, np.linalg.norm(s.qd, axis=1), label=f"radius {r:g}")
        axes[0].set(xlabel="q0", ylabel="q1", aspect="equal", title="paths")
        axes[1].set(xlabel="t [s]", ylabel="|qd|", title="speed")
        axes[0].legend(fontsize="small")
        return fig

    sec.figures.append(
        Figure(
            "B.3",
            "rvc.traj.multipoint_blend: linear segments (the slowest axis at vmax) with parabolic blends near the "
            "corners of a square, for three blend radii (at 0.05 the blends are as short as amax allows); "
            "the wider the radius, the less the segments next to a corner are slowed",
            {
                "vmax": 0.5,
                "amax": 1.0,
                **{
                    f"radius {r:g}: duration [s], deviations": (
                        round(tr.duration, 3),
                        [round(x, 4) for x in d["deviation"]],
                    )
                    for r, (tr, d) in blends.items()
                },
            },
            draw_blend,
        )
    )
    return sec

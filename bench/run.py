"""Benchmarks of rvc.traj against peers measured in the same run (make bench).

Each line prints rvc's best time over repeats and the ratio peer/rvc (> 1: rvc faster).
rtb's trapezoidal_func only builds a closure (its work happens per evaluation), so the
construction lines compare rvc's full planning with that closure.
rvc evaluates large calls on every core (above about 90,000 samples of q, qd, qdd);
numpy's elementwise kernels use one. The bandwidth lines set evaluation against the
machine's copy bandwidth.
"""

from __future__ import annotations

import sys
import time
import timeit
from typing import Callable

import numpy as np
from rvc import traj


def best(fn: Callable[[], object], repeat: int = 15, number: int = 1) -> float:
    """Best wall time of `number` calls, over `repeat` repeats, per call (seconds)."""
    fn()  # warm up (page faults, caches, imports)
    return min(timeit.repeat(fn, repeat=repeat, number=number)) / number


def best_pair(ours: Callable[[], object], theirs: Callable[[], object], repeat: int = 15) -> tuple[float, float]:
    """Best wall times of two calls measured in turns, so that a slow spell of the machine
    (a shared virtual machine's speed drifts over seconds) weighs on both alike."""
    ours(), theirs()
    a = b = float("inf")
    for _ in range(repeat):
        a = min(a, min(timeit.repeat(ours, repeat=1, number=1)))
        b = min(b, min(timeit.repeat(theirs, repeat=1, number=1)))
    return a, b


def numpy_horner(c: np.ndarray, t: np.ndarray, out=None):
    """q, qd, qdd of a polynomial (ascending c) with in-place numpy Horner sweeps."""
    ys = []
    for k in range(3):
        d = np.polynomial.polynomial.polyder(c, k) if k else c
        y = np.full_like(t, d[-1]) if out is None else out[k]
        if out is not None:
            y.fill(d[-1])
        for cj in d[-2::-1]:
            y *= t
            y += cj
        ys.append(y)
    return ys


def fmt(seconds: float) -> str:
    return f"{seconds * 1e3:8.3f} ms" if seconds >= 1e-4 else f"{seconds * 1e6:8.3f} us"


def row(name: str, ours: float, peers: dict) -> None:
    ratios = "  ".join(f"{p}: {fmt(t)} = {t / ours:5.2f}x" for p, t in peers.items())
    print(f"{name:<48} rvc {fmt(ours)}   {ratios}")


def splines(rtb) -> None:
    from scipy.interpolate import CubicSpline, make_smoothing_spline

    rng = np.random.default_rng(0)
    # 4. A clamped spline through 100,000 waypoints.
    n = 100_000
    t = np.cumsum(rng.uniform(0.5, 1.5, n))
    q = np.cumsum(rng.normal(size=n))
    sp = traj.cubic_spline(t, q, v0=0.0, vn=0.0)
    ref = CubicSpline(t, q, bc_type="clamped")
    x = np.linspace(t[0], t[-1], 1_000_000)
    np.testing.assert_allclose(sp(x[:1000]), ref(x[:1000]), atol=1e-8)
    row(
        "clamped cubic spline, build, 1e5 waypoints",
        best(lambda: traj.cubic_spline(t, q), repeat=20),
        {
            "scipy CubicSpline": best(lambda: CubicSpline(t, q, bc_type="clamped"), repeat=20),
        },
    )
    # 5. q, qd, qdd of that spline at 1,000,000 sorted times.
    row(
        "spline q,qd,qdd at 1e6 sorted times",
        best(lambda: sp.evaluate(x, up_to=2)),
        {
            "scipy CubicSpline": best(lambda: (ref(x), ref(x, 1), ref(x, 2)), repeat=5),
        },
    )
    # 6. Smoothing splines. scipy's make_smoothing_spline has natural ends (rvc imposes v0, vn),
    # lam = (1 - mu) / mu makes the two functionals the same up to the end conditions.
    mu = 0.5
    for m, reps in ((10_000, 20), (1_000_000, 3)):
        ts = np.cumsum(rng.uniform(0.5, 1.5, m))
        ys = np.sin(ts / 50.0) + 0.1 * rng.normal(size=m)
        ours = best(lambda ts=ts, ys=ys: traj.smoothing_spline(ts, ys, mu=mu), repeat=reps)
        theirs = best(lambda ts=ts, ys=ys: make_smoothing_spline(ts, ys, lam=(1 - mu) / mu), repeat=reps)
        row(f"smoothing spline, {m:,} points", ours, {"scipy make_smoothing_spline": theirs})
    bsplines(t, q, x)


def bsplines(t, q, x) -> None:
    """Interpolating B-splines of degrees 3 and 5 through the 1e5 waypoints (scipy's default
    not-a-knot knots on both sides), and their values and 2 derivatives at 1e6 sorted times."""
    from scipy.interpolate import make_interp_spline

    for k in (3, 5):
        ours, ref = traj.bspline(t, q, k), make_interp_spline(t, q, k=k)
        np.testing.assert_allclose(ours(x[:1000]), ref(x[:1000]), atol=1e-8)
        build, peer = best_pair(lambda k=k: traj.bspline(t, q, k), lambda k=k: make_interp_spline(t, q, k=k), 20)
        row(f"B-spline degree {k}, build, 1e5 waypoints", build, {"scipy make_interp_spline": peer})
        evaluate, peer = best_pair(
            lambda ours=ours: ours.evaluate(x, up_to=2), lambda ref=ref: (ref(x), ref(x, 1), ref(x, 2)), 5
        )
        row(f"B-spline degree {k}, q,qd,qdd at 1e6 sorted times", evaluate, {"scipy BSpline": peer})


def numpy_cartesian(path, timing, t):
    """The same line/arc evaluation in numpy: p, v, a, j and the Frenet frame at times t."""
    s, s1, s2, s3 = timing.evaluate(t, up_to=3)
    starts = np.asarray(path.starts)
    k = np.clip(np.searchsorted(starts, s, side="right") - 1, 0, len(path) - 1)
    u = s - starts[k]
    d = [np.zeros((len(t), 3)) for _ in range(4)]
    nrm = np.zeros((len(t), 3))
    for i, seg in enumerate(path.segments):
        m = k == i
        if seg["kind"] == "line":
            d[0][m] = seg["a"] + u[m, None] * seg["e1"]
            d[1][m] = seg["e1"]
            ref = np.array([0.0, 0.0, 1.0])
            nrm[m] = ref - (ref @ seg["e1"]) * seg["e1"]
        else:
            r = seg["radius"]
            c, sn = np.cos(u[m] / r)[:, None], np.sin(u[m] / r)[:, None]
            radial, tangent = c * seg["e1"] + sn * seg["e2"], c * seg["e2"] - sn * seg["e1"]
            d[0][m] = seg["a"] + r * radial
            d[1][m], d[2][m], d[3][m] = tangent, -radial / r, -tangent / r**2
            nrm[m] = -radial
    v = d[1] * s1[:, None]
    a = d[2] * (s1**2)[:, None] + d[1] * s2[:, None]
    j = d[3] * (s1**3)[:, None] + 3 * d[2] * (s1 * s2)[:, None] + d[1] * s3[:, None]
    R = np.stack([d[1], nrm, np.cross(d[1], nrm)], axis=2)
    return d[0], v, a, j, R


def cartesian_bench() -> None:
    # 7. A 10-segment composite path (5 lines blended by 4 arcs, then an arc) at 100,000 times.
    pts = [[0, 0, 0], [0.5, 0, 0], [0.5, 0.4, 0.1], [0.1, 0.5, 0.2], [0.2, 0.9, 0.2], [0.7, 0.9, 0.4]]
    poly = traj.compose([traj.line(a, b) for a, b in zip(pts[:-1], pts[1:])], blend_radius=0.05)
    end = poly.evaluate(np.array([poly.length]), up_to=1)
    tail = traj.arc(
        center=end[0][0] + [0.0, 0.0, 0.2], start=end[0][0], normal=np.cross([0.0, 0.0, 0.2], end[1][0]), angle=1.0
    )
    path = traj.compose([poly, tail])
    assert len(path) == 10
    timing = traj.trapezoidal(0.0, path.length, amax=1.0, vmax=0.5)
    ct = traj.cartesian(path, timing)
    t = np.linspace(ct.t0, ct.t1, 100_000)
    ours, theirs = ct.sample(t), numpy_cartesian(path, timing, t)
    for x, y in zip((ours.p, ours.v, ours.a, ours.j), theirs[:4]):
        np.testing.assert_allclose(x, y, atol=1e-9)
    row(
        "cartesian 10 segments p,v,a,j,R at 1e5 times",
        best(lambda: ct.sample(t), repeat=20),
        {
            "numpy line/arc evaluation": best(lambda: numpy_cartesian(path, timing, t), repeat=10),
        },
    )


def robot_bench(rtb) -> None:
    # 8. UR5 inverse kinematics through Python: rvc's batch call against ur-analytic-ik (one
    # pose per call, its API) and roboticstoolbox-python's C++ ik_LM (numeric).
    from rvc import robot

    ur5 = robot.UR5()
    rng = np.random.default_rng(0)
    Q = rng.uniform(-np.pi, np.pi, (10_000, 6))
    T = ur5.fk(Q)
    counts = ur5.ik_batch(T).counts
    assert np.all(counts > 0)
    ours = best(lambda: ur5.ik_batch(T), repeat=10) / len(T)
    peers = {}
    try:
        import ur_analytic_ik

        np.testing.assert_allclose(ur_analytic_ik.ur5.forward_kinematics(*Q[0]), T[0], atol=1e-12)
        peers["ur-analytic-ik"] = (
            best(lambda: [ur_analytic_ik.ur5.inverse_kinematics(x) for x in T[:2000]], repeat=5) / 2000
        )
    except ImportError:
        print("(ur-analytic-ik not installed: skipped)")
    dh = rtb.models.DH.UR5()  # the DH model: no robot data to download
    peers["rtb ik_LM"] = best(lambda: [dh.ik_LM(x, q0=np.zeros(6)) for x in T[:50]], repeat=3) / 50
    row("UR5 analytic IK through Python, per pose", ours, peers)

    # 9. Numeric IK of a 7-joint arm from random seeds within the limits: rvc's Panda from
    # example-robot-data's URDF against roboticstoolbox-python's DH Panda (ik_LM, C++), each
    # on its own model, 200 reachable poses.
    import importlib.metadata

    urdf = importlib.metadata.distribution("example-robot-data").locate_file(
        "cmeel.prefix/share/example-robot-data/robots/panda_description/urdf/panda.urdf"
    )
    panda = robot.SerialRobot.from_urdf(urdf, "panda_link0", "panda_link8")
    lo, hi = panda.joint_limits.T
    Qp, seeds = rng.uniform(lo, hi, (200, 7)), rng.uniform(lo, hi, (200, 7))
    Tp = panda.fk(Qp)
    res = panda.ik_numeric_batch(Tp, seeds)
    ours = best(lambda: panda.ik_numeric_batch(Tp, seeds), repeat=3) / len(Tp)
    rp = rtb.models.DH.Panda()
    Tr = [rp.fkine(q) for q in Qp]
    ok_rtb = np.mean([rp.ik_LM(T, q0=s).success for T, s in zip(Tr, seeds)])
    theirs = best(lambda: [rp.ik_LM(T, q0=s) for T, s in zip(Tr[:50], seeds[:50])], repeat=3) / 50
    row(
        f"Panda numeric IK, per pose (solved: rvc {100 * res.success.mean():.1f} %, rtb {100 * ok_rtb:.1f} %)",
        ours,
        {"rtb ik_LM": theirs},
    )


def main() -> int:
    try:
        import roboticstoolbox as rtb
        from roboticstoolbox.tools.trajectory import trapezoidal_func
    except ImportError:  # pragma: no cover
        print("roboticstoolbox-python is not installed: `make bench` installs it", file=sys.stderr)
        return 1

    # 1. q, qd, qdd of a quintic at 1,000,000 times: into new arrays (both sides pay the
    # kernel's page zeroing of 24 MB), and into preallocated arrays.
    n = 1_000_000
    t = np.linspace(0.0, 1.0, n)
    quintic = traj.polynomial(0.0, 1.0, duration=1.0, order=5)
    c = quintic.coefficients[0, 0]
    for ours_k, theirs_k in zip(quintic.evaluate(t), numpy_horner(c, t)):
        np.testing.assert_allclose(ours_k, theirs_k, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(rtb.quintic(0.0, 1.0, t).q, quintic(t), atol=1e-12)
    ours = best(lambda: quintic.evaluate(t, up_to=2))
    row(
        "quintic q,qd,qdd at 1e6 times, new arrays",
        ours,
        {
            "numpy Horner": best(lambda: numpy_horner(c, t)),
            "rtb.quintic": best(lambda: rtb.quintic(0.0, 1.0, t), repeat=5),
        },
    )
    bufs = (np.empty(n), np.empty(n), np.empty(n))
    ours = best(lambda: quintic.evaluate(t, up_to=2, out=bufs))
    row(
        "quintic q,qd,qdd at 1e6 times, out= arrays",
        ours,
        {
            "numpy Horner in place": best(lambda: numpy_horner(c, t, out=bufs)),
        },
    )

    # 2. A trapezoid at 100,000 times (rtb: trapezoidal with the same duration and cruise velocity).
    m = 100_000
    trap = traj.trapezoidal(0.0, 1.0, duration=2.0, vmax=0.75)
    tt = np.linspace(0.0, 2.0, m)
    np.testing.assert_allclose(rtb.trapezoidal(0.0, 1.0, tt, V=0.75).q, trap(tt), atol=1e-9)
    ours = best(lambda: trap.evaluate(tt, up_to=2), repeat=50)
    row(
        "trapezoid q,qd,qdd at 1e5 times",
        ours,
        {
            "rtb.trapezoidal": best(lambda: rtb.trapezoidal(0.0, 1.0, tt, V=0.75), repeat=5),
        },
    )

    # 3. Constructing a trapezoid from Python.
    k = 20_000
    ours = best(lambda: traj.trapezoidal(0.0, 1.0, amax=2.0, vmax=1.0), repeat=7, number=k)
    row(
        "construct trapezoid (amax, vmax), per call",
        ours,
        {
            "rtb trapezoidal_func": best(lambda: trapezoidal_func(0.0, 1.0, 2.0), repeat=7, number=k),
        },
    )
    ours = best(lambda: traj.trapezoidal(0.0, 1.0, duration=2.0, vmax=0.75), repeat=7, number=k)
    row(
        "construct trapezoid (duration, vmax), per call",
        ours,
        {
            "rtb trapezoidal_func": best(lambda: trapezoidal_func(0.0, 1.0, 2.0, V=0.75), repeat=7, number=k),
        },
    )
    splines(rtb)
    from jerk import jerk_bench

    jerk_bench(best, row)
    cartesian_bench()
    from blend import blend_bench

    blend_bench(best, row)
    from orientation import orientation_bench

    orientation_bench(best, row)
    from bandwidth import bandwidth_bench

    bandwidth_bench(best)
    robot_bench(rtb)
    from imports import imports_bench

    imports_bench()
    from vision import vision_bench

    vision_bench(best, row)
    from image import image_bench

    image_bench(best, row)
    from pose import pose_bench

    pose_bench(best, row)
    from markers import markers_bench

    markers_bench(best, row)
    from reconstruction import reconstruction_bench

    rec = reconstruction_bench(best, row)
    from dask_scaling import dask_bench

    dask_bench(rec)
    print(f"(best of repeats; {time.strftime('%Y-%m-%d %H:%M')}; numpy {np.__version__})")
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""Orientation splines against scipy.spatial.transform: the slerp chain against Slerp and the
C2 cubic against RotationSpline (the same construction with chord rates at the ends: scipy
iterates its knot rates 10 times at most to a 1e-9 tolerance, rvc runs Newton to rounding).
The continuity line reports the largest step of the angular acceleration at the waypoints."""

from __future__ import annotations

import numpy as np
from rvc import traj
from scipy.spatial.transform import Rotation, RotationSpline, Slerp


def _walk(n: int, seed: int = 0):
    rng = np.random.default_rng(seed)
    t = np.cumsum(rng.uniform(0.1, 2.0, n))
    rots = [Rotation.random(random_state=seed)]
    for v in rng.normal(size=(n - 1, 3)):
        rots.append(rots[-1] * Rotation.from_rotvec(v / np.linalg.norm(v) * rng.uniform(0.1, 2.5)))
    return t, Rotation.concatenate(rots)


def orientation_bench(best, row) -> None:
    t, rot = _walk(50)
    R = rot.as_matrix()
    first, last = (rot[0].inv() * rot[1]).as_rotvec(), (rot[-2].inv() * rot[-1]).as_rotvec()
    ends = dict(w0=R[0] @ first / (t[1] - t[0]), w1=R[-1] @ last / (t[-1] - t[-2]))
    x = np.linspace(t[0], t[-1], 1_000_000)
    row(
        "orientation cubic (C2), build, 50 waypoints",
        best(lambda: traj.orientation_spline(t, R, **ends), repeat=20),
        {"scipy RotationSpline": best(lambda: RotationSpline(t, rot), repeat=10)},
    )
    ours, ref = traj.orientation_spline(t, R, **ends), RotationSpline(t, rot)
    row(
        "orientation cubic, R,w,dw at 1e6 times",
        best(lambda: ours.sample(x), repeat=5),
        {"scipy RotationSpline": best(lambda: (ref(x), ref(x, 1), ref(x, 2)), repeat=3)},
    )
    knots = t[1:-1]
    left, right = np.nextafter(knots, -np.inf), np.nextafter(knots, np.inf)
    jump_ours = np.abs(ours.sample(left).dw - ours.sample(right).dw).max()
    jump_ref = np.abs(ref(knots - 1e-9, 2) - ref(knots + 1e-9, 2)).max()
    diff = np.abs(ours.sample(x[::100]).R - ref(x[::100]).as_matrix()).max()
    print(
        f"{'  angular acceleration step at the waypoints':<48} rvc {jump_ours:.1e} rad/s^2   "
        f"scipy RotationSpline: {jump_ref:.1e} rad/s^2   (largest |R_rvc - R_scipy| {diff:.1e})"
    )
    slerp, sl = traj.orientation_spline(t, R, method="slerp"), Slerp(t, rot)
    row(
        "orientation slerp chain, R at 1e6 times",
        best(lambda: slerp.sample(x), repeat=5),
        {"scipy Slerp": best(lambda: sl(x), repeat=3)},
    )
    squad = traj.orientation_spline(t, R, method="squad")
    row("orientation squad (C1), R,w,dw at 1e6 times", best(lambda: squad.sample(x), repeat=5), {})

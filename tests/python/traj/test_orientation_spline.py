"""Orientation splines: rotations through waypoints, with exact angular velocity and acceleration.

Oracles: scipy's Slerp (the slerp chain), Shoemake's SQUAD on equal intervals written here
with quaternions, and scipy's CubicSpline of the angle for rotations about one axis (where
the cubic on SO(3) is the scalar cubic spline); properties: rotations, waypoints, continuity
at the waypoints, finite differences of R(t) and w(t), end conditions."""

import numpy as np
import pytest
import rvc
from rvc import traj
from scipy.interpolate import CubicSpline
from scipy.spatial.transform import Rotation, Slerp

METHODS = ["cubic", "squad", "slerp"]


def random_case(seed, n=None):
    """Waypoints a random walk on SO(3): steps of 0.1 to 2.5 rad about random axes, 0.1 to 2 s apart."""
    rng = np.random.default_rng(seed)
    n = int(rng.integers(2, 10)) if n is None else n
    t = np.cumsum(rng.uniform(0.1, 2.0, n)) - 1.0
    axes = rng.normal(size=(n - 1, 3))
    steps = axes / np.linalg.norm(axes, axis=1, keepdims=True) * rng.uniform(0.1, 2.5, (n - 1, 1))
    rots = [Rotation.random(random_state=seed)]
    for v in steps:
        rots.append(rots[-1] * Rotation.from_rotvec(v))
    return rng, t, Rotation.concatenate(rots)


def vee(W):
    return np.stack([W[..., 2, 1], W[..., 0, 2], W[..., 1, 0]], axis=-1)


def one_sided(sp, t, side):
    """w and dw just left (side=-1) or right (+1) of t, 8 ulp away."""
    x = np.asarray(t, dtype=float)
    for _ in range(8):
        x = np.nextafter(x, side * np.inf)
    return sp.sample(x)


@pytest.mark.parametrize("method", METHODS)
def test_samples_are_rotations_through_every_waypoint(method):
    for seed in range(40):
        _, t, rot = random_case(seed)
        sp = traj.orientation_spline(t, rot.as_matrix(), method=method)
        s = sp.sample(n=2001)
        RtR = np.einsum("nji,njk->nik", s.R, s.R)
        assert np.abs(RtR - np.eye(3)).max() < 1e-12 and np.all(np.linalg.det(s.R) > 0)
        assert np.abs(sp.sample(t).R - rot.as_matrix()).max() < 1e-12


@pytest.mark.parametrize("method", METHODS)
def test_angular_velocity_and_acceleration_equal_finite_differences(method):
    for seed in range(20):
        _, t, rot = random_case(seed)
        sp = traj.orientation_spline(t, rot.as_quat(), method=method)
        h = 1e-6
        tt = np.linspace(t[0], t[-1], 777)[1:-1]
        tt = tt[np.min(np.abs(tt[:, None] - t[None, :]), axis=1) > 10 * h]  # not across a waypoint
        a, b, c = sp.sample(tt + h), sp.sample(tt - h), sp.sample(tt)
        w_fd = vee((a.R - b.R) / (2 * h) @ np.transpose(c.R, (0, 2, 1)))
        scale = 1 + np.abs(c.w).max() ** 2 + np.abs(c.dw).max()
        assert np.abs(w_fd - c.w).max() < 1e-6 * scale
        assert np.abs((a.w - b.w) / (2 * h) - c.dw).max() < 1e-6 * scale


@pytest.mark.parametrize("method", ["cubic", "squad"])
def test_angular_velocity_is_continuous_at_the_waypoints(method):
    worst_w = worst_dw = 0.0
    for seed in range(40):
        _, t, rot = random_case(seed)
        if len(t) < 3:
            continue
        sp = traj.orientation_spline(t, rot.as_matrix(), method=method)
        left, right = one_sided(sp, t[1:-1], -1), one_sided(sp, t[1:-1], +1)
        worst_w = max(worst_w, np.abs(left.w - right.w).max())
        worst_dw = max(worst_dw, np.abs(left.dw - right.dw).max())
    assert worst_w < 1e-9
    if method == "cubic":
        assert worst_dw < 1e-9
    else:  # squad is C1: its acceleration steps, as a check that the test sees a step
        assert worst_dw > 1e-3


@pytest.mark.parametrize(
    "method, ends", [("cubic", False), ("squad", False), ("slerp", False), ("cubic", True), ("squad", True)]
)
def test_rotation_is_continuous_between_the_waypoints(method, ends):
    """Densely sampled, R moves at most as far as its angular velocity takes it: no jump
    inside an interval (where two rotations of the construction pass pi apart, say)."""
    for seed in range(40):
        rng, t, rot = random_case(seed)
        kw = dict(w0=0.5 * rng.normal(size=3), w1=0.5 * rng.normal(size=3)) if ends else {}
        try:
            sp = traj.orientation_spline(t, rot.as_matrix(), method=method, **kw)
        except rvc.InvalidInputError as e:  # an end rate too fast for squad's first or last interval
            assert method == "squad" and "too fast for the interval" in str(e)
            continue
        s = sp.sample(n=40001)
        step = np.linalg.norm(np.diff(s.R, axis=0), axis=(1, 2))
        dt = s.t[1] - s.t[0]
        bound = np.sqrt(2) * np.maximum(np.linalg.norm(s.w[1:], axis=1), np.linalg.norm(s.w[:-1], axis=1)) * dt
        assert np.all(step <= 1.01 * bound + 1e-12), (seed, step.max(), np.argmax(step - bound))


def test_the_slerp_chain_steps_its_angular_velocity():
    _, t, rot = random_case(3, n=5)
    sp = traj.orientation_spline(t, rot.as_matrix(), method="slerp")
    left, right = one_sided(sp, t[1:-1], -1), one_sided(sp, t[1:-1], +1)
    assert np.abs(left.w - right.w).max() > 1e-3
    assert np.abs(sp.sample(n=101).dw).max() == 0.0


def test_slerp_chain_equals_scipy():
    for seed in range(20):
        _, t, rot = random_case(seed)
        tt = np.linspace(t[0], t[-1], 3001)
        ours = traj.orientation_spline(t, rot.as_matrix(), method="slerp").sample(tt).R
        assert np.abs(ours - Slerp(t, rot)(tt).as_matrix()).max() < 1e-12


def _quat_log(q):  # q (4,) x, y, z, w, unit: the half-angle vector
    v, w = q[:3], q[3]
    s = np.linalg.norm(v)
    return np.zeros(3) if s == 0 else np.arctan2(s, w) * v / s


def _quat_exp(v):
    a = np.linalg.norm(v)
    return np.array([0, 0, 0, 1.0]) if a == 0 else np.r_[np.sin(a) * v / a, np.cos(a)]


def _qmul(a, b):
    return (Rotation.from_quat(a) * Rotation.from_quat(b)).as_quat(canonical=False)


def _qinv(a):
    return np.r_[-a[:3], a[3]]


def _slerp(a, b, u):  # on the quaternions as they are: no change of sign (Shoemake)
    return _qmul(a, _quat_exp(u * _quat_log(_qmul(_qinv(a), b))))


def test_squad_on_equal_intervals_is_shoemakes():
    """Shoemake's s_i = q_i exp(-(log(q_i^-1 q_{i+1}) + log(q_i^-1 q_{i-1})) / 4), end points s = q."""
    rot = Rotation.random(6, random_state=7)
    q = rot.as_quat()
    for i in range(1, len(q)):  # one hemisphere, as rvc keeps them
        if q[i] @ q[i - 1] < 0:
            q[i] = -q[i]
    s = [q[0]]
    for i in range(1, len(q) - 1):
        a = _quat_log(_qmul(_qinv(q[i]), q[i + 1])) + _quat_log(_qmul(_qinv(q[i]), q[i - 1]))
        s.append(_qmul(q[i], _quat_exp(-a / 4)))
    s.append(q[-1])
    t = 0.5 + 0.8 * np.arange(len(q))
    sp = traj.orientation_spline(t, q, method="squad")
    for i in range(len(q) - 1):
        for u in np.linspace(0, 1, 17):
            ref = _slerp(_slerp(q[i], q[i + 1], u), _slerp(s[i], s[i + 1], u), 2 * u * (1 - u))
            got = sp.sample([t[i] + u * 0.8]).R[0]
            assert np.abs(got - Rotation.from_quat(ref).as_matrix()).max() < 1e-12


@pytest.mark.parametrize("ends", ["natural", "clamped"])
def test_cubic_about_one_axis_is_the_scalar_cubic_spline_of_the_angle(ends):
    rng = np.random.default_rng(11)
    axis = rng.normal(size=3)
    axis /= np.linalg.norm(axis)
    t = np.cumsum(rng.uniform(0.2, 1.5, 8))
    angle = np.cumsum(rng.uniform(-2.5, 2.5, 8))  # steps below pi
    kw, bc = {}, "natural"
    if ends == "clamped":
        kw, bc = {"w0": 0.7 * axis, "w1": -1.3 * axis}, ((1, 0.7), (1, -1.3))
    sp = traj.orientation_spline(t, Rotation.from_rotvec(angle[:, None] * axis).as_matrix(), method="cubic", **kw)
    ref = CubicSpline(t, angle, bc_type=bc)
    tt = np.linspace(t[0], t[-1], 2001)
    s = sp.sample(tt)
    assert np.abs(s.R - Rotation.from_rotvec(ref(tt)[:, None] * axis).as_matrix()).max() < 1e-12
    assert np.abs(s.w - ref(tt, 1)[:, None] * axis).max() < 1e-11
    assert np.abs(s.dw - ref(tt, 2)[:, None] * axis).max() < 1e-10


@pytest.mark.parametrize("method", ["cubic", "squad"])
def test_end_angular_velocities_as_given(method):
    built = 0
    for seed in range(20):
        rng, t, rot = random_case(seed)
        w0, w1 = 0.5 * rng.normal(size=3), 0.5 * rng.normal(size=3)
        try:
            sp = traj.orientation_spline(t, rot.as_matrix(), method=method, w0=w0, w1=w1)
        except rvc.InvalidInputError as e:  # squad: an end control point pi/2 or more from its waypoint
            assert method == "squad" and "too fast for the interval" in str(e)
            continue
        built += 1
        a, b = one_sided(sp, t[0], +1), one_sided(sp, t[-1], -1)
        scale = 1 + np.abs(sp.sample(n=201).dw).max()
        assert np.abs(a.w[()] - w0).max() < 1e-12 * scale and np.abs(b.w[()] - w1).max() < 1e-12 * scale
    assert built >= (20 if method == "cubic" else 12), built


def test_natural_cubic_ends_have_zero_angular_acceleration():
    for seed in range(20):
        _, t, rot = random_case(seed)
        sp = traj.orientation_spline(t, rot.as_matrix())
        a, b = one_sided(sp, t[0], +1), one_sided(sp, t[-1], -1)
        assert np.abs(a.dw).max() < 1e-9 and np.abs(b.dw).max() < 1e-9


def test_outside_the_waypoints_the_end_rotation_is_held():
    _, t, rot = random_case(2, n=4)
    s = traj.orientation_spline(t, rot.as_matrix()).sample([t[0] - 1, t[-1] + 1])
    np.testing.assert_allclose(s.R, rot.as_matrix()[[0, -1]], atol=1e-15)
    assert not s.w.any() and not s.dw.any()


def test_matrices_and_quaternions_give_the_same_spline():
    _, t, rot = random_case(5, n=6)
    q = rot.as_quat()
    q[2] *= -1  # the other sign of the same rotation
    a = traj.orientation_spline(t, rot.as_matrix()).sample(n=301)
    b = traj.orientation_spline(t, q).sample(n=301)
    assert np.abs(a.R - b.R).max() < 1e-14 and np.abs(a.w - b.w).max() < 1e-12


def test_bad_input_is_named():
    t = [0.0, 1.0, 2.0]
    R = Rotation.from_euler("z", [[0], [1], [2]]).as_matrix()
    cases = [
        (dict(times=[0.0], rotations=R[:1]), "at least 2 waypoints"),
        (dict(times=[0.0, 1.0, 1.0], rotations=R), r"strictly increasing: times\[2\]"),
        (dict(times=[0.0, np.nan, 2.0], rotations=R), r"times\[1\] = nan"),
        (dict(times=t, rotations=R[:2]), "3 times but 2 rotations"),
        (dict(times=t, rotations=R * [1, 1, -1]), r"rotations\[0\] is not a rotation"),
        (dict(times=t, rotations=R * 1.01), r"rotations\[0\] is not a rotation"),
        (dict(times=t, rotations=[[0, 0, 0, 1], [0, 0, 0, 2], [0, 0, 0, 1]]), r"rotations\[1\] is not a unit"),
        (dict(times=t, rotations=np.zeros((3, 3))), r"shape \(n, 3, 3\)"),
        (dict(times=t, rotations=R, method="bezier"), "method='bezier'"),
        (dict(times=t, rotations=R, method="slerp", w0=[0, 0, 1]), "w0 and w1 do not apply"),
        (dict(times=t, rotations=R, w0=[0, np.inf, 1]), "w0 must be finite"),
        (dict(times=t, rotations=R, w1=[0, 1]), r"w1 must have shape \(3,\)"),
    ]
    for kwargs, message in cases:
        with pytest.raises(rvc.InvalidInputError, match=message):
            traj.orientation_spline(**kwargs)
    flip = Rotation.from_euler("z", [[0], [np.pi], [0.5]]).as_matrix()
    for method in METHODS:
        with pytest.raises(rvc.InvalidInputError, match=r"rotations\[0\] and rotations\[1\] are 3.14159.* not unique"):
            traj.orientation_spline(t, flip, method=method)
    # squad's end control points stay within pi/2 of their waypoints, where its slerps are
    # continuous: a 2.99 rad step in 1 s started at 1.3 rad/s the other way is refused.
    q = [[0, 0, 0, 1], [-0.00872252365544566, -0.9654174865879622, 0.24909252266637205, 0.07645854643507526]]
    w0, w1 = [-0.1442982193280592, 1.2648810744187227, -0.2663211808519407], [-0.066, -0.566, 0.0096]
    with pytest.raises(rvc.InvalidInputError, match=r"waypoint 0 turns .* \(pi/2 or more\): w0 is too fast"):
        traj.orientation_spline([0.0, 1.0], q, method="squad", w0=w0, w1=w1)
    with pytest.raises(rvc.InvalidInputError, match="w0 must be finite"):
        traj.orientation_spline(t, R, w0=[1e155, 3e154, 1e155])
    with pytest.raises(rvc.InvalidInputError, match=r"too short for method 'cubic' \(h\^3 underflows\)"):
        traj.orientation_spline([0.0, 1e-105, 2e-105], R)
    sp = traj.orientation_spline(t, R)
    with pytest.raises(rvc.InvalidInputError, match=r"t\[1\] = nan"):
        sp.sample([0.5, np.nan])


def line_then_arc():
    """A line 0.4 long, then a half circle of radius 0.1 (0.4 + 0.1 pi in all)."""
    arc = traj.arc_through([0.4, 0, 0], [0.5, 0.1, 0], [0.4, 0.2, 0])
    return traj.compose([traj.line([0, 0, 0], [0.4, 0, 0]), arc])


def test_cartesian_trajectory_carries_the_spline_along_arc_length():
    path = line_then_arc()
    L = path.length
    s_way = np.array([0.0, 0.25, 0.4, 0.6, L])
    rot = Rotation.from_euler("xyz", [[0, 0, 0], [0.3, 0.2, 0.5], [0.5, -0.2, 0.9], [0.1, 0.4, 1.4], [1.0, 0.2, -0.4]])
    sp = traj.orientation_spline(s_way, rot.as_matrix())
    timing = traj.double_s(0, L, vmax=0.3, amax=1.0, jmax=5.0)
    ct = traj.cartesian(path, timing, orientation=sp)
    c = ct.sample(n=3001)
    ref = sp.sample(c.s)
    assert np.abs(c.R - ref.R).max() < 1e-15
    sd = timing(c.t, derivative=1)[:, None]
    sdd = timing(c.t, derivative=2)[:, None]
    assert np.abs(c.w - ref.w * sd).max() < 1e-14
    assert np.abs(c.dw - (ref.dw * sd**2 + ref.w * sdd)).max() < 1e-13
    # the waypoints are reached where the path is at their arc lengths
    from scipy.optimize import brentq

    t_way = [brentq(lambda x, sw=sw: float(timing(x)) - sw, ct.t0, ct.t1, xtol=1e-15) for sw in s_way[1:-1]]
    assert np.abs(ct.sample([ct.t0, *t_way, ct.t1]).R - rot.as_matrix()).max() < 1e-9
    h = 1e-6
    tt = np.linspace(ct.t0 + 0.01, ct.t1 - 0.01, 501)
    a, b, m = ct.sample(tt + h), ct.sample(tt - h), ct.sample(tt)
    assert np.abs(vee((a.R - b.R) / (2 * h) @ np.transpose(m.R, (0, 2, 1))) - m.w).max() < 1e-6
    with pytest.raises(rvc.InvalidInputError, match=r"runs over s in \[0, 1\]; the path needs \[0, 0.71"):
        traj.cartesian(path, timing, orientation=traj.orientation_spline([0, 1], rot.as_matrix()[:2]))


@pytest.mark.parametrize("orientation", ["frenet", "normal", "slerp", "constant"])
def test_cartesian_angular_velocity_of_every_orientation_is_the_derivative_of_R(orientation):
    path = line_then_arc()
    o = {"slerp": (np.eye(3), Rotation.from_euler("zy", [2.0, 0.4]).as_matrix()), "constant": np.eye(3)}.get(
        orientation, orientation
    )
    timing = traj.double_s(0, path.length, vmax=0.3, amax=1.0, jmax=5.0)
    ct = traj.cartesian(path, timing, orientation=o)
    h = 1e-6
    tt = np.linspace(ct.t0 + 0.01, ct.t1 - 0.01, 501)
    grid = np.linspace(ct.t0, ct.t1, 100001)
    join = float(np.interp(0.4, timing(grid), grid))
    tt = tt[np.abs(tt - join) > 1e-3]  # the frames' w steps where the line meets the arc
    a, b, m = ct.sample(tt + h), ct.sample(tt - h), ct.sample(tt)
    assert np.abs(vee((a.R - b.R) / (2 * h) @ np.transpose(m.R, (0, 2, 1))) - m.w).max() < 1e-7
    assert np.abs((a.w - b.w) / (2 * h) - m.dw).max() < 1e-6


def test_cubic_with_chord_rates_at_the_ends_equals_scipys_rotation_spline():
    """scipy's RotationSpline is the same construction with the end rates Log(R_0^T R_1) / h_0
    and Log(R_{n-2}^T R_{n-1}) / h_{n-2}; it iterates to a 1e-9 tolerance, 10 times at most,
    so the comparison takes gentle waypoints, where it converges, and checks that it did."""
    from scipy.spatial.transform import RotationSpline

    for seed in range(20):
        rng = np.random.default_rng(seed)
        n = 6
        t = np.cumsum(rng.uniform(0.5, 1.5, n))
        rots = [Rotation.random(random_state=seed)]
        for v in rng.normal(size=(n - 1, 3)) * 0.3:
            rots.append(rots[-1] * Rotation.from_rotvec(v))
        rot = Rotation.concatenate(rots)
        R = rot.as_matrix()
        first, last = (rot[0].inv() * rot[1]).as_rotvec(), (rot[-2].inv() * rot[-1]).as_rotvec()
        ours = traj.orientation_spline(t, R, w0=R[0] @ first / (t[1] - t[0]), w1=R[-1] @ last / (t[-1] - t[-2]))
        ref = RotationSpline(t, rot)
        assert np.abs(ref(t[1:-1] - 1e-9, 2) - ref(t[1:-1] + 1e-9, 2)).max() < 1e-6  # scipy converged
        tt = np.linspace(t[0], t[-1], 1001)
        s = ours.sample(tt)
        assert np.abs(s.R - ref(tt).as_matrix()).max() < 1e-9
        body = np.einsum("nji,nj->ni", s.R, s.w)  # scipy's rate is in the body frame
        assert np.abs(body - ref(tt, 1)).max() < 1e-8

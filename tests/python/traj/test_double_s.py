"""Double-S profiles: B&M's worked examples, ruckig's time-optimal durations over seeded
campaigns, limits on dense samples, synchronisation, given durations, multipoint, bad input."""

import numpy as np
import pytest
import rvc
from hypothesis import given, settings
from hypothesis import strategies as st
from rvc import traj

ruckig = pytest.importorskip("ruckig")

CAMPAIGN = 4_000  # random cases per kind of end velocities


def ruckig_duration(q0, q1, v0, v1, vmax, amax, jmax):
    """ruckig's time-optimal duration (zero end accelerations) and its trajectory."""
    inp = ruckig.InputParameter(1)
    inp.current_position, inp.current_velocity, inp.current_acceleration = [q0], [v0], [0.0]
    inp.target_position, inp.target_velocity, inp.target_acceleration = [q1], [v1], [0.0]
    inp.max_velocity, inp.max_acceleration, inp.max_jerk = [vmax], [amax], [jmax]
    out = ruckig.Trajectory(1)
    result = ruckig.Ruckig(1).calculate(inp, out)
    assert result == ruckig.Result.Working, result
    return out.duration, out


def check_profile(tr, q0, q1, v0, v1, vmax, amax, jmax, n=64):
    """Ends exact, every sample finite and within the limits to 1e-9 relative."""
    q0, q1, v0, v1 = (np.atleast_1d(np.asarray(x, float)) for x in (q0, q1, v0, v1))
    s = tr.sample(n=n)
    for x in (s.q, s.qd, s.qdd, s.qddd):
        assert np.isfinite(x).all()
    lim = (1 + 1e-9) * np.broadcast_to(np.asarray([vmax, amax, jmax], float).T, (len(q0), 3)).T
    assert (np.abs(s.qd) <= lim[0]).all()
    assert (np.abs(s.qdd) <= lim[1]).all()
    # The jerk steps at the breaks: sample just inside every piece as well.
    b = np.asarray(tr.breaks)
    inner = np.concatenate([b[:-1] + 1e-9 * (b[1:] - b[:-1]), b[1:] - 1e-9 * (b[1:] - b[:-1])])
    assert (np.abs(tr.sample(inner).qddd) <= lim[2] * (1 + 1e-9)).all()
    # q, qd, qdd continuous at every break: each piece's end against the next one's start.
    inner_breaks = b[1:-1]
    if len(inner_breaks):
        span = max(1.0, float(b[-1] - b[0]))
        k = len(inner_breaks)
        both = tr.sample(np.concatenate([inner_breaks - 1e-12 * span, inner_breaks]))
        for x, scale in (
            (both.q, max(1.0, float(np.max(np.abs(q1 - q0))))),
            (both.qd, np.max(vmax)),
            (both.qdd, np.max(amax)),
        ):
            x = np.reshape(x, (2 * k, -1))
            np.testing.assert_allclose(x[:k], x[k:], rtol=0, atol=1e-9 * scale + 1e-11 * np.max(jmax) * span)
    scale = np.maximum(1.0, np.abs(q1 - q0))
    np.testing.assert_allclose(s.q[0], q0, rtol=0, atol=1e-12 * scale.max())
    np.testing.assert_allclose(s.q[-1], q1, rtol=0, atol=1e-12 * scale.max())
    np.testing.assert_allclose(s.qd[0], v0, rtol=0, atol=1e-10 * max(1.0, np.max(vmax)))
    np.testing.assert_allclose(s.qd[-1], v1, rtol=0, atol=1e-10 * max(1.0, np.max(vmax)))
    np.testing.assert_allclose(s.qdd[[0, -1]], 0.0, atol=1e-9 * max(1.0, np.max(amax)))


def test_bm_example_3_9_cruise_and_amax_reached():
    # B&M Example 3.9: Ta = 0.7333, Tv = 1.1433, Td = 0.8333, Tj1 = Tj2 = 0.3333.
    tr = traj.double_s(0.0, 10.0, v0=1.0, v1=0.0, vmax=5.0, amax=10.0, jmax=30.0)
    Tj = 10.0 / 30.0
    Ta, Td = Tj + 4.0 / 10.0, Tj + 5.0 / 10.0
    Tv = 10.0 / 5.0 - Ta / 2 * (1 + 1.0 / 5.0) - Td / 2
    assert tr.duration == pytest.approx(Ta + Tv + Td, rel=1e-14)
    np.testing.assert_allclose([Ta, Tv, Td], [0.7333, 1.1433, 0.8333], atol=5e-5)
    assert np.diff(tr.breaks) == pytest.approx([Tj, Ta - 2 * Tj, Tj, Tv, Tj, Td - 2 * Tj, Tj], rel=1e-12)
    check_profile(tr, 0.0, 10.0, 1.0, 0.0, 5.0, 10.0, 30.0)


def test_bm_example_3_10_no_cruise():
    # B&M Example 3.10 (vmax not reached, amax reached): the closed form of their Case 2,
    # Ta = 1.0747, Td = 1.1747, vlim = 8.4136.
    h, v0, v1, a, j = 10.0, 1.0, 0.0, 10.0, 30.0
    tr = traj.double_s(0.0, h, v0=v0, v1=v1, vmax=10.0, amax=a, jmax=j)
    delta = a**4 / j**2 + 2 * (v0**2 + v1**2) + a * (4 * h - 2 * a / j * (v0 + v1))
    Ta = (a**2 / j - 2 * v0 + np.sqrt(delta)) / (2 * a)
    Td = (a**2 / j - 2 * v1 + np.sqrt(delta)) / (2 * a)
    assert tr.duration == pytest.approx(Ta + Td, rel=1e-13)
    np.testing.assert_allclose([Ta, Td, v0 + (Ta - a / j) * a], [1.0747, 1.1747, 8.4136], atol=5e-5)
    assert tr(Ta, 1) == pytest.approx(v0 + (Ta - a / j) * a, rel=1e-12)
    check_profile(tr, 0.0, h, v0, v1, 10.0, a, j)


def test_rest_to_rest_amax_not_reached_closed_form():
    # Neither vmax nor amax reached, v0 = v1 = 0: h = 2 vp sqrt(vp/j), so
    # vp = (h^2 j / 4)^(1/3) and T = 4 sqrt(vp/j).
    h, j = 0.3, 50.0
    tr = traj.double_s(1.0, 1.0 - h, vmax=10.0, amax=100.0, jmax=j)
    vp = (h**2 * j / 4) ** (1 / 3)
    assert tr.duration == pytest.approx(4 * np.sqrt(vp / j), rel=1e-14)
    assert tr(tr.duration / 2, 1) == pytest.approx(-vp, rel=1e-13)


def draw_case(rng, kind):
    vmax, amax, jmax = rng.uniform(0.1, 10, 3) * np.array([1, 3, 30])
    q0 = rng.uniform(-5, 5)
    h = rng.choice([rng.uniform(1e-3, 0.1), rng.uniform(0.1, 10)])
    sign = rng.choice([-1.0, 1.0])
    if kind == "rest":
        v0 = v1 = 0.0
    elif kind == "moving":  # end velocities in the direction of the motion
        v0, v1 = sign * rng.uniform(0, vmax, 2)
    else:  # one end velocity against the motion
        v0, v1 = sign * rng.uniform(0, vmax, 2)
        v0 = -v0
    return q0, q0 + sign * h, v0, v1, vmax, amax, jmax


@pytest.mark.parametrize("kind", ["rest", "moving", "reversing"])
def test_minimum_time_equals_ruckig_over_a_campaign(kind):
    rng = np.random.default_rng({"rest": 1, "moving": 2, "reversing": 3}[kind])
    compared, infeasible, worst = 0, 0, 0.0
    while compared < CAMPAIGN:
        q0, q1, v0, v1, vmax, amax, jmax = draw_case(rng, kind)
        T_ref, _ = ruckig_duration(q0, q1, v0, v1, vmax, amax, jmax)
        # B&M's feasibility condition: h at least the displacement of the one velocity
        # change from v0 to v1 (jerk +-jmax, acceleration up to amax), computed here.
        s = np.sign(q1 - q0)
        h, dv = abs(q1 - q0), abs(v1 - v0)
        t_change = dv / amax + amax / jmax if dv * jmax >= amax**2 else 2 * np.sqrt(dv / jmax)
        d_min = 0.5 * s * (v0 + v1) * t_change
        try:
            tr = traj.double_s(q0, q1, v0=v0, v1=v1, vmax=vmax, amax=amax, jmax=jmax)
        except rvc.InfeasibleTrajectoryError as e:
            assert "feasibility" in str(e)
            assert h < d_min * (1 + 1e-12)
            infeasible += 1
            continue
        assert h >= d_min - 1e-12 * max(1.0, abs(d_min))
        worst = max(worst, abs(tr.duration - T_ref) / T_ref)
        check_profile(tr, q0, q1, v0, v1, vmax, amax, jmax, n=16)
        compared += 1
    print(f"{kind}: {compared} compared with ruckig, {infeasible} outside B&M's class, worst {worst:.2e}")
    assert worst <= 1e-9, worst
    if kind == "rest":
        assert infeasible == 0


def test_limits_and_ends_on_every_case_of_a_campaign():
    rng = np.random.default_rng(7)
    for _ in range(2000):
        q0, q1, v0, v1, vmax, amax, jmax = draw_case(rng, "moving")
        try:
            tr = traj.double_s(q0, q1, v0=v0, v1=v1, vmax=vmax, amax=amax, jmax=jmax)
        except rvc.InfeasibleTrajectoryError:
            continue
        check_profile(tr, q0, q1, v0, v1, vmax, amax, jmax, n=16)


def test_continuity_and_finite_differences():
    tr = traj.double_s(0.0, 3.0, v0=0.5, v1=-0.2, vmax=2.0, amax=3.0, jmax=20.0)
    b = np.asarray(tr.breaks)[1:-1]
    for d in range(3):  # q, qd, qdd continuous at every break; jerk steps
        left = np.array([tr(x - 1e-9, d) for x in b])
        right = np.array([tr(x + 1e-9, d) for x in b])
        np.testing.assert_allclose(left, right, atol=1e-7 * 20)
    t = np.linspace(0, tr.duration, 2001)
    s = tr.sample(t)
    dt = t[1] - t[0]  # central differences: errors up to jmax dt^2 / 6, and jmax dt / 2 at a jerk step
    np.testing.assert_allclose(np.gradient(s.q, t)[1:-1], s.qd[1:-1], atol=20.0 * dt**2)
    np.testing.assert_allclose(np.gradient(s.qd, t)[1:-1], s.qdd[1:-1], atol=20.0 * dt / 2)


def test_several_dof_finish_together_within_their_limits():
    q0, q1 = np.array([0.0, 1.0, -2.0]), np.array([2.0, 0.5, 3.0])
    vmax, amax, jmax = np.array([1.0, 2.0, 1.5]), np.array([2.0, 4.0, 3.0]), np.array([10.0, 40.0, 8.0])
    tr = traj.double_s(q0, q1, vmax=vmax, amax=amax, jmax=jmax)
    alone = [traj.double_s(q0[i], q1[i], vmax=vmax[i], amax=amax[i], jmax=jmax[i]).duration for i in range(3)]
    assert tr.duration == pytest.approx(max(alone), rel=1e-14)
    check_profile(tr, q0, q1, 0 * q0, 0 * q0, vmax, amax, jmax, n=400)
    # The slower axes are re-solved, not stretched in time: their velocity changes keep jmax.
    for i in range(3):
        one = traj.double_s(q0[i], q1[i], vmax=vmax[i], amax=amax[i], jmax=jmax[i], duration=tr.duration)
        t = np.linspace(0, tr.duration, 301)
        np.testing.assert_allclose(tr.sample(t).q[:, i], one.sample(t).q, atol=1e-12)
        assert np.abs(one.sample(n=2001).qddd).max() == pytest.approx(jmax[i], rel=1e-12)


@pytest.mark.parametrize(("v0", "v1"), [(0.0, 0.0), (0.8, 0.3), (0.9, 0.9), (-0.4, 0.6), (0.6, -0.5)])
def test_given_duration(v0, v1):
    vmax, amax, jmax = 1.0, 2.0, 8.0
    fast = traj.double_s(0.0, 2.0, v0=v0, v1=v1, vmax=vmax, amax=amax, jmax=jmax)
    for T in (fast.duration, fast.duration * (1 + 1e-13), fast.duration * 1.3, fast.duration * 2.5):
        try:
            tr = traj.double_s(0.0, 2.0, v0=v0, v1=v1, vmax=vmax, amax=amax, jmax=jmax, duration=T)
        except rvc.InfeasibleTrajectoryError as e:
            assert v0 != 0 or v1 != 0
            assert "too long" in str(e)
            continue
        assert tr.duration == pytest.approx(T, rel=1e-14)
        check_profile(tr, 0.0, 2.0, v0, v1, vmax, amax, jmax, n=1001)
    with pytest.raises(rvc.InfeasibleTrajectoryError, match="below the minimum time"):
        traj.double_s(0.0, 2.0, v0=v0, v1=v1, vmax=vmax, amax=amax, jmax=jmax, duration=0.99 * fast.duration)


@pytest.mark.parametrize("kind", ["moving", "reversing"])
def test_given_durations_over_a_campaign(kind):
    # Durations from the minimum to 1.5 times it, end velocities differing: where two velocity
    # changes between v0 and v1 no longer fit, the profile holds v0, changes once and holds v1.
    rng = np.random.default_rng({"moving": 21, "reversing": 22}[kind])
    planned = too_long = 0
    while planned < 1500:
        q0, q1, v0, v1, vmax, amax, jmax = draw_case(rng, kind)
        try:
            fast = traj.double_s(q0, q1, v0=v0, v1=v1, vmax=vmax, amax=amax, jmax=jmax)
        except rvc.InfeasibleTrajectoryError:
            continue
        T = fast.duration * rng.uniform(1.0, 1.5)
        try:
            tr = traj.double_s(q0, q1, v0=v0, v1=v1, vmax=vmax, amax=amax, jmax=jmax, duration=T)
        except rvc.InfeasibleTrajectoryError as e:
            assert "too long" in str(e)
            too_long += 1
            continue
        assert tr.duration == pytest.approx(T, rel=1e-12)
        check_profile(tr, q0, q1, v0, v1, vmax, amax, jmax, n=16)
        planned += 1
    assert too_long < planned


def test_synchronised_and_multipoint_with_end_velocities_are_continuous():
    # Synchronising re-solves the faster axes for a longer duration: with v0 != v1 that is where
    # two velocity changes may not fit.
    rng = np.random.default_rng(5)
    for _ in range(300):
        q0, q1 = rng.uniform(-1, 1, 2), rng.uniform(-1, 1, 2)
        v1 = rng.uniform(-1, 1, 2) * 0.9
        try:
            tr = traj.double_s(q0, q1, vmax=1.0, amax=1.0, jmax=10.0, v1=v1)
        except rvc.InfeasibleTrajectoryError:
            continue
        check_profile(tr, q0, q1, [0, 0], v1, [1.0, 1.0], [1.0, 1.0], [10.0, 10.0], n=16)
    for q in ([[0, 0], [0.6, 0.29], [1.2, 0]], [[0, 0], [0.6, 0.28], [1.3, 0.5], [0.2, 0.9]]):
        tr = traj.multipoint_double_s(q, vmax=1.0, amax=1.0, jmax=10.0)
        check_profile(tr, q[0], q[-1], [0, 0], [0, 0], [1.0, 1.0], [1.0, 1.0], [10.0, 10.0], n=16)


def test_rest_to_rest_stretched_lowers_the_cruise():
    fast = traj.double_s(0.0, 1.0, vmax=1.0, amax=2.0, jmax=10.0)
    slow = traj.double_s(0.0, 1.0, vmax=1.0, amax=2.0, jmax=10.0, duration=3.0)
    assert slow.sample(n=3001).qd.max() < fast.sample(n=3001).qd.max()
    assert np.abs(slow.sample(n=3001).qddd).max() == pytest.approx(10.0)


def test_multipoint_through_waypoints():
    q = np.array([[0.0, 0.0], [1.0, 0.5], [2.5, 0.4], [3.0, 2.0]])
    vmax, amax, jmax = np.array([1.0, 0.8]), np.array([2.0, 1.5]), np.array([10.0, 6.0])
    for heuristic in (False, True):
        tr = traj.multipoint_double_s(q, vmax=vmax, amax=amax, jmax=jmax, heuristic=heuristic)
        check_profile(tr, q[0], q[-1], [0, 0], [0, 0], vmax, amax, jmax, n=2001)
        # Every waypoint is passed at a segment boundary, with zero acceleration.
        ends = (
            np.cumsum(
                [0.0] + [traj.double_s(q[k], q[k + 1], vmax=vmax, amax=amax, jmax=jmax).duration for k in range(3)]
            )
            if not heuristic
            else None
        )
        if ends is not None:
            np.testing.assert_allclose(tr.sample(ends).q, q, atol=1e-12)
            np.testing.assert_allclose(tr.sample(ends).qdd, 0.0, atol=1e-9)
    stop = traj.multipoint_double_s(q, vmax=vmax, amax=amax, jmax=jmax, heuristic=False)
    go = traj.multipoint_double_s(q, vmax=vmax, amax=amax, jmax=jmax, heuristic=True)
    assert go.duration < stop.duration


@pytest.mark.parametrize(
    ("kwargs", "error", "match"),
    [
        ({"vmax": 0.0}, rvc.InvalidInputError, "vmax=0 must be positive"),
        ({"amax": -1.0}, rvc.InvalidInputError, "amax=-1 must be positive"),
        ({"jmax": float("nan")}, rvc.InvalidInputError, r"jmax(\[0\])?=nan is not finite"),
        ({"v0": 2.0}, rvc.InfeasibleTrajectoryError, r"\|v0\|=2 exceeds vmax=1"),
        ({"v1": -1.5}, rvc.InfeasibleTrajectoryError, r"\|v1\|=1.5 exceeds vmax=1"),
        ({"v0": 1.0, "v1": 0.0, "q1": 0.01}, rvc.InfeasibleTrajectoryError, "feasibility"),
        ({"duration": 0.1}, rvc.InfeasibleTrajectoryError, "duration=0.1 is below the minimum time"),
        ({"duration": float("inf")}, rvc.InvalidInputError, "duration=inf is not finite"),
        ({"q1": float("nan")}, rvc.InvalidInputError, "q1"),
    ],
)
def test_bad_input(kwargs, error, match):
    args = {"q1": 1.0, "vmax": 1.0, "amax": 2.0, "jmax": 10.0} | kwargs
    q1 = args.pop("q1")
    with pytest.raises(error, match=match):
        traj.double_s(0.0, q1, **args)


finite = st.floats(-1e3, 1e3, allow_nan=False)
positive = st.floats(1e-3, 1e3)


@settings(max_examples=300, deadline=None)
@given(q0=finite, q1=finite, v0=finite, v1=finite, vmax=positive, amax=positive, jmax=positive)
def test_fuzz_valid_or_rvc_error(q0, q1, v0, v1, vmax, amax, jmax):
    try:
        tr = traj.double_s(q0, q1, v0=v0, v1=v1, vmax=vmax, amax=amax, jmax=jmax)
    except rvc.Error:
        return
    s = tr.sample(n=33)
    assert np.isfinite(s.q).all() and np.isfinite(s.qddd).all()
    assert np.abs(s.qd).max() <= vmax * (1 + 1e-9)
    assert np.abs(s.qdd).max() <= amax * (1 + 1e-9)

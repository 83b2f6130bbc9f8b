"""Multipoint trapezoids: report Figures 1.16 and 1.17, synchronisation, limits."""

import numpy as np
import pytest
import rvc
from hypothesis import given
from hypothesis import strategies as st
from rvc import traj
from rvc.report.traj_cases import MULTIPOINT, MULTIPOINT_WAYPOINTS


def waypoint_times(tr, q):
    """Break times at which the trajectory sits on each waypoint, in order."""
    q = np.asarray(q, dtype=float).reshape(len(q), -1)
    times, k = [], 0
    for b in tr.breaks:
        if k < len(q) and np.allclose(np.atleast_1d(tr(b)), q[k], rtol=0, atol=1e-10):
            times.append(b)
            k += 1
    return np.array(times)


def heuristic_velocities(q, vmax, v0=0.0, vn=0.0):
    d = np.sign(np.diff(q))
    v = [v0] + [float(d[k - 1] * vmax) if d[k - 1] == d[k] else 0.0 for k in range(1, len(q) - 1)] + [vn]
    return np.array(v)


@pytest.mark.parametrize("case", MULTIPOINT, ids=[c.figure for c in MULTIPOINT])
def test_report_figures_pass_waypoints_with_expected_velocities(case):
    kw = case.kwargs
    tr = traj.multipoint_trapezoidal(**kw)
    q = np.array(kw["q"])
    tw = waypoint_times(tr, q)
    assert len(tw) == len(q), "every waypoint is reached at a break, in order"
    expected = heuristic_velocities(q, kw["vmax"]) if kw["heuristic"] else np.zeros(len(q))
    np.testing.assert_allclose(tr(tw, derivative=1), expected, atol=1e-12)
    # each segment is the minimum-time trapezoid between its waypoints
    for k in range(len(q) - 1):
        seg = traj.trapezoidal(q[k], q[k + 1], amax=kw["amax"], vmax=kw["vmax"], v0=expected[k], v1=expected[k + 1])
        assert tw[k + 1] - tw[k] == pytest.approx(seg.duration, rel=1e-12)
    s = tr.sample(n=5001)
    assert np.all(np.abs(s.qd) <= kw["vmax"] * (1 + 1e-9))
    assert np.all(np.abs(s.qdd) <= kw["amax"] * (1 + 1e-9))


def test_heuristic_is_faster_than_stopping_at_every_waypoint():
    fast = traj.multipoint_trapezoidal(MULTIPOINT_WAYPOINTS, amax=2.0, vmax=2.0, heuristic=True)
    slow = traj.multipoint_trapezoidal(MULTIPOINT_WAYPOINTS, amax=2.0, vmax=2.0, heuristic=False)
    assert fast.duration < slow.duration


def test_several_dof_reach_each_waypoint_together():
    q = np.array([[0.0, 0.0, 1.0], [3.0, -1.0, 1.0], [8.0, 2.0, 0.0], [6.0, 2.0, 0.5]])
    amax, vmax = np.array([2.0, 1.0, 3.0]), np.array([2.0, 1.5, 0.5])
    tr = traj.multipoint_trapezoidal(q, amax=amax, vmax=vmax, v0=[0.5, 0.0, 0.0])
    assert tr.dof == 3
    tw = waypoint_times(tr, q)
    assert len(tw) == len(q)
    assert tr(tr.t0, derivative=1) == pytest.approx([0.5, 0.0, 0.0], abs=1e-12)
    s = tr.sample(n=8001)
    assert np.all(np.abs(s.qd) <= vmax * (1 + 1e-9)) and np.all(np.abs(s.qdd) <= amax * (1 + 1e-9))
    # the segment time is set by the slowest axis
    for k in range(len(q) - 1):
        own = [
            traj.trapezoidal(
                q[k, i], q[k + 1, i], amax=amax[i], vmax=vmax[i], v0=tr(tw[k], 1)[i], v1=tr(tw[k + 1], 1)[i]
            ).duration
            for i in range(3)
        ]
        assert tw[k + 1] - tw[k] == pytest.approx(max(own), rel=1e-9)


def test_infeasible_heuristic_velocity_is_lowered():
    # From vmax = 2 at waypoint 1 the short last segment cannot stop within amax = 1:
    # the waypoint velocity is halved until the segment is feasible.
    q = [0.0, 5.0, 10.0, 10.5]
    tr = traj.multipoint_trapezoidal(q, amax=1.0, vmax=2.0)
    tw = waypoint_times(tr, q)
    v2 = tr(tw[2], derivative=1)
    assert 0.0 < v2 < 2.0
    assert v2**2 <= 2 * 1.0 * 0.5 + 1e-12  # can stop within 0.5 at amax = 1
    assert tr(tr.t1) == pytest.approx(10.5, abs=1e-12)


@pytest.mark.parametrize(
    "args,kwargs,match",
    [
        (([0.0],), dict(amax=1.0, vmax=1.0), "at least 2"),
        (([0.0, np.nan, 1.0],), dict(amax=1.0, vmax=1.0), r"q\[1, 0\]=nan"),
        (([0.0, 1.0],), dict(amax=0.0, vmax=1.0), r"amax\[0\]=0 must be positive"),
        (([[0.0, 1.0], [1.0, 2.0]],), dict(amax=[1.0, 2.0, 3.0], vmax=1.0), r"amax must be .* shape \(2,\)"),
        ((np.zeros((2, 2, 2)),), dict(amax=1.0, vmax=1.0), "shape"),
    ],
)
def test_bad_input(args, kwargs, match):
    with pytest.raises(rvc.InvalidInputError, match=match):
        traj.multipoint_trapezoidal(*args, **kwargs)


def test_infeasible_end_velocity_names_the_segment():
    with pytest.raises(rvc.InfeasibleTrajectoryError, match=r"segment 1 \(waypoint 1 to 2\).*amax=1"):
        traj.multipoint_trapezoidal([0.0, 5.0, 5.5], amax=1.0, vmax=3.0, vn=3.0, heuristic=False)


@given(data=st.data(), n=st.integers(2, 8), dof=st.integers(1, 4), heuristic=st.booleans())
def test_property_waypoints_and_limits(data, n, dof, heuristic):
    q = np.array(data.draw(st.lists(st.lists(st.floats(-10, 10), min_size=dof, max_size=dof), min_size=n, max_size=n)))
    amax = np.array(data.draw(st.lists(st.floats(0.1, 10), min_size=dof, max_size=dof)))
    vmax = np.array(data.draw(st.lists(st.floats(0.1, 10), min_size=dof, max_size=dof)))
    tr = traj.multipoint_trapezoidal(q, amax=amax, vmax=vmax, heuristic=heuristic)
    s = tr.sample(n=2001)
    assert np.all(np.isfinite(s.q))
    np.testing.assert_allclose(np.atleast_1d(tr(tr.t0)), q[0], atol=1e-12)
    np.testing.assert_allclose(np.atleast_1d(tr(tr.t1)), q[-1], atol=1e-10)
    assert np.all(np.abs(s.qd).reshape(-1, dof) <= vmax * (1 + 1e-9))
    assert np.all(np.abs(s.qdd).reshape(-1, dof) <= amax * (1 + 1e-9))
    # position and velocity are continuous at every break: the left piece's end value
    # equals the right piece's start value
    b, c = tr.breaks, tr.coefficients
    L = np.diff(b)[:-1, None]
    left_q = c[:-1, :, 0] + c[:-1, :, 1] * L + c[:-1, :, 2] * L**2
    left_v = c[:-1, :, 1] + 2 * c[:-1, :, 2] * L
    np.testing.assert_allclose(left_q, c[1:, :, 0], rtol=1e-10, atol=1e-10)
    np.testing.assert_allclose(left_v, c[1:, :, 1], rtol=1e-10, atol=1e-10)


def test_equal_waypoints_give_a_hold_of_zero_duration():
    tr = traj.multipoint_trapezoidal([1.0, 1.0], amax=0.5, vmax=1.5)
    assert tr.duration == 0.0 and tr(0.0) == 1.0 and tr(0.0, 1) == 0.0


def test_repeated_waypoint_stops_there():
    tr = traj.multipoint_trapezoidal([0.0, 1.0, 1.0, 2.0], amax=1.0, vmax=1.0)
    q, qd = tr.evaluate(tr.breaks, up_to=1)
    assert np.all(np.diff(tr.breaks) > 0)
    assert np.isclose(q[-1], 2.0) and np.isclose(qd[-1], 0.0)
    # the motion pauses at q = 1 (zero velocity there) and never goes back
    s = tr.sample(n=2001)
    assert np.all(np.diff(s.q) >= -1e-12)
    assert np.any(np.isclose(s.q, 1.0) & np.isclose(s.qd, 0.0, atol=1e-9))


def test_magnitudes_beyond_the_limit_raise():
    with pytest.raises(rvc.InvalidInputError, match="1e\\+15"):
        traj.multipoint_trapezoidal([0.0, 1e300], amax=1.0, vmax=1.0)
    with pytest.raises(rvc.InvalidInputError, match="1e\\+15"):
        traj.multipoint_trapezoidal([0.0, 1.0], amax=1e300, vmax=1.0)


def test_a_long_path_lowers_each_waypoint_by_halvings_only():
    """5,000 random waypoints: every lowered heuristic velocity is vmax / 2^k (or 0), the
    path meets every waypoint, and no limit is broken; planning resumes at the failing
    segment, so the long path plans in linear time."""
    rng = np.random.default_rng(11)
    q = np.cumsum(rng.normal(size=5000))
    tr = traj.multipoint_trapezoidal(q, amax=1.0, vmax=1.5)
    tw = waypoint_times(tr, q)
    assert len(tw) == len(q)
    v = np.array([float(tr(t, derivative=1)) for t in tw[1:-1]])
    h = heuristic_velocities(q, 1.5)[1:-1]
    moving = h != 0
    ratio = np.abs(v[moving] / h[moving])
    k = np.log2(1 / ratio[ratio > 0])
    assert np.all(np.abs(k - np.round(k)) < 1e-9)  # halvings of the heuristic, nothing else
    assert np.all(v[~moving] == 0) and np.sum(ratio < 1) > 100  # many waypoints were lowered
    s = tr.sample(n=200_001)
    assert np.abs(s.qd).max() <= 1.5 * (1 + 1e-9) and np.abs(s.qdd).max() <= 1.0 * (1 + 1e-9)

"""Time-optimal path timing: toppra's durations on the same paths and limits, every point
within the limits, the path followed, the straight line's closed form, jerk, bad input."""

import numpy as np
import pytest
import rvc
from hypothesis import given, settings
from hypothesis import strategies as st
from rvc import traj

toppra = pytest.importorskip("toppra")
from toppra import algorithm, constraint  # noqa: E402
from toppra.interpolator import AbstractGeometricPath  # noqa: E402


class SamePath(AbstractGeometricPath):
    """An rvc Trajectory as toppra's geometric path, so both time the very same q(s)."""

    def __init__(self, tr):
        self.tr = tr

    def __call__(self, s, order=0):
        s = np.atleast_1d(np.asarray(s, float))
        out = self.tr.sample(np.clip(s, self.tr.t0, self.tr.t1))
        return np.reshape((out.q, out.qd, out.qdd)[order], (len(s), -1))

    @property
    def dof(self):
        return self.tr.dof

    @property
    def path_interval(self):
        return np.array([self.tr.t0, self.tr.t1])


def random_path(seed, dof=6, knots=6):
    rng = np.random.default_rng(seed)
    s = np.linspace(0.0, 1.0, knots)
    q = np.cumsum(rng.normal(0, 0.6, (knots, dof)), axis=0)
    return traj.cubic_spline(s, q, bc="natural")


def toppra_duration(path, vmax, amax, grid):
    vel = constraint.JointVelocityConstraint(np.column_stack([-vmax, vmax]))
    acc = constraint.JointAccelerationConstraint(np.column_stack([-amax, amax]))
    inst = algorithm.TOPPRA(
        [vel, acc],
        SamePath(path),
        gridpoints=np.linspace(path.t0, path.t1, grid + 1),
        parametrizer="ParametrizeConstAccel",
    )
    out = inst.compute_trajectory()
    assert out is not None
    return out.duration


def within(tr, vmax, amax, rel):
    s = tr.sample(n=50 * len(tr.breaks))
    return np.abs(s.qd).max(axis=0) <= vmax * (1 + rel), np.abs(s.qdd).max(axis=0) <= amax * (1 + rel)


@pytest.mark.parametrize("seed", range(6))
def test_duration_within_3_percent_of_toppra_and_every_point_within_the_limits(seed):
    path = random_path(seed)
    rng = np.random.default_rng(100 + seed)
    vmax, amax = rng.uniform(0.5, 2.0, 6), rng.uniform(1.0, 5.0, 6)
    tr = traj.time_optimal(path, vmax=vmax, amax=amax, grid=1000)
    ref = toppra_duration(path, vmax, amax, 1000)
    assert abs(tr.duration - ref) / ref < 0.03, (tr.duration, ref)
    v_ok, a_ok = within(tr, vmax, amax, 1e-9)
    assert v_ok.all() and a_ok.all()
    # At rest at both ends, on the path at every break (q(t_i) = path(s_i)).
    ends = tr.sample([tr.t0, tr.t1])
    np.testing.assert_allclose(ends.qd, 0.0, atol=1e-9)
    np.testing.assert_allclose(ends.q, path.sample([path.t0, path.t1]).q, atol=1e-12)
    _, prof = traj.time_optimal(path, vmax=vmax, amax=amax, grid=1000, profile=True)
    np.testing.assert_allclose(tr.sample(prof["t"]).q, path.sample(prof["s"]).q, atol=1e-10)
    # Time optimality: at almost every time some joint is at one of its limits.
    s = tr.sample(n=4001)
    near = (np.abs(s.qd) >= 0.99 * vmax) | (np.abs(s.qdd) >= 0.99 * amax)
    assert near.any(axis=1).mean() > 0.9


def test_straight_line_is_the_trapezoid_of_the_limiting_joint():
    # Along a line q0 + s (q1 - q0) every joint moves in proportion: the limiting joint's
    # minimum-time trapezoid is the optimum.
    q0, q1 = np.array([0.0, 1.0, -1.0]), np.array([2.0, 0.0, 2.0])
    vmax, amax = np.array([1.0, 0.5, 2.0]), np.array([2.0, 4.0, 1.5])
    line = traj.polynomial(q0, q1, duration=1.0, order=3, v0=q1 - q0, v1=q1 - q0)  # q(s) linear in s
    d = np.abs(q1 - q0)
    v, a = np.min(vmax / d), np.min(amax / d)  # limits on s
    T = 1.0 / v + v / a if v * v < a else 2.0 / np.sqrt(a)
    for grid, tol in ((250, 1e-4), (1000, 1e-5), (4000, 1e-6)):
        tr = traj.time_optimal(line, vmax=vmax, amax=amax, grid=grid)
        # Never faster than the optimum; slower only by the interval holding the switch.
        assert -1e-12 < (tr.duration - T) / T < tol, grid


def test_grid_refinement_converges():
    path = random_path(11)
    vmax, amax = np.full(6, 1.0), np.full(6, 2.0)
    T1 = traj.time_optimal(path, vmax=vmax, amax=amax, grid=1000).duration
    T4 = traj.time_optimal(path, vmax=vmax, amax=amax, grid=4000).duration
    assert abs(T1 - T4) / T4 < 5e-3


def test_jerk_limit_is_kept_at_every_point():
    path = random_path(2)
    vmax, amax, jmax = np.full(6, 1.0), np.full(6, 2.0), np.full(6, 10.0)
    free = traj.time_optimal(path, vmax=vmax, amax=amax)
    tr = traj.time_optimal(path, vmax=vmax, amax=amax, jmax=jmax)
    assert tr.duration >= free.duration
    s = tr.sample(n=50 * len(tr.breaks))
    assert (np.abs(s.qddd) <= jmax * (1 + 1e-9)).all()
    assert (np.abs(s.qd) <= vmax * (1 + 1e-9)).all() and (np.abs(s.qdd) <= amax * (1 + 1e-9)).all()
    np.testing.assert_allclose(tr.sample([tr.t1]).q[0], path.sample([path.t1]).q[0], atol=1e-10)


@pytest.mark.parametrize(
    ("kwargs", "error", "match"),
    [
        ({"vmax": 0.0}, rvc.InvalidInputError, "vmax"),
        ({"amax": float("nan")}, rvc.InvalidInputError, "amax"),
        ({"jmax": -1.0}, rvc.InvalidInputError, "jmax"),
        ({"grid": 1}, rvc.InvalidInputError, "grid"),
        ({"vmax": [1.0, 2.0]}, rvc.InvalidInputError, "vmax"),
    ],
)
def test_bad_input(kwargs, error, match):
    args = {"vmax": 1.0, "amax": 1.0} | kwargs
    with pytest.raises(error, match=match):
        traj.time_optimal(random_path(0, dof=3), **args)


def test_a_cusp_is_refused_naming_s():
    # q(s) = (s - 0.5)^2 along one joint: q' = 0 at s = 0.5, inside the path.
    cusp = traj.Trajectory([0.0, 1.0], [[[0.25, -1.0, 1.0]]])
    with pytest.raises(rvc.InvalidInputError, match=r"s=0\.5"):
        traj.time_optimal(cusp, vmax=1.0, amax=1.0)


@settings(max_examples=60, deadline=None)
@given(
    vmax=st.lists(st.floats(1e-3, 1e3), min_size=3, max_size=3),
    amax=st.lists(st.floats(1e-3, 1e3), min_size=3, max_size=3),
    grid=st.integers(2, 400),
    seed=st.integers(0, 50),
)
def test_fuzz_limits_kept_or_rvc_error(vmax, amax, grid, seed):
    path = random_path(seed, dof=3, knots=4)
    try:
        tr = traj.time_optimal(path, vmax=vmax, amax=amax, grid=grid)
    except rvc.Error:
        return
    s = tr.sample(n=20 * len(tr.breaks))
    assert np.isfinite(s.q).all() and np.isfinite(s.qdd).all()
    assert (np.abs(s.qd) <= np.array(vmax) * (1 + 1e-9)).all()
    assert (np.abs(s.qdd) <= np.array(amax) * (1 + 1e-9)).all()

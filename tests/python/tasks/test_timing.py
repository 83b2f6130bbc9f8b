"""The cell's timing laws: the quintic Hermite pieces against scipy, the 1 kHz joint peaks
against closed forms, and the cell under each law end to end."""

import numpy as np
import pytest
import rvc
from rvc import traj
from rvc.tasks import pick_and_place as pp
from rvc.tasks import timing
from scipy.interpolate import BPoly


def test_quintic_hermite_equals_scipys_from_derivatives():
    rng = np.random.default_rng(3)
    t = np.cumsum(rng.uniform(0.1, 1.0, 7))
    q, qd, qdd = rng.normal(size=(3, 7, 2))
    tr = timing.quintic_hermite(t, q, qd, qdd)
    tt = np.linspace(t[0], t[-1], 501)
    s = tr.sample(tt)
    for axis in range(2):
        ref = BPoly.from_derivatives(t, np.stack([q[:, axis], qd[:, axis], qdd[:, axis]], axis=1))
        for d, mine in enumerate((s.q, s.qd, s.qdd, s.qddd)):
            np.testing.assert_allclose(mine[:, axis], ref(tt, d), rtol=1e-9, atol=1e-9 * np.abs(ref(tt, d)).max())


def test_joint_peaks_count_acceleration_steps_as_jerk():
    tr = traj.trapezoidal(0.0, 1.0, amax=2.0, vmax=0.5)
    peaks = timing.joint_peaks([tr], rate=1000.0)
    assert peaks["qd"][0] == pytest.approx(0.5)
    assert peaks["qdd"][0] == pytest.approx(2.0)
    dt = tr.duration / np.ceil(tr.duration * 1000.0)
    assert peaks["qddd"][0] == pytest.approx(2.0 / dt)  # the step from rest
    ds = traj.double_s(0.0, 1.0, vmax=0.5, amax=2.0, jmax=20.0)
    p = timing.joint_peaks([ds], rate=1000.0)
    assert 0.99 * 20.0 < p["qddd"][0] <= 20.0 * (1 + 1e-9)


def test_slow_down_scales_each_derivative_by_its_power():
    limits = {"qd": np.ones(2), "qdd": np.ones(2), "qddd": np.ones(2)}
    assert timing.slow_down({"qd": np.full(2, 0.5), "qdd": np.full(2, 0.5), "qddd": np.full(2, 0.5)}, limits) == 1.0
    k = timing.slow_down(
        {"qd": np.array([0.5, 2.0]), "qdd": np.array([9.0, 0.0]), "qddd": np.array([0.0, 64.0])}, limits
    )
    assert k == pytest.approx(4.0)


def test_an_unknown_timing_is_refused_by_name():
    with pytest.raises(rvc.InvalidInputError, match="timing 'fast' is not one of"):
        pp.run(pp.TaskConfig(timing="fast", animation_period=0))


@pytest.mark.slow
@pytest.mark.parametrize("seed", range(3))
def test_double_s_cell_places_every_cube_within_the_joint_limits(seed):
    r = pp.run(pp.TaskConfig(seed=seed, timing="double_s", animation_period=0))
    assert r.cubes_placed == 4, [c.reason for c in r.cubes]
    assert r.arm_contacts == 0
    for key in ("qd", "qdd", "qddd"):
        assert (r.joint_peaks[key] <= r.joint_limits[key] * (1 + 1e-9)).all(), (key, r.joint_peaks[key])


@pytest.mark.slow
@pytest.mark.parametrize("seed", [0, 3])  # 3: a move whose limits needed more than five corrections
def test_time_optimal_cell_is_faster_than_the_trapezoid_and_keeps_its_limits(seed):
    fast = pp.run(pp.TaskConfig(seed=seed, timing="time_optimal", animation_period=0))
    base = pp.run(pp.TaskConfig(seed=seed, timing="trapezoid", animation_period=0))
    assert fast.cubes_placed == 4, [c.reason for c in fast.cubes]
    assert fast.cycle_time_s < base.cycle_time_s
    for key in ("qd", "qdd", "qddd"):
        assert (fast.joint_peaks[key] <= fast.joint_limits[key] * (1 + 1e-6)).all(), (key, fast.joint_peaks[key])

"""Trajectory (PiecewisePolynomial): evaluation against numpy.polynomial, shapes, algebra."""

import numpy as np
import pytest
import rvc
from numpy.polynomial import polynomial as P
from rvc import traj


def random_trajectory(rng, pieces=4, dof=3, degree=5):
    breaks = np.cumsum(np.r_[0.3, rng.uniform(0.2, 1.5, pieces)])
    coeffs = rng.normal(size=(pieces, dof, degree + 1))
    return traj.Trajectory(breaks, coeffs), breaks, coeffs


def oracle(breaks, coeffs, t, derivative):
    """Independent evaluation with numpy.polynomial, end-hold outside."""
    out = np.empty((len(t), coeffs.shape[1]))
    for i, ti in enumerate(t):
        inside = breaks[0] <= ti <= breaks[-1]
        tc = min(max(ti, breaks[0]), breaks[-1])
        k = min(np.searchsorted(breaks, tc, side="right") - 1, len(breaks) - 2)
        for a in range(coeffs.shape[1]):
            c = P.polyder(coeffs[k, a], derivative) if derivative else coeffs[k, a]
            out[i, a] = P.polyval(tc - breaks[k], c) if (inside or derivative == 0) else 0.0
    return out


@pytest.mark.parametrize("derivative", [0, 1, 2, 3, 4])
def test_matches_numpy_polynomial_at_unsorted_times(derivative):
    rng = np.random.default_rng(1)
    tr, b, c = random_trajectory(rng)
    t = rng.uniform(b[0] - 1, b[-1] + 1, 2000)
    t[: len(b)] = b  # exactly on the breaks too
    got = tr(t, derivative=derivative)
    np.testing.assert_allclose(got, oracle(b, c, t, derivative), rtol=1e-12, atol=1e-12)


def test_sample_shapes_and_fields():
    rng = np.random.default_rng(2)
    tr, _, _ = random_trajectory(rng, dof=2)
    s = tr.sample(np.linspace(0, 1, 7))
    assert s.t.shape == (7,) and s.q.shape == (7, 2) and s.qddd.shape == (7, 2)
    one = traj.polynomial(0.0, 1.0, duration=2.0)
    s1 = one.sample(n=11)
    assert s1.q.shape == (11,) and s1.t[0] == 0.0 and s1.t[-1] == 2.0
    assert isinstance(one(0.5), float)
    assert tr(0.5).shape == (2,)
    assert tr(np.zeros((3, 4))).shape == (3, 4, 2)
    np.testing.assert_array_equal(s.q, tr(s.t))
    np.testing.assert_array_equal(s.qdd, tr(s.t, derivative=2))


def test_holds_end_position_outside():
    tr = traj.trapezoidal(1.0, 3.0, amax=1.0, vmax=1.0, t0=0.5)
    assert tr(-10.0) == 1.0 and tr(0.0, derivative=1) == 0.0
    assert tr(100.0) == pytest.approx(3.0, rel=1e-15) and tr(100.0, derivative=2) == 0.0


def test_properties_are_read_only_copies():
    tr = traj.polynomial(0.0, 1.0, duration=1.0, order=3)
    assert tr.dof == 1 and tr.degree == 3 and tr.pieces == 1 and tr.t0 == 0.0 and tr.t1 == 1.0
    assert tr.coefficients.shape == (1, 1, 4)
    with pytest.raises(ValueError):
        tr.breaks[0] = 5.0


def test_shift_concatenate_stack():
    a = traj.polynomial(0.0, 1.0, duration=1.0)
    b = traj.trapezoidal(1.0, 0.0, duration=2.0, tc=0.5)
    s = a.shifted(3.0)
    assert s.t0 == 3.0 and s(3.4) == pytest.approx(a(0.4), abs=1e-14)
    c = traj.concatenate([a, b])
    assert c.duration == pytest.approx(3.0) and c.pieces == 4
    t = np.linspace(0, 2, 9)
    np.testing.assert_allclose(c(1.0 + t), b(t), atol=1e-14)
    st = traj.Trajectory.stack([a.shifted(0.0), traj.polynomial(5.0, 6.0, duration=1.0, order=3)])
    assert st.dof == 2
    np.testing.assert_allclose(st(t / 2)[:, 0], a(t / 2), atol=1e-14)
    with pytest.raises(rvc.InvalidInputError, match="dof"):
        traj.concatenate([a, st])


def test_constructor_rejects_bad_data():
    with pytest.raises(rvc.InvalidInputError, match="strictly increasing"):
        traj.Trajectory([0.0, 1.0, 1.0], np.zeros((2, 1, 2)))
    with pytest.raises(rvc.InvalidInputError, match="pieces"):
        traj.Trajectory([0.0, 1.0], np.zeros((2, 1, 2)))
    with pytest.raises(rvc.InvalidInputError, match="powers"):
        traj.Trajectory([0.0, 1.0], np.zeros((1, 1, 9)))
    with pytest.raises(rvc.InvalidInputError, match="not finite"):
        traj.Trajectory([0.0, np.nan], np.zeros((1, 2)))


def test_evaluation_rejects_non_finite_times():
    tr = traj.polynomial(0.0, 1.0, duration=1.0)
    with pytest.raises(rvc.InvalidInputError, match=r"t\[2\]=nan"):
        tr(np.array([0.0, 0.5, np.nan]))
    with pytest.raises(rvc.InvalidInputError, match="inf"):
        tr.sample([np.inf])
    with pytest.raises(rvc.InvalidInputError, match="derivative"):
        tr(0.5, derivative=5)


def test_plot_returns_four_stacked_axes():
    import matplotlib

    matplotlib.use("Agg")
    tr = traj.multipoint_trapezoidal([[0, 0], [1, 2], [3, 1]], amax=2.0, vmax=1.0)
    fig = tr.plot(title="demo", breaks=False)
    assert len(fig.axes) == 4
    assert [ax.get_ylabel() for ax in fig.axes] == ["position", "velocity", "acceleration", "jerk"]
    assert len(fig.axes[0].lines) == 2  # one curve per axis
    t, q = fig.axes[0].lines[1].get_data()
    np.testing.assert_allclose(q, tr(t)[:, 1], atol=1e-14)
    fig = tr.plot(fig=fig)  # overlay, with break markers
    assert len(fig.axes[0].lines) == 2 + 2 + (tr.pieces - 1)
    import matplotlib.pyplot as plt

    plt.close(fig)
    fig = tr.plot(unit="rad")
    assert [ax.get_ylabel() for ax in fig.axes] == [
        "position [rad]",
        "velocity [rad/s]",
        "acceleration [rad/s^2]",
        "jerk [rad/s^3]",
    ]
    plt.close(fig)


def test_evaluate_in_one_pass_and_into_out_arrays():
    tr = traj.multipoint_trapezoidal([[0, 0], [1, 2], [3, 1]], amax=2.0, vmax=1.0)
    t = np.linspace(-1, tr.t1 + 1, 3001)
    q, qd, qdd = tr.evaluate(t)
    np.testing.assert_array_equal(q, tr(t))
    np.testing.assert_array_equal(qdd, tr(t, derivative=2))
    out = tuple(np.full((len(t), 2), np.nan) for _ in range(4))
    res = tr.evaluate(t, up_to=3, out=out)
    assert all(r is o for r, o in zip(res, out))
    np.testing.assert_array_equal(out[1], qd)
    with pytest.raises(rvc.InvalidInputError, match="out must be a sequence of 3"):
        tr.evaluate(t, out=out)
    with pytest.raises(rvc.InvalidInputError, match=r"out\[0\]"):
        tr.evaluate(t, up_to=0, out=[np.empty((len(t), 2), dtype=np.float32)])
    with pytest.raises(rvc.InvalidInputError, match=r"out\[0\]"):
        tr.evaluate(t, up_to=0, out=[np.empty((len(t), 3))])
    masked = np.ma.masked_array(np.zeros((len(t), 2)))  # a subclass: written behind its mask
    with pytest.raises(rvc.InvalidInputError, match=r"out\[0\]"):
        tr.evaluate(t, up_to=0, out=[masked])
    misaligned = np.zeros(len(t) * 2 * 8 + 1, np.uint8)[1:].view(np.float64).reshape(len(t), 2)
    with pytest.raises(rvc.InvalidInputError, match=r"out\[0\]"):
        tr.evaluate(t, up_to=0, out=[misaligned])


def test_large_outputs_are_independent_and_survive_their_trajectory():
    # Large outputs come from a pool of reused blocks: they must stay independent.
    t = np.linspace(0, 1, 300_000)
    a = traj.polynomial(0.0, 1.0, duration=1.0)(t)
    b = traj.polynomial(0.0, 2.0, duration=1.0)(t)
    np.testing.assert_allclose(b, 2 * a, rtol=1e-13)
    del b
    c = traj.polynomial(0.0, 3.0, duration=1.0)(t)
    np.testing.assert_allclose(c, 3 * a, rtol=1e-13)
    a[:] = 0.0
    assert c[-1] == pytest.approx(3.0) and c.flags.writeable and c.base is not None


def test_huge_python_integers_are_rejected_cleanly():
    with pytest.raises(rvc.InvalidInputError, match="too large"):
        traj.trapezoidal(0, 10**400, amax=1.0, vmax=1.0)


def test_shift_beyond_the_time_range_raises():
    tr = traj.cubic_spline([0.0, 1.0, 2.0], [0.0, 1.0, 0.0])
    with pytest.raises(rvc.InvalidInputError, match=r"shifted\(dt=1e\+300\).*time range"):
        tr.shifted(1e300)
    fine = traj.cubic_spline([0.0, 1e-3, 2e-3], [0.0, 1.0, 0.0])
    with pytest.raises(rvc.InvalidInputError, match="strictly increasing"):
        fine.shifted(1e14)  # within the range, but 1 ms is below the spacing of doubles there
    far = tr.shifted(1e9)
    assert far(1e9 + 2.0) == tr(2.0)


def test_evaluate_refuses_aliased_outputs():
    tr = traj.cubic_spline([0.0, 1.0, 2.0], [0.0, 1.0, 0.0])
    t = np.linspace(0.0, 2.0, 5)
    a = np.empty(5)
    with pytest.raises(rvc.InvalidInputError, match=r"out\[1\] shares memory with out\[0\]"):
        tr.evaluate(t, out=(a, a, a))
    buf = np.empty(10)
    with pytest.raises(rvc.InvalidInputError, match="shares memory"):
        tr.evaluate(t, out=(buf[:5], buf[4:9], np.empty(5)))  # overlapping views
    with pytest.raises(rvc.InvalidInputError, match="shares memory with t"):
        tr.evaluate(t, out=(t, np.empty(5), np.empty(5)))
    q, qd, qdd = (np.empty(5) for _ in range(3))
    tr.evaluate(t, out=(q, qd, qdd))
    np.testing.assert_array_equal(q, tr(t))

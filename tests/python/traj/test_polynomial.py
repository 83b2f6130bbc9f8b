"""Polynomials of order 3, 5, 7: report Figures 1.1-1.4 against scipy's BPoly oracle."""

import numpy as np
import pytest
import rvc
from hypothesis import given
from hypothesis import strategies as st
from rvc import traj
from rvc.report.traj_cases import POLY_ORDERS, POLYNOMIALS, polynomial_kwargs
from scipy.interpolate import BPoly

CASES = [(c, o) for c in POLYNOMIALS for o in POLY_ORDERS]


def ends(kw):
    t0 = kw.get("t0", 0.0)
    t1 = kw.get("t1", t0 + kw.get("duration", 0.0))
    start = [kw["q0"], kw.get("v0", 0.0), kw.get("a0", 0.0), kw.get("j0", 0.0)]
    end = [kw["q1"], kw.get("v1", 0.0), kw.get("a1", 0.0), kw.get("j1", 0.0)]
    return t0, t1, start, end


@pytest.mark.parametrize("case,order", CASES, ids=[f"fig{c.figure}-order{o}" for c, o in CASES])
def test_report_cases_meet_boundary_conditions_and_match_bpoly(case, order):
    kw = polynomial_kwargs(case, order)
    tr = traj.polynomial(**kw)
    t0, t1, start, end = ends(kw)
    m = (order + 1) // 2
    assert tr.t0 == t0 and tr.t1 == pytest.approx(t1, rel=1e-15)
    for r in range(m):
        assert tr(t0, derivative=r) == pytest.approx(start[r], rel=1e-12, abs=1e-12)
        assert tr(t1, derivative=r) == pytest.approx(end[r], rel=1e-12, abs=1e-12)
    # Independent oracle: the unique polynomial with these end derivatives (Bernstein basis).
    oracle = BPoly.from_derivatives([t0, t1], [start[:m], end[:m]])
    t = np.linspace(t0, t1, 101)
    for r in range(4):
        np.testing.assert_allclose(tr(t, derivative=r), oracle(t, nu=r), rtol=1e-9, atol=1e-9)


def test_derivatives_agree_with_finite_differences():
    tr = traj.polynomial(2.0, 1.0, t0=1.0, t1=2.0, order=7, v0=1, a0=2, a1=2, j0=2)
    t = np.linspace(1.05, 1.95, 50)
    h = 1e-5
    for r in range(4):
        fd = (tr(t + h, derivative=r) - tr(t - h, derivative=r)) / (2 * h)
        np.testing.assert_allclose(fd, tr(t, derivative=r + 1), rtol=1e-6, atol=1e-5)


def test_vector_positions_give_several_dof():
    tr = traj.polynomial([0.0, 1.0, -2.0], [1.0, 1.0, 3.0], duration=2.0, v0=[0.0, 1.0, 0.0])
    assert tr.dof == 3
    np.testing.assert_allclose(tr(2.0), [1.0, 1.0, 3.0], atol=1e-14)
    np.testing.assert_allclose(tr(0.0, derivative=1), [0.0, 1.0, 0.0], atol=1e-14)


@pytest.mark.parametrize(
    "kwargs,match",
    [
        (dict(duration=1.0, order=4), "order=4"),
        (dict(), "give t1 or duration"),
        (dict(t1=1.0, duration=1.0), "not both"),
        (dict(t1=-1.0), "t1=-1"),
        (dict(duration=0.0), "duration=0"),
        (dict(duration=1.0, order=3, a0=1.0), "needs order 5"),
        (dict(duration=1.0, order=5, j1=1.0), "needs order 7"),
        (dict(duration=np.nan), "duration=nan"),
        (dict(duration=1.0, v0=[1.0, 2.0]), "shape"),
    ],
)
def test_bad_input_raises_invalid_input(kwargs, match):
    with pytest.raises(rvc.InvalidInputError, match=match):
        traj.polynomial(0.0, 1.0, **kwargs)


@given(
    q0=st.floats(-100, 100),
    q1=st.floats(-100, 100),
    T=st.floats(0.01, 50),
    t0=st.floats(-10, 10),
    d=st.lists(st.floats(-10, 10), min_size=6, max_size=6),
    order=st.sampled_from(POLY_ORDERS),
)
def test_property_boundary_conditions(q0, q1, T, t0, d, order):
    m = (order + 1) // 2
    names = [("v0", "v1"), ("a0", "a1"), ("j0", "j1")]
    kw = {n: d[2 * i + j] for i in range(m - 1) for j, n in enumerate(names[i])}
    tr = traj.polynomial(q0, q1, t0=t0, duration=T, order=order, **kw)
    start = [q0] + [kw[names[i][0]] for i in range(m - 1)]
    end = [q1] + [kw[names[i][1]] for i in range(m - 1)]
    for r in range(m):
        scale = max(abs(q0), abs(q1), 1.0) / T**r + max(abs(x) for x in d) + 1.0
        assert abs(tr(t0, derivative=r) - start[r]) <= 1e-11 * scale
        assert abs(tr(t0 + T, derivative=r) - end[r]) <= 1e-10 * scale
    assert np.all(np.isfinite(tr.sample().qddd))

"""B-splines against scipy on the same knots: interpolation of every degree with and without
end conditions, least squares, smoothing against a dense solve of the same problem."""

import numpy as np
import pytest
import rvc
from rvc import traj
from scipy.interpolate import BSpline, make_interp_spline, make_lsq_spline, make_smoothing_spline

RNG = np.random.default_rng(0)
T = np.cumsum(RNG.uniform(0.1, 1.0, 14))
Q = RNG.normal(size=(14, 2))
TT = np.linspace(T[0], T[-1], 2001)


def agree(ours, ref, x, k, tol):
    """Values and derivatives up to degree - 1 (the evaluator's limit is 4) relative to scale."""
    for d in range(min(k, 5)):
        a, b = np.reshape(ours(x, d), (len(x), -1)), np.reshape(ref(x, nu=d), (len(x), -1))
        assert np.abs(a - b).max() <= tol * max(1.0, np.abs(b).max()), (k, d, np.abs(a - b).max())


@pytest.mark.parametrize("k", range(1, 8))
def test_interpolation_equals_make_interp_spline(k):
    ours = traj.bspline(T, Q, k)
    agree(ours, make_interp_spline(T, Q, k=k), TT, k, 1e-10)
    np.testing.assert_allclose(ours(T), Q, atol=1e-12)
    assert ours.degree == k and ours.dof == 2


@pytest.mark.parametrize(("k", "bc"), [(3, "clamped"), (3, "natural"), (5, "clamped"), (5, "natural"), (7, "clamped")])
def test_end_conditions_equal_scipys(k, bc):
    h, first = (k - 1) // 2, 1 if bc == "clamped" else (k + 1) // 2
    side = [(d, np.zeros(2)) for d in range(first, first + h)]
    ref = make_interp_spline(T, Q, k=k, bc_type=(side, side))
    agree(traj.bspline(T, Q, k, bc=bc), ref, TT, k, 1e-10)


def test_explicit_end_derivatives_and_one_axis():
    q = Q[:, 0]
    bc = ([(1, 0.5), (2, -1.0)], [(1, 0.0), (2, 2.0)])
    ours = traj.bspline(T, q, 5, bc=bc)
    agree(ours, make_interp_spline(T, q, k=5, bc_type=bc), TT, 5, 1e-10)
    assert ours(T[0], 1) == pytest.approx(0.5) and ours(T[-1], 2) == pytest.approx(2.0)
    # The clamped cubic is the cubic spline with zero end velocities (an independent solver).
    np.testing.assert_allclose(traj.bspline(T, q, 3, bc="clamped")(TT), traj.cubic_spline(T, q)(TT), atol=1e-11)


@pytest.mark.parametrize(
    ("k", "bc", "dt"), [(5, "natural", 1e-3), (7, "clamped", 1e-4), (7, "natural", 1e3), (3, "natural", 1e-7)]
)
def test_end_conditions_at_any_time_scale(k, bc, dt):
    # Derivative rows scale as 1/dt^order: the solve must not call these systems singular,
    # and the curve must not depend on the time unit (the same spline at dt = 1, stretched).
    t, q = np.arange(12) * dt, np.sin(np.arange(12.0))
    ours, unit = traj.bspline(t, q, k, bc=bc), traj.bspline(t / dt, q, k, bc=bc)
    np.testing.assert_allclose(ours(t), q, atol=1e-12)
    x = np.linspace(0.0, 11.0, 501)
    np.testing.assert_allclose(ours(x * dt), unit(x), atol=1e-10)
    h, first = (k - 1) // 2, 1 if bc == "clamped" else (k + 1) // 2
    for d in range(first, min(first + h, 5)):  # the conditions hold relative to the derivative's scale
        assert np.abs(ours([t[0], t[-1]], d)).max() <= 1e-9 * np.abs(ours(x * dt, d)).max()
    if dt <= 1e-3:  # (at dt = 1e3 scipy's own solve drifts 1e-6 from its dt = 1 curve)
        side = [(d, 0.0) for d in range(first, first + h)]
        ref = make_interp_spline(t, q, k=k, bc_type=(side, side))
        np.testing.assert_allclose(ours(x * dt), ref(x * dt), atol=1e-9)


def test_given_knots():
    U = np.r_[[T[0]] * 4, T[2:-2:2], [T[-1]] * 4]
    # Too few knots for 14 points: refused by count.
    with pytest.raises(rvc.InvalidInputError, match="knots has"):
        traj.bspline(T, Q, 3, knots=U)
    U = np.r_[[T[0]] * 4, T[2:-2], [T[-1]] * 4]
    agree(traj.bspline(T, Q, 3, knots=U), make_interp_spline(T, Q, k=3, t=U), TT, 3, 1e-10)


@pytest.mark.parametrize("k", range(1, 8))
@pytest.mark.parametrize("dof", [1, 3])
def test_many_points_equal_make_interp_spline(k, dof):
    # Enough points for every core's share and many blocks of spans; one axis and several.
    rng = np.random.default_rng(k + 10 * dof)
    t = np.cumsum(rng.uniform(0.5, 1.5, 70_000))
    q = np.cumsum(rng.normal(size=(70_000, dof)), axis=0)
    q = q[:, 0] if dof == 1 else q
    ours, ref = traj.bspline(t, q, k), make_interp_spline(t, q, k=k)
    x = np.sort(rng.uniform(t[0], t[-1], 20_000))
    scale = np.abs(q).max()
    for d in range(min(k, 5)):  # (the evaluator's limit is 4)
        assert np.abs(ours(x, d).reshape(len(x), -1) - ref(x, nu=d).reshape(len(x), -1)).max() <= 1e-9 * scale
    assert np.abs(ours(t).reshape(q.shape) - q).max() <= 1e-10 * scale


@pytest.mark.parametrize("k", [3, 4, 5])
def test_irregular_and_repeated_knots_equal_scipys(k):
    # Knots moved off the sites (spans a varying distance from their rows) and one inner knot
    # doubled (an empty span, so that pieces skip a span): the same curve as scipy's.
    rng = np.random.default_rng(k)
    t = np.cumsum(rng.uniform(0.5, 1.5, 400))
    U = make_interp_spline(t, t, k=k).t.copy()
    inner = slice(k + 1, len(U) - k - 1)
    gaps = np.diff(U[k:-k])
    U[inner] += rng.uniform(-0.3, 0.3, U[inner].size) * np.minimum(gaps[:-1], gaps[1:])
    U[inner] = np.sort(U[inner])
    U[200] = U[201]  # a double knot
    q = np.column_stack([np.sin(t / 7.0), np.cos(t / 5.0)])  # two axes
    ref, ours = make_interp_spline(t, q, k=k, t=U), traj.bspline(t, q, k, knots=U)
    x = np.linspace(t[0], t[-1], 5001)
    for d in range(k - 1):  # (C^(k-2) at the double knot)
        np.testing.assert_allclose(ours(x, d), ref(x, nu=d), atol=1e-8 * 5.0 ** (-d))
    assert ours.pieces == len(np.unique(U[k : len(U) - k])) - 1


@pytest.mark.parametrize("k", [1, 2, 3, 5, 7])
def test_least_squares_equals_make_lsq_spline(k):
    x = np.sort(RNG.uniform(0, 10, 300))
    y = np.column_stack([np.sin(x), np.cos(x)]) + 0.1 * RNG.normal(size=(300, 2))
    U = np.r_[[x[0]] * (k + 1), np.linspace(x[0], x[-1], 14)[1:-1], [x[-1]] * (k + 1)]
    w = RNG.uniform(0.5, 2.0, 300)
    # rvc weighs squared residuals by w, scipy squares weighted residuals: its w is sqrt(w).
    agree(traj.bspline_fit(x, y, k, knots=U, weights=w), make_lsq_spline(x, y, U, k=k, w=np.sqrt(w)), x, k, 1e-10)
    # n_ctrl gives the same evenly spaced knots.
    agree(traj.bspline_fit(x, y, k, n_ctrl=len(U) - k - 1), make_lsq_spline(x, y, U, k=k), x, k, 1e-10)


def test_smoothing_solves_the_penalised_problem():
    x = np.sort(RNG.uniform(0, 10, 120))
    y = np.sin(x) + 0.2 * RNG.normal(size=120)
    k, lam = 3, 0.5
    U = np.r_[[x[0]] * 3, x, [x[-1]] * 3]
    ours = traj.bspline_fit(x, y, k, knots=U, smoothing=lam)
    # Dense oracle: (B^T B + lam R) c = B^T y with R = integral B'' B'' by 4-point Gauss-Legendre.
    B = BSpline.design_matrix(x, U, k).toarray()
    g, gw = np.polynomial.legendre.leggauss(4)
    R = np.zeros((B.shape[1], B.shape[1]))
    for a, b in zip(U[:-1], U[1:]):
        if b > a:
            xs = (a + b) / 2 + (b - a) / 2 * g
            D2 = np.column_stack([BSpline(U, np.eye(B.shape[1])[j], k)(xs, nu=2) for j in range(B.shape[1])])
            R += (D2 * ((b - a) / 2 * gw)[:, None]).T @ D2
    c = np.linalg.solve(B.T @ B + lam * R, B.T @ y)
    agree(ours, BSpline(U, c, k), x, 3, 1e-9)
    # The minimiser over all functions is scipy's natural smoothing spline with the same lam.
    np.testing.assert_allclose(ours(x), make_smoothing_spline(x, y, lam=lam)(x), atol=1e-6)
    assert np.abs(ours(x) - y).std() > 0.1  # it smooths


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: traj.bspline(T[:3], Q[:3], 3), "needs at least 4 points"),
        (lambda: traj.bspline(T[::-1], Q, 3), "times must increase strictly"),
        (lambda: traj.bspline(T, Q, 8), "degree"),
        (lambda: traj.bspline(T, Q, 3, knots=np.r_[[T[0]] * 5, T[2:-2], [T[-1]] * 3]), "at most degree"),
        (lambda: traj.bspline(T, Q, 3, knots=np.r_[[T[0]] * 4, T[2:-2][::-1], [T[-1]] * 4]), "must not decrease"),
        (lambda: traj.bspline(T, Q, 4, bc="clamped"), "needs an odd degree"),
        (lambda: traj.bspline(T, Q, 3, bc="free"), "bc='free'"),
        (lambda: traj.bspline(T, Q, 3, bc=([(4, 0.0)], [(1, 0.0)])), "order"),
        (lambda: traj.bspline_fit(T, Q, 3), "exactly one of n_ctrl and knots"),
        (lambda: traj.bspline_fit(T, Q, 3, knots=np.r_[[10.0] * 4, [100.0] * 4]), "beyond the knots"),
        (lambda: traj.bspline_fit(T, Q, 3, n_ctrl=40), "holds no weighted point"),
        (lambda: traj.bspline_fit(T, Q, 3, n_ctrl=6, smoothing=-1.0), "smoothing"),
        (lambda: traj.bspline_fit(T, Q, 3, n_ctrl=6, weights=np.ones(3)), "weights"),
        (lambda: traj.bspline(T, np.where(Q > 1, np.nan, Q), 3), "not finite"),
        # Every row within the band, but the fifth basis function is zero at its point: a zero pivot.
        (
            lambda: traj.bspline(
                [0, 0.01, 0.02, 0.03, 0.04, 1], np.ones(6), 3, knots=[0, 0, 0, 0, 0.04, 0.5, 1, 1, 1, 1]
            ),
            "Schoenberg-Whitney",
        ),
        (lambda: traj.bspline(T, Q, 3, knots=np.r_[[-2e15] * 4, T[2:-2], [T[-1]] * 4]), "beyond the time range"),
        (lambda: traj.bspline(np.arange(8) * 1e-100, 1e300 * (-1.0) ** np.arange(8), 3), "overflows"),
        # Knots crowded at one end: most points beyond their control points' support.
        (
            lambda: traj.bspline(T, Q, 3, knots=np.r_[[T[0]] * 4, np.linspace(T[0], T[1], 12)[1:-1], [T[-1]] * 4]),
            "Schoenberg-Whitney",
        ),
    ],
)
def test_bad_input(call, match):
    with pytest.raises(rvc.InvalidInputError, match=match):
        call()

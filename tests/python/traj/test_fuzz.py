"""Fuzzing the public planners: any numbers in, a Trajectory or an rvc.Error out."""

import numpy as np
import rvc
from hypothesis import given
from hypothesis import strategies as st
from rvc import traj

anything = st.floats(allow_nan=True, allow_infinity=True)


def check(fn):
    try:
        tr = fn()
    except rvc.Error as e:
        assert str(e)  # every error says what is wrong
        return None
    s = tr.sample(n=21)
    assert np.all(np.isfinite(s.q)) and np.all(np.isfinite(s.qddd))
    return tr


@given(
    q0=anything,
    q1=anything,
    t0=anything,
    T=anything,
    d=st.lists(anything, min_size=6, max_size=6),
    order=st.sampled_from([1, 3, 5, 7, 9]),
)
def test_polynomial(q0, q1, t0, T, d, order):
    names = ["v0", "v1", "a0", "a1", "j0", "j1"][: max(0, order - 1)]
    check(lambda: traj.polynomial(q0, q1, t0=t0, duration=T, order=order, **dict(zip(names, d))))


@given(
    q=st.lists(st.lists(anything, min_size=2, max_size=2), min_size=0, max_size=6),
    amax=anything,
    vmax=anything,
    v0=anything,
    heuristic=st.booleans(),
)
def test_multipoint(q, amax, vmax, v0, heuristic):
    check(
        lambda: traj.multipoint_trapezoidal(
            np.array(q).reshape(len(q), 2), amax=amax, vmax=vmax, v0=v0, heuristic=heuristic
        )
    )


@given(
    breaks=st.lists(anything, min_size=0, max_size=5),
    c=st.lists(anything, min_size=0, max_size=12),
    t=st.lists(anything, min_size=1, max_size=8),
)
def test_trajectory_from_arrays_and_evaluation(breaks, c, t):
    pieces = max(len(breaks) - 1, 1)
    width = max(len(c) // pieces, 1)
    coeffs = np.resize(np.array(c or [0.0]), (pieces, width))

    def build():
        return traj.Trajectory(breaks, coeffs)

    tr = check(build)
    if tr is not None:
        try:
            y = tr(np.array(t))
            assert np.all(np.isfinite(y))
        except rvc.InvalidInputError as e:
            assert "not finite" in str(e)


@given(
    t=st.lists(anything, min_size=0, max_size=6),
    q=st.lists(anything, min_size=0, max_size=6),
    v0=anything,
    bc=st.sampled_from([None, "natural", "periodic"]),
    method=st.sampled_from(["velocities", "accelerations"]),
    heuristic=st.booleans(),
)
def test_cubic_spline(t, q, v0, bc, method, heuristic):
    if heuristic:
        check(lambda: traj.cubic_spline(t, q, velocities="heuristic", v0=v0))
    elif bc is None:
        check(lambda: traj.cubic_spline(t, q, v0=v0, method=method))
    else:
        check(lambda: traj.cubic_spline(t, q, bc=bc))


@given(
    t=st.lists(anything, min_size=0, max_size=6),
    q=st.lists(anything, min_size=0, max_size=6),
    w=st.lists(anything, min_size=0, max_size=6),
    mu=anything,
    v0=anything,
)
def test_smoothing_spline(t, q, w, mu, v0):
    check(lambda: traj.smoothing_spline(t, q, mu=mu, weights=w if len(w) == len(t) else None, v0=v0))


point = st.lists(anything, min_size=3, max_size=3)


@given(
    a=point,
    b=point,
    c=point,
    angle=anything,
    radius=anything,
    kind=st.sampled_from(["line", "arc", "through", "sphere"]),
)
def test_paths(a, b, c, angle, radius, kind):
    def build():
        if kind == "line":
            return traj.line(a, b)
        if kind == "arc":
            return traj.arc(center=a, start=b, normal=c, angle=angle)
        if kind == "through":
            return traj.arc_through(a, b, c)
        return traj.sphere_path(a, radius, np.array([b, c]))

    try:
        path = build()
    except rvc.Error as e:
        assert str(e)
        return
    assert path.length > 0
    s = np.linspace(0, path.length, 9)
    assert all(np.all(np.isfinite(d)) for d in path.evaluate(s))
    assert np.all(np.isfinite(path.frenet(s)))


@given(q=st.lists(anything, min_size=6, max_size=6), T=st.lists(anything, min_size=16, max_size=16))
def test_robot(q, T):
    r = rvc.robot.UR5()
    try:
        F = r.fk(q)
        assert np.all(np.isfinite(F))
        assert np.all(np.isfinite(r.jacobian(q)))
    except rvc.Error as e:
        assert "not finite" in str(e)
    M = np.array(T).reshape(4, 4)
    calls = (lambda: r.ik(M), lambda: r.ik_nearest(M, np.zeros(6)), lambda: r.ik_numeric(M, np.zeros(6), restarts=1))
    for call in calls:
        try:
            out = call()
        except rvc.Error as e:
            assert str(e)
            continue
        assert np.all(np.isfinite(out[0] if isinstance(out, tuple) else out))

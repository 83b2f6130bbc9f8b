"""Linear segments with parabolic blends: the trapezoid it reduces to, limits on dense samples,
the deviation at every via point against the sampled distance and the radius, blend times,
synchronisation, bad input."""

import numpy as np
import pytest
import rvc
from rvc import traj

Q = np.array([[0.0, 0.0], [1.0, 0.5], [2.0, 0.2], [2.5, 1.5], [1.0, 1.8]])
VMAX, AMAX = np.array([1.0, 0.8]), np.array([2.0, 1.5])


def within(tr, vmax, amax, n=20001):
    s = tr.sample(n=n)
    assert (np.abs(s.qd) <= np.asarray(vmax) * (1 + 1e-9)).all()
    assert (np.abs(s.qdd) <= np.asarray(amax) * (1 + 1e-9)).all()
    return s


@pytest.mark.parametrize(("h", "vmax", "amax"), [(10.0, 2.0, 1.0), (1.0, 2.0, 1.0), (0.3, 1.0, 8.0)])
def test_two_waypoints_are_the_trapezoid_of_the_same_limits(h, vmax, amax):
    # With vmax reached the blend is the trapezoid's acceleration phase (vmax/amax long).
    tr = traj.multipoint_blend([0.0, h], vmax=vmax, amax=amax)
    if h * amax >= vmax**2:
        assert tr.duration == pytest.approx(traj.trapezoidal(0.0, h, vmax=vmax, amax=amax).duration, rel=1e-12)
    np.testing.assert_allclose(tr([tr.t0, tr.t1]), [0.0, h], atol=1e-12)
    within(tr, vmax, amax)


def test_limits_ends_and_synchronised_segments():
    tr, d = traj.multipoint_blend(Q, vmax=VMAX, amax=AMAX, details=True)
    s = within(tr, VMAX, AMAX)
    np.testing.assert_allclose(s.q[[0, -1]], Q[[0, -1]], atol=1e-12)
    np.testing.assert_allclose(s.qd[[0, -1]], 0.0, atol=1e-12)
    # Mid-segment, some axis cruises at its vmax (the slowest one sets the segment time).
    mid = 0.5 * (d["times"][:-1] + d["times"][1:])
    v = np.abs(tr(mid, 1)) / VMAX
    assert np.allclose(v.max(axis=1), 1.0)
    # The lines meet the waypoints at their times: the midpoint between two blends lies on the segment.
    lam = (mid - d["times"][:-1]) / np.diff(d["times"])
    np.testing.assert_allclose(tr(mid), Q[:-1] + lam[:, None] * np.diff(Q, axis=0), atol=1e-12)


@pytest.mark.parametrize("radius", [0.2, 0.05, 0.01])
def test_deviation_at_each_via_point_within_the_radius(radius):
    tr, d = traj.multipoint_blend(Q, vmax=VMAX, amax=AMAX, blend_radius=radius, details=True)
    s = within(tr, VMAX, AMAX, n=200001)
    closest = np.array([np.linalg.norm(s.q - Q[k], axis=1).min() for k in range(1, len(Q) - 1)])
    assert (d["deviation"] <= radius * (1 + 1e-9)).all()
    assert (closest <= d["deviation"] + 1e-9).all()  # the blend's middle is no closer than its closest point
    free = traj.multipoint_blend(Q, vmax=VMAX, amax=AMAX)
    assert tr.duration >= free.duration - 1e-12


def test_a_radius_slows_each_segment_only_as_much_as_its_tighter_corner_needs():
    # Round a square: every corner needs the same slow-down, so every deviation lands on the radius.
    corners = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.0, 0.3]])
    for radius in (0.01, 0.025):
        _, d = traj.multipoint_blend(corners, vmax=0.5, amax=1.0, blend_radius=radius, details=True)
        np.testing.assert_allclose(d["deviation"], radius, rtol=1e-6)


def test_blend_time_sets_the_least_blend_duration():
    tb = 0.6
    tr, d = traj.multipoint_blend(Q, vmax=VMAX, amax=AMAX, blend_time=tb, details=True)
    within(tr, VMAX, AMAX)
    # The acceleration is non-zero on each inner blend, for tb around its waypoint's time.
    for t in d["times"][1:-1]:
        assert np.abs(tr(np.linspace(t - 0.49 * tb, t + 0.49 * tb, 51), 2)).max(axis=1).min() > 0
    # The deviation is |dv| tb_k / 8 with the segment velocities, tb_k the longer of tb and what amax needs.
    v = np.diff(Q, axis=0) / np.diff(d["times"])[:, None]
    dv = np.diff(v, axis=0)
    tb_k = np.maximum(tb, (np.abs(dv) / AMAX).max(axis=1))
    np.testing.assert_allclose(d["deviation"], np.linalg.norm(dv, axis=1) * tb_k / 8, rtol=1e-12)


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"q": [0.0]}, "at least 2"),
        ({"q": [0.0, 1.0, 1.0, 2.0]}, "waypoints 1 and 2 are equal"),
        ({"vmax": 0.0}, "vmax"),
        ({"amax": float("nan")}, "amax"),
        ({"blend_time": 0.5, "blend_radius": 0.1}, "at most one"),
        ({"blend_radius": -0.1}, "blend_radius"),
    ],
)
def test_bad_input(kwargs, match):
    args = {"q": [0.0, 1.0, 0.5], "vmax": 1.0, "amax": 2.0} | kwargs
    q = args.pop("q")
    with pytest.raises(rvc.InvalidInputError, match=match):
        traj.multipoint_blend(q, **args)

"""Paths of lines and arcs, composites, sphere geodesics and Cartesian trajectories."""

import numpy as np
import pytest
import rvc
from hypothesis import assume, given
from hypothesis import strategies as st
from rvc import traj
from scipy.spatial.transform import Rotation


def unit(v):
    v = np.asarray(v, float)
    return v / np.linalg.norm(v)


def sample_paths():
    rect = traj.compose(
        [
            traj.line([0, 0, 0], [0.4, 0, 0]),
            traj.line([0.4, 0, 0], [0.4, 0.3, 0]),
            traj.line([0.4, 0.3, 0], [0, 0.3, 0.1]),
        ],
        blend_radius=0.05,
    )
    return {
        "line": traj.line([0, 1, 2], [3, -1, 0.5]),
        "arc": traj.arc(center=[1, 0, 0], start=[1, 2, 0], normal=[1, 0, 0], angle=2.5),
        "arc_through": traj.arc_through([0, 0, 0], [1, 1, 0.2], [2, 0, 0.5]),
        "blended": rect,
        "sphere": traj.sphere_path([0.1, 0.2, 0.3], 0.5, np.array([[0.6, 0.2, 0.3], [0.1, 0.7, 0.3], [0.1, 0.2, 0.8]])),
    }


PATHS = sample_paths()


def interior(path, m=400):
    """Arc lengths away from the junctions (where p'' may jump)."""
    s = np.linspace(0, path.length, m)
    return s[np.min(np.abs(s[:, None] - path.starts[None, :]), axis=1) > 1e-4 * path.length]


@pytest.mark.parametrize("name", PATHS)
def test_unit_speed_and_exact_derivatives(name):
    path = PATHS[name]
    s = interior(path)
    p, d1, d2, d3 = path.evaluate(s)
    np.testing.assert_allclose(np.linalg.norm(d1, axis=1), 1.0, atol=1e-12)
    h = 1e-6 * path.length
    for lo, hi in ((p, d1), (d1, d2), (d2, d3)):
        k = {id(p): 0, id(d1): 1, id(d2): 2}[id(lo)]
        fd = (path.evaluate(s + h)[k] - path.evaluate(s - h)[k]) / (2 * h)
        np.testing.assert_allclose(fd, hi, atol=1e-6 * (1 + np.abs(hi).max()))


@pytest.mark.parametrize("name", PATHS)
def test_frenet_frames_are_right_handed_rotations(name):
    path = PATHS[name]
    F = path.frenet(np.linspace(0, path.length, 300))
    np.testing.assert_allclose(np.einsum("nji,njk->nik", F, F), np.broadcast_to(np.eye(3), F.shape), atol=1e-12)
    np.testing.assert_allclose(np.linalg.det(F), 1.0, atol=1e-12)


@pytest.mark.parametrize("name", PATHS)
def test_continuity_at_every_junction(name):
    path = PATHS[name]
    eps = 1e-9 * path.length
    for b in path.starts[1:-1]:
        left, right = path.evaluate(np.array([b - eps])), path.evaluate(np.array([b + eps]))
        np.testing.assert_allclose(left[0], right[0], atol=1e-8)
        if name != "sphere":  # geodesics through three points turn at the middle one
            np.testing.assert_allclose(left[1], right[1], atol=1e-6)  # tangent-continuous composites


def test_arc_through_and_closed_forms():
    p0, pm, p1 = np.array([0, 0, 0.0]), np.array([1, 1, 0.2]), np.array([2, 0, 0.5])
    path = traj.arc_through(p0, pm, p1)
    s = np.linspace(0, path.length, 2001)
    p = path.evaluate(s, up_to=0)[0]
    np.testing.assert_allclose(p[0], p0, atol=1e-12)
    np.testing.assert_allclose(p[-1], p1, atol=1e-12)
    assert np.min(np.linalg.norm(p - pm, axis=1)) < 1e-3 * path.length  # passes p_mid
    # constant curvature 1/r with r the circumradius (a b c / 4 area)
    a, b, c = np.linalg.norm(pm - p0), np.linalg.norm(p1 - pm), np.linalg.norm(p1 - p0)
    r = a * b * c / (2 * np.linalg.norm(np.cross(pm - p0, p1 - p0)))
    np.testing.assert_allclose(np.linalg.norm(path.evaluate(s)[2], axis=1), 1 / r, rtol=1e-12)


def test_arc_matches_rodrigues_rotation():
    c, start, n, ang = np.array([1.0, -2, 0.5]), np.array([1.0, -2, 2.5]), np.array([0.0, 1, 0]), 1.3
    path = traj.arc(center=c, start=start, normal=n, angle=ang)
    assert path.length == pytest.approx(2.0 * ang, rel=1e-15)
    s = np.linspace(0, path.length, 50)
    expected = Rotation.from_rotvec(np.outer(s / 2.0, n)).apply(start - c) + c
    np.testing.assert_allclose(path.evaluate(s, up_to=0)[0], expected, atol=1e-12)
    neg = traj.arc(center=c, start=start, normal=-n, angle=-ang)  # same arc
    np.testing.assert_allclose(neg.evaluate(s, up_to=0)[0], expected, atol=1e-12)


def test_blending_replaces_corners_by_tangent_arcs():
    sharp = traj.compose([traj.line([0, 0, 0], [1, 0, 0]), traj.line([1, 0, 0], [1, 1, 0])])
    r = 0.25
    smooth = sharp.blended(r)
    assert smooth.kinds == ["line", "arc", "line"]
    assert smooth.length == pytest.approx(2.0 - 2 * r + r * np.pi / 2, rel=1e-14)
    np.testing.assert_allclose(smooth.evaluate(np.array([smooth.length]), up_to=0)[0][0], [1, 1, 0], atol=1e-14)
    with pytest.raises(rvc.InvalidInputError, match="blending with radius 2 needs"):
        sharp.blended(2.0)


def test_gap_names_the_segment():
    with pytest.raises(rvc.InvalidInputError, match=r"segment 1 starts 0.1 away from the end of segment 0"):
        traj.compose([traj.line([0, 0, 0], [1, 0, 0]), traj.line([1, 0.1, 0], [2, 0, 0])])
    # within the tolerance it is accepted
    traj.compose([traj.line([0, 0, 0], [1, 0, 0]), traj.line([1, 1e-12, 0], [2, 0, 0])])


def test_sphere_geodesics():
    c, R = np.array([0.1, 0.2, 0.3]), 0.5
    rng = np.random.default_rng(0)
    u = rng.normal(size=(3, 3))
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    pts = c + R * u
    path = traj.sphere_path(c, R, pts)
    central = [np.arccos(np.clip(u[i] @ u[i + 1], -1, 1)) for i in range(2)]
    np.testing.assert_allclose(np.diff(path.starts), R * np.array(central), rtol=1e-12)
    timing = traj.trapezoidal(0.0, path.length, amax=1.0, vmax=0.5)
    s = traj.cartesian(path, timing, orientation="normal").sample(n=400)
    np.testing.assert_allclose(np.linalg.norm(s.p - c, axis=1), R, atol=1e-12)  # on the sphere
    z = s.R[:, :, 2]
    inward = (c - s.p) / R
    np.testing.assert_allclose(z, inward, atol=1e-12)  # z along the normal, towards the centre
    np.testing.assert_allclose(np.linalg.det(s.R), 1.0, atol=1e-12)
    moving = np.linalg.norm(s.v, axis=1) > 1e-9
    np.testing.assert_allclose(
        s.R[moving, :, 0], s.v[moving] / np.linalg.norm(s.v[moving], axis=1, keepdims=True), atol=1e-9
    )  # x along the velocity
    # waypoints are passed in order
    for k, pk in enumerate(pts):
        assert np.min(np.linalg.norm(path.evaluate(path.starts[[k]], up_to=0)[0] - pk, axis=1)) < 1e-12


@pytest.mark.parametrize(
    "points,match",
    [
        ([[1, 0, 0], [0, 1.1, 0]], r"points\[1\] is 0.1 off the sphere"),
        ([[1, 0, 0], [1, 0, 0]], "coincide"),
        ([[1, 0, 0], [-1, 0, 0]], "antipodal"),
        ([[1, 0, 0]], "at least 2"),
    ],
)
def test_sphere_path_rejects(points, match):
    with pytest.raises(rvc.InvalidInputError, match=match):
        traj.sphere_path([0, 0, 0], 1.0, np.array(points, float))


def test_cartesian_chain_rule_matches_finite_differences():
    path = PATHS["blended"]
    timing = traj.polynomial(0.0, path.length, duration=3.0, order=7)  # smooth s(t): jerk exists
    ct = traj.cartesian(path, timing)
    t = np.linspace(0.05, 2.95, 300)
    s = ct.sample(t).s
    t = t[np.min(np.abs(s[:, None] - path.starts[None, :]), axis=1) > 1e-3]
    h = 1e-5
    a, b = ct.sample(t - h), ct.sample(t + h)
    mid = ct.sample(t)
    for lo, hi in (("p", "v"), ("v", "a"), ("a", "j")):
        fd = (getattr(b, lo) - getattr(a, lo)) / (2 * h)
        np.testing.assert_allclose(fd, getattr(mid, hi), atol=1e-5 * (1 + np.abs(getattr(mid, hi)).max()))


def test_orientations():
    path = PATHS["arc"]
    timing = traj.trapezoidal(0.0, path.length, duration=2.0, tc=0.5)
    R0 = np.eye(3)
    R1 = Rotation.from_rotvec([0.3, -0.8, 1.1]).as_matrix()
    s = traj.cartesian(path, timing, orientation=(R0, R1)).sample(n=101)
    np.testing.assert_allclose(s.R[0], R0, atol=1e-12)
    np.testing.assert_allclose(s.R[-1], R1, atol=1e-12)
    mid = Rotation.from_matrix(R0).inv() * Rotation.from_matrix(s.R[50])
    frac = s.s[50] / path.length
    np.testing.assert_allclose(mid.as_rotvec(), frac * Rotation.from_matrix(R1).as_rotvec(), atol=1e-9)
    c = traj.cartesian(path, timing, orientation=R1).sample(n=5)
    np.testing.assert_allclose(c.R, np.broadcast_to(R1, (5, 3, 3)), atol=1e-15)
    f = traj.cartesian(path, timing, orientation="frenet").sample(n=5)
    np.testing.assert_array_equal(f.R, f.frenet)


@pytest.mark.parametrize(
    "call,match",
    [
        (lambda: traj.line([0, 0, 0], [0, 0, 0]), "coincide"),
        (lambda: traj.line([0, 0, np.nan], [0, 0, 1]), "not finite"),
        (lambda: traj.arc(center=[0, 0, 0], start=[1, 0, 0], normal=[1, 1, 0], angle=1.0), "not perpendicular"),
        (lambda: traj.arc(center=[0, 0, 0], start=[1, 0, 0], normal=[0, 0, 1], angle=0.0), "nonzero"),
        (lambda: traj.arc_through([0, 0, 0], [1, 1, 1], [2, 2, 2]), "collinear"),
        (
            lambda: traj.cartesian(PATHS["line"], traj.trapezoidal(0, 1, duration=1, tc=0.2)),
            "path needs 0 to its length",
        ),
        (
            lambda: traj.cartesian(
                PATHS["line"], traj.trapezoidal(0, PATHS["line"].length, duration=1, tc=0.2), orientation="tool"
            ),
            "orientation='tool'",
        ),
        (
            lambda: traj.cartesian(
                PATHS["line"], traj.trapezoidal(0, PATHS["line"].length, duration=1, tc=0.2), orientation=2 * np.eye(3)
            ),
            "not a rotation",
        ),
        (lambda: traj.compose([]), "at least one segment"),
    ],
)
def test_bad_input(call, match):
    with pytest.raises(rvc.InvalidInputError, match=match):
        call()


vec = st.lists(st.floats(-10, 10), min_size=3, max_size=3)


@given(c=vec, r=vec, axis=vec, angle=st.floats(-6.2, 6.2))
def test_property_random_arcs(c, r, axis, angle):
    c, r, axis = np.array(c), np.array(r), np.array(axis)
    assume(np.linalg.norm(r) > 1e-3 and abs(angle) > 1e-6)
    n = np.cross(r, axis)
    assume(np.linalg.norm(n) > 1e-3 * np.linalg.norm(r) * max(np.linalg.norm(axis), 1e-12))
    path = traj.arc(center=c, start=c + r, normal=n, angle=angle)
    assert path.length > 0
    end = Rotation.from_rotvec(unit(n) * angle).apply(r) + c
    p = path.evaluate(np.array([0.0, path.length]), up_to=0)[0]
    scale = 1 + np.abs(c).max() + np.linalg.norm(r)
    np.testing.assert_allclose(p[0], c + r, atol=1e-12 * scale)
    np.testing.assert_allclose(p[1], end, atol=1e-9 * scale)
    F = path.frenet(np.linspace(0, path.length, 17))
    assert np.all(np.isfinite(F)) and np.allclose(np.linalg.det(F), 1.0, atol=1e-9)


@given(pts=st.lists(vec, min_size=2, max_size=6))
def test_property_random_polylines(pts):
    pts = np.array(pts)
    assume(np.all(np.linalg.norm(np.diff(pts, axis=0), axis=1) > 1e-3))
    path = traj.compose([traj.line(a, b) for a, b in zip(pts[:-1], pts[1:])])
    assert path.length == pytest.approx(np.linalg.norm(np.diff(pts, axis=0), axis=1).sum(), rel=1e-12)
    p = path.evaluate(path.starts, up_to=0)[0]
    np.testing.assert_allclose(p, pts, atol=1e-9)
    F = path.frenet(np.linspace(0, path.length, 33))
    assert np.all(np.isfinite(F)) and np.allclose(np.linalg.det(F), 1.0, atol=1e-9)


def test_cartesian_plot_labels_its_axes_in_metres():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    p = traj.line([0, 0, 0], [1, 0, 0])
    fig = traj.cartesian(p, traj.polynomial(0, p.length, duration=1.0)).plot()
    labels = [ax.get_ylabel() for ax in fig.axes]
    assert labels == ["position [m]", "velocity [m/s]", "acceleration [m/s^2]", "jerk [m/s^3]"]
    x, y = fig.axes[0].lines[0].get_data()  # x of the line runs from 0 to 1 m
    assert abs(y[0]) < 1e-12 and abs(y[-1] - 1.0) < 1e-12
    plt.close(fig)

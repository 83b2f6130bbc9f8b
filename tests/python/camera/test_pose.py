"""Camera pose: Fiore's linear method against the ground truth and OpenCV, refinement, RANSAC,
projection."""

import cv2
import numpy as np
import pytest
import rvc
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from rvc import vision
from scipy.spatial.transform import Rotation

K = np.array([[800.0, 0.0, 320.5], [0.0, 790.0, 240.5], [0.0, 0.0, 1.0]])


def scene(n, rng, *, planar=False, noise_px=0.0, distance=6.0, spread=1.0):
    """n model points in a cube (or a tilted square) of half-side `spread`, seen by a random
    camera `distance` away; returns (X, x, R, t)."""
    X = rng.uniform(-spread, spread, (n, 3))
    if planar:
        X[:, 2] = 0.0
        X = X @ Rotation.from_rotvec(rng.normal(size=3) * 0.5).as_matrix().T
    R = Rotation.random(random_state=rng.integers(1 << 31)).as_matrix()
    t = np.array([0.0, 0.0, distance]) + rng.normal(size=3) * 0.2
    c = X @ R.T + t
    x = c[:, :2] / c[:, 2:] * [K[0, 0], K[1, 1]] + K[:2, 2]
    return X, x + rng.normal(size=x.shape) * noise_px, R, t


def opencv_pose(X, x, flags):
    ok, rvec, tvec = cv2.solvePnP(X, x, K, None, flags=flags)
    assert ok
    return cv2.Rodrigues(rvec)[0], tvec.ravel()


finite = st.floats(-1e3, 1e3, allow_nan=False)


@pytest.mark.parametrize("planar", [False, True])
@pytest.mark.parametrize("extra", [0, 1, 10, 100, 2000])
def test_fiore_is_exact_on_noise_free_data(planar, extra):
    n = (4 if planar else 6) + extra  # from the minimum up
    rng = np.random.default_rng(1000 + extra + planar)
    while True:  # well-spread points: a near-collinear minimal set is ill-conditioned by nature
        X, x, R, t = scene(n, rng, planar=planar)
        sv = np.linalg.svd(X - X.mean(axis=0), compute_uv=False)
        if sv[1 if planar else 2] > 0.3 * sv[0]:
            break
    assert vision.coplanar(X) == planar
    pose = vision.pnp_fiore(X, x, K)
    np.testing.assert_allclose(pose.R, R, atol=1e-9)
    np.testing.assert_allclose(pose.t, t, atol=1e-9 * np.linalg.norm(t))
    assert np.max(vision.reprojection_error(X, x, K, pose)) < 1e-7


def test_fiore_accepts_intrinsics_or_matrix_and_float32():
    rng = np.random.default_rng(3)
    X, x, R, t = scene(30, rng)
    a = vision.pnp_fiore(X, x, vision.Intrinsics(800.0, 790.0, 320.5, 240.5))
    b = vision.pnp_fiore(X.astype(np.float32), x.astype(np.float32), K)
    np.testing.assert_allclose(a.R, R, atol=1e-9)
    np.testing.assert_allclose(b.R, R, atol=1e-4)  # float32 input: rounded points


@pytest.mark.parametrize("sigma", [0.5, 1.0, 2.0])
@pytest.mark.parametrize("planar", [False, True])
def test_noise_against_opencv_iterative(sigma, planar):
    # A box of side 2 seen from 4 (a 0.25 m part from 0.5 m): the linear estimate's error
    # relative to the maximum-likelihood one grows as the field of view narrows.
    rng = np.random.default_rng(int(sigma * 10) + 100 * planar)
    fiore, refined, iterative = [], [], []
    for _ in range(60):
        X, x, R, _ = scene(50, rng, planar=planar, noise_px=sigma, distance=4.0)
        p = vision.pnp_fiore(X, x, K)
        r = vision.refine_pose(X, x, K, p)
        Ri, _ = opencv_pose(X, x, cv2.SOLVEPNP_ITERATIVE)
        fiore.append(vision.rotation_error_deg(p.R, R))
        refined.append(vision.rotation_error_deg(r.R, R))
        iterative.append(vision.rotation_error_deg(Ri, R))
    f, r, i = np.mean(fiore), np.mean(refined), np.mean(iterative)
    assert abs(r - i) <= 0.05 * i, (r, i)
    assert f <= 4.0 * i, (f, i)
    assert f > r  # the linear estimate is not the maximum-likelihood one


def test_refinement_reaches_the_same_minimum_as_opencv():
    rng = np.random.default_rng(8)
    X, x, _, _ = scene(80, rng, noise_px=1.0)
    r = vision.refine_pose(X, x, K, vision.pnp_fiore(X, x, K))
    Ri, ti = opencv_pose(X, x, cv2.SOLVEPNP_ITERATIVE)
    assert r.converged
    assert vision.rotation_error_deg(r.R, Ri) < 1e-5
    np.testing.assert_allclose(r.t, ti, atol=1e-6 * np.linalg.norm(ti))
    e = vision.reprojection_error(X, x, K, r.pose)
    assert r.rms_px == pytest.approx(np.sqrt(np.mean(e**2)), rel=1e-9)


def test_refinement_from_a_distant_start():
    rng = np.random.default_rng(9)
    X, x, R, t = scene(40, rng, distance=3.0)
    start = vision.Pose(Rotation.from_rotvec([0.1, -0.05, 0.08]).as_matrix() @ R, t + [0.1, -0.1, 0.3])
    r = vision.refine_pose(X, x, K, start)
    assert vision.rotation_error_deg(r.R, R) < 1e-7
    assert r.rms_px < 1e-6


@pytest.mark.parametrize("seed", range(6))
def test_ransac_with_30_percent_outliers(seed):
    rng = np.random.default_rng(50 + seed)
    n = 400
    X, x, R, t = scene(n, rng, noise_px=1.0, distance=4.0)
    bad = rng.choice(n, int(0.3 * n), replace=False)
    x[bad] = rng.uniform([0, 0], [640, 480], (len(bad), 2))
    r = vision.pnp_ransac(X, x, K, threshold_px=3.0, seed=seed)
    assert vision.rotation_error_deg(r.R, R) < 0.2
    assert np.linalg.norm(r.pose.center - (-R.T @ t)) < 0.01 * np.linalg.norm(t)
    inl = set(r.inliers.tolist())
    assert len(inl & set(bad.tolist())) <= 0.02 * n  # a random point may fall near its true place
    assert len(inl) >= 0.65 * n
    again = vision.pnp_ransac(X, x, K, threshold_px=3.0, seed=seed)
    np.testing.assert_array_equal(again.inliers, r.inliers)  # seeded: reproducible


def test_ransac_on_a_coplanar_model():
    rng = np.random.default_rng(4)
    X, x, R, _ = scene(200, rng, planar=True, noise_px=0.5, distance=4.0)
    bad = rng.choice(200, 60, replace=False)
    x[bad] += rng.uniform(20, 80, (60, 2))
    r = vision.pnp_ransac(X, x, K, threshold_px=2.0, seed=1)
    assert vision.rotation_error_deg(r.R, R) < 0.2
    assert not set(r.inliers.tolist()) & set(bad.tolist())


def test_project_matches_opencv():
    rng = np.random.default_rng(5)
    X, _, R, t = scene(25, rng)
    uv = vision.project(X, K, (R, t))
    ref, _ = cv2.projectPoints(X, cv2.Rodrigues(R)[0], t, K, None)
    np.testing.assert_allclose(uv, ref.reshape(-1, 2), atol=1e-9)
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = R, t
    np.testing.assert_allclose(vision.project(X, K, T), uv, atol=1e-12)
    behind = vision.project(np.array([[0.0, 0.0, -100.0]]), K, vision.Pose(np.eye(3), np.zeros(3)))
    assert np.isnan(behind).all()


def test_pose_object():
    R = Rotation.from_rotvec([0.3, -0.2, 0.5]).as_matrix()
    p = vision.Pose(R, [1.0, 2.0, 3.0])
    np.testing.assert_allclose(p.center, -R.T @ [1, 2, 3])
    q = p.inverse()
    np.testing.assert_allclose(q.matrix @ p.matrix, np.eye(4), atol=1e-12)
    assert "Pose(" in repr(p)
    with pytest.raises(rvc.InvalidInputError, match="not a rotation"):
        vision.Pose(2 * np.eye(3), np.zeros(3))


def test_align_similarity():
    rng = np.random.default_rng(6)
    src = rng.normal(size=(20, 3))
    R = Rotation.random(random_state=1).as_matrix()
    dst = 0.7 * src @ R.T + [1, 2, 3]
    s = vision.align_similarity(src, dst)
    assert s.scale == pytest.approx(0.7, rel=1e-12)
    np.testing.assert_allclose(s.R, R, atol=1e-12)
    np.testing.assert_allclose(s.apply(src), dst, atol=1e-12)
    rigid = vision.align_similarity(src, src @ R.T, scale=False)
    assert rigid.scale == 1.0


@pytest.mark.parametrize(
    "args, match",
    [
        ((np.zeros((3, 3)), np.zeros((3, 2))), "at least 4"),
        ((np.random.default_rng(0).normal(size=(5, 3)), np.zeros((5, 2))), "not coplanar"),
        ((np.outer(np.arange(8.0), [1, 2, 3]), np.zeros((8, 2))), "collinear"),
        ((np.ones((6, 3)) * [[1], [2], [3], [4], [5], [np.nan]], np.zeros((6, 2))), "not finite"),
        ((np.zeros((6, 2)), np.zeros((6, 2))), r"shape \(N, 3\)"),
        ((np.zeros((6, 3)), np.zeros((7, 2))), "rows"),
    ],
)
def test_fiore_bad_input(args, match):
    with pytest.raises(rvc.InvalidInputError, match=match):
        vision.pnp_fiore(*args, K)


def test_bad_intrinsics_and_options():
    rng = np.random.default_rng(7)
    X, x, _, _ = scene(20, rng)
    skew = K.copy()
    skew[0, 1] = 1.0
    with pytest.raises(rvc.InvalidInputError, match="no skew"):
        vision.pnp_fiore(X, x, skew)
    with pytest.raises(rvc.InvalidInputError, match="3 x 3"):
        vision.pnp_fiore(X, x, np.eye(2))
    with pytest.raises(rvc.InvalidInputError, match="fx"):
        vision.pnp_fiore(X, x, vision.Intrinsics(-1, 1, 0, 0))
    with pytest.raises(rvc.InvalidInputError, match="threshold_px"):
        vision.pnp_ransac(X, x, K, threshold_px=0)
    with pytest.raises(rvc.InvalidInputError, match="solver"):
        vision.pnp_ransac(X, x, K, solver="p3p")
    with pytest.raises(rvc.InvalidInputError, match="at least"):
        vision.pnp_ransac(X[:5], x[:5], K)
    with pytest.raises(rvc.InvalidInputError, match="behind"):
        vision.refine_pose(X, x, K, vision.Pose(np.eye(3), [0, 0, -50]))
    with pytest.raises(rvc.InvalidInputError, match="4 x 4"):
        vision.project(X, K, np.eye(3))


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(n=st.integers(0, 12), data=st.data())
def test_fuzz_never_crashes(n, data):
    X = np.array(data.draw(st.lists(st.tuples(finite, finite, finite), min_size=n, max_size=n)), float).reshape(-1, 3)
    x = np.array(data.draw(st.lists(st.tuples(finite, finite), min_size=n, max_size=n)), float).reshape(-1, 2)
    if n and data.draw(st.booleans()):
        X[data.draw(st.integers(0, n - 1)), 0] = data.draw(st.sampled_from([np.nan, np.inf, -np.inf]))
    for f in (lambda: vision.pnp_fiore(X, x, K), lambda: vision.pnp_ransac(X, x, K, seed=1)):
        try:
            p = f()
        except rvc.InvalidInputError:
            continue
        R = p.R
        assert np.isfinite(R).all() and np.allclose(R.T @ R, np.eye(3), atol=1e-9)


@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), n=st.integers(6, 60), planar=st.booleans())
def test_fuzz_exact_recovery(seed, n, planar):
    rng = np.random.default_rng(seed)
    X, x, R, t = scene(n, rng, planar=planar, distance=float(rng.uniform(3, 20)))
    p = vision.pnp_fiore(X, x, K)
    # Exact up to rounding amplified by the conditioning of the depth system: a median of
    # 1e-11 degrees over 3,000 such draws, the worst 2.4e-7 (six points, nearly degenerate).
    assert vision.rotation_error_deg(p.R, R) < 1e-5


def test_pose_arguments_are_checked():
    with pytest.raises(rvc.InvalidInputError, match="3 x 3"):
        vision.Pose(np.eye(2), [0, 0, 1])
    with pytest.raises(rvc.InvalidInputError, match="3 values"):
        vision.Pose(np.eye(3), [0, 1])
    T = np.eye(4)
    T[3, 0] = 1.0
    with pytest.raises(rvc.InvalidInputError, match=r"\[0, 0, 0, 1\]"):
        vision.project(np.zeros((1, 3)), K, T)
    with pytest.raises(rvc.InvalidInputError, match="coincide"):
        vision.align_similarity(np.ones((4, 3)), np.random.default_rng(0).normal(size=(4, 3)))
    with pytest.raises(rvc.InvalidInputError, match="not finite"):
        vision.coplanar(np.array([[0, 0, np.nan]] * 5))

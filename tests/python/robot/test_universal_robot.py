"""The UR arms' kinematics against an independent numpy DH product, finite differences and FK."""

import numpy as np
import pytest
import rvc
from rvc import robot, traj

# d1, a2, a3, d4, d5, d6 from Universal Robots' "DH parameters for calculations of kinematics
# and dynamics" (typed in here, independently of the library's table).
UR_DH = {
    "UR3": (0.1519, -0.24365, -0.21325, 0.11235, 0.08535, 0.0819),
    "UR5": (0.089159, -0.425, -0.39225, 0.10915, 0.09465, 0.0823),
    "UR10": (0.1273, -0.612, -0.5723, 0.163941, 0.1157, 0.0922),
    "UR3e": (0.15185, -0.24355, -0.2132, 0.13105, 0.08535, 0.0921),
    "UR5e": (0.1625, -0.425, -0.3922, 0.1333, 0.0997, 0.0996),
    "UR10e": (0.1807, -0.6127, -0.57155, 0.17415, 0.11985, 0.11655),
    "UR16e": (0.1807, -0.4784, -0.36, 0.17415, 0.11985, 0.11655),
}
MODELS = list(UR_DH)


def dh_table(model):
    d1, a2, a3, d4, d5, d6 = UR_DH[model]
    return [
        (0.0, np.pi / 2, d1),
        (a2, 0.0, 0.0),
        (a3, 0.0, 0.0),
        (0.0, np.pi / 2, d4),
        (0.0, -np.pi / 2, d5),
        (0.0, 0.0, d6),
    ]


def dh_fk(q, tool=None, model="UR5"):
    """Standard DH product Rz(q) Tz(d) Tx(a) Rx(alpha), written independently."""
    tool = np.eye(4) if tool is None else tool
    T = np.eye(4)
    for (a, alpha, d), th in zip(dh_table(model), q):
        Rz = np.array([[np.cos(th), -np.sin(th), 0, 0], [np.sin(th), np.cos(th), 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
        Tz = np.eye(4)
        Tz[2, 3] = d
        Tx = np.eye(4)
        Tx[0, 3] = a
        Rx = np.array(
            [[1, 0, 0, 0], [0, np.cos(alpha), -np.sin(alpha), 0], [0, np.sin(alpha), np.cos(alpha), 0], [0, 0, 0, 1]]
        )
        T = T @ Rz @ Tz @ Tx @ Rx
    return T @ tool


def rot_err(A, B):
    R = A[:3, :3].T @ B[:3, :3]
    s = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    return np.arctan2(np.linalg.norm(s) / 2, (np.trace(R) - 1) / 2)


TOOL = np.eye(4)
TOOL[:3, 3] = [0.0, 0.0, 0.15]


def test_presets_are_the_models():
    assert robot.ur_models() == MODELS
    for name in MODELS:
        r = getattr(robot, name)()
        assert isinstance(r, robot.UniversalRobot) and isinstance(r, robot.SerialRobot)
        assert r.model == name and r.name == name and repr(r) == f"{name}(dof=6)"
        assert robot.preset(name.lower()).model == name
        np.testing.assert_allclose(r.dh[:, :3], dh_table(name), atol=0)
        assert np.all(r.dh[:, 3] == 0)
    with pytest.raises(rvc.InvalidInputError, match="ur7"):
        robot.preset("ur7")
    with pytest.raises(rvc.InvalidInputError, match="UR3, UR5"):
        robot.UniversalRobot("UR7")
    # Joint speeds: the UR10's base and shoulder 120 deg/s, the UR3e's wrists 360 deg/s.
    np.testing.assert_allclose(robot.UR10().velocity_limits, np.radians([120, 120, 180, 180, 180, 180]))
    np.testing.assert_allclose(robot.UR3e().velocity_limits, np.radians([180, 180, 180, 360, 360, 360]))


@pytest.mark.parametrize("model", MODELS)
def test_fk_matches_independent_dh_product_and_kdl(model):
    rng = np.random.default_rng(0)
    r = getattr(robot, model)(tool=TOOL)
    Q = rng.uniform(-2 * np.pi, 2 * np.pi, (500, 6))
    T = r.fk(Q)
    assert T.shape == (500, 4, 4)
    for q, Tq in zip(Q[:100], T[:100]):
        np.testing.assert_allclose(Tq, dh_fk(q, TOOL, model), atol=1e-12)
        np.testing.assert_allclose(r.fk_kdl(q), Tq, atol=1e-12)
    np.testing.assert_allclose(r.fk(Q[0]), T[0], atol=0)


@pytest.mark.parametrize("model", MODELS)
def test_ik_round_trip_on_10000_configurations(model):
    rng = np.random.default_rng(1)
    base = np.eye(4)
    base[:3, :3] = rvc.geometry.rot_z(0.7)
    base[:3, 3] = [0.3, -0.2, 0.8]
    r = getattr(robot, model)(TOOL, base=base)
    Q = rng.uniform(-np.pi, np.pi, (10_000, 6))
    T = r.fk(Q)
    found = r.ik_batch(T)
    sols, counts = found.solutions, found.counts
    assert np.all(counts >= 1) and np.all(counts <= 8)
    valid = ~np.isnan(sols[..., 0])
    assert np.array_equal(valid.sum(axis=1), counts)
    F = r.fk(sols[valid])  # every branch of every pose
    Tk = np.repeat(T, counts, axis=0)
    assert np.max(np.linalg.norm(F[:, :3, 3] - Tk[:, :3, 3], axis=1)) < 1e-10
    assert max(rot_err(f, t) for f, t in zip(F[::7], Tk[::7])) < 1e-10
    assert np.max(np.abs(F[:, :3, :3] - Tk[:, :3, :3])) < 1e-10
    d = np.abs(np.remainder(sols - Q[:, None, :] + np.pi, 2 * np.pi) - np.pi).max(axis=2)
    assert np.all(np.nanmin(d, axis=1) < 1e-6)  # the generating configuration is among the solutions


def test_ik_nearest_and_single_call():
    r = robot.UR5(tool=TOOL)
    q = np.array([0.3, -1.2, 1.4, -0.5, 1.2, 0.4])
    T = r.fk(q)
    S = r.ik(T)
    assert S.shape[1] == 6 and 1 <= len(S) <= 8
    np.testing.assert_allclose(r.ik_nearest(T, q + 0.01), q, atol=1e-9)
    # a joint limit that excludes q1 near 0.3 removes those branches
    lim = np.tile([-2 * np.pi, 2 * np.pi], (6, 1))
    lim[0] = [-np.pi, 0.0]
    S2 = robot.UR5(tool=TOOL, joint_limits=lim).ik(T)
    assert np.all(S2[:, 0] <= 0.0) and len(S2) < len(S)


def test_numeric_ik_solve_rate():
    rng = np.random.default_rng(2)
    r = robot.UR5()
    ok = 0
    n = 200
    for i in range(n):
        T = r.fk(rng.uniform(-np.pi, np.pi, 6))
        found = r.ik_numeric(T, rng.uniform(-np.pi, np.pi, 6), seed=i)
        q, success = found.q, found.success
        if success:
            ok += 1
            F = r.fk(q)
            assert np.linalg.norm(F[:3, 3] - T[:3, 3]) < 1e-9 and rot_err(F, T) < 1e-9
            assert np.all(np.abs(q) <= 2 * np.pi)
    assert ok >= 0.99 * n


def test_jacobian_matches_finite_differences():
    rng = np.random.default_rng(3)
    r = robot.UR5(tool=TOOL)
    for q in rng.uniform(-np.pi, np.pi, (30, 6)):
        J = r.jacobian(q)
        h = 1e-6
        for i in range(6):
            e = np.zeros(6)
            e[i] = h
            Tp, Tm, T = dh_fk(q + e, TOOL), dh_fk(q - e, TOOL), dh_fk(q, TOOL)
            v = (Tp[:3, 3] - Tm[:3, 3]) / (2 * h)
            W = (Tp[:3, :3] - Tm[:3, :3]) / (2 * h) @ T[:3, :3].T
            np.testing.assert_allclose(J[:3, i], v, atol=1e-7)
            np.testing.assert_allclose(J[3:, i], [W[2, 1], W[0, 2], W[1, 0]], atol=1e-7)
    assert r.manipulability(q) == pytest.approx(np.sqrt(np.linalg.det(J @ J.T)), rel=1e-9)


@pytest.mark.parametrize(
    "q",
    [
        [0.3, -1.0, 0.0, 0.5, 0.0, 0.7],  # elbow straight, wrist singular
        [0.0, -np.pi / 2, 0.0, -np.pi / 2, 0.0, 0.0],  # upright
        [1.0, -0.5, 2.0, 0.3, 0.0, -1.0],
    ],
)  # wrist singular
def test_singular_configurations_give_finite_correct_output(q):
    r = robot.UR5()
    T = r.fk(q)
    assert np.all(np.isfinite(r.jacobian(q)))
    S = r.ik(T, q6_free=q[5])
    assert np.all(np.isfinite(S))
    for s in S:
        F = r.fk(s)
        assert np.linalg.norm(F[:3, 3] - T[:3, 3]) < 1e-9 and rot_err(F, T) < 1e-9
    assert r.manipulability(q) < 1e-6 or q[4] != 0.0


def test_unreachable_and_bad_input():
    r = robot.UR5()
    T = np.eye(4)
    T[:3, 3] = [2.0, 0.0, 0.3]
    with pytest.raises(rvc.UnreachablePoseError, match=r"m outside the elbow's reach"):
        r.ik(T)
    T[:3, 3] = [0.0, 0.0, 0.5]
    with pytest.raises(rvc.UnreachablePoseError, match="inside the cylinder"):
        r.ik(T)
    found = r.ik_batch(np.stack([T, r.fk(np.zeros(6))]))
    _, counts = found.solutions, found.counts
    assert counts[0] == 0 and counts[1] > 0
    with pytest.raises(rvc.InvalidInputError, match=r"shape \(6,\) or \(N, 6\)"):
        r.fk(np.zeros(5))
    with pytest.raises(rvc.InvalidInputError, match="not finite"):
        r.fk([0, 0, np.nan, 0, 0, 0])
    with pytest.raises(rvc.InvalidInputError, match="not a rotation"):
        r.ik(np.diag([2.0, 1.0, 1.0, 1.0]))
    with pytest.raises(rvc.InvalidInputError, match="joint_limits"):
        robot.UR5(joint_limits=np.zeros((6, 3)))
    with pytest.raises(rvc.InvalidInputError, match="lower < upper"):
        robot.UR5(joint_limits=np.zeros((6, 2)))


DOWN = np.diag([1.0, -1.0, -1.0])


def test_joint_trajectory_keeps_one_branch_on_a_line_and_an_arc():
    r = robot.UR5()
    path = traj.compose(
        [
            traj.line([0.45, -0.15, 0.3], [0.45, 0.15, 0.3]),
            traj.arc(center=[0.45, 0.15, 0.2], start=[0.45, 0.15, 0.3], normal=[1, 0, 0], angle=1.0),
        ]
    )
    ct = traj.cartesian(path, traj.trapezoidal(0.0, path.length, amax=0.5, vmax=0.1), orientation=DOWN)
    t = np.linspace(ct.t0, ct.t1, 200)
    q_start = r.ik_nearest(
        np.block([[DOWN, np.array([[0.45], [-0.15], [0.3]])], [np.zeros((1, 3)), 1]]),
        np.array([0.0, -1.5, 1.5, -1.5, -1.5, 0.0]),
    )
    res = robot.joint_trajectory(r, ct, t, q_start)
    s = ct.sample(t)
    F = r.fk(res.trajectory(t))
    np.testing.assert_allclose(F[:, :3, 3], s.p, atol=1e-9)  # tracks the path at the samples
    poses = [np.block([[s.R[k], s.p[k][:, None]], [np.zeros((1, 3)), 1]]) for k in range(len(t))]
    assert max(rot_err(F[k], poses[k]) for k in range(len(t))) < 1e-9
    assert np.all(np.abs(np.diff(res.q, axis=0)) < 0.1)  # continuous, no branch switch
    assert np.ptp(np.sign(np.sin(res.q[:, 4]))) == 0 and np.ptp(np.sign(res.q[:, 2])) == 0
    assert np.all(res.manipulability > 0) and res.min_singular_value.shape == (200,)
    np.testing.assert_allclose(res.trajectory(t, 1), res.qd, atol=1e-12)
    with pytest.raises(rvc.InfeasibleTrajectoryError, match=r"joint \d needs .* above qd_max=0.01"):
        robot.joint_trajectory(r, ct, t, q_start, qd_max=0.01)


def test_joint_path_follows_the_cartesian_path_in_arc_length_and_can_be_timed():
    r = robot.UR5()
    path = traj.line([0.45, -0.15, 0.3], [0.40, 0.15, 0.25])
    q_start = r.ik_nearest(
        np.block([[DOWN, np.array([[0.45], [-0.15], [0.3]])], [np.zeros((1, 3)), 1]]),
        np.array([0.0, -1.5, 1.5, -1.5, -1.5, 0.0]),
    )
    q_path, res = robot.joint_path(r, path, q_start, orientation=DOWN, spacing=0.01)
    assert q_path.t0 == 0.0 and q_path.t1 == pytest.approx(path.length)
    s = np.linspace(0.0, path.length, 997)  # between the samples too
    F = r.fk(q_path(s))
    np.testing.assert_allclose(F[:, :3, 3], path.evaluate(s, up_to=0)[0], atol=2e-6)
    np.testing.assert_allclose(q_path(res.t), res.q, atol=1e-12)  # through the IK samples
    # dq/ds of the clamped ends is the Jacobian's: J dq/ds = [dp/ds; 0] (constant orientation)
    for k in (0, -1):
        twist = r.jacobian(res.q[k]) @ q_path(res.t[k], 1)
        np.testing.assert_allclose(twist, [*path.evaluate(res.t[k], up_to=1)[1], 0, 0, 0], atol=1e-9)
    tr = traj.time_optimal(q_path, vmax=np.full(6, 1.0), amax=np.full(6, 2.0))
    np.testing.assert_allclose(r.fk(tr(tr.t1))[:3, 3], [0.40, 0.15, 0.25], atol=1e-9)
    with pytest.raises(rvc.InvalidInputError, match="spacing"):
        robot.joint_path(r, path, q_start, orientation=DOWN, spacing=0.0)


# --- targets that are not poses, and extreme free angles ---

SINGULAR_Q = np.array([0.3, -1.0, 1.2, -0.4, 0.0, 0.7])  # q5 = 0: the wrist is singular


NOT_ROTATIONS = [np.diag([2.0, 2.0, 2.0]), np.array([[1.0, 0.3, 0], [0, 1.0, 0], [0, 0, 1.0]]), np.diag([1, 1, -1.0])]


@pytest.mark.parametrize("M", NOT_ROTATIONS)
@pytest.mark.parametrize("solver", ["ik", "ik_nearest", "ik_numeric", "ik_batch"])
def test_every_ik_refuses_a_block_that_is_not_a_rotation(solver, M):
    ur5 = robot.UR5()
    q = np.array([0.1, -1.2, 1.4, -0.6, 1.1, 0.3])
    T = ur5.fk(q)
    T[:3, :3] = T[:3, :3] @ M
    call = {
        "ik": lambda: ur5.ik(T),
        "ik_nearest": lambda: ur5.ik_nearest(T, q),
        "ik_numeric": lambda: ur5.ik_numeric(T, q),
        "ik_batch": lambda: ur5.ik_batch(T[None]),
    }[solver]
    with pytest.raises(rvc.InvalidInputError, match="not a rotation"):
        call()


@pytest.mark.parametrize("q6_free", [1e300, -1e300, 1e17, 7.0, -3.0])
def test_free_wrist_angle_of_any_magnitude_gives_solutions_that_reach(q6_free):
    ur5 = robot.UR5()
    T = ur5.fk(SINGULAR_Q)
    sols = ur5.ik(T, q6_free=q6_free)
    assert len(sols) >= 1
    for s in sols:
        np.testing.assert_allclose(ur5.fk(s), T, atol=1e-9)
    # the free angle is the requested one up to whole turns
    free = [s[5] for s in sols if abs(np.sin(s[4])) < 1e-12]
    assert free
    if abs(q6_free) < 1e6:
        for q6 in free:
            assert abs(np.remainder(q6 - q6_free + np.pi, 2 * np.pi) - np.pi) < 1e-12

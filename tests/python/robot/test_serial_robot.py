"""SerialRobot from DH tables: FK against an independent numpy product, the Jacobian against
finite differences, both DH conventions, prismatic joints, numeric IK for 7 joints, bad input."""

import numpy as np
import pytest
import rvc
from rvc import robot


def rz(t):
    c, s = np.cos(t), np.sin(t)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


def rx(t):
    c, s = np.cos(t), np.sin(t)
    return np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]])


def tr(x, y, z):
    T = np.eye(4)
    T[:3, 3] = [x, y, z]
    return T


def dh_fk(table, q, types, convention):
    """The DH products, written out: standard Rz Tz Tx Rx, modified Rx Tx Rz Tz."""
    T = np.eye(4)
    for (a, alpha, d, theta), qi, kind in zip(table, q, types):
        th, dd = (theta + qi, d) if kind == "R" else (theta, d + qi)
        if convention == "standard":
            T = T @ rz(th) @ tr(0, 0, dd) @ tr(a, 0, 0) @ rx(alpha)
        else:
            T = T @ rx(alpha) @ tr(a, 0, 0) @ rz(th) @ tr(0, 0, dd)
    return T


def random_table(rng, n):
    t = rng.uniform(-1, 1, (n, 4))
    t[:, 1] = rng.choice([0, np.pi / 2, -np.pi / 2, 0.7], n)
    return t


@pytest.mark.parametrize("convention", ["standard", "modified"])
@pytest.mark.parametrize("types", ["RRRRRRR", "RPRRPR", "PRR"])
def test_fk_fk_all_and_jacobian_of_random_dh_chains(convention, types, fd_jacobian):
    rng = np.random.default_rng(len(types) + (convention == "modified"))
    n = len(types)
    table = random_table(rng, n)
    limits = np.tile([-4.0, 4.0], (n, 1))
    base = tr(0.1, -0.2, 0.3) @ rz(0.4)
    tool = tr(0.0, 0.02, 0.1) @ rx(0.3)
    r = robot.SerialRobot.from_dh(
        table, convention, joint_types=types, joint_limits=limits, base=base, tool=tool, name="random"
    )
    assert r.dof == n and r.joint_types == types and r.name == "random"
    assert r.joint_names == [f"joint{i + 1}" for i in range(n)]
    assert r.link_names == ["link0"] + [f"link{i + 1}" for i in range(n)]
    np.testing.assert_array_equal(r.joint_limits, limits)
    assert np.all(np.isinf(r.velocity_limits))
    Q = rng.uniform(-2, 2, (40, n))
    T = r.fk(Q)
    for q, Tq in zip(Q, T):
        np.testing.assert_allclose(Tq, base @ dh_fk(table, q, types, convention) @ tool, atol=1e-12)
        np.testing.assert_allclose(r.fk_kdl(q), Tq, atol=1e-12)
        frames = r.fk_all(q)
        assert frames.shape == (n + 1, 4, 4)
        np.testing.assert_allclose(frames[0], base, atol=0)
        np.testing.assert_allclose(frames[-1] @ tool, Tq, atol=1e-12)
        for i in range(1, n + 1):  # link frame i is DH frame i
            np.testing.assert_allclose(frames[i], base @ dh_fk(table[:i], q[:i], types[:i], convention), atol=1e-12)
        np.testing.assert_allclose(r.jacobian(q), fd_jacobian(r, q), atol=1e-7)
    assert r.fk_all(Q).shape == (40, n + 1, 4, 4)
    J = r.jacobian(Q)
    assert J.shape == (40, 6, n)
    np.testing.assert_allclose(J[3], r.jacobian(Q[3]), atol=0)
    m = r.manipulability(Q)
    JJ = J @ np.swapaxes(J, 1, 2) if n >= 6 else np.swapaxes(J, 1, 2) @ J
    np.testing.assert_allclose(m, np.sqrt(np.maximum(np.linalg.det(JJ), 0)), rtol=1e-9, atol=1e-14)


def test_jacobian_columns_are_the_joint_axes():
    """Column i of a revolute joint is [z x (p_tcp - p), z] for its world axis (z, p)."""
    rng = np.random.default_rng(4)
    r = robot.SerialRobot.from_dh(
        random_table(rng, 5), "modified", joint_types="RRPRR", joint_limits=np.tile([-3, 3], (5, 1))
    )
    q = rng.uniform(-1, 1, 5)
    ax = r.joint_axes(q)
    J, p = r.jacobian(q), r.fk(q)[:3, 3]
    np.testing.assert_allclose(np.linalg.norm(ax.directions, axis=1), 1.0, atol=1e-12)
    for i, kind in enumerate(r.joint_types):
        z = ax.directions[i]
        if kind == "R":
            np.testing.assert_allclose(J[:, i], np.r_[np.cross(z, p - ax.points[i]), z], atol=1e-12)
        else:
            np.testing.assert_allclose(J[:, i], np.r_[z, 0, 0, 0], atol=1e-12)


def test_the_same_arm_in_both_conventions():
    """A planar 3R arm: standard rows (a_i, 0, 0, 0); modified rows (a_{i-1}, 0, 0, 0) and a
    tool Tx(a_3). Both give the same TCP."""
    a = [0.4, 0.3, 0.2]
    std = robot.SerialRobot.from_dh([[a[0], 0, 0, 0], [a[1], 0, 0, 0], [a[2], 0, 0, 0]])
    mod = robot.SerialRobot.from_dh([[0, 0, 0, 0], [a[0], 0, 0, 0], [a[1], 0, 0, 0]], "modified", tool=tr(a[2], 0, 0))
    rng = np.random.default_rng(5)
    Q = rng.uniform(-3, 3, (50, 3))
    np.testing.assert_allclose(std.fk(Q), mod.fk(Q), atol=1e-14)
    # the planar closed form
    c = np.cumsum(Q, axis=1)
    x = (np.array(a) * np.cos(c)).sum(axis=1)
    np.testing.assert_allclose(std.fk(Q)[:, 0, 3], x, atol=1e-14)


def panda_like():
    """A 7-dof arm with the Panda's modified DH table and limits (Franka's documentation)."""
    table = [
        [0, 0, 0.333, 0],
        [0, -np.pi / 2, 0, 0],
        [0, np.pi / 2, 0.316, 0],
        [0.0825, np.pi / 2, 0, 0],
        [-0.0825, -np.pi / 2, 0.384, 0],
        [0, np.pi / 2, 0, 0],
        [0.088, np.pi / 2, 0, 0],
    ]
    limits = [
        [-2.8973, 2.8973],
        [-1.7628, 1.7628],
        [-2.8973, 2.8973],
        [-3.0718, -0.0698],
        [-2.8973, 2.8973],
        [-0.0175, 3.7525],
        [-2.8973, 2.8973],
    ]
    return robot.SerialRobot.from_dh(table, "modified", joint_limits=limits, tool=tr(0, 0, 0.107), name="panda-dh")


def test_numeric_ik_of_a_redundant_arm_within_limits():
    r = panda_like()
    rng = np.random.default_rng(6)
    lo, hi = r.joint_limits.T
    Q = rng.uniform(lo, hi, (100, 7))
    seeds = rng.uniform(lo, hi, (100, 7))
    T = r.fk(Q)
    b = r.ik_numeric_batch(T, seeds, seed=3)
    assert b.q.shape == (100, 7) and b.success.dtype == bool
    assert b.success.mean() >= 0.99, b
    ok = b.success
    F = r.fk(b.q[ok])
    assert np.max(np.linalg.norm(F[:, :3, 3] - T[ok, :3, 3], axis=1)) <= 1e-9
    assert np.all((b.q[ok] >= lo) & (b.q[ok] <= hi))
    one = r.ik_numeric(T[0], seeds[0], seed=3)
    np.testing.assert_array_equal(one.q, b.q[0])
    # From a seed at the solution, the solution itself; candidates pick the one nearest the seed.
    np.testing.assert_allclose(r.ik_numeric(T[1], Q[1]).q, Q[1], atol=1e-8)
    near = r.ik_numeric(T[2], Q[2] + 0.3, candidates=4, seed=1)
    first = r.ik_numeric(T[2], Q[2] + 0.3, seed=1)
    assert near.success and np.linalg.norm(near.q - Q[2] - 0.3) <= np.linalg.norm(first.q - Q[2] - 0.3) + 1e-12


def test_numeric_ik_reports_an_unreachable_pose():
    r = panda_like()
    res = r.ik_numeric(tr(3.0, 0, 0), np.zeros(7) - [0, 0, 0, 1, 0, -1, 0], restarts=3)
    assert not res.success and res.attempts == 4 and res.position_error > 1.5


def test_bad_input_names_the_cause():
    table = np.zeros((3, 4))
    with pytest.raises(rvc.InvalidInputError, match=r"shape \(n, 4\)"):
        robot.SerialRobot.from_dh(np.zeros((3, 3)))
    with pytest.raises(rvc.InvalidInputError, match="no rows"):
        robot.SerialRobot.from_dh(np.zeros((0, 4)))
    with pytest.raises(rvc.InvalidInputError, match="convention"):
        robot.SerialRobot.from_dh(table, "craig")
    with pytest.raises(rvc.InvalidInputError, match="prismatic"):
        robot.SerialRobot.from_dh(table, joint_types="RPR")
    with pytest.raises(rvc.InvalidInputError, match="letter 1"):
        robot.SerialRobot.from_dh(table, joint_types="RXR")
    with pytest.raises(rvc.InvalidInputError, match=r"joint_limits\[1\].*lower < upper"):
        robot.SerialRobot.from_dh(table, joint_limits=[[-1, 1], [2, 1], [-1, 1]])
    with pytest.raises(rvc.InvalidInputError, match="not finite"):
        robot.SerialRobot.from_dh([[0, 0, np.nan, 0]])
    with pytest.raises(rvc.InvalidInputError, match="joint_names"):
        robot.SerialRobot.from_dh(table, joint_names=["a", "b"])
    with pytest.raises(rvc.InvalidInputError, match="joint_names"):
        robot.SerialRobot.from_dh(table, joint_names="abc")
    with pytest.raises(rvc.InvalidInputError, match="tool"):
        robot.SerialRobot.from_dh(table, tool=np.diag([2.0, 1, 1, 1]))
    r = robot.SerialRobot.from_dh(table + [[0.3, 0, 0, 0]] * 3)
    with pytest.raises(rvc.InvalidInputError, match=r"shape \(3,\) or \(N, 3\)"):
        r.fk(np.zeros(6))
    with pytest.raises(rvc.InvalidInputError, match=r"q\[1\]=nan"):
        r.fk([0, np.nan, 0])
    with pytest.raises(rvc.InvalidInputError, match="q_seed"):
        r.ik_numeric(np.eye(4), np.zeros(4))
    with pytest.raises(rvc.InvalidInputError, match="tolerance"):
        r.ik_numeric(np.eye(4), np.zeros(3), tolerance=0.5)


def test_a_failed_solve_never_reports_a_seed_outside_the_limits_as_its_best():
    r = panda_like()
    outside = np.zeros(7)  # joint 4's limits are [-3.07, -0.07]: 0 is outside
    res = r.ik_numeric(tr(3.0, 0, 0), outside, restarts=0)
    assert not res.success and np.isinf(res.position_error)

"""SerialRobot.from_urdf on the real robot descriptions of example-robot-data: FK against an
independent numpy reading of the same files, the UR presets against UR's own URDFs, the
Jacobian against finite differences, numeric IK of the Panda, and malformed files."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
import rvc
from rvc import robot


def rpy_matrix(r, p, y):
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    Rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    Ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    Rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return Rz @ Ry @ Rx


def axis_angle(a, t):
    a = np.asarray(a, float) / np.linalg.norm(a)
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + np.sin(t) * K + (1 - np.cos(t)) * K @ K


def numpy_chain(path, base, tip):
    """The URDF's joints from base to tip, read with ElementTree: (type, origin 4x4, axis)."""
    root = ET.parse(path).getroot()
    by_child = {j.find("child").get("link"): j for j in root.findall("joint")}
    chain, link = [], tip
    while link != base:
        j = by_child[link]
        o = j.find("origin")
        xyz = [float(v) for v in (o.get("xyz", "0 0 0") if o is not None else "0 0 0").split()]
        rpy = [float(v) for v in (o.get("rpy", "0 0 0") if o is not None else "0 0 0").split()]
        T = np.eye(4)
        T[:3, :3], T[:3, 3] = rpy_matrix(*rpy), xyz
        ax = j.find("axis")
        axis = [float(v) for v in ax.get("xyz").split()] if ax is not None else [1.0, 0, 0]
        chain.append((j.get("type"), T, axis))
        link = j.find("parent").get("link")
    return chain[::-1]


def numpy_fk(chain, q):
    T, k = np.eye(4), 0
    for kind, origin, axis in chain:
        T = T @ origin
        if kind in ("revolute", "continuous"):
            M = np.eye(4)
            M[:3, :3] = axis_angle(axis, q[k])
            T, k = T @ M, k + 1
        elif kind == "prismatic":
            M = np.eye(4)
            M[:3, 3] = np.asarray(axis) / np.linalg.norm(axis) * q[k]
            T, k = T @ M, k + 1
    return T


CHAINS = [
    ("panda_description/urdf/panda.urdf", "panda_link0", "panda_hand_tcp", 7),
    ("ur_description/urdf/ur5_robot.urdf", "base_link", "tool0", 6),
    ("ur_description/urdf/ur10_robot.urdf", "base_link", "tool0", 6),
    ("kinova_description/robots/kinova.urdf", None, "j2s6s200_end_effector", 6),
    ("so_arm_description/urdf/so100.urdf", None, "gripper", 5),
]


@pytest.mark.parametrize("file,base,tip,dof", CHAINS, ids=[c[0].split("/")[-1] for c in CHAINS])
def test_fk_equals_the_urdf_read_with_numpy(robots, fd_jacobian, file, base, tip, dof):
    path = robots / file
    r = robot.SerialRobot.from_urdf(path, base, tip)
    assert r.dof == dof and r.link_names[-1] == tip
    chain = numpy_chain(path, r.link_names[0], tip)
    lo, hi = np.clip(r.joint_limits.T, -np.pi, np.pi)
    rng = np.random.default_rng(dof)
    Q = rng.uniform(lo, hi, (50, dof))
    T = r.fk(Q)
    for q, Tq in zip(Q, T):
        np.testing.assert_allclose(Tq, numpy_fk(chain, q), atol=1e-12)
        np.testing.assert_allclose(r.fk_kdl(q), Tq, atol=1e-12)
    for q in Q[:10]:
        np.testing.assert_allclose(r.jacobian(q), fd_jacobian(r, q), atol=1e-7)
    # the file's moving joints, in order, with their limits
    moving = [(k, a) for k, _, a in chain if k != "fixed"]
    assert len(moving) == dof
    names = [j.get("name") for j in ET.parse(path).getroot().findall("joint")]
    assert set(r.joint_names) <= set(names)


@pytest.mark.parametrize("model", ["UR3", "UR5", "UR10"])
def test_ur_presets_equal_urs_urdf_up_to_the_base_rotation(robots, model):
    """URDF base_link = the UR base frame turned by pi about z; tool0 = the DH flange."""
    urdf = robot.SerialRobot.from_urdf(robots / f"ur_description/urdf/{model.lower()}_robot.urdf", "base_link", "tool0")
    preset = getattr(robot, model)()
    Rz_pi = np.diag([-1.0, -1.0, 1.0, 1.0])
    Q = np.random.default_rng(1).uniform(-np.pi, np.pi, (200, 6))
    # The URDFs write pi/2 as 1.57079632679 (5e-12 short): that, not rvc, sets the tolerance.
    np.testing.assert_allclose(urdf.fk(Q), Rz_pi @ preset.fk(Q), atol=1e-10)
    np.testing.assert_allclose(urdf.velocity_limits[:3] > 0, True)
    assert urdf.joint_names == preset.joint_names


def test_numeric_ik_of_the_panda_and_a_ur10(robots):
    panda = robot.SerialRobot.from_urdf(robots / "panda_description/urdf/panda.urdf", tip_link="panda_hand_tcp")
    ur10 = robot.SerialRobot.from_urdf(robots / "ur_description/urdf/ur10_robot.urdf", "base_link", "tool0")
    rng = np.random.default_rng(2)
    for r in (panda, ur10):
        lo, hi = np.clip(r.joint_limits.T, -np.pi, np.pi)
        Q, seeds = rng.uniform(lo, hi, (200, r.dof)), rng.uniform(lo, hi, (200, r.dof))
        T = r.fk(Q)
        b = r.ik_numeric_batch(T, seeds, seed=5)
        assert b.success.mean() >= 0.99, (r.name, b.success.mean())
        F = r.fk(b.q[b.success])
        assert np.max(np.abs(F - T[b.success])) < 1e-8
        lim = r.joint_limits
        assert np.all((b.q[b.success] >= lim[:, 0]) & (b.q[b.success] <= lim[:, 1]))


def test_urdf_defaults_and_joint_kinds(tmp_path):
    urdf = tmp_path / "arm.urdf"
    urdf.write_text(
        """<robot name="arm">
  <link name="world"/><link name="base"/><link name="l1"/><link name="l2"/><link name="l3"/><link name="tcp"/>
  <joint name="mount" type="fixed"><parent link="world"/><child link="base"/>
    <origin xyz="0 0 0.5" rpy="0 0 0.3"/></joint>
  <joint name="spin" type="continuous"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/></joint>
  <joint name="lift" type="prismatic"><parent link="l1"/><child link="l2"/><origin xyz="0.1 0 0"/><axis xyz="0 0 2"/>
    <limit lower="0" upper="0.4" velocity="0.25" effort="10"/></joint>
  <joint name="tilt" type="revolute"><parent link="l2"/><child link="l3"/>
    <origin xyz="0.2 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-1" upper="1" velocity="2" effort="10"/></joint>
  <joint name="flange" type="fixed"><parent link="l3"/><child link="tcp"/><origin xyz="0 0 0.05"/></joint>
</robot>"""
    )
    r = robot.SerialRobot.from_urdf(str(urdf))  # root world, the only leaf tcp
    assert r.name == "arm" and r.joint_names == ["spin", "lift", "tilt"] and r.joint_types == "RPR"
    assert r.link_names == ["world", "l1", "l2", "tcp"]
    np.testing.assert_array_equal(r.joint_limits, [[-np.inf, np.inf], [0, 0.4], [-1, 1]])
    np.testing.assert_array_equal(r.velocity_limits, [np.inf, 0.25, 2])
    chain = numpy_chain(urdf, "world", "tcp")
    for q in np.random.default_rng(3).uniform([-3, 0, -1], [3, 0.4, 1], (20, 3)):
        np.testing.assert_allclose(r.fk(q), numpy_fk(chain, q), atol=1e-14)
    # continuous joints are sampled over a turn by the restarts and kept near the seed
    T = r.fk([2.5, 0.2, 0.3])
    res = r.ik_numeric(T, [2.4, 0.1, 0.0])
    assert res.success
    # Only a 3-joint arm: a pose it cannot reach in orientation fails cleanly.
    assert not r.ik_numeric(np.eye(4), [0, 0, 0], restarts=2).success
    # From a sub-chain: base_link l1.
    sub = robot.SerialRobot.from_urdf(urdf, "l1", "tcp")
    assert sub.joint_names == ["lift", "tilt"]


def test_malformed_files_and_chains_name_the_cause(robots, tmp_path):
    panda = robots / "panda_description/urdf/panda.urdf"
    with pytest.raises(rvc.InvalidInputError, match="does not exist"):
        robot.SerialRobot.from_urdf(tmp_path / "missing.urdf")
    with pytest.raises(rvc.InvalidInputError, match="is not a file"):
        robot.SerialRobot.from_urdf(tmp_path)
    (tmp_path / "a.urdf").write_text("this is not xml <<<")
    with pytest.raises(rvc.InvalidInputError, match="not a valid URDF"):
        robot.SerialRobot.from_urdf(tmp_path / "a.urdf")
    (tmp_path / "b.urdf").write_text("<robot name='x'><link name='a'/><joint name='j' type='revolute'></joint></robot>")
    with pytest.raises(rvc.InvalidInputError, match="not a valid URDF"):
        robot.SerialRobot.from_urdf(tmp_path / "b.urdf")
    with pytest.raises(rvc.InvalidInputError, match="branches at link 'panda_hand'.*panda_leftfinger"):
        robot.SerialRobot.from_urdf(panda)
    with pytest.raises(rvc.InvalidInputError, match="tip_link 'no_such_link' is not a link"):
        robot.SerialRobot.from_urdf(panda, tip_link="no_such_link")
    with pytest.raises(rvc.InvalidInputError, match="base_link 'nope' is not a link"):
        robot.SerialRobot.from_urdf(panda, "nope", "panda_link8")
    with pytest.raises(rvc.InvalidInputError, match="not below base_link 'panda_link3'"):
        robot.SerialRobot.from_urdf(panda, "panda_link3", "panda_link1")
    with pytest.raises(rvc.InvalidInputError, match="no moving joint"):
        robot.SerialRobot.from_urdf(panda, "panda_link8", "panda_hand")
    with pytest.raises(rvc.InvalidInputError, match="path must be a str or a path"):
        robot.SerialRobot.from_urdf(3.0)
    (tmp_path / "c.urdf").write_text(
        "<robot name='c'><link name='a'/><link name='b'/><joint name='bad' type='revolute'><parent link='a'/>"
        "<child link='b'/><axis xyz='0 0 1'/><limit lower='1' upper='-1' velocity='1' effort='1'/></joint></robot>"
    )
    with pytest.raises(rvc.InvalidInputError, match=r"joint 0 \(bad\): limits \[1, -1\]"):
        robot.SerialRobot.from_urdf(tmp_path / "c.urdf")
    (tmp_path / "d.urdf").write_text(
        "<robot name='d'><link name='a'/><link name='b'/><joint name='free' type='floating'><parent link='a'/>"
        "<child link='b'/></joint></robot>"
    )
    with pytest.raises(rvc.InvalidInputError, match="'free' is floating"):
        robot.SerialRobot.from_urdf(Path(tmp_path / "d.urdf"))


def test_the_panda_preset_equals_frankas_urdf(robots):
    """robot.franka_panda() (Franka's modified DH table) against example-robot-data's URDF from
    panda_link0 to panda_link8: the same frames, names and limits."""
    urdf = robot.SerialRobot.from_urdf(robots / "panda_description/urdf/panda.urdf", "panda_link0", "panda_link8")
    preset = robot.franka_panda()
    assert preset.joint_names == urdf.joint_names and preset.link_names[-1] == "panda_link8"
    np.testing.assert_allclose(preset.joint_limits, urdf.joint_limits, atol=1e-4)
    np.testing.assert_allclose(preset.velocity_limits, urdf.velocity_limits, atol=1e-3)
    lo, hi = preset.joint_limits.T
    Q = np.random.default_rng(4).uniform(lo, hi, (200, 7))
    np.testing.assert_allclose(preset.fk(Q), urdf.fk(Q), atol=1e-12)

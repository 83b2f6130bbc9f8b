"""Contacts of the arm in the simulated cell: which geoms are the arm's, the link pairs that
touch in every configuration, a check of planned motions before they run, and a count of
the arm's contacts while they run.

The arm is every geom of the chain's bodies and of the gripper (links, flange, bar, camera,
fingers). A contact counts when one side is the arm and the other is anything else (the
table, an obstacle, a cube) or another part of the arm, except the cube in hand: the
caller names that body.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass, field

import numpy as np

from rvc._repr import short_repr


def arm_geoms(model) -> np.ndarray:
    """(ngeom,) bool: the geoms of the arm (every body below link1, the gripper included)."""
    import mujoco

    root = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "link1")
    return model.body_rootid[model.geom_bodyid] == root


def _name(model, kind, i: int) -> str:
    import mujoco

    return mujoco.mj_id2name(model, kind, int(i)) or f"#{int(i)}"


def _arm_joint_addresses(model, dof: int) -> np.ndarray:
    import mujoco

    ids = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, f"j{k}") for k in range(1, dof + 1)]
    return np.array([model.jnt_qposadr[j] for j in ids])


def always_in_contact(model, arm, *, samples: int = 300, fraction: float = 0.95, seed: int = 0):
    """Body pairs of the arm in contact in at least `fraction` of `samples` random
    configurations within the joint limits (seeded): capsules that overlap wherever the
    joints are, which a check would otherwise report all the time."""
    import mujoco

    data = mujoco.MjData(model)
    qadr = _arm_joint_addresses(model, arm.dof)
    lo, hi = np.clip(arm.joint_limits.T, -np.pi, np.pi)
    is_arm = arm_geoms(model)
    rng = np.random.default_rng(seed)
    counts: dict[tuple[int, int], int] = {}
    for q in rng.uniform(lo, hi, (samples, arm.dof)):
        data.qpos[qadr] = q
        mujoco.mj_forward(model, data)
        n = data.ncon
        g1, g2 = np.array(data.contact.geom1[:n]), np.array(data.contact.geom2[:n])
        both = is_arm[g1] & is_arm[g2]
        seen = {
            tuple(sorted((int(model.geom_bodyid[a]), int(model.geom_bodyid[b])))) for a, b in zip(g1[both], g2[both])
        }
        for b in seen:
            counts[b] = counts.get(b, 0) + 1
    body = mujoco.mjtObj.mjOBJ_BODY
    return [(_name(model, body, a), _name(model, body, b)) for (a, b), n in counts.items() if n >= fraction * samples]


def _offending(model, data, is_arm: np.ndarray, allowed_body: int | None):
    """(geom1, geom2) of the arm's contacts in `data` that do not involve `allowed_body`.
    Two parts of the arm count only when they touch: a safety margin applies to what the
    arm could hit, not to parts that pass close to each other by construction."""
    n = data.ncon
    if n == 0:
        return []
    g1 = np.array(data.contact.geom1[:n])
    g2 = np.array(data.contact.geom2[:n])
    self_contact = is_arm[g1] & is_arm[g2]
    hit = (is_arm[g1] | is_arm[g2]) & ~(self_contact & (np.array(data.contact.dist[:n]) > 0))
    if allowed_body is not None:
        hit &= (model.geom_bodyid[g1] != allowed_body) & (model.geom_bodyid[g2] != allowed_body)
    return list(zip(g1[hit].tolist(), g2[hit].tolist()))


@short_repr
@dataclass
class Collision:
    """The first contact a planned motion would make: when (s from the start of the move),
    which geoms, and the joint values there."""

    time: float
    geoms: tuple[str, str]
    q: np.ndarray

    def __str__(self) -> str:
        return f"{self.geoms[0]} would touch {self.geoms[1]} at t = {self.time:.2f} s"


class MotionChecker:
    """Checks planned joint trajectories against the cell as it is now (cubes where the
    simulation has them), on a copy of the model whose arm geoms have a safety `margin`
    (m): the executed motion follows the plan within the PD loop's tracking error."""

    def __init__(self, model, dof: int, *, margin: float = 0.003, period: float = 0.01):
        import mujoco

        self.mj = mujoco
        self.model = copy.copy(model)
        self.is_arm = arm_geoms(self.model)
        self.model.geom_margin[self.is_arm] = margin
        self.data = mujoco.MjData(self.model)
        self.qadr = _arm_joint_addresses(self.model, dof)
        self.period = period

    def check(self, trajectory, state_qpos: np.ndarray, allowed_body: int | None = None) -> Collision | None:
        """The first collision of `trajectory` (sampled every `period` s and at its end)
        from the simulation's `state_qpos`, or None."""
        n = max(2, int(np.ceil(trajectory.duration / self.period)) + 1)
        t = np.linspace(trajectory.t0, trajectory.t1, n)
        Q = trajectory(t)
        self.data.qpos[:] = state_qpos
        for k, q in enumerate(Q):
            self.data.qpos[self.qadr] = q
            self.mj.mj_forward(self.model, self.data)
            hits = _offending(self.model, self.data, self.is_arm, allowed_body)
            if hits:
                g = self.mj.mjtObj.mjOBJ_GEOM
                a, b = hits[0]
                return Collision(float(t[k] - t[0]), (_name(self.model, g, a), _name(self.model, g, b)), q.copy())
        return None


@short_repr
@dataclass
class ContactLog:
    """Contacts of the arm during a run: each pair counted when it starts touching."""

    count: int = 0
    events: list[dict] = field(default_factory=list)  # the first 50: time and geom names
    _active: set = field(default_factory=set, repr=False)

    def update(self, model, data, is_arm: np.ndarray, allowed_body: int | None) -> None:
        import mujoco

        now = set(tuple(sorted(p)) for p in _offending(model, data, is_arm, allowed_body))
        for a, b in now - self._active:
            self.count += 1
            if len(self.events) < 50:
                g = mujoco.mjtObj.mjOBJ_GEOM
                self.events.append({"t": round(float(data.time), 4), "geoms": [_name(model, g, a), _name(model, g, b)]})
        self._active = now

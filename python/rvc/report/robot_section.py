"""Report section: robot kinematics (the UR5's workspace, a Cartesian line executed in joint
space, the UR family drawn, a 7-joint arm from a modified DH table solved by numeric IK, an
animation)."""

from __future__ import annotations

import os
import time

import numpy as np

from rvc import robot, traj
from rvc.report import Figure, Section

DOWN = np.diag([1.0, -1.0, -1.0])  # tool z pointing down


def _pose(p) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3] = DOWN
    T[:3, 3] = p
    return T


def section() -> Section:
    sec = Section(
        "Robot kinematics",
        "rvc.robot.SerialRobot: any serial chain from a DH table (standard or modified) or a URDF file, "
        "with forward kinematics, every link frame, the geometric Jacobian and numeric IK for any number "
        "of joints. The UR family (UR3 ... UR16e) adds the analytic inverse kinematics with all branches. "
        "Below: the UR5's workspace, a Cartesian line executed as a joint trajectory that keeps one IK "
        "branch (rvc.robot.joint_trajectory), the UR presets drawn with robot.plot, a 7-joint arm solved "
        "by numeric IK, and the line animated with robot.animate.",
    )
    ur5 = robot.UR5()

    # Workspace slice: number of IK solutions with the tool pointing down, in the plane y = 0.
    xs, zs = np.linspace(-1.0, 1.0, 161), np.linspace(-0.6, 1.0, 129)
    X, Z = np.meshgrid(xs, zs)
    T = np.zeros((X.size, 4, 4))
    T[:] = _pose([0, 0, 0])
    T[:, 0, 3], T[:, 2, 3] = X.ravel(), Z.ravel()
    counts = ur5.ik_batch(T).counts
    counts = counts.reshape(X.shape)

    def ws():
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(6.4, 5.0), constrained_layout=True)
        im = ax.pcolormesh(X, Z, counts, cmap="viridis", vmin=0, vmax=8, shading="auto")
        fig.colorbar(im, ax=ax, label="IK solutions")
        ax.set_aspect("equal")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("z [m]")
        fig.suptitle("Figure K.1")
        return fig

    sec.figures.append(
        Figure(
            "K.1",
            "Workspace slice y = 0 with the tool pointing down: number of analytic IK solutions per point",
            {"grid": f"{len(xs)} x {len(zs)}", "reachable points": int(np.count_nonzero(counts))},
            ws,
        )
    )

    # A Cartesian line (and back up on an arc) executed in joint space.
    path = traj.compose(
        [
            traj.line([0.45, -0.2, 0.25], [0.45, 0.2, 0.25]),
            traj.arc(center=[0.45, 0.2, 0.35], start=[0.45, 0.2, 0.25], normal=[1, 0, 0], angle=1.2),
        ]
    )
    ct = traj.cartesian(path, traj.trapezoidal(0.0, path.length, amax=0.5, vmax=0.15), orientation=DOWN)
    t = np.linspace(ct.t0, ct.t1, 300)
    q_start = ur5.ik_nearest(_pose([0.45, -0.2, 0.25]), np.array([0.0, -1.5, 1.5, -1.5, -1.5, 0.0]))
    res = robot.joint_trajectory(ur5, ct, t, q_start)
    track = float(np.max(np.linalg.norm(ur5.fk(res.trajectory(t))[:, :3, 3] - ct.sample(t).p, axis=1)))

    def joints():
        fig = res.trajectory.plot(labels=[f"q{i + 1}" for i in range(6)], title="Figure K.2", breaks=False, unit="rad")
        return fig

    def manip():
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(2, 1, sharex=True, figsize=(6.4, 4.4), constrained_layout=True)
        ax[0].plot(t, res.manipulability)
        ax[0].set_ylabel("manipulability")
        ax[1].plot(t, res.min_singular_value)
        ax[1].set_ylabel("smallest singular value")
        ax[1].set_xlabel("t [s]")
        for a in ax:
            a.grid(True, alpha=0.3)
        fig.suptitle("Figure K.3")
        return fig

    params = {
        "path": " ".join(path.kinds),
        "length [m]": round(path.length, 6),
        "samples": len(t),
        "q_start": np.round(q_start, 4).tolist(),
        "branch (shoulder, elbow, wrist)": res.branch,
    }
    notes = f"Largest tracking error of the joint trajectory at the samples: {track:.1e} m."
    sec.figures += [
        Figure(
            "K.2",
            "A Cartesian line and arc (tool pointing down) executed as a joint trajectory",
            params,
            joints,
            notes=notes,
            view=lambda: _line_view(ur5, res, t, ct),
        ),
        Figure("K.3", "Manipulability and distance to a singularity along the path", params, manip),
    ]
    sec.figures += [_family(), _redundant(), _animation(ur5, res, t)]
    return sec


def _line_view(ur5, res, t, ct):
    """The UR5 at the start, middle and end of the Cartesian line and arc, the path and the
    tool frames, to turn in 3D."""
    from rvc import vision
    from rvc.robot.plot import skeleton

    Q = res.trajectory(t)
    picks = [0, len(t) // 2, len(t) - 1]
    fig = vision.show(
        lines=[ct.sample(t).p] + [skeleton(ur5, Q[k]) for k in picks],
        frames=[np.eye(4)] + [ur5.fk(Q[k]) for k in picks],
    )
    names = ["tool path", "arm at the start", "arm half-way", "arm at the end", "base frame"]
    names += [f"tool frame, {w}" for w in ("start", "half-way", "end")]
    lines = fig.data[:4]
    axes = fig.data[4:]  # three axes per frame
    for trace, name in zip(lines, names[:4]):
        trace.name = name
    for k, trace in enumerate(axes):
        trace.name = names[4 + k // 3]
    return fig


def _family() -> Figure:
    """Every UR preset drawn at one configuration, with its reach |a2| + |a3|."""
    q = np.array([np.pi, -1.2, 1.5, -1.9, -1.5707963, 0.0])  # q1 = pi: the arm reaches along +x
    arms = [robot.preset(m) for m in robot.ur_models()]
    reach = {a.model: round(float(abs(a.dh[1, 0] + a.dh[2, 0])), 5) for a in arms}

    def draw():
        import matplotlib.pyplot as plt

        fig = plt.figure(figsize=(11.0, 5.4), constrained_layout=True)
        box = np.array([[-0.2, -0.7, -0.1], [1.2, 0.7, 1.3]])
        for k, arm in enumerate(arms):
            ax = fig.add_subplot(2, 4, k + 1, projection="3d")
            arm.plot(q, ax=ax, limits=box)
            ax.set_title(f"{arm.model}: reach {reach[arm.model]:.3f} m", fontsize=9)
            ax.tick_params(labelsize=6, pad=0)
            ax.set_xlabel("x (m)", fontsize=7, labelpad=-4)
            ax.set_ylabel("y (m)", fontsize=7, labelpad=-4)
            ax.set_zlabel("z (m)", fontsize=7, labelpad=-4)
            ax.view_init(elev=18, azim=-70)
        fig.suptitle("Figure K.4")
        return fig

    return Figure(
        "K.4",
        "The UR presets (UR's published DH tables) drawn by robot.plot at one configuration: links, joint "
        "axes (black), base and flange frames (x red, y green, z blue)",
        {"q [rad]": q.round(4).tolist(), "reach |a2| + |a3| [m]": reach},
        draw,
    )


def _redundant() -> Figure:
    """One pose of a 7-joint arm reached from several seeds: the same TCP, different elbows."""
    arm = robot.franka_panda()
    q_goal = np.array([0.2, 0.3, -0.2, -2.0, 0.1, 2.2, 0.6])
    T = arm.fk(q_goal)
    rng = np.random.default_rng(0)
    lo, hi = arm.joint_limits.T
    seeds = rng.uniform(lo, hi, (4, 7))
    sols = [arm.ik_numeric(T, s, seed=i) for i, s in enumerate(seeds)]
    # Solve rate and time on random reachable poses, measured in this run.
    Q, S = rng.uniform(lo, hi, (200, 7)), rng.uniform(lo, hi, (200, 7))
    t0 = time.perf_counter()
    batch = arm.ik_numeric_batch(arm.fk(Q), S, seed=1)
    per_pose = (time.perf_counter() - t0) / len(Q)

    def draw():
        import matplotlib.pyplot as plt

        fig = plt.figure(figsize=(6.4, 5.6), constrained_layout=True)
        ax = fig.add_subplot(projection="3d")
        for k, r in enumerate(sols):
            arm.plot(r.q, ax=ax, color=f"C{k}", frames=k == 0, label=f"from seed {k}")
        ax.legend(loc="upper left", fontsize=8)
        fig.suptitle("Figure K.5")
        return fig

    return Figure(
        "K.5",
        "A 7-joint arm (robot.franka_panda(): Franka's modified DH table) reaching one pose from four random seeds: "
        "numeric IK (KDL's LMA, restarts, Newton polish) finds a different elbow each time",
        {
            "pose position [m]": T[:3, 3].round(4).tolist(),
            "seeds": len(seeds),
            "position errors [m]": [float(f"{r.position_error:.1e}") for r in sols],
            "random poses solved": f"{int(batch.success.sum())}/{len(Q)}",
            "mean time per pose [ms]": round(per_pose * 1e3, 3),
        },
        draw,
    )


def _animation(ur5, res, t) -> Figure:
    """The K.2 line drawn at five instants, and the whole motion as a GIF."""
    Q = res.trajectory(t)

    def draw():
        import matplotlib.pyplot as plt

        fig = plt.figure(figsize=(6.4, 5.6), constrained_layout=True)
        ax = fig.add_subplot(projection="3d")
        p = ur5.fk(Q)[:, :3, 3]
        for k, i in enumerate(np.linspace(0, len(t) - 1, 5).astype(int)):
            ur5.plot(Q[i], ax=ax, color=plt.cm.viridis(k / 4), frames=k == 4, label=f"t = {t[i]:.2f} s")
        ax.plot(p[:, 0], p[:, 1], p[:, 2], color="#ff7f0e", lw=1.2, label="TCP path")
        ax.legend(loc="upper left", fontsize=8)
        fig.suptitle("Figure K.6")
        return fig

    def gif(out_dir: str) -> str:
        rel = os.path.join("figures", "ur5_line.gif")
        ur5.animate(t, Q, os.path.join(out_dir, rel), fps=12, dpi=60, title="UR5")
        return rel

    return Figure(
        "K.6",
        "The joint trajectory of Figure K.2 drawn at five instants by robot.plot; robot.animate writes the "
        "whole motion as a GIF (linked)",
        {"frames per second": 12, "duration [s]": round(float(t[-1] - t[0]), 3)},
        draw,
        media=gif,
    )

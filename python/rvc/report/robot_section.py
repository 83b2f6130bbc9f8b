"""Report section: UR5 kinematics (workspace slice, a Cartesian line executed in joint space)."""

from __future__ import annotations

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
        "Kinematics of the UR5",
        "rvc.robot.UR5: the standard DH table of Universal Robots, forward kinematics in closed form "
        "(checked against KDL), the analytic inverse kinematics with all branches, and a Cartesian "
        "line executed as a joint trajectory that keeps one IK branch (rvc.robot.joint_trajectory).",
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
        fig = res.trajectory.plot(labels=[f"q{i + 1}" for i in range(6)], title="Figure K.2", breaks=False)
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
        ),
        Figure("K.3", "Manipulability and distance to a singularity along the path", params, manip),
    ]
    return sec

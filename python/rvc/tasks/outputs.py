"""Files and figures of a pick-and-place run: result.json, the joint log as CSV with units,
the whole task as a URScript program (program.script), an MCAP log of ROS 2 messages
(run.mcap, see rvc.tasks.run_log), joint and end-effector plots, the scan path with frames,
wrist-camera frames with the detected markers, pick / home / place snapshots and an
animation."""

from __future__ import annotations

import csv
import json
import os

import numpy as np

from rvc import robot as _robot
from rvc.robot import export
from rvc.tasks import cell as _cell
from rvc.tasks import run_log
from rvc.tasks.pick_and_place import TaskResult

FIGURES = {
    "scan_path": "Scan path with frames (report Figure 1.28)",
    "frames": "Wrist-camera frames with the detected markers (report Figure 1.29)",
    "pick": "Pick: each cube lifted in the gripper (report Figure 1.30)",
    "home": "Home: back at the home pose with the cube (report Figure 1.31)",
    "place": "Place: each cube released on its destination (report Figure 1.32)",
    "joints": "Joint positions, commands and tracking error over the whole task",
    "end_effector": "End-effector (TCP) position over the whole task",
}


def _tcp(result: TaskResult, step: int = 10) -> tuple:
    ur5 = type(_robot.preset(result.robot))(tool=_cell.tcp_tool())
    t = result.log["t"][::step]
    return t, ur5.fk(result.log["q"][::step])


def fig_scan_path(result: TaskResult):
    import matplotlib.pyplot as plt

    ct = result.scan_cartesian
    s = ct.sample(np.linspace(ct.t0, ct.t1, 400))
    fig = plt.figure(figsize=(7.5, 6.2), constrained_layout=True)
    ax = fig.add_subplot(projection="3d")
    ax.plot(*s.p.T, color="tab:blue", lw=1.5, label="TCP scan path (lines and an arc)")
    ks = np.linspace(0, len(s.t) - 1, 9).astype(int)
    for k in ks:
        for axis, colour in zip(range(3), ("r", "g", "b")):
            ax.quiver(*s.p[k], *(0.05 * s.R[k][:, axis]), color=colour, lw=1)
    T_cam = _cell.camera_in_tcp()
    cams = np.array([(np.vstack([np.hstack([s.R[k], s.p[k][:, None]]), [0, 0, 0, 1]]) @ T_cam)[:3, 3] for k in ks])
    ax.scatter(*cams.T, color="k", s=12, label="wrist camera")
    lay = result.layout
    for i, (x, y, _) in lay.cubes.items():
        ax.scatter([x], [y], [_cell.CUBE_SIZE], color="tab:red", s=25, marker="s")
        ax.text(x, y, _cell.CUBE_SIZE + 0.01, f"cube {i}", fontsize=7)
    for i, (x, y, _) in lay.destinations.items():
        ax.scatter([x], [y], [0.0], color="tab:green", s=25, marker="x")
        ax.text(x, y, 0.01, f"dest {i}", fontsize=7)
    xs, ys = np.array([-0.05, 0.85]) * lay.scale, np.array([-0.55, 0.55]) * lay.scale
    X, Y = np.meshgrid(xs, ys)
    ax.plot_surface(X, Y, np.zeros_like(X), alpha=0.15, color="0.5")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    ax.set_box_aspect((0.9, 1.1, 0.45))
    ax.legend(fontsize=7, loc="upper left")
    ax.view_init(elev=32, azim=-135)
    return fig


def best_frames(result: TaskResult, count: int = 6) -> list[int]:
    """Frames spread over the scan that show the most markers."""
    n = len(result.frames)
    if n == 0:
        return []
    bins = np.array_split(np.arange(n), min(count, n))
    return [int(b[np.argmax([len(result.frames[k][2]) for k in b])]) for b in bins if len(b)]


def fig_frames(result: TaskResult, count: int = 6):
    import matplotlib.pyplot as plt

    picks = best_frames(result, count)
    cols = 3
    rows = int(np.ceil(len(picks) / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(12, 3.3 * rows), constrained_layout=True, squeeze=False)
    for ax in axes.ravel():
        ax.set_axis_off()
    for ax, k in zip(axes.ravel(), picks):
        t, img, ds = result.frames[k]
        ax.imshow(img)
        for d in ds:
            c = np.vstack([d.corners, d.corners[:1]])
            colour = "red" if d.marker_id in _cell.CUBE_IDS else "lime"
            ax.plot(c[:, 0], c[:, 1], "-", color=colour, lw=1.5)
            ax.text(*d.corners[0], f"{d.marker_id}", color=colour, fontsize=8, fontweight="bold")
        ax.set_title(f"t = {t:.1f} s: {len(ds)} markers", fontsize=9)
    return fig


def fig_snapshots(result: TaskResult, kind: str):
    import matplotlib.pyplot as plt

    shots = result.snapshots.get(kind, [])
    n = max(1, len(shots))
    fig, axes = plt.subplots(1, n, figsize=(3.3 * n, 2.8), constrained_layout=True, squeeze=False)
    for ax in axes.ravel():
        ax.set_axis_off()
    by_id = {c.id: c for c in result.cubes}
    for ax, (cube_id, img) in zip(axes.ravel(), shots):
        ax.imshow(img)
        ax.set_title(f"cube {cube_id} ({by_id[cube_id].orientation} grasp)", fontsize=9)
    return fig


def fig_joints(result: TaskResult):
    import matplotlib.pyplot as plt

    t, q, cmd, grip = (result.log[k] for k in ("t", "q", "q_cmd", "gripper"))
    fig, axes = plt.subplots(3, 1, figsize=(10, 7.5), sharex=True, constrained_layout=True)
    for j in range(6):
        axes[0].plot(t, q[:, j], lw=1, label=f"q{j + 1}")
    axes[0].set_ylabel("joint angle [rad]")
    axes[0].legend(fontsize=7, ncol=6)
    axes[1].plot(t, np.degrees(np.abs(q - cmd)).max(axis=1), lw=0.8, color="tab:red")
    axes[1].set_ylabel("max |q - q_cmd| [deg]")
    axes[2].plot(t, grip * 1000, lw=1, color="k")
    axes[2].set_ylabel("finger command [mm]")
    axes[2].set_xlabel("simulated time [s]")
    return fig


def fig_end_effector(result: TaskResult):
    import matplotlib.pyplot as plt

    t, T = _tcp(result)
    fig, axes = plt.subplots(1, 2, figsize=(11, 3.8), constrained_layout=True)
    for k, name in enumerate("xyz"):
        axes[0].plot(t, T[:, k, 3], label=name)
    axes[0].set_xlabel("simulated time [s]")
    axes[0].set_ylabel("TCP position [m]")
    axes[0].legend(fontsize=8)
    axes[1].plot(T[:, 0, 3], T[:, 1, 3], lw=0.8)
    lay = result.layout
    for x, y, _ in lay.cubes.values():
        axes[1].plot(x, y, "s", color="tab:red", ms=6)
    for x, y, _ in lay.destinations.values():
        axes[1].plot(x, y, "x", color="tab:green", ms=7)
    axes[1].set_aspect("equal")
    axes[1].set_xlabel("x [m]")
    axes[1].set_ylabel("y [m]")
    axes[1].set_title("TCP path seen from above (cubes red, destinations green)", fontsize=9)
    return fig


DRAW = {
    "scan_path": fig_scan_path,
    "frames": fig_frames,
    "pick": lambda r: fig_snapshots(r, "pick"),
    "home": lambda r: fig_snapshots(r, "home"),
    "place": lambda r: fig_snapshots(r, "place"),
    "joints": fig_joints,
    "end_effector": fig_end_effector,
}


def write(result: TaskResult, out_dir: str, *, animation: bool = True) -> dict[str, str]:
    """Writes every output into out_dir; returns {name: path}."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    os.makedirs(out_dir, exist_ok=True)
    paths = {}
    paths["result"] = os.path.join(out_dir, "result.json")
    with open(paths["result"], "w", encoding="utf-8") as fh:
        json.dump(result.to_json(), fh, indent=2)
    arm = type(_robot.preset(result.robot))(tool=_cell.tcp_tool())
    names = arm.joint_names
    paths["trajectory"] = os.path.join(out_dir, "joint_trajectory.csv")
    with open(paths["trajectory"], "w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(
            ["t [s]"]
            + [f"{n} [rad]" for n in names]
            + [f"{n} velocity [rad/s]" for n in names]
            + [f"{n} command [rad]" for n in names]
            + ["finger command [m]"]
        )
        log = result.log
        for k in range(0, len(log["t"]), 5):  # every 10 ms; repr floats, exact
            w.writerow(
                [repr(float(log["t"][k]))]
                + [repr(float(v)) for v in log["q"][k]]
                + [repr(float(v)) for v in log["qd"][k]]
                + [repr(float(v)) for v in log["q_cmd"][k]]
                + [repr(float(log["gripper"][k]))]
            )
    paths["program"] = os.path.join(out_dir, "program.script")
    script = export.to_urscript([item for _, item in result.program], robot=arm, name="rvc_pick_and_place")
    with open(paths["program"], "w", encoding="utf-8") as fh:
        fh.write(script)
    paths["mcap"] = str(run_log.write(result, os.path.join(out_dir, "run.mcap"), arm))
    for name, draw in DRAW.items():
        fig = draw(result)
        paths[name] = os.path.join(out_dir, f"{name}.png")
        fig.savefig(paths[name], dpi=110)
        plt.close(fig)
    if animation and result.animation:
        from PIL import Image

        frames = [Image.fromarray(f).quantize(colors=128) for f in result.animation]
        paths["animation"] = os.path.join(out_dir, "animation.gif")
        frames[0].save(paths["animation"], save_all=True, append_images=frames[1:], duration=100, loop=0)
    return paths

"""Report section 1.7: the UR5 scans the table with its wrist camera, finds four cubes and
their destinations by ArUco markers and moves each cube onto its destination, in a
headless MuJoCo simulation (the original ran in ROS with a Unity scene)."""

from __future__ import annotations

import os
from dataclasses import asdict
from functools import cache

import numpy as np

from rvc.report import Figure, Section

SEED = 0


@cache
def _run():
    from rvc.tasks import pick_and_place

    return pick_and_place.run(pick_and_place.TaskConfig(seed=SEED))


def section() -> Section:
    from rvc.tasks import cell, outputs, pick_and_place

    sec = Section(
        "Scan, then pick and place four cubes",
        "rvc.tasks.pick_and_place in a MuJoCo cell built by rvc.tasks.cell: the UR5's bodies follow "
        "rvc.robot.UR5's DH table (the simulated TCP equals rvc's forward kinematics), a two-finger gripper "
        "grasps by contact and friction only, and a wrist camera renders through EGL. The scan path is lines "
        "and an arc from rvc.traj; every marker seen is located by Fiore's method on its corners (rvc.vision), "
        "carried into the world by the forward kinematics of the measured joints, put on its known plane "
        "and fused over the frames. Each cube is then picked and placed by linear Cartesian moves (trapezoidal "
        "timing, slerped orientation) executed as joint trajectories on one IK branch by PD position "
        "actuators. The errors are MuJoCo's true final cube poses against the true destinations.",
    )
    r = _run()
    config = pick_and_place.TaskConfig(seed=SEED)
    summary = {
        f"cube {c.id} ({c.orientation})": (
            f"{1000 * c.position_error_m:.1f} mm, {c.yaw_error_deg:.2f} deg"
            if c.position_error_m is not None
            else c.reason
        )
        for c in r.cubes
    }
    common = {
        "seed": SEED,
        "cubes placed": f"{r.cubes_placed}/{len(r.cubes)}",
        "simulated [s]": round(r.simulated_time_s, 1),
        "wall [s]": round(r.wall_time_s, 1),
    }
    est_err = max(
        np.hypot(c.estimated_pose["x"] - c.true_initial_pose["x"], c.estimated_pose["y"] - c.true_initial_pose["y"])
        for c in r.cubes
        if c.estimated_pose
    )
    specs = [
        (
            "1.28",
            "scan_path",
            {
                "scan height [m]": config.scan_height,
                "camera passes x [m]": config.scan_lines_x,
                "speed [m/s]": config.scan_speed,
            },
        ),
        (
            "1.29",
            "frames",
            {
                "frames": len(r.frames),
                "detections": len(r.detections),
                "markers found": sorted(r.fused),
                "dictionary": cell.DICTIONARY,
                "largest cube position error of the scan [mm]": round(1000 * float(est_err), 2),
            },
        ),
        ("1.30", "pick", {"grasps": [c.orientation for c in r.cubes], "tilt [deg]": config.tilt_deg}),
        ("1.31", "home", {"home TCP [m]": config.home}),
        ("1.32", "place", {**common, **summary}),
        ("T.1", "joints", {"PD": "kp 4000 N m/rad, kv 80 N m s/rad, velocity feed-forward"}),
        ("T.2", "end_effector", {"cruise [m/s]": config.speed, "acceleration [m/s^2]": config.acceleration}),
    ]
    for number, name, params in specs:

        def draw(name=name, number=number):
            fig = outputs.DRAW[name](r)
            fig.suptitle(f"Figure {number}")
            return fig

        media = None
        if name == "place":

            def media(out_dir: str) -> str:
                paths = outputs.write(r, os.path.join(out_dir, "pick_and_place"), animation=False)
                return os.path.relpath(paths["result"], out_dir)

        sec.figures.append(Figure(number, outputs.FIGURES[name], params, draw, media=media))

    def filmstrip():
        import matplotlib.pyplot as plt

        frames = r.animation
        picks = np.linspace(0, len(frames) - 1, 8).astype(int)
        fig, axes = plt.subplots(2, 4, figsize=(12, 4.8), constrained_layout=True)
        for ax, k in zip(axes.ravel(), picks):
            ax.imshow(frames[k])
            ax.set_title(f"t = {k * config.animation_period:.1f} s", fontsize=9)
            ax.set_axis_off()
        fig.suptitle("Figure T.3")
        return fig

    def gif(out_dir: str) -> str:
        from PIL import Image

        rel = os.path.join("figures", "pick_and_place.gif")
        frames = [Image.fromarray(f).quantize(colors=128) for f in r.animation]
        frames[0].save(os.path.join(out_dir, rel), save_all=True, append_images=frames[1:], duration=100, loop=0)
        return rel

    sec.figures.append(
        Figure(
            "T.3",
            "The whole task seen by the overview camera (the animation plays at twice the simulated speed)",
            {
                "frame period [s]": config.animation_period,
                "frames": len(r.animation),
                **{k: v for k, v in asdict(config).items() if k in ("seed",)},
            },
            filmstrip,
            media=gif,
        )
    )
    return sec

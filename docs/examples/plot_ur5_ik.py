"""
All inverse kinematics solutions of a UR5
=========================================

A UR5 (:class:`rvc.robot.UR5`) can reach a generic pose of its tool flange in up to eight
joint configurations: two for the shoulder, two for the elbow and two for the wrist.
:meth:`~rvc.robot.UniversalRobot.ik` returns all of them in closed form. Each is drawn with
the robot's :meth:`~rvc.robot.SerialRobot.plot` method, and forward kinematics
(:meth:`~rvc.robot.SerialRobot.fk`) checks that it reproduces the pose.
"""

# %%
# The target pose
# ---------------
# The flange at x = 0.4 m, y = 0.2 m, z = 0.3 m in the base frame, its z axis (the tool axis)
# tilted 30 degrees from pointing straight down. Lengths are in metres, angles in radians
# (printed in degrees).

import matplotlib.pyplot as plt
import numpy as np
from rvc import robot
from rvc.geometry import rot_x, rot_y, rotation_error_deg

ur5 = robot.UR5()
target = np.eye(4)
target[:3, :3] = rot_x(np.pi) @ rot_y(np.radians(30.0))
target[:3, 3] = [0.4, 0.2, 0.3]

solutions = ur5.ik(target)
print(f"{len(solutions)} IK solutions of the {ur5.name}, joint angles [deg]:")
print("      " + " ".join(f"{name.removesuffix('_joint'):>15s}" for name in ur5.joint_names))
for k, q in enumerate(solutions):
    print(f"  #{k}  " + " ".join(f"{v:15.2f}" for v in np.degrees(q)))

# %%
# Forward kinematics of every solution
# ------------------------------------
# Each solution's flange pose against the target: the distance between the positions and the
# angle of the rotation from one orientation to the other
# (:func:`rvc.geometry.rotation_error_deg`).

poses = ur5.fk(solutions)
position_error = np.linalg.norm(poses[:, :3, 3] - target[:3, 3], axis=1)
rotation_error = np.array([rotation_error_deg(T[:3, :3], target[:3, :3]) for T in poses])
for k in range(len(solutions)):
    print(f"  #{k}: position error {position_error[k]:.1e} m, rotation error {rotation_error[k]:.1e} deg")

# %%
# The eight configurations
# ------------------------
# The two shoulder solutions differ in ``q1`` (the arm on either side of the wrist centre),
# the elbow solutions in the sign of ``q3``, the wrist solutions in the sign of ``q5``. Every
# drawing shares the same box, with equal scales; the base and flange frames are drawn as x,
# y, z triads in red, green and blue. :meth:`~rvc.robot.UniversalRobot.ik` keeps the
# solutions within the joint limits and checks nothing else: some put a link frame below the
# base plane ``z = 0``, where a robot mounted on a table could not go.

link_frames = ur5.fk_all(solutions)[:, :, :3, 3]
below = [k for k in range(len(solutions)) if link_frames[k, :, 2].min() < -1e-9]
print("solutions with a link frame below z = 0:", ", ".join(f"#{k}" for k in below) or "none")
frames = link_frames.reshape(-1, 3)
lower, upper = frames.min(axis=0) - 0.08, frames.max(axis=0) + 0.08
shoulders = np.unique(np.round(solutions[:, 0], 6))

fig = plt.figure(figsize=(12.0, 7.0))
for k, q in enumerate(solutions):
    ax = fig.add_subplot(2, 4, k + 1, projection="3d")
    ur5.plot(q, ax=ax, limits=np.array([lower, upper]))
    ax.scatter(*target[:3, 3], color="k", s=12, depthshade=False)
    shoulder = "AB"[int(np.argmin(np.abs(shoulders - q[0])))]
    elbow = "+" if np.sin(q[2]) > 0 else "-"
    wrist = "+" if np.sin(q[4]) > 0 else "-"
    ax.set_title(f"#{k}: shoulder {shoulder}, q3 {elbow}, q5 {wrist}", fontsize=9)
    ax.view_init(elev=20, azim=-50)
    ax.tick_params(labelsize=6, pad=0)
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        axis.set_major_locator(plt.MaxNLocator(4))
        axis.label.set_size(7)
        axis.labelpad = 0
fig.subplots_adjust(left=0.0, right=0.96, bottom=0.03, top=0.9, wspace=0.2, hspace=0.15)
fig.suptitle(f"The {len(solutions)} analytic IK solutions of the UR5 for one flange pose (black dot: its position)")

# %%
# Joint angles per solution
# -------------------------
# The same solutions as bars: the first three joints place the wrist centre, the last three
# orient the flange.

fig, ax = plt.subplots(figsize=(8.0, 3.8), layout="constrained")
width = 0.8 / len(solutions)
for k, q in enumerate(solutions):
    ax.bar(np.arange(6) + (k - (len(solutions) - 1) / 2) * width, np.degrees(q), width, label=f"#{k}")
ax.set_xticks(np.arange(6), [f"q{i + 1}" for i in range(6)])
ax.set_ylabel("joint angle [deg]")
ax.axhline(0.0, color="k", lw=0.8)
ax.grid(True, axis="y", alpha=0.3)
ax.legend(ncol=8, fontsize="small", loc="upper center", bbox_to_anchor=(0.5, -0.08))
ax.set_title(f"Joint angles of the {len(solutions)} solutions")

print(f"largest position error {position_error.max():.1e} m, largest rotation error {rotation_error.max():.1e} deg")

plt.show()

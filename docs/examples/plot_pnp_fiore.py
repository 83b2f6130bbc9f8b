"""
Camera pose from 2D-3D correspondences
======================================

Points on a box of known size are projected into a camera at a known pose
(:func:`rvc.camera.project`), their pixels are perturbed by Gaussian noise, and a quarter of
them are replaced by random pixels, as wrong matches would be. Fiore's linear method
(:func:`rvc.camera.pnp_fiore`) recovers the pose from clean correspondences, but one wrong
match in four ruins it; RANSAC over minimal Fiore samples (:func:`rvc.camera.pnp_ransac`)
finds the wrong matches and refines the pose on the rest. A noise study then compares the
linear estimate with its Levenberg-Marquardt refinement (:func:`rvc.camera.refine_pose`).
"""

# %%
# The model, the camera and the observations
# ------------------------------------------
# Sixty points on the visible faces of a 30 x 20 x 15 cm box, a camera of 800 px focal length
# about 1.2 m away looking at the box (:func:`rvc.geometry.look_at` gives the world-to-camera
# transform), pixel noise of 1 px and 15 outliers. Every random draw is seeded.

import matplotlib.pyplot as plt
import numpy as np
from rvc import camera
from rvc.geometry import look_at

rng = np.random.default_rng(0)
size = np.array([0.30, 0.20, 0.15])  # m
K = camera.Intrinsics(800.0, 800.0, 319.5, 239.5)  # fx, fy, cx, cy [px]
width, height = 640, 480
truth = camera.Pose.from_matrix(look_at([0.95, -0.5, 0.7], size / 2))  # aimed at the box's centre


def box_surface_points(n, rng):
    """n points (m) on the top, front (y = 0) and right (x = size_x) faces of the box."""
    u, v = rng.uniform(size=(2, n))
    face = rng.integers(0, 3, n)
    top = np.column_stack([u * size[0], v * size[1], np.full(n, size[2])])
    front = np.column_stack([u * size[0], np.zeros(n), v * size[2]])
    right = np.column_stack([np.full(n, size[0]), u * size[1], v * size[2]])
    return np.choose(face[:, None], [top, front, right])


n, n_outliers, sigma = 60, 15, 1.0
points3d = box_surface_points(n, rng)
pixels_true = camera.project(points3d, K, truth)
pixels = pixels_true + rng.normal(0.0, sigma, (n, 2))
outliers = np.sort(rng.choice(n, n_outliers, replace=False))
pixels[outliers] = rng.uniform([0.0, 0.0], [width, height], (n_outliers, 2))
print(f"{n} correspondences, noise {sigma:g} px, {n_outliers} outliers; true camera centre {truth.center.round(3)} m")

# %%
# Three estimates
# ---------------
# Fiore's method on the inliers alone, on all correspondences, and RANSAC on all of them
# (a correspondence is an inlier within 3 px; with 1 px of noise per axis a few good
# correspondences fall outside that too). The errors: the rotation angle between the
# estimate and the truth, the distance between the translations ``t`` of the world-to-camera
# poses, and the distance between the camera centres.


def errors(pose):
    """Rotation error (deg), translation error (mm) and camera-centre error (mm) against the truth."""
    rotation = camera.rotation_error_deg(pose.R, truth.R)
    return rotation, 1e3 * np.linalg.norm(pose.t - truth.t), 1e3 * np.linalg.norm(pose.center - truth.center)


inliers = np.setdiff1d(np.arange(n), outliers)
fiore_clean = camera.pnp_fiore(points3d[inliers], pixels[inliers], K)
fiore_all = camera.pnp_fiore(points3d, pixels, K)
ransac = camera.pnp_ransac(points3d, pixels, K, threshold_px=3.0, seed=0)
estimates = {"Fiore, inliers only": fiore_clean, "Fiore, all points": fiore_all, "RANSAC + LM, all points": ransac.pose}
for name, pose in estimates.items():
    rot, trans, centre = errors(pose)
    print(f"{name:24s}: rotation {rot:8.3f} deg, translation {trans:8.2f} mm, camera centre {centre:8.2f} mm")
rejected = np.setdiff1d(np.arange(n), ransac.inliers)
print(
    f"RANSAC: {len(ransac.inliers)} inliers after {ransac.iterations} iterations, RMS {ransac.rms_px:.2f} px; "
    f"rejected {np.isin(outliers, rejected).sum()} of the {n_outliers} outliers "
    f"and {np.isin(inliers, rejected).sum()} of the {len(inliers)} inliers"
)

# %%
# The image
# ---------
# The observed pixels, the outliers marked, and the box's edges projected with the true pose,
# the RANSAC pose and Fiore's pose from all points. Circled: the good correspondences whose
# noise put them beyond RANSAC's threshold.

corners = np.array([[x, y, z] for z in (0.0, size[2]) for y in (0.0, size[1]) for x in (0.0, size[0])])
edges = [(a, b) for a in range(8) for b in range(a + 1, 8) if bin(a ^ b).count("1") == 1]

fig, ax = plt.subplots(figsize=(8.0, 6.2), layout="constrained")
for name, pose, style in (
    ("box, true pose", truth, dict(color="k", lw=2.0)),
    ("box, RANSAC pose", ransac.pose, dict(color="tab:green", lw=1.2, ls="--")),
    ("box, Fiore pose from all points", fiore_all, dict(color="tab:red", lw=1.0, ls=":")),
):
    uv = camera.project(corners, K, pose)
    for k, (a, b) in enumerate(edges):
        ax.plot(uv[[a, b], 0], uv[[a, b], 1], **style, label=name if k == 0 else None)
ax.plot(*pixels[inliers].T, ".", color="tab:blue", ms=6, label="observed (noisy) pixels")
ax.plot(*pixels[outliers].T, "x", color="tab:red", ms=7, mew=1.5, label="outliers")
lost = np.setdiff1d(inliers, ransac.inliers)
ax.plot(*pixels[lost].T, "o", mfc="none", mec="tab:orange", ms=10, mew=1.5, label="good pixels RANSAC rejected")
ax.set_xlim(0, width)
ax.set_ylim(height, 0)  # image rows grow downwards
ax.set_aspect("equal")
ax.set_xlabel("u [px]")
ax.set_ylabel("v [px]")
ax.legend(loc="lower left", fontsize="small")
ax.set_title(f"{n} correspondences, {n_outliers} of them wrong, σ = {sigma:g} px")

# %%
# Accuracy against pixel noise
# ----------------------------
# Fifty random scenes per noise level, each with 40 correspondences and no outliers: Fiore's
# linear estimate, and the same refined by Levenberg-Marquardt on the reprojection error. The
# linear method minimises an algebraic error, so the refinement reduces the pose error
# further at every noise level.

sigmas = np.array([0.25, 0.5, 1.0, 2.0, 4.0])
trials = 50
rotation = np.zeros((2, len(sigmas)))
centre = np.zeros((2, len(sigmas)))
study = np.random.default_rng(1)
for i, s in enumerate(sigmas):
    for _ in range(trials):
        X = box_surface_points(40, study)
        x = camera.project(X, K, truth) + study.normal(0.0, s, (40, 2))
        linear = camera.pnp_fiore(X, x, K)
        refined = camera.refine_pose(X, x, K, linear).pose
        for j, pose in enumerate((linear, refined)):
            rotation[j, i] += camera.rotation_error_deg(pose.R, truth.R) / trials
            centre[j, i] += 1e3 * np.linalg.norm(pose.center - truth.center) / trials

fig, axes = plt.subplots(1, 2, figsize=(9.0, 3.8), layout="constrained")
for j, (name, marker) in enumerate((("Fiore", "o"), ("Fiore + Levenberg-Marquardt", "s"))):
    axes[0].loglog(sigmas, rotation[j], marker=marker, label=name)
    axes[1].loglog(sigmas, centre[j], marker=marker, label=name)
axes[0].set_ylabel("mean rotation error [deg]")
axes[1].set_ylabel("mean camera-centre error [mm]")
for ax in axes:
    ax.set_xlabel("pixel noise σ per axis [px]")
    ax.set_xticks(sigmas, [f"{v:g}" for v in sigmas])
    ax.minorticks_off()
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="small")
fig.suptitle(f"Pose error against pixel noise: 40 points, {trials} trials per level")

for i, s in enumerate(sigmas):
    print(
        f"σ = {s:4.2f} px: rotation {rotation[0, i]:.3f} -> {rotation[1, i]:.3f} deg, "
        f"camera centre {centre[0, i]:.2f} -> {centre[1, i]:.2f} mm"
    )

plt.show()

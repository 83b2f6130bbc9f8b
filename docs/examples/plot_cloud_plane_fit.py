"""
Planes in a point cloud of a tabletop
=====================================

An RGB-D frame of boxes on a table, generated with known geometry by
:mod:`rvc.synthetic.scenes`, is back-projected to a point cloud
(:func:`rvc.vision.cloud_from_depth`). RANSAC (:func:`rvc.vision.fit_plane`) finds the table
as the largest plane; the points above it are split into objects by labelling their pixels
(:func:`rvc.image.label`), and :func:`rvc.vision.fit_planes` extracts the two largest faces of
each object, its top and one side. The heights of the tops above the table are compared with
the scene's ground truth.
"""

# %%
# The frame
# ---------
# :func:`~rvc.synthetic.scenes.tabletop_scene` places three boxes on a table and a pinhole
# camera about 0.8 m above it; ``scenes.render`` (:func:`rvc.synthetic.raycast.render`) ray
# casts the colour image and the depth image (camera z in metres), with depth noise of 1 mm
# at 1 m growing as ``z²`` and dropped pixels, random ones and more at occlusion edges. Both
# are seeded.

import matplotlib.pyplot as plt
import numpy as np
from rvc import image, vision
from rvc.synthetic import scenes

scene = scenes.tabletop_scene(0)
frame = scenes.render(scene, seed=0)
camera = scene.camera
print(f"{camera.width} x {camera.height} pixels, fx = {camera.fx:g} px, {np.count_nonzero(~frame.valid)} invalid")

fig, axes = plt.subplots(1, 2, figsize=(10.0, 3.9), layout="constrained")
axes[0].imshow(frame.rgb)
axes[0].set_title("colour image")
depth = np.where(frame.valid, frame.depth, np.nan)
im = axes[1].imshow(depth, cmap="viridis")
axes[1].set_title("depth image (white: no depth)")
fig.colorbar(im, ax=axes[1], label="depth z [m]")
for ax in axes:
    ax.set_xlabel("u [px]")
    ax.set_ylabel("v [px]")
fig.suptitle("A generated RGB-D frame of three boxes on a table")

# %%
# Point cloud and the table plane
# -------------------------------
# The cloud keeps its image layout (an organised cloud): ``valid_points`` returns the valid
# points and their pixel indices, so every fit can be drawn back onto the image. The largest
# plane is the table. The inlier threshold, 3 mm, is about three times the depth noise at the
# table's distance. A plane's normal faces the camera, so the signed distance to the table is
# the height above it.

cloud = vision.cloud_from_depth(frame.depth, camera.K(), rgb=frame.rgb)
points, pixels = cloud.valid_points()
table = vision.fit_plane(points, threshold=0.003, seed=0)
height = table.distance(points)
print(f"{cloud.count} points; table: {len(table.inliers)} inliers, RMS distance {1e3 * table.rms:.2f} mm")

# The truth: the table is the plane z = 0 of the world, seen from the camera.
normal_true = camera.T_world_cam[:3, :3].T @ [0.0, 0.0, 1.0]  # world up, in camera axes: towards the camera
angle = np.degrees(np.arccos(np.clip(table.normal @ normal_true, -1.0, 1.0)))
print(f"table normal off by {angle:.4f} deg")
print(f"camera {1e3 * table.d:.2f} mm above the table plane (true {1e3 * camera.position[2]:.2f} mm)")

# %%
# Objects above the table
# -----------------------
# Pixels more than 1 cm above the table are labelled into connected regions, after removing
# specks of fewer than 200 pixels (:func:`rvc.image.area_open`). The floor, seen around the
# table, lies below it and drops out. In each region ``fit_planes`` takes the largest plane,
# then the largest of the remaining points; the one parallel to the table is the top.

height_image = np.full(cloud.shape, np.nan)
height_image.reshape(-1)[pixels] = height
above = image.area_open(np.nan_to_num(height_image, nan=-1.0) > 0.01, 200)
objects = image.label(above)
print(f"{objects.count} objects above the table")

faces = []  # (object, plane, is_top, pixel indices of the inliers)
tops = []
for k in range(1, objects.count + 1):
    region = cloud.valid & (objects.labels == k)
    region_pixels = np.flatnonzero(region)
    planes = vision.fit_planes(cloud.xyz[region].astype(float), 2, threshold=0.003, min_inliers=200, seed=0)
    for plane in planes:
        tilt = np.degrees(np.arccos(min(1.0, abs(plane.normal @ table.normal))))
        is_top = tilt < 5.0
        faces.append((k, plane, is_top, region_pixels[plane.inliers]))
        if is_top:
            # The ground truth of the region: the scene object most of its pixels show.
            truth = scene.boxes[np.bincount(frame.labels[region][frame.labels[region] > 0]).argmax() - 1]
            tops.append((k, table.d - plane.d, truth.size[2], region_pixels[plane.inliers]))
        print(
            f"  object {k}: {'top ' if is_top else 'side'} plane, {len(plane.inliers):5d} inliers, "
            f"RMS {1e3 * plane.rms:.2f} mm, {tilt:5.2f} deg from the table's normal"
        )
for k, h, h_true, _ in tops:
    print(f"  object {k}: top {100 * h:.2f} cm above the table (true box height {100 * h_true:.2f} cm)")

# %%
# The inliers
# -----------
# Left, each plane's inliers drawn over a dimmed copy of the image: the table in grey, each
# object's top in a strong colour and its side face in a light one. Right, the heights of all
# points above the table plane: the table is the peak at 0, each top a narrow peak at its
# box's height, the side faces spread between.

palette = plt.get_cmap("tab10").colors
overlay = 0.35 * frame.rgb.astype(float) / 255.0
flat = overlay.reshape(-1, 3)
flat[pixels[table.inliers]] = 0.75
for k, _, is_top, inlier_pixels in faces:
    color = np.asarray(palette[k - 1])
    flat[inlier_pixels] = color if is_top else 0.45 * color + 0.55

fig, axes = plt.subplots(1, 2, figsize=(10.5, 4.0), layout="constrained", width_ratios=[1.25, 1.0])
axes[0].imshow(overlay)
for _, h, _, inlier_pixels in tops:
    v, u = np.divmod(inlier_pixels, cloud.shape[1])
    label = f"{100 * h:.1f} cm"
    axes[0].text(u.mean(), v.mean(), label, ha="center", va="center", fontsize=8, bbox=dict(fc="w", ec="none", pad=1.5))
axes[0].set_xlabel("u [px]")
axes[0].set_ylabel("v [px]")
axes[0].set_title("plane inliers: table (grey), tops, sides (light)")

bins = np.linspace(-1.0, 17.0, 181)  # cm
axes[1].hist(100 * height, bins=bins, color="0.5", log=True)
for k, _, h_true, _ in tops:
    axes[1].axvline(100 * h_true, color=palette[k - 1], lw=1.0, ls="--")
axes[1].plot([], [], color="k", lw=1.0, ls="--", label="true box heights")
axes[1].set_xlim(bins[0], bins[-1])
axes[1].set_xlabel("height above the fitted table [cm]")
axes[1].set_ylabel("points per 1 mm bin")
axes[1].legend(loc="upper right", fontsize="small")
axes[1].set_title("heights of the cloud's points")
fig.suptitle("RANSAC planes: the table, then two faces per object")

plt.show()

"""
Counting and measuring coins
============================

The coins photograph shipped with scikit-image (``skimage.data.coins()``) is lit unevenly:
the background is about three times brighter at the top than at the bottom, so no single grey
level separates coins from background. A white top-hat with a disk larger than the coins
(:func:`rvc.image.tophat`) removes the slow background, a threshold from Otsu's method
(:func:`rvc.image.otsu_threshold`, :func:`rvc.image.binarize_with_threshold`) binarises the
result, a few morphological steps clean the mask, and :func:`rvc.image.label` and
:func:`rvc.image.regionprops` number the coins and measure them.
"""

# %%
# Flattening the background
# -------------------------
# The opening with a disk of radius 40 px (:func:`rvc.image.open`) removes every bright
# detail narrower than the disk, the coins among them, and leaves an estimate of the
# background; the top-hat is the image minus that opening.

import matplotlib.pyplot as plt
import numpy as np
import skimage.data
from rvc import image

coins = skimage.data.coins()  # (303, 384) uint8
background = image.open(coins, 40)
flat = image.tophat(coins, 40)
print(f"image {coins.shape[1]} x {coins.shape[0]} px; background from {background.min()} to {background.max()}")

# %%
# Binarisation and clean-up
# -------------------------
# Otsu's threshold on the flattened image separates the bright parts of each coin from the
# background, but large parts of two worn, darker coins in the top row fall below it, more
# than the clean-up below can restore. A threshold of 0.85 times Otsu's keeps them whole while
# the background stays below it. The mask is then cleaned: a closing (radius 3 px) joins
# broken rims, hole filling closes the faces, an opening (radius 5 px) smooths the outlines,
# and an area opening drops regions of fewer than 50 px.


def clean(binary_mask):
    """Closing, hole filling, opening and area opening of a binary mask."""
    mask = image.close(binary_mask, 3)
    mask = image.fill_holes(mask)
    mask = image.open(mask, 5)
    return image.area_open(mask, 50)


otsu = image.binarize_with_threshold(flat)
scaled = image.binarize_with_threshold(flat, 0.85 * otsu.threshold)
mask_otsu = clean(otsu.mask)
mask = clean(scaled.mask)
print(
    f"Otsu threshold on the top-hat {otsu.threshold:g} grey levels (on the raw image it would be "
    f"{image.otsu_threshold(coins):g}); used: {scaled.threshold:g}"
)

fig, axes = plt.subplots(2, 3, figsize=(11.0, 6.4), layout="constrained")
panels = (
    (coins, "skimage.data.coins()"),
    (background, "background: opening, disk of 40 px"),
    (flat, "white top-hat: image − background"),
    (otsu.mask, f"top-hat > {otsu.threshold:g} (Otsu)"),
    (scaled.mask, f"top-hat > {scaled.threshold:g} (0.85 × Otsu)"),
    (mask, "closed, filled, opened, area-opened"),
)
for ax, (img, title) in zip(axes.flat, panels):
    ax.imshow(img, cmap="gray", vmin=0, vmax=1 if img.dtype == bool else 255)
    ax.set_title(title, fontsize=10)
    ax.set_xlabel("x [px]")
    ax.set_ylabel("y [px]")
fig.suptitle("From the photograph to a mask of the coins (grey levels 0 to 255)")

# %%
# Labels and region properties
# ----------------------------
# :func:`~rvc.image.label` numbers the connected regions 1..count in row-major order of their
# first pixel. :func:`~rvc.image.regionprops` returns MATLAB's region properties as a dict of
# arrays, one row per label; with the grey image as ``intensity`` it adds the intensity
# columns. Here: the area in pixels, the centroid (x, y), the circularity and the mean grey
# level.

labels = image.label(mask)
props = image.regionprops(labels.labels, coins)
area = props["Area"]
print(f"{labels.count} coins; area {area.min():.0f} to {area.max():.0f} px, median {np.median(area):.0f} px")
print(f"circularity {props['Circularity'].min():.3f} to {props['Circularity'].max():.3f}")
print(" label  area [px]  diameter [px]  circularity  mean grey")
for k in np.argsort(area)[[0, 1, -2, -1]]:
    print(
        f"{props['Label'][k]:6d} {area[k]:10.0f} {props['EquivDiameter'][k]:14.1f} "
        f"{props['Circularity'][k]:12.3f} {props['MeanIntensity'][k]:10.1f}"
    )

# %%
# The labelled coins over the photograph, each with its area in pixels, and each coin's
# circularity (``4 pi area / perimeter²`` with MATLAB's correction, about 0.98 for a digitised
# disk) against its size, for the masks from both thresholds: at Otsu's threshold the two
# worn coins lose part of their rim, which shows as a smaller, less circular region.

rng = np.random.default_rng(0)
colors = np.vstack([[0.0, 0.0, 0.0], rng.uniform(0.2, 1.0, (labels.count, 3))])
grey = np.repeat(coins[..., None] / 255.0, 3, axis=2)
inside = labels.labels > 0
overlay = grey.copy()
overlay[inside] = 0.45 * grey[inside] + 0.55 * colors[labels.labels[inside]]

fig, axes = plt.subplots(1, 2, figsize=(11.0, 4.4), layout="constrained", width_ratios=[1.35, 1.0])
axes[0].imshow(overlay)
for (x, y), a in zip(props["Centroid"], area):
    axes[0].text(x, y, f"{a:.0f}", ha="center", va="center", fontsize=7, bbox=dict(fc="w", ec="none", pad=1, alpha=0.8))
axes[0].set_xlabel("x [px]")
axes[0].set_ylabel("y [px]")
axes[0].set_title(f"{labels.count} labelled coins, area in px")

props_otsu = image.regionprops(image.label(mask_otsu).labels)
axes[1].scatter(
    props_otsu["EquivDiameter"],
    props_otsu["Circularity"],
    facecolors="none",
    edgecolors="tab:red",
    s=45,
    label=f"threshold {otsu.threshold:g} (Otsu)",
)
axes[1].scatter(
    props["EquivDiameter"], props["Circularity"], color="tab:blue", s=18, label=f"threshold {scaled.threshold:g}"
)
axes[1].set_xlabel("equivalent diameter √(4 area / π) [px]")
axes[1].set_ylabel("circularity")
axes[1].grid(True, alpha=0.3)
axes[1].legend(loc="lower right", fontsize="small")
axes[1].set_title("circularity against size per coin")
fig.suptitle("Region properties of the coins")

plt.show()

"""Vision: RGB-D back-projection (:mod:`~rvc.vision.cloud`), organised meshes
(:mod:`~rvc.vision.mesh`), PCA canonical frames (:mod:`~rvc.vision.pca`), robust plane and
line fitting (:mod:`~rvc.vision.fitting`), object boundaries with corners
(:mod:`~rvc.vision.boundary`), cloud and mesh files (:mod:`~rvc.vision.io`), interactive 3D
views and Open3D conversions (:mod:`~rvc.vision.display`) and the RGB-D box pipeline
(:mod:`~rvc.vision.pipeline`).

The 2D analysis of :mod:`rvc.image` and the cameras of :mod:`rvc.camera` are re-exported
here too, so ``rvc.vision.regionprops`` and ``rvc.vision.pnp_fiore`` work; each lives, by
its name, in its own module.

Arrays, not objects: a cloud is an (N, 3) array or an organised (H, W, 3) array with a
validity mask; a mesh is vertices (N, 3) and faces (M, 3); an image is (H, W[, C]).
"""

from rvc import camera, image
from rvc.image import *  # noqa: F403 - and the 2D analysis names
from rvc.image import __all__ as _image_all
from rvc.vision.boundary import Boundary, fit_boundary
from rvc.vision.cloud import OrganizedCloud, cloud_from_depth
from rvc.vision.display import from_open3d, frustum, show, to_open3d
from rvc.vision.fitting import Line, Plane, fit_line, fit_plane, fit_planes, intersect_lines
from rvc.vision.io import Cloud, read_cloud, read_mesh, write_cloud, write_mesh
from rvc.vision.mesh import Mesh, mesh_from_organized
from rvc.vision.pca import Frame, canonical_frame, canonicalize

# The camera names, re-exported: the eager ones now, the lazy ones (reconstruction) on use.
_camera_all = [n for n in camera.__all__ if n not in camera._LAZY]
globals().update({n: getattr(camera, n) for n in _camera_all})

__all__ = [
    "OrganizedCloud",
    "cloud_from_depth",
    "Mesh",
    "mesh_from_organized",
    "Frame",
    "canonical_frame",
    "canonicalize",
    "Plane",
    "Line",
    "fit_plane",
    "fit_planes",
    "fit_line",
    "intersect_lines",
    "Boundary",
    "fit_boundary",
    "Cloud",
    "read_cloud",
    "write_cloud",
    "read_mesh",
    "write_mesh",
    "show",
    "frustum",
    "to_open3d",
    "from_open3d",
    "camera",
    "image",
    *_camera_all,
    *_image_all,
]


def __getattr__(name: str):
    if name == "pipeline":
        import importlib

        return importlib.import_module("rvc.vision.pipeline")
    if name in camera._LAZY:
        return getattr(camera, name)  # loaded on first use
    raise AttributeError(f"module 'rvc.vision' has no attribute {name!r}")

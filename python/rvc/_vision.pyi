"""
rvc C++ core: RGB-D clouds, organised meshes, PCA frames, RANSAC fitting, boundaries, cloud/mesh files.
"""
from __future__ import annotations
import numpy
import numpy.typing
import rvc._camera
import typing
__all__: list[str] = ['Boundary', 'Frame', 'Line', 'Plane', 'back_project', 'canonical_frame', 'fit_boundary', 'fit_line', 'fit_plane', 'fit_planes', 'gather_valid', 'intersect_lines', 'mesh_from_organized', 'organized_normals', 'read_cloud', 'read_mesh', 'write_cloud', 'write_mesh']
class Boundary:
    """
    Outer contour of a mask, its 3D points, side lines and corners.
    """
    def __getstate__(self) -> tuple[numpy.typing.NDArray[numpy.int32], numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.int32], list, list]:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    @property
    def contour(self) -> numpy.typing.NDArray[numpy.int32]:
        """
        (M, 2) int pixels (u, v) in contour order.
        """
    @property
    def corners(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (C, 3): corner i is where lines i and i + 1 (cyclically) meet.
        """
    @property
    def lines(self) -> list[Line]:
        """
        One Line per side, in contour order.
        """
    @property
    def points(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (K, 3) 3D points of the contour's valid pixels.
        """
    @property
    def polygon(self) -> numpy.typing.NDArray[numpy.int32]:
        """
        Contour indices of the simplified polygon's vertices.
        """
class Frame:
    """
    Canonical frame of a point set (PCA of its covariance).
    """
    def __getstate__(self) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]]:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    @property
    def axes(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        """
        Principal axes as columns, by decreasing variance; right-handed.
        """
    @property
    def centroid(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @property
    def covariance(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        ...
    @property
    def eigenvalues(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Covariance eigenvalues (1/N), decreasing.
        """
    @property
    def skewness(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        Third central moments along the first two axes.
        """
    @property
    def transform(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
        """
        4 x 4 world-from-canonical [axes centroid; 0 1].
        """
class Line:
    """
    3D line point + s direction; point is the inliers' centroid.
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    @property
    def direction(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @property
    def endpoints(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 3]"]:
        """
        (2, 3): the segment the inliers span.
        """
    @property
    def inliers(self) -> numpy.typing.NDArray[numpy.int64]:
        ...
    @property
    def iterations(self) -> int:
        ...
    @property
    def point(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @property
    def rms(self) -> float:
        ...
    @property
    def s_max(self) -> float:
        ...
    @property
    def s_min(self) -> float:
        """
        Extent of the inliers along the direction.
        """
class Plane:
    """
    Plane n . p + d = 0, |n| = 1, n towards the origin (d >= 0).
    """
    def __getstate__(self) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"], float, numpy.typing.NDArray[numpy.int64], float, int]:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def distance(self, points: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        Signed distances (N,) of points (N, 3); positive on the normal's side.
        """
    @property
    def d(self) -> float:
        ...
    @property
    def inliers(self) -> numpy.typing.NDArray[numpy.int64]:
        """
        Indices of the inliers into the points, increasing (int64).
        """
    @property
    def iterations(self) -> int:
        """
        RANSAC hypotheses drawn (-1: not reported by PCL).
        """
    @property
    def normal(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @property
    def rms(self) -> float:
        """
        RMS distance of the inliers.
        """
def back_project(depth: numpy.typing.ArrayLike, K: rvc._camera.Intrinsics, zmin: float, zmax: float, depth_scale: float) -> tuple[numpy.typing.NDArray[numpy.float32], numpy.typing.NDArray[numpy.bool], int]:
    """
    Organised back-projection: (xyz (H, W, 3) float32 with NaN where invalid, valid (H, W) bool, count).
    """
def canonical_frame(points: numpy.typing.ArrayLike) -> Frame:
    """
    PCA in double precision; axes signed by the third moment (heavier tail positive), right-handed.
    """
def fit_boundary(xyz: numpy.typing.ArrayLike, valid: numpy.typing.ArrayLike, mask: numpy.typing.ArrayLike, plane: rvc._vision.Plane | None, line_threshold: float, epsilon: float, trim: float, min_points: int, close_radius: int, max_parallel_deg: float, seed: int) -> Boundary:
    ...
def fit_line(points: numpy.typing.ArrayLike, *, threshold: float, max_iterations: int = 1000, seed: int = 0, probability: float = 0.999, refine_iterations: int = 5) -> Line:
    ...
def fit_plane(points: numpy.typing.ArrayLike, *, threshold: float, max_iterations: int = 1000, seed: int = 0, probability: float = 0.999, refine_iterations: int = 5, backend: typing.Literal['rvc', 'pcl'] = 'rvc') -> Plane:
    ...
def fit_planes(points: numpy.typing.ArrayLike, count: int, *, threshold: float, min_inliers: int = 100, max_iterations: int = 1000, seed: int = 0, probability: float = 0.999, refine_iterations: int = 5) -> list[Plane]:
    ...
def gather_valid(xyz: numpy.typing.ArrayLike, valid: numpy.typing.ArrayLike) -> tuple[numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.int64]]:
    """
    The valid points (N, 3) float64 and their pixel indices v * W + u.
    """
def intersect_lines(a: Line, b: Line, max_parallel_deg: float = 20.0) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] | None:
    """
    The midpoint of the common perpendicular of two lines; None when nearly parallel.
    """
def mesh_from_organized(xyz: numpy.typing.ArrayLike, valid: numpy.typing.ArrayLike, max_edge: float, max_depth_jump: float) -> tuple[numpy.typing.NDArray[numpy.float32], numpy.typing.NDArray[numpy.int32], numpy.typing.NDArray[numpy.int64]]:
    """
    Organised triangulation: (vertices (N, 3) float32, faces (M, 3) int32, pixel (N,) int64).
    """
def organized_normals(xyz: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
    """
    Unit normals (H, W, 3) of an organised cloud by central differences, towards the camera; NaN on the
    border and where a neighbour is missing.
    """
def read_cloud(path: str) -> tuple[numpy.typing.NDArray[numpy.float32], numpy.typing.NDArray[numpy.uint8] | None]:
    ...
def read_mesh(path: str) -> tuple[numpy.typing.NDArray[numpy.float32], numpy.typing.NDArray[numpy.int32], numpy.typing.NDArray[numpy.uint8] | None]:
    ...
def write_cloud(path: str, points: numpy.typing.ArrayLike, colors: numpy.typing.ArrayLike | None = None, binary: bool = True) -> None:
    ...
def write_mesh(path: str, vertices: numpy.typing.ArrayLike, faces: numpy.typing.ArrayLike, colors: numpy.typing.ArrayLike | None = None, binary: bool = True) -> None:
    ...

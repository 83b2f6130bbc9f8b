"""
3D and 2D vision: clouds, meshes, PCA, fitting, boundaries.
"""
from __future__ import annotations
import numpy
import numpy.typing
import typing
__all__: list[str] = ['Boundary', 'Frame', 'Intrinsics', 'Line', 'Plane', 'area_open', 'back_project', 'canonical_frame', 'disk', 'fill_holes', 'fit_boundary', 'fit_line', 'fit_plane', 'fit_planes', 'gather_valid', 'intersect_lines', 'label', 'mesh_from_organized', 'morphology', 'otsu_threshold', 'read_cloud', 'read_mesh', 'regionprops', 'write_cloud', 'write_mesh']
class Boundary:
    """
    Outer contour of a mask, its 3D points, side lines and corners.
    """
    @property
    def contour(self) -> numpy.ndarray[typing.Any, numpy.dtype[typing.Any]]:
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
    def points(self) -> numpy.ndarray[typing.Any, numpy.dtype[typing.Any]]:
        """
        (K, 3) 3D points of the contour's valid pixels.
        """
    @property
    def polygon(self) -> numpy.ndarray[typing.Any, numpy.dtype[typing.Any]]:
        """
        Contour indices of the simplified polygon's vertices.
        """
class Frame:
    """
    Canonical frame of a point set (PCA of its covariance).
    """
    def __repr__(self) -> str:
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
class Intrinsics:
    """
    Pinhole intrinsics in pixels (OpenCV convention: pixel centres at integers).
    """
    def __init__(self, fx: typing.SupportsFloat | typing.SupportsIndex, fy: typing.SupportsFloat | typing.SupportsIndex, cx: typing.SupportsFloat | typing.SupportsIndex, cy: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def K(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        """
        The 3 x 3 camera matrix.
        """
    @property
    def cx(self) -> float:
        ...
    @property
    def cy(self) -> float:
        ...
    @property
    def fx(self) -> float:
        ...
    @property
    def fy(self) -> float:
        ...
class Line:
    """
    3D line point + s direction; point is the inliers' centroid.
    """
    def __repr__(self) -> str:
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
    def inliers(self) -> numpy.ndarray[typing.Any, numpy.dtype[typing.Any]]:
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
    def __repr__(self) -> str:
        ...
    def distance(self, points: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        Signed distances (N,) of points (N, 3); positive on the normal's side.
        """
    @property
    def d(self) -> float:
        ...
    @property
    def inliers(self) -> numpy.ndarray[typing.Any, numpy.dtype[typing.Any]]:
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
def area_open(mask: typing.Any, min_area: typing.SupportsInt | typing.SupportsIndex, connectivity: typing.SupportsInt | typing.SupportsIndex = 8) -> numpy.ndarray[typing.Any, numpy.dtype[typing.Any]]:
    """
    The mask without its components of fewer than `min_area` pixels.
    """
def back_project(depth: typing.Any, K: Intrinsics, zmin: typing.SupportsFloat | typing.SupportsIndex, zmax: typing.SupportsFloat | typing.SupportsIndex, depth_scale: typing.SupportsFloat | typing.SupportsIndex) -> tuple[numpy.typing.NDArray[numpy.float32], numpy.ndarray[typing.Any, numpy.dtype[typing.Any]], int]:
    """
    Organised back-projection: (xyz (H, W, 3) float32 with NaN where invalid, valid (H, W) bool, count).
    """
def canonical_frame(points: typing.Any) -> Frame:
    """
    PCA in double precision; axes signed by the third moment (heavier tail positive), right-handed.
    """
def disk(radius: typing.SupportsInt | typing.SupportsIndex) -> numpy.ndarray[typing.Any, numpy.dtype[typing.Any]]:
    """
    The exact disk x^2 + y^2 <= r^2 as a (2r+1, 2r+1) bool array.
    """
def fill_holes(mask: typing.Any) -> numpy.ndarray[typing.Any, numpy.dtype[typing.Any]]:
    """
    The mask with its holes (background not 4-connected to the border) set.
    """
def fit_boundary(xyz: typing.Any, valid: typing.Any, mask: typing.Any, plane: rvc._rvc.vision.Plane | None, line_threshold: typing.SupportsFloat | typing.SupportsIndex, epsilon: typing.SupportsFloat | typing.SupportsIndex, trim: typing.SupportsFloat | typing.SupportsIndex, min_points: typing.SupportsInt | typing.SupportsIndex, close_radius: typing.SupportsInt | typing.SupportsIndex, max_parallel_deg: typing.SupportsFloat | typing.SupportsIndex, seed: typing.SupportsInt | typing.SupportsIndex) -> Boundary:
    ...
def fit_line(points: typing.Any, *, threshold: typing.SupportsFloat | typing.SupportsIndex, max_iterations: typing.SupportsInt | typing.SupportsIndex = 1000, seed: typing.SupportsInt | typing.SupportsIndex = 0, probability: typing.SupportsFloat | typing.SupportsIndex = 0.999, refine_iterations: typing.SupportsInt | typing.SupportsIndex = 5) -> Line:
    ...
def fit_plane(points: typing.Any, *, threshold: typing.SupportsFloat | typing.SupportsIndex, max_iterations: typing.SupportsInt | typing.SupportsIndex = 1000, seed: typing.SupportsInt | typing.SupportsIndex = 0, probability: typing.SupportsFloat | typing.SupportsIndex = 0.999, refine_iterations: typing.SupportsInt | typing.SupportsIndex = 5, backend: str = 'rvc') -> Plane:
    ...
def fit_planes(points: typing.Any, count: typing.SupportsInt | typing.SupportsIndex, *, threshold: typing.SupportsFloat | typing.SupportsIndex, min_inliers: typing.SupportsInt | typing.SupportsIndex = 100, max_iterations: typing.SupportsInt | typing.SupportsIndex = 1000, seed: typing.SupportsInt | typing.SupportsIndex = 0, probability: typing.SupportsFloat | typing.SupportsIndex = 0.999, refine_iterations: typing.SupportsInt | typing.SupportsIndex = 5) -> list[Plane]:
    ...
def gather_valid(xyz: typing.Any, valid: typing.Any) -> tuple[numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.int64]]:
    """
    The valid points (N, 3) float64 and their pixel indices v * W + u.
    """
def intersect_lines(a: Line, b: Line, max_parallel_deg: typing.SupportsFloat | typing.SupportsIndex = 20.0) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] | None:
    """
    The midpoint of the common perpendicular of two lines; None when nearly parallel.
    """
def label(mask: typing.Any, connectivity: typing.SupportsInt | typing.SupportsIndex = 8) -> tuple[numpy.typing.NDArray[numpy.int32], int]:
    """
    Connected components: (labels (H, W) int32 with 1..count, 0 background; count).
    """
def mesh_from_organized(xyz: typing.Any, valid: typing.Any, max_edge: typing.SupportsFloat | typing.SupportsIndex, max_depth_jump: typing.SupportsFloat | typing.SupportsIndex) -> tuple[..., ..., ...]:
    """
    Organised triangulation: (vertices (N, 3) float32, faces (M, 3) int32, pixel (N,) int64).
    """
def morphology(image: typing.Any, op: str, radius: typing.SupportsInt | typing.SupportsIndex) -> numpy.ndarray[typing.Any, numpy.dtype[typing.Any]]:
    """
    Grey-scale morphology with the exact disk of `radius`; the result has the input's dtype.
    """
def otsu_threshold(image: typing.Any) -> float:
    """
    Otsu's threshold t: foreground is image > t.
    """
def read_cloud(path: str) -> tuple[numpy.typing.NDArray[numpy.float32], typing.Any]:
    ...
def read_mesh(path: str) -> tuple[numpy.typing.NDArray[numpy.float32], numpy.typing.NDArray[numpy.int32], typing.Any]:
    ...
def regionprops(labels: typing.Any, intensity: typing.Any = None) -> dict:
    """
    Region properties (MATLAB semantics, 0-based pixel coordinates) as a dict of arrays, one row per label 1..max(labels).
    """
def write_cloud(path: str, points: typing.Any, colors: typing.Any = None, binary: bool = True) -> None:
    ...
def write_mesh(path: str, vertices: typing.Any, faces: typing.Any, colors: typing.Any = None, binary: bool = True) -> None:
    ...

"""
3D and 2D vision: clouds, meshes, PCA, fitting, boundaries, images, camera pose.
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import typing
__all__: list[str] = ['Boundary', 'ChessboardCalibration', 'Frame', 'Intrinsics', 'Line', 'Plane', 'PnpRansacResult', 'Pose', 'Refinement', 'Similarity', 'align_similarity', 'area_open', 'back_project', 'calibrate_chessboard', 'canonical_frame', 'consistent_depth', 'coplanar', 'detect_markers', 'detect_sift', 'disk', 'fill_holes', 'find_chessboard', 'fit_boundary', 'fit_line', 'fit_plane', 'fit_planes', 'gather_valid', 'intersect_lines', 'label', 'marker_image', 'match_descriptors', 'mesh_from_organized', 'morphology', 'otsu_threshold', 'pair_depth', 'pnp_fiore', 'pnp_ransac', 'poisson_mesh', 'project', 'read_cloud', 'read_mesh', 'refine_pose', 'regionprops', 'render_mesh', 'reprojection_error', 'write_cloud', 'write_mesh']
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
class ChessboardCalibration:
    """
    Intrinsics from chessboard views.
    """
    def __repr__(self) -> str:
        ...
    @property
    def K(self) -> Intrinsics:
        ...
    @property
    def distortion(self) -> list[float]:
        """
        OpenCV's (k1, k2, p1, p2, k3).
        """
    @property
    def poses(self) -> list[Pose]:
        """
        Board-to-camera pose per used image.
        """
    @property
    def rms_px(self) -> float:
        ...
    @property
    def used(self) -> list[int]:
        """
        Indices of the images that showed the board.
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
class PnpRansacResult:
    """
    A robust pose with its inliers.
    """
    def __repr__(self) -> str:
        ...
    @property
    def R(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        ...
    @property
    def inliers(self) -> numpy.typing.NDArray[numpy.int64]:
        """
        Indices of the inliers, increasing.
        """
    @property
    def iterations(self) -> int:
        ...
    @property
    def pose(self) -> Pose:
        ...
    @property
    def rms_px(self) -> float:
        ...
    @property
    def t(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
class Pose:
    """
    World-to-camera pose: x_cam = R x_world + t (OpenCV axes: x right, y down, z forward).
    """
    def __init__(self, R: typing.Any, t: typing.Any) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def inverse(self) -> Pose:
        """
        The camera-to-world pose.
        """
    @property
    def R(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        """
        (3, 3) rotation.
        """
    @property
    def center(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (3,) camera centre in the world, -R^T t.
        """
    @property
    def matrix(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
        """
        (4, 4) world-to-camera homogeneous matrix.
        """
    @property
    def t(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (3,) translation.
        """
class Refinement:
    """
    A pose refined by Levenberg-Marquardt.
    """
    def __repr__(self) -> str:
        ...
    @property
    def R(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        ...
    @property
    def converged(self) -> bool:
        ...
    @property
    def iterations(self) -> int:
        ...
    @property
    def pose(self) -> Pose:
        ...
    @property
    def rms_px(self) -> float:
        ...
    @property
    def t(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
class Similarity:
    """
    dst = scale R src + t.
    """
    def __repr__(self) -> str:
        ...
    def apply(self, points: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        scale R p + t for each row of an (N, 3) array.
        """
    @property
    def R(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        ...
    @property
    def scale(self) -> float:
        ...
    @property
    def t(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
def align_similarity(src: typing.Any, dst: typing.Any, *, scale: bool = True) -> Similarity:
    """
    Least-squares similarity (Umeyama 1991) with dst ~ scale R src + t; scale=False fixes it at 1.
    """
def area_open(mask: typing.Any, min_area: typing.SupportsInt | typing.SupportsIndex, connectivity: typing.SupportsInt | typing.SupportsIndex = 8) -> numpy.ndarray[typing.Any, numpy.dtype[typing.Any]]:
    """
    The mask without its components of fewer than `min_area` pixels.
    """
def back_project(depth: typing.Any, K: Intrinsics, zmin: typing.SupportsFloat | typing.SupportsIndex, zmax: typing.SupportsFloat | typing.SupportsIndex, depth_scale: typing.SupportsFloat | typing.SupportsIndex) -> tuple[numpy.typing.NDArray[numpy.float32], numpy.ndarray[typing.Any, numpy.dtype[typing.Any]], int]:
    """
    Organised back-projection: (xyz (H, W, 3) float32 with NaN where invalid, valid (H, W) bool, count).
    """
def calibrate_chessboard(images: collections.abc.Sequence, pattern: tuple[typing.SupportsInt | typing.SupportsIndex, typing.SupportsInt | typing.SupportsIndex], square: typing.SupportsFloat | typing.SupportsIndex, *, fix_distortion: bool = False) -> ChessboardCalibration:
    """
    Zhang's calibration (OpenCV calibrateCamera) from views of a chessboard with pattern =
    (cols, rows) inner corners of side `square`; at least 3 views must show the board.
    """
def canonical_frame(points: typing.Any) -> Frame:
    """
    PCA in double precision; axes signed by the third moment (heavier tail positive), right-handed.
    """
def consistent_depth(a: typing.Any, b: typing.Any, *, tolerance: typing.SupportsFloat | typing.SupportsIndex = 0.01) -> numpy.typing.NDArray[numpy.float32]:
    """
    Depths two maps agree on within tolerance (relative): their mean; NaN elsewhere.
    """
def coplanar(points3d: typing.Any, *, tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-09) -> bool:
    """
    Whether the smallest principal spread of the points is at most tolerance times the largest.
    """
def detect_markers(image: typing.Any, *, dictionary: str = '4X4_50') -> tuple[numpy.typing.NDArray[numpy.int64], numpy.typing.NDArray[numpy.float64]]:
    """
    ArUco markers in a grey or RGB uint8 image: (ids (N,), corners (N, 4, 2) pixels, clockwise from the marker's top-left).
    """
def detect_sift(image: typing.Any, *, max_features: typing.SupportsInt | typing.SupportsIndex = 0, contrast_threshold: typing.SupportsFloat | typing.SupportsIndex = 0.04, edge_threshold: typing.SupportsFloat | typing.SupportsIndex = 10.0, sigma: typing.SupportsFloat | typing.SupportsIndex = 1.6) -> dict:
    """
    SIFT keypoints of a grey or RGB uint8 image: dict of keypoints (N, 2) x, y pixels, sizes, angles, descriptors (N, 128) float32.
    """
def disk(radius: typing.SupportsInt | typing.SupportsIndex) -> numpy.ndarray[typing.Any, numpy.dtype[typing.Any]]:
    """
    The exact disk x^2 + y^2 <= r^2 as a (2r+1, 2r+1) bool array.
    """
def fill_holes(mask: typing.Any) -> numpy.ndarray[typing.Any, numpy.dtype[typing.Any]]:
    """
    The mask with its holes (background not 4-connected to the border) set.
    """
def find_chessboard(image: typing.Any, pattern: tuple[typing.SupportsInt | typing.SupportsIndex, typing.SupportsInt | typing.SupportsIndex]) -> typing.Any:
    """
    Subpixel inner corners (cols * rows, 2) of a chessboard with pattern = (cols, rows) inner corners, or None.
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
def marker_image(id: typing.SupportsInt | typing.SupportsIndex, side: typing.SupportsInt | typing.SupportsIndex, *, dictionary: str = '4X4_50', border_bits: typing.SupportsInt | typing.SupportsIndex = 1) -> numpy.typing.NDArray[numpy.uint8]:
    """
    The (side, side) uint8 image of ArUco marker `id` (black 0, white 255), border included.
    """
def match_descriptors(query: typing.Any, train: typing.Any, *, ratio: typing.SupportsFloat | typing.SupportsIndex = 0.8, cross_check: bool = False) -> tuple[numpy.typing.NDArray[numpy.int64], numpy.typing.NDArray[numpy.float32]]:
    """
    Exact L2 nearest neighbours with Lowe's ratio test: (pairs (K, 2) query/train indices, distances (K,)).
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
def pair_depth(image_a: typing.Any, K_a: typing.Any, pose_a: typing.Any, image_b: typing.Any, K_b: typing.Any, pose_b: typing.Any, *, zmin: typing.SupportsFloat | typing.SupportsIndex, zmax: typing.SupportsFloat | typing.SupportsIndex, block_size: typing.SupportsInt | typing.SupportsIndex = 5, uniqueness: typing.SupportsInt | typing.SupportsIndex = 10, max_disparities: typing.SupportsInt | typing.SupportsIndex = 512) -> numpy.typing.NDArray[numpy.float32]:
    """
    Depth map (H, W) float32 of view a (camera z, NaN where unknown) from the calibrated pair (a, b):
    rectified by rvc onto a plane parallel to the baseline, matched by OpenCV's StereoSGBM over the
    disparities that the depth range [zmin, zmax] implies, triangulated and written back into view a.
    """
def pnp_fiore(points3d: typing.Any, points2d: typing.Any, K: typing.Any, *, planar_tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-09) -> Pose:
    """
    Camera pose by Fiore's linear exterior orientation (TPAMI 2001), in O(n).
    
    points3d (N, 3) model points, points2d (N, 2) pixels, K an Intrinsics or 3 x 3 matrix.
    N >= 6, or N >= 4 when the model points are coplanar (smallest principal spread at most
    planar_tolerance times the largest). Raises InvalidInputError for too few, collinear or
    non-finite points.
    """
def pnp_ransac(points3d: typing.Any, points2d: typing.Any, K: typing.Any, *, solver: str = 'fiore', threshold_px: typing.SupportsFloat | typing.SupportsIndex = 2.0, seed: typing.SupportsInt | typing.SupportsIndex = 0, max_iterations: typing.SupportsInt | typing.SupportsIndex = 2000, probability: typing.SupportsFloat | typing.SupportsIndex = 0.999, sample_size: typing.SupportsInt | typing.SupportsIndex = 0, refine: bool = True) -> PnpRansacResult:
    """
    Robust pose: RANSAC over minimal Fiore samples (6 points, 4 for a coplanar model),
    MSAC scoring with threshold_px, re-estimation on the inliers, then Levenberg-Marquardt.
    """
def poisson_mesh(points: typing.Any, normals: typing.Any, colors: typing.Any = None, *, depth: typing.SupportsInt | typing.SupportsIndex = 8, trim_distance: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> tuple[numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.int64], typing.Any]:
    """
    Poisson surface (PCL) of oriented points: (vertices (n, 3), faces (m, 3), colours (n, 3) uint8 or None); triangles with a vertex farther than trim_distance from every point are dropped (0: none).
    """
def project(points3d: typing.Any, pose: typing.Any, K: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
    """
    Pixels (N, 2) of world points (N, 3) seen by a camera at `pose` (Pose, (R, t) or 4 x 4); NaN behind it.
    """
def read_cloud(path: str) -> tuple[numpy.typing.NDArray[numpy.float32], typing.Any]:
    ...
def read_mesh(path: str) -> tuple[numpy.typing.NDArray[numpy.float32], numpy.typing.NDArray[numpy.int32], typing.Any]:
    ...
def refine_pose(points3d: typing.Any, points2d: typing.Any, K: typing.Any, pose: typing.Any, *, max_iterations: typing.SupportsInt | typing.SupportsIndex = 100, tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-12) -> Refinement:
    """
    Levenberg-Marquardt on the squared reprojection error from `pose` (N >= 3 points in front of it).
    """
def regionprops(labels: typing.Any, intensity: typing.Any = None) -> dict:
    """
    Region properties (MATLAB semantics, 0-based pixel coordinates) as a dict of arrays, one row per label 1..max(labels).
    """
def render_mesh(vertices: typing.Any, faces: typing.Any, K: typing.Any, pose: typing.Any, *, width: typing.SupportsInt | typing.SupportsIndex, height: typing.SupportsInt | typing.SupportsIndex, uv: typing.Any = None, texture: typing.Any = None, colors: typing.Any = None, supersample: typing.SupportsInt | typing.SupportsIndex = 3, ambient: typing.SupportsFloat | typing.SupportsIndex = 0.35, background: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex] = [0, 0, 0]) -> tuple[numpy.typing.NDArray[numpy.uint8], numpy.typing.NDArray[numpy.float32]]:
    """
    Renders a triangle mesh seen from `pose` (world to camera) with intrinsics K.
    
    Returns (image (H, W, 3) uint8, depth (H, W) float32 camera z, inf where empty). Give uv
    (N, 2) in [0, 1] with texture (h, w, 3) uint8, or colors (N, 3) uint8 per vertex.
    """
def reprojection_error(points3d: typing.Any, points2d: typing.Any, pose: typing.Any, K: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
    """
    Per-correspondence reprojection error (N,) in pixels; inf for a point behind the camera.
    """
def write_cloud(path: str, points: typing.Any, colors: typing.Any = None, binary: bool = True) -> None:
    ...
def write_mesh(path: str, vertices: typing.Any, faces: typing.Any, colors: typing.Any = None, binary: bool = True) -> None:
    ...

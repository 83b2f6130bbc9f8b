"""
rvc C++ core: camera intrinsics and poses (Fiore, LM, RANSAC), rendering, SIFT, chessboard calibration, ArUco markers, stereo depth, Poisson surfaces.
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import typing
__all__: list[str] = ['ChessboardCalibration', 'Features', 'FusedCloud', 'Intrinsics', 'Markers', 'Matches', 'PnpRansacResult', 'Pose', 'Refinement', 'Rendering', 'Similarity', 'align_similarity', 'best_view_colors', 'calibrate_chessboard', 'consistent_depth', 'coplanar', 'detect_markers', 'detect_sift', 'find_chessboard', 'fuse_voxels', 'marker_dictionaries', 'marker_image', 'match_descriptors', 'pair_depth', 'pnp_fiore', 'pnp_ransac', 'poisson_mesh', 'project', 'refine_pose', 'render_mesh', 'reprojection_error', 'undistort_image', 'undistort_points']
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
class Features:
    """
    Keypoints of an image and their descriptors.
    """
    def __len__(self) -> int:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def angles(self) -> numpy.typing.NDArray[numpy.float32]:
        """
        (N,) orientations (degrees).
        """
    @property
    def descriptors(self) -> numpy.typing.NDArray[numpy.float32]:
        """
        (N, 128) float32 SIFT descriptors.
        """
    @property
    def keypoints(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (N, 2) x, y pixels.
        """
    @property
    def sizes(self) -> numpy.typing.NDArray[numpy.float32]:
        """
        (N,) keypoint diameters (pixels).
        """
class FusedCloud:
    """
    Points fused on a voxel grid: one mean point, normal and colour per voxel.
    """
    def __len__(self) -> int:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def colors(self) -> numpy.typing.NDArray[numpy.uint8] | None:
        """
        (M, 3) uint8 mean colours, or None.
        """
    @property
    def normals(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (M, 3) mean normals, unit length.
        """
    @property
    def points(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (M, 3) mean points.
        """
class Intrinsics:
    """
    Pinhole intrinsics in pixels (OpenCV convention: pixel centres at integers).
    """
    def __getstate__(self) -> tuple[float, float, float, float]:
        ...
    def __init__(self, fx: float, fy: float, cx: float, cy: float) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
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
class Markers:
    """
    Detected ArUco markers.
    """
    def __len__(self) -> int:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def corners(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (N, 4, 2) pixels, clockwise from the marker's top-left.
        """
    @property
    def ids(self) -> numpy.typing.NDArray[numpy.int64]:
        """
        (N,) marker ids.
        """
class Matches:
    """
    Descriptor matches: index pairs into query and train, distances.
    """
    def __len__(self) -> int:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def distances(self) -> numpy.typing.NDArray[numpy.float32]:
        """
        (K,) L2 descriptor distances.
        """
    @property
    def pairs(self) -> numpy.typing.NDArray[numpy.int64]:
        """
        (K, 2) int64: query index, train index.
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
    @staticmethod
    def from_matrix(T: numpy.typing.ArrayLike) -> Pose:
        """
        From a 4 x 4 world-to-camera matrix (rvc.geometry.look_at gives one), a Pose or (R, t).
        """
    def __getstate__(self) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]]:
        ...
    def __init__(self, R: numpy.typing.ArrayLike, t: numpy.typing.ArrayLike) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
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
class Rendering:
    """
    A rendered view: colour image and depth.
    """
    def __repr__(self) -> str:
        ...
    @property
    def depth(self) -> numpy.typing.NDArray[numpy.float32]:
        """
        (H, W) float32 camera z, inf where nothing was drawn.
        """
    @property
    def image(self) -> numpy.typing.NDArray[numpy.uint8]:
        """
        (H, W, 3) uint8.
        """
class Similarity:
    """
    dst = scale R src + t.
    """
    def __repr__(self) -> str:
        ...
    def apply(self, points: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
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
def align_similarity(src: numpy.typing.ArrayLike, dst: numpy.typing.ArrayLike, *, scale: bool = True) -> Similarity:
    """
    Least-squares similarity (Umeyama 1991) with dst ~ scale R src + t; scale=False fixes it at 1.
    """
def best_view_colors(vertices: numpy.typing.ArrayLike, faces: numpy.typing.ArrayLike, images: collections.abc.Sequence[numpy.typing.ArrayLike], K: collections.abc.Sequence[Intrinsics | numpy.typing.ArrayLike], poses: collections.abc.Sequence[Pose | numpy.typing.ArrayLike]) -> numpy.typing.NDArray[numpy.uint8]:
    """
    Vertex colours (N, 3) uint8 of a mesh from photos (H, W, 3) uint8 with their intrinsics and poses: each
    vertex takes the colour of the view that sees it (the mesh's own z-buffer) most squarely; black if none.
    """
def calibrate_chessboard(images: collections.abc.Sequence[numpy.typing.ArrayLike], pattern: tuple[typing.SupportsInt | typing.SupportsIndex, typing.SupportsInt | typing.SupportsIndex], square: float, *, fix_distortion: bool = False) -> ChessboardCalibration:
    """
    Zhang's calibration (OpenCV calibrateCamera) from views of a chessboard with pattern =
    (cols, rows) inner corners of side `square`; at least 3 views must show the board.
    """
def consistent_depth(a: numpy.typing.ArrayLike, b: numpy.typing.ArrayLike, *, tolerance: float = 0.01) -> numpy.typing.NDArray[numpy.float32]:
    """
    Depths two maps agree on within tolerance (relative): their mean; NaN elsewhere.
    """
def coplanar(points3d: numpy.typing.ArrayLike, *, tolerance: float = 1e-09) -> bool:
    """
    Whether the smallest principal spread of the points is at most tolerance times the largest.
    """
def detect_markers(image: numpy.typing.ArrayLike, *, dictionary: str = '4X4_50') -> Markers:
    """
    ArUco markers in a grey or RGB uint8 image: ids (N,) and corners (N, 4, 2) pixels, clockwise from the marker's top-left, where lines fitted to the marker's outer edges meet (subpixel at any marker size; the profiles across an edge stay within its one-cell border). `dictionary` is one of marker_dictionaries().
    """
def detect_sift(image: numpy.typing.ArrayLike, *, max_features: int = 0, contrast_threshold: float = 0.04, edge_threshold: float = 10.0, sigma: float = 1.6) -> Features:
    """
    SIFT keypoints of a grey or RGB uint8 image: keypoints (N, 2) x, y pixels, sizes, angles and descriptors (N, 128) float32.
    """
def find_chessboard(image: numpy.typing.ArrayLike, pattern: tuple[typing.SupportsInt | typing.SupportsIndex, typing.SupportsInt | typing.SupportsIndex]) -> numpy.typing.NDArray[numpy.float64] | None:
    """
    Subpixel inner corners (cols * rows, 2) of a chessboard with pattern = (cols, rows) inner corners, or None.
    """
def fuse_voxels(points: numpy.typing.ArrayLike, normals: numpy.typing.ArrayLike, colors: numpy.typing.ArrayLike | None = None, *, voxel: float) -> FusedCloud:
    """
    Means per voxel of edge `voxel` of points (N, 3), normals (N, 3) and colours (N, 3) uint8 (optional);
    voxels in increasing (x, y, z) cell order. A grid too large to number in 63 bits raises
    rvc.InvalidInputError naming its span.
    """
def marker_dictionaries() -> list[str]:
    """
    The names of the predefined ArUco and AprilTag dictionaries: "4X4_50" ... "7X7_1000", "ARUCO_ORIGINAL", "APRILTAG_16h5", "APRILTAG_25h9", "APRILTAG_36h10", "APRILTAG_36h11".
    """
def marker_image(id: int, side: int, *, dictionary: str = '4X4_50', border_bits: int = 1) -> numpy.typing.NDArray[numpy.uint8]:
    """
    The (side, side) uint8 image of ArUco marker `id` (black 0, white 255), border included. `dictionary` is one of marker_dictionaries(), in any case, with or without OpenCV's "DICT_" prefix.
    """
def match_descriptors(query: numpy.typing.ArrayLike, train: numpy.typing.ArrayLike, *, ratio: float = 0.8, cross_check: bool = False) -> Matches:
    """
    Exact L2 nearest neighbours with Lowe's ratio test: pairs (K, 2) query/train indices, distances (K,).
    """
def pair_depth(image_a: numpy.typing.ArrayLike, K_a: Intrinsics | numpy.typing.ArrayLike, pose_a: Pose | numpy.typing.ArrayLike, image_b: numpy.typing.ArrayLike, K_b: Intrinsics | numpy.typing.ArrayLike, pose_b: Pose | numpy.typing.ArrayLike, *, zmin: float, zmax: float, block_size: int = 5, uniqueness: int = 10, max_disparities: int = 512) -> numpy.typing.NDArray[numpy.float32]:
    """
    Depth map (H, W) float32 of view a (camera z, NaN where unknown) from the calibrated pair (a, b):
    rectified by rvc onto a plane parallel to the baseline, matched by OpenCV's StereoSGBM over the
    disparities that the depth range [zmin, zmax] implies, triangulated and written back into view a.
    """
def pnp_fiore(points3d: numpy.typing.ArrayLike, points2d: numpy.typing.ArrayLike, K: Intrinsics | numpy.typing.ArrayLike, *, planar_tolerance: float = 1e-09) -> Pose:
    """
    Camera pose by Fiore's linear exterior orientation (TPAMI 2001), in O(n).
    
    points3d (N, 3) model points, points2d (N, 2) pixels, K an Intrinsics or 3 x 3 matrix.
    N >= 6, or N >= 4 when the model points are coplanar (smallest principal spread at most
    planar_tolerance times the largest). Raises InvalidInputError for too few, collinear or
    non-finite points.
    """
def pnp_ransac(points3d: numpy.typing.ArrayLike, points2d: numpy.typing.ArrayLike, K: Intrinsics | numpy.typing.ArrayLike, *, solver: typing.Literal['fiore'] = 'fiore', threshold_px: float = 2.0, seed: int = 0, max_iterations: int = 2000, probability: float = 0.999, sample_size: int = 0, refine: bool = True) -> PnpRansacResult:
    """
    Robust pose: RANSAC over minimal Fiore samples (6 points, 4 for a coplanar model),
    MSAC scoring with threshold_px, re-estimation on the inliers, then Levenberg-Marquardt.
    """
def poisson_mesh(points: numpy.typing.ArrayLike, normals: numpy.typing.ArrayLike, colors: numpy.typing.ArrayLike | None = None, *, depth: int = 8, trim_distance: float = 0.0, verbose: bool = False) -> tuple[numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.int64], numpy.typing.NDArray[numpy.uint8] | None]:
    """
    Poisson surface (PCL) of oriented points: (vertices (n, 3), faces (m, 3), colours (n, 3) uint8 or None); triangles with a vertex farther than trim_distance from every point are dropped (0: none). PCL's messages (printed to stdout) are silenced unless verbose.
    """
def project(points3d: numpy.typing.ArrayLike, K: Intrinsics | numpy.typing.ArrayLike, pose: Pose | numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
    """
    Pixels (N, 2) of world points (N, 3) seen by a camera at `pose` (Pose, (R, t) or 4 x 4); NaN behind it.
    """
def refine_pose(points3d: numpy.typing.ArrayLike, points2d: numpy.typing.ArrayLike, K: Intrinsics | numpy.typing.ArrayLike, pose: Pose | numpy.typing.ArrayLike, *, max_iterations: int = 100, tolerance: float = 1e-12) -> Refinement:
    """
    Levenberg-Marquardt on the squared reprojection error from `pose` (N >= 3 points in front of it).
    """
def render_mesh(vertices: numpy.typing.ArrayLike, faces: numpy.typing.ArrayLike, K: Intrinsics | numpy.typing.ArrayLike, pose: Pose | numpy.typing.ArrayLike, *, width: int, height: int, uv: numpy.typing.ArrayLike | None = None, texture: numpy.typing.ArrayLike | None = None, colors: numpy.typing.ArrayLike | None = None, supersample: int = 3, ambient: float = 0.35, background: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex] = [0, 0, 0]) -> Rendering:
    """
    Renders a triangle mesh seen from `pose` (world to camera) with intrinsics K.
    
    Returns a Rendering: image (H, W, 3) uint8 and depth (H, W) float32 camera z, inf where empty. Give uv
    (N, 2) in [0, 1] with texture (h, w, 3) uint8, or colors (N, 3) uint8 per vertex.
    """
def reprojection_error(points3d: numpy.typing.ArrayLike, points2d: numpy.typing.ArrayLike, K: Intrinsics | numpy.typing.ArrayLike, pose: Pose | numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
    """
    Per-correspondence reprojection error (N,) in pixels; inf for a point behind the camera.
    """
def undistort_image(image: numpy.typing.ArrayLike, K: Intrinsics | numpy.typing.ArrayLike, distortion: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.uint8]:
    """
    The uint8 image (H, W[, C]) of a camera with OpenCV distortion as the pinhole camera with the same K
    sees it: bilinear samples at the distorted positions, 0 outside the image.
    """
def undistort_points(uv: numpy.typing.ArrayLike, K: Intrinsics | numpy.typing.ArrayLike, distortion: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
    """
    Pixels (N, 2) of a camera with OpenCV distortion (k1, k2, p1, p2[, k3]) as its pinhole counterpart
    with the same K sees them (the model inverted by fixed-point iteration).
    """

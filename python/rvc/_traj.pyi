"""
rvc C++ core: joint-space trajectories (piecewise polynomials), paths and Cartesian trajectories.
"""
from __future__ import annotations
import collections.abc
import matplotlib.figure
import numpy
import numpy.typing
import typing
__all__: list[str] = ['CartesianSample', 'CartesianTrajectory', 'OrientationSample', 'OrientationSpline', 'Path', 'Sample', 'Trajectory', 'arc', 'arc_through', 'bspline', 'bspline_fit', 'cartesian', 'compose', 'concatenate', 'cubic_spline', 'double_s', 'line', 'multipoint_blend', 'multipoint_double_s', 'multipoint_trapezoidal', 'orientation_spline', 'polynomial', 'smoothing_spline', 'sphere_path', 'time_optimal', 'trapezoidal']
class CartesianSample:
    """
    Samples of a Cartesian trajectory.
    """
    def __repr__(self) -> str:
        ...
    @property
    def R(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Orientation, (N, 3, 3).
        """
    @property
    def a(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Acceleration, (N, 3).
        """
    @property
    def dw(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Angular acceleration dw/dt, (N, 3).
        """
    @property
    def frenet(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Frenet frames [t n b] as columns, (N, 3, 3).
        """
    @property
    def j(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Jerk, (N, 3).
        """
    @property
    def p(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Position, (N, 3).
        """
    @property
    def s(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Arc length s(t), shape (N,).
        """
    @property
    def t(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Times, shape (N,).
        """
    @property
    def v(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Velocity, (N, 3).
        """
    @property
    def w(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Angular velocity of R in the base frame (dR/dt = [w]x R), (N, 3).
        """
class CartesianTrajectory:
    """
    A path followed with a timing law s(t).
    """
    def __repr__(self) -> str:
        ...
    def plot(self, *args, **kwargs) -> matplotlib.figure.Figure:
        """
        Position, velocity, acceleration and jerk per axis against time (rvc.traj.plot.plot_cartesian).
        """
    def sample(self, t: numpy.typing.ArrayLike | None = None, *, n: int = 501) -> CartesianSample:
        """
        p, v, a, j, R, the Frenet frame, w and dw at times t (default: n times on [t0, t1]).
        """
    @property
    def duration(self) -> float:
        ...
    @property
    def path(self) -> Path:
        ...
    @property
    def t0(self) -> float:
        ...
    @property
    def t1(self) -> float:
        ...
    @property
    def timing(self) -> Trajectory:
        ...
class OrientationSample:
    """
    Samples of an orientation spline.
    """
    def __repr__(self) -> str:
        ...
    @property
    def R(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Rotations, (N, 3, 3).
        """
    @property
    def dw(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Angular acceleration dw/dt, (N, 3).
        """
    @property
    def t(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Times, shape (N,).
        """
    @property
    def w(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Angular velocity in the base frame (dR/dt = [w]x R), (N, 3).
        """
class OrientationSpline:
    """
    A rotation R(t) through waypoint rotations.
    """
    def __repr__(self) -> str:
        ...
    def sample(self, t: numpy.typing.ArrayLike | None = None, *, n: int = 501) -> OrientationSample:
        """
        R, w and dw at times t (default: n times on [t0, t1]).
        """
    @property
    def duration(self) -> float:
        ...
    @property
    def method(self) -> str:
        ...
    @property
    def quaternions(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The waypoint rotations as unit quaternions (x, y, z, w), each in the hemisphere of the one before.
        """
    @property
    def t0(self) -> float:
        ...
    @property
    def t1(self) -> float:
        ...
    @property
    def times(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The waypoint times.
        """
class Path:
    """
    
    A 3-D path of lines and circular arcs parametrised by arc length s in [0, length].
    
    Frenet frame: t = p', n = p''/|p''|, b = t x n. On a straight segment n is undefined: rvc
    takes the normal of the nearest arc before it (else after it) made perpendicular to t; on
    a path without arcs, the unit vector perpendicular to t closest to +z (+x when t is almost
    vertical).
    """
    def __len__(self) -> int:
        ...
    def __repr__(self) -> str:
        ...
    def blended(self, radius: typing.SupportsFloat | typing.SupportsIndex) -> Path:
        """
        Corners between lines rounded by tangent arcs.
        """
    def evaluate(self, s: numpy.typing.ArrayLike, *, up_to: int = 3) -> tuple[numpy.typing.NDArray[numpy.float64], ...]:
        """
        The point and its first up_to derivatives in arc length at s, each of shape s.shape + (3,).
        """
    def frenet(self, s: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        Frenet frames [t n b] (as columns), shape s.shape + (3, 3).
        """
    def plot(self, *args, **kwargs) -> matplotlib.figure.Figure:
        """
        3-D plot of the path, with Frenet frames (rvc.traj.plot.plot_path).
        """
    @property
    def kinds(self) -> list[str]:
        """
        'line' or 'arc' per segment.
        """
    @property
    def length(self) -> float:
        ...
    @property
    def segments(self) -> list[dict[str, typing.Any]]:
        """
        Per segment: kind, length and the geometry (line p(s) = a + s e1; arc p(s) = a + radius
        (cos(s/radius) e1 + sin(s/radius) e2) about the axis n).
        """
    @property
    def starts(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Arc length at which each segment starts, then the length.
        """
class Sample:
    """
    Samples of a trajectory: times and q, qd, qdd, qddd.
    """
    def __repr__(self) -> str:
        ...
    @property
    def q(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Position, shape (N,) for 1 dof, (N, dof) otherwise.
        """
    @property
    def qd(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Velocity.
        """
    @property
    def qdd(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Acceleration.
        """
    @property
    def qddd(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Jerk.
        """
    @property
    def t(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Times, shape (N,).
        """
class Trajectory:
    """
    
    A piecewise polynomial joint-space trajectory (1..N dof, degree <= 7).
    
    Piece k covers [breaks[k], breaks[k+1]] with q(t) = sum_j coefficients[k, axis, j] (t - breaks[k])^j.
    Outside [t0, t1] the trajectory holds its end position with zero derivatives. Breaks are
    strictly increasing and lie within +-1e15 s, except that a trajectory of zero duration (two
    equal breaks, one piece: a constant position) is allowed.
    """
    @staticmethod
    def concatenate(parts: collections.abc.Sequence[Trajectory]) -> Trajectory:
        """
        Joins trajectories end to end, shifting each to start where the previous ends.
        """
    @staticmethod
    def stack(axes: collections.abc.Sequence[Trajectory]) -> Trajectory:
        """
        Stacks trajectories on the same interval into one with the sum of their dofs.
        """
    def __call__(self, t: numpy.typing.ArrayLike, derivative: int = 0) -> float | numpy.typing.NDArray[numpy.float64]:
        """
        Derivative `derivative` (0 position .. 4 snap) at t (a number or an array of any shape).
        """
    def __getstate__(self) -> tuple[numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
        ...
    def __init__(self, breaks: numpy.typing.ArrayLike, coefficients: numpy.typing.ArrayLike) -> None:
        """
        From breaks (n+1,) and coefficients (n, dof, degree+1) or (n, degree+1), ascending powers.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def evaluate(self, t: numpy.typing.ArrayLike, *, up_to: int = 2, out: collections.abc.Sequence[numpy.typing.NDArray[numpy.float64]] | None = None) -> tuple[numpy.typing.NDArray[numpy.float64], ...]:
        """
        Derivatives 0..up_to at times t in one pass, as a tuple (q, qd, ...); with out=, written
        into those arrays (float64, C-contiguous, of the output shape) and returned.
        """
    def plot(self, *args, **kwargs) -> matplotlib.figure.Figure:
        """
        Plots q, qd, qdd, qddd in four stacked axes (matplotlib) and returns the figure;
        arguments as rvc.traj.plot.plot_trajectory (n, fig=, label=, labels=, title=, breaks=, unit=).
        """
    def sample(self, t: numpy.typing.ArrayLike | None = None, *, n: int = 501) -> Sample:
        """
        q, qd, qdd, qddd at times t (default: n times evenly spaced on [t0, t1]).
        """
    def shifted(self, dt: float) -> Trajectory:
        """
        The trajectory delayed by dt.
        """
    @property
    def breaks(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Break times t_0 < ... < t_n, shape (n+1,).
        """
    @property
    def coefficients(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Coefficients, shape (pieces, dof, degree+1), ascending powers of (t - breaks[k]).
        """
    @property
    def degree(self) -> int:
        ...
    @property
    def dof(self) -> int:
        ...
    @property
    def duration(self) -> float:
        ...
    @property
    def pieces(self) -> int:
        ...
    @property
    def t0(self) -> float:
        ...
    @property
    def t1(self) -> float:
        ...
def _checked(function: collections.abc.Callable, handler: collections.abc.Callable) -> collections.abc.Callable:
    """
    function, forwarded without a Python frame; a TypeError of a call with keywords goes through
    handler(function, keyword_names) first, which may raise a clearer one.
    """
def arc(*, center: numpy.typing.ArrayLike, start: numpy.typing.ArrayLike, normal: numpy.typing.ArrayLike, angle: float) -> Path:
    """
    The circular arc about center from start, turning by angle (radians, right-hand rule about normal).
    """
def arc_through(p0: numpy.typing.ArrayLike, p_mid: numpy.typing.ArrayLike, p1: numpy.typing.ArrayLike) -> Path:
    """
    The circular arc from p0 through p_mid to p1.
    """
def bspline(t: numpy.typing.ArrayLike, q: numpy.typing.ArrayLike, degree: int = 3, *, bc: typing.Any = None, knots: numpy.typing.ArrayLike | None = None) -> Trajectory:
    """
    Interpolating B-spline of any degree (1..7) through (t, q), q of shape (n,) or (n, dof) (B&M 8.4).
    
    bc: None (no end conditions: scipy's "not-a-knot" knots), "clamped" (the derivatives 1 ..
    (degree - 1)/2 zero at both ends; degree 3: zero end velocities), "natural" (the
    derivatives (degree + 1)/2 .. degree - 1 zero; degree 3: zero end accelerations), or a pair
    ([(order, value), ...], [(order, value), ...]) of derivative conditions at t[0] and t[-1]
    (values per axis). Without knots, degree copies of the ends around t when there are end
    conditions, which must then number degree - 1 in all. The control points solve the banded collocation system; the result is the
    polynomial of every knot span (a Trajectory of that degree), the same curve as scipy's
    make_interp_spline on the same knots.
    
    Raises rvc.InvalidInputError for fewer points than the degree needs, times not strictly
    increasing, knots of the wrong count, decreasing or repeated more than degree + 1 times,
    or knots that do not fit the points (a singular system), naming the value.
    """
def bspline_fit(t: numpy.typing.ArrayLike, q: numpy.typing.ArrayLike, degree: int = 3, *, n_ctrl: int | None = None, knots: numpy.typing.ArrayLike | None = None, weights: numpy.typing.ArrayLike | None = None, smoothing: float | None = None) -> Trajectory:
    """
    Least-squares B-spline of any degree (1..7) approximating (t, q) (B&M 8.6).
    
    Give n_ctrl (that many control points on clamped knots with evenly spaced interior knots
    over [min t, max t]) or knots. Minimises sum_i w_i |q_i - s(t_i)|^2 + smoothing *
    integral |s^(m)|^2 with m = (degree + 1) // 2 (degree 3: the second derivative) over the
    knots' span; weights default to 1 (scipy's make_lsq_spline takes their square roots: it
    squares weighted residuals), smoothing to 0. t need only be non-decreasing. Weighted points
    that do not determine every control point (Schoenberg-Whitney) raise rvc.InvalidInputError,
    naming an empty knot span if there is one.
    """
def cartesian(path: Path, timing: Trajectory, *, orientation: numpy.typing.ArrayLike = 'frenet') -> CartesianTrajectory:
    """
    A Cartesian trajectory: `path` followed with the timing law `timing` (a 1-dof Trajectory
    from s = 0 to s = path.length, for example traj.trapezoidal(0, path.length, ...)).
    
    orientation: "frenet" (R = [t n b]), "normal" (x along t, z along n), a 3x3 rotation
    (constant), a pair (R0, R1): slerp from R0 to R1 with the fraction s / length, or an
    OrientationSpline (traj.orientation_spline) whose times are arc lengths from 0 to
    path.length: the tool reaches each waypoint rotation where the path is at that arc length.
    
    The sample's w and dw are the angular velocity and acceleration of R in the base frame
    (dR/dt = [w]x R): w = s' w_s(s) for a spline. The Frenet and normal frames turn at
    s' p' x p'' (zero on lines, s'/r about an arc's axis), so their w steps where a line
    meets an arc.
    """
def compose(parts: collections.abc.Sequence[Path], *, blend_radius: float | None = None, tolerance: float = 1e-09) -> Path:
    """
    Joins paths end to start; a gap above tolerance raises rvc.InvalidInputError naming the segment.
    blend_radius rounds every corner between two lines with a tangent arc of that radius.
    """
def concatenate(parts: collections.abc.Sequence[Trajectory]) -> Trajectory:
    """
    Joins trajectories end to end, shifting each to start where the previous ends.
    """
def cubic_spline(t: numpy.typing.ArrayLike, q: numpy.typing.ArrayLike, *, velocities: numpy.typing.ArrayLike | None = None, v0: numpy.typing.ArrayLike = 0.0, vn: numpy.typing.ArrayLike = 0.0, method: typing.Literal['velocities', 'accelerations'] = 'velocities', a0: numpy.typing.ArrayLike | None = None, an: numpy.typing.ArrayLike | None = None, bc: typing.Literal['clamped', 'natural', 'periodic'] | None = None) -> Trajectory:
    """
    Cubic spline through the waypoints (t, q), q of shape (n,) or (n, dof).
    
    - velocities=array: the given waypoint velocities (Hermite pieces);
    - velocities="heuristic": the Euler-approximation velocities, v0 and vn at the ends;
    - default (bc="clamped"): continuous accelerations with end velocities v0, vn, solved on
      the velocities by the Thomas algorithm, or with method="accelerations" on the accelerations
      (the same curve); with a0 and/or an also the end accelerations (two free points are
      added in the first and last segments, B&M 4.4.4);
    - bc="natural": end accelerations a0, an (default 0);
    - bc="periodic": q[0] == q[-1], velocity and acceleration wrap around.
    """
def double_s(q0: numpy.typing.ArrayLike, q1: numpy.typing.ArrayLike, *, vmax: numpy.typing.ArrayLike, amax: numpy.typing.ArrayLike, jmax: numpy.typing.ArrayLike, v0: numpy.typing.ArrayLike = 0.0, v1: numpy.typing.ArrayLike = 0.0, duration: float | None = None, t0: float = 0.0) -> Trajectory:
    """
    Double-S (seven-segment, jerk-limited) profile from q0 to q1 starting at t0 (B&M 3.4).
    
    |qd| <= vmax, |qdd| <= amax, |qddd| <= jmax per axis; v0, v1 are the end velocities, the end
    accelerations are zero. The result is a piecewise cubic Trajectory (jerk piecewise
    constant: +-jmax or 0).
    
    Without duration it is the minimum-time profile of B&M's class (the peak velocity at least
    both end velocities): it cruises at vmax when the displacement allows, otherwise its peak
    velocity solves the displacement equation exactly (closed form when amax is reached on both
    sides, a Newton iteration to rounding otherwise). With duration it takes exactly that long:
    the velocity changes keep jmax and amax and the cruise velocity is lowered (re-solved, not
    time-scaled, so non-zero end velocities are kept). For several dof every axis is limited and
    all finish together: the slowest axis sets the duration, the others are re-solved for it.
    
    Raises rvc.InfeasibleTrajectoryError naming the value and the limit for |v0| or |v1| > vmax,
    a displacement below the least one that changes the velocity from v0 to v1 under amax and
    jmax (B&M's feasibility condition), a duration below the minimum time, or a duration too
    long for non-zero end velocities; rvc.InvalidInputError for limits <= 0, NaN or inf, and
    magnitudes beyond 1e15.
    """
def line(p0: numpy.typing.ArrayLike, p1: numpy.typing.ArrayLike) -> Path:
    """
    The straight path from p0 to p1.
    """
def multipoint_blend(q: numpy.typing.ArrayLike, *, vmax: numpy.typing.ArrayLike, amax: numpy.typing.ArrayLike, blend_time: float | None = None, blend_radius: float | None = None, t0: float = 0.0, details: bool = False) -> typing.Any:
    """
    Linear segments with parabolic blends through (near) the waypoints q, shape (n,) or (n, dof).
    
    As LSPB through via points (roboticstoolbox's mstraj): each segment cruises at the velocity
    that takes its slowest axis at vmax (the axes synchronised); at every waypoint a parabolic
    blend centred on the time the two segments' lines meet there changes the velocity at
    constant acceleration, from and to rest at the ends. The blend's middle passes an inner
    waypoint at the distance |v_k - v_{k-1}| tb_k / 8 (tb_k the blend's duration; the closest
    approach is at most that): near it, not through it.
    
    tb_k is the least duration that keeps |qdd| <= amax, or blend_time if longer. blend_radius
    instead bounds that distance (Euclidean over the axes): the segments next to a waypoint are
    slowed down until it holds. A segment too short for its two half blends is lengthened.
    Every sample is within vmax and amax; the ends are exact and at rest.
    
    With details=True, returns (trajectory, {"deviation": (n - 2,), "times": (n,)}): the
    distance of each blend's middle from its waypoint and the times the segment lines meet the
    waypoints.
    """
def multipoint_double_s(q: numpy.typing.ArrayLike, *, vmax: numpy.typing.ArrayLike, amax: numpy.typing.ArrayLike, jmax: numpy.typing.ArrayLike, v0: numpy.typing.ArrayLike = 0.0, vn: numpy.typing.ArrayLike = 0.0, heuristic: bool = True, t0: float = 0.0) -> Trajectory:
    """
    Double-S segments through the waypoints q, shape (n,) or (n, dof).
    
    Waypoint velocities are zero, or with heuristic=True sign(dq) * vmax where the motion keeps
    its direction and zero where it reverses (as multipoint_trapezoidal); v0, vn are imposed at
    the ends. Each segment is the minimum-time double-S under vmax, amax, jmax, synchronised
    across axes; the accelerations at the waypoints are zero. A heuristic velocity that would
    make a segment infeasible is halved until it is feasible (down to zero).
    """
def multipoint_trapezoidal(q: numpy.typing.ArrayLike, *, amax: numpy.typing.ArrayLike, vmax: numpy.typing.ArrayLike, v0: numpy.typing.ArrayLike = 0.0, vn: numpy.typing.ArrayLike = 0.0, heuristic: bool = True, t0: float = 0.0) -> Trajectory:
    """
    Trapezoidal segments through the waypoints q, shape (n,) or (n, dof).
    
    Waypoint velocities are zero, or with heuristic=True sign(dq) * vmax where the motion keeps
    its direction and zero where it reverses; v0, vn are imposed at the ends. Each segment is
    the minimum-time profile under amax, vmax, synchronised across axes. A heuristic velocity
    that would make a segment infeasible is halved until it is feasible (down to zero).
    A repeated waypoint adds a segment of zero duration; waypoints that are all equal give a
    trajectory of zero duration (t0 == t1). Limits as trapezoidal's (magnitudes up to 1e15).
    """
def orientation_spline(times: numpy.typing.ArrayLike, rotations: numpy.typing.ArrayLike, *, method: str = 'cubic', w0: numpy.typing.ArrayLike | None = None, w1: numpy.typing.ArrayLike | None = None) -> OrientationSpline:
    """
    A smooth rotation R(t) through waypoint rotations at strictly increasing times.
    
    rotations: (n, 3, 3) rotation matrices or (n, 4) unit quaternions in the order (x, y, z, w)
    (scipy's and ROS's order); each is checked to 1e-6.
    
    method:
      - "cubic" (default): on each interval R(t) = R_i Exp(theta(t)) with theta a cubic in the
        tangent space; the knot angular velocities make the angular acceleration continuous (C2
        on SO(3)). They solve a block-tridiagonal system, nonlinear through the derivative of
        the right Jacobian, by Newton's method (Park & Ravani's construction). Where steps near
        pi meet short intervals no such spline may exist: rvc.InvalidInputError then names the
        largest step (add waypoints, lengthen the intervals, or use "squad").
      - "squad": Shoemake's spherical quadrangle interpolation, C1: its inner control points are
        chosen for unequal intervals so that the angular velocity is continuous, at waypoint i
        the body angular velocity (Log(R_{i-1}^T R_i) + Log(R_i^T R_{i+1})) / (t_{i+1} - t_{i-1}).
      - "slerp": the geodesic between consecutive waypoints at constant angular velocity (C0).
    
    w0, w1: angular velocities (rad/s, base frame) at t0 and t1. Without them "cubic" takes zero
    angular acceleration at the ends (natural) and "squad" its end control points at the
    waypoints; "slerp" accepts neither. For "squad" an end rate must leave its control point
    within pi/2 of the waypoint (where its slerps stay continuous): a faster one is refused.
    
    The result's sample(t) gives R (N, 3, 3), w (N, 3) the angular velocity in the base frame
    (dR/dt = [w]x R, the frame of a Jacobian's angular rows) and dw (N, 3), all exact (no
    differences). Outside [t0, t1] R holds its end value with w = dw = 0. Consecutive
    rotations pi apart (the geodesic is not unique) and non-rotations raise rvc.InvalidInputError.
    """
def polynomial(q0: numpy.typing.ArrayLike, q1: numpy.typing.ArrayLike, *, t0: float = 0.0, t1: float | None = None, duration: float | None = None, order: int = 5, v0: numpy.typing.ArrayLike = 0.0, v1: numpy.typing.ArrayLike = 0.0, a0: numpy.typing.ArrayLike = 0.0, a1: numpy.typing.ArrayLike = 0.0, j0: numpy.typing.ArrayLike = 0.0, j1: numpy.typing.ArrayLike = 0.0) -> Trajectory:
    """
    Point-to-point polynomial of order 3, 5 or 7 on [t0, t1] (or [t0, t0 + duration]).
    
    Order 3 meets positions and velocities, 5 also accelerations, 7 also jerks (B&M 2.1).
    q0, q1 are numbers or arrays (one entry per dof); the derivatives are numbers or arrays.
    """
def smoothing_spline(t: numpy.typing.ArrayLike, q: numpy.typing.ArrayLike, *, mu: float, weights: numpy.typing.ArrayLike | None = None, v0: numpy.typing.ArrayLike = 0.0, vn: numpy.typing.ArrayLike = 0.0) -> Trajectory:
    """
    Smoothing cubic spline (B&M 4.4.5): minimises mu * sum w_k (q_k - s(t_k))^2 +
    (1 - mu) * integral s''(t)^2 dt with s'(t_0) = v0, s'(t_n) = vn imposed.
    
    A larger weight fits its point more closely; inf makes the spline pass through it, 0
    ignores it. mu in (0, 1]: mu = 1 interpolates. O(n): one banded system.
    """
def sphere_path(center: numpy.typing.ArrayLike, radius: float, points: numpy.typing.ArrayLike, *, tolerance: float = 1e-09) -> Path:
    """
    Geodesics (great-circle arcs) through points on the sphere, in order.
    
    With orientation="normal" in rvc.traj.cartesian the end effector's z axis is the path's
    principal normal, which on a great circle points to the centre (n = d^2 gamma / ds^2).
    Points off the sphere (relative tolerance), coincident or antipodal neighbours raise
    rvc.InvalidInputError with the reason.
    """
def time_optimal(path: Trajectory, *, vmax: numpy.typing.ArrayLike, amax: numpy.typing.ArrayLike, jmax: numpy.typing.ArrayLike | None = None, grid: int = 1000, profile: bool = False) -> typing.Any:
    """
    Minimum-time timing of a geometric joint path under per-joint limits (TOPP-RA).
    
    path is any Trajectory read as a path q(s) in its own parameter s (its time axis); the
    result is a Trajectory q(t), t from 0, that follows the same path at rest at both ends with
    |qd| <= vmax and |qdd| <= amax per joint: at every point, to 1e-9 relative (the extrema of
    each piece are checked, and the limits lowered where the grid alone would overshoot them).
    
    Method: the reachability formulation of H. Pham and Q.-C. Pham (IEEE T-RO 2018) on a
    uniform grid of `grid` intervals in s, with the acceleration limits imposed at both ends of
    every interval; O(grid) work. Each grid interval becomes one quintic piece through
    path(s_i) at its breaks.
    
    With jmax, a documented approximation: the time-optimal s(t) is averaged over the shortest
    window tau (searched from amax/jmax) for which |qddd| <= jmax everywhere, B&M's view of a
    double-S as a filtered trapezoid; the duration grows by about tau. It is a jerk-bounded
    timing near the optimum, not the jerk-limited optimum.
    
    With profile=True, returns (trajectory, {"s", "sd", "u", "t"}): the timing law at the grid
    points (sd = ds/dt, u = d2s/dt2 on each interval).
    
    Raises rvc.InvalidInputError for limits <= 0, NaN or of the wrong size, a grid outside
    [2, 1e6], a path of zero duration, or a path whose derivative vanishes (a cusp) or jumps (a
    corner) inside it, naming s; rvc.InfeasibleTrajectoryError when no timing exists.
    """
def trapezoidal(q0: numpy.typing.ArrayLike, q1: numpy.typing.ArrayLike, *, t0: float = 0.0, duration: float | None = None, tc: float | None = None, amax: numpy.typing.ArrayLike | None = None, vmax: numpy.typing.ArrayLike | None = None, v0: numpy.typing.ArrayLike = 0.0, v1: numpy.typing.ArrayLike = 0.0) -> Trajectory:
    """
    Trapezoidal velocity profile from q0 to q1 starting at t0 (B&M 3.2).
    
    Give exactly one of (duration, tc), (duration, amax), (duration, vmax), (amax, vmax);
    v0, v1 are the end velocities. tc is the acceleration time; with duration, amax and vmax
    are the acceleration and cruise velocity the profile uses; with (amax, vmax) it is the
    minimum-time profile under those limits (triangular when vmax is not reached). For several
    dof with (amax, vmax) all axes take the duration of the slowest. Infeasible requests raise
    rvc.InfeasibleTrajectoryError naming the violated condition and the limiting value.
    
    A zero move (q0 == q1, zero end velocities) with (amax, vmax) takes no time: the result is a
    trajectory of zero duration (t0 == t1) holding q0. Every input is limited to magnitudes of at
    most 1e15 (and the trajectory's times to +-1e15 s); an acceleration so large (or tc so short)
    that its phase is shorter than the times can resolve raises rvc.InvalidInputError naming the
    largest acceleration that can be represented.
    """

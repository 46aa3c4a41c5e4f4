"""Perception: ArUco markers seen by simulated cameras give the poses of tools and containers.

Seed 000, 4.1 and Fig. 16: an ArUco marker is attached to each tool and its pose is detected from a 2D
RGB camera image.  Here cameras render with PyBullet's TinyRenderer, ``cv2.aruco.ArucoDetector`` finds
the markers and ``cv2.solvePnP`` (IPPE_SQUARE) with the camera's intrinsics gives their poses; the
object's pose follows from where its marker sits on it (``kb/props.yaml``).  Food carries no marker:
it is located from the camera's depth and instance mask (an RGB-D sensor), top surface and main axis.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np
import pybullet as p

from executor.world import Pose, World
from kb.props import PropSpec

__all__ = ["Camera", "Detection", "default_cameras", "perceive", "perceive_object", "render"]

_CV_FROM_GL = np.diag([1.0, -1.0, -1.0])


@dataclass(frozen=True)
class Camera:
    """A pinhole camera fixed above the table: eye, target, vertical field of view, image size."""

    name: str
    eye: tuple[float, float, float]
    target: tuple[float, float, float]
    fov: float = 55.0
    width: int = 1024
    height: int = 768

    @property
    def view(self) -> list[float]:
        return p.computeViewMatrix(self.eye, self.target, (0, 0, 1))

    @property
    def projection(self) -> list[float]:
        return p.computeProjectionMatrixFOV(self.fov, self.width / self.height, 0.05, 3.0)

    @property
    def intrinsics(self) -> np.ndarray:
        """K of the rendered image: the TinyRenderer's projection as a pinhole camera matrix."""
        f = (self.height / 2) / math.tan(math.radians(self.fov) / 2)
        return np.array([[f, 0, self.width / 2], [0, f, self.height / 2], [0, 0, 1]], dtype=np.float64)

    @property
    def world_from_cv(self) -> np.ndarray:
        """4x4 pose of the OpenCV camera frame (x right, y down, z forward) in the world."""
        v = np.asarray(self.view, dtype=np.float64).reshape(4, 4).T  # world -> GL camera
        gl_from_world = v
        world_from_gl = np.linalg.inv(gl_from_world)
        out = np.eye(4)
        out[:3, :3] = world_from_gl[:3, :3] @ _CV_FROM_GL
        out[:3, 3] = world_from_gl[:3, 3]
        return out


def default_cameras() -> tuple[Camera, ...]:
    """Two scene cameras facing the robot across the table, one over each half (Fig. 15/16)."""
    return (
        Camera("left", (-0.28, 0.92, 0.58), (-0.28, 0.40, 0.0), fov=45.0, width=1280, height=960),
        Camera("right", (0.28, 0.92, 0.58), (0.28, 0.40, 0.0), fov=45.0, width=1280, height=960),
    )


def head_camera(world: World, at: tuple[float, float, float] | None = None) -> Camera | None:
    """A mobile robot's camera head (``Platform.head``) where the platform stands now (seed 002, V:
    the robot's active camera head), gazing at ``at`` (else straight ahead), or None.  It looks from
    the robot's side of the table, where the scene cameras (across the table) see least: the far
    edge of the stove.  Gazing at what it looks for, it sees it closer up (a narrower view)."""
    platform = world.robot.platform
    if platform is None or platform.head is None:
        return None
    (ex, ey, ez), (tx, ty, tz) = platform.head
    x = world.platform_x
    target, fov = ((x + tx, ty, tz), 60.0) if at is None else (at, 45.0)
    return Camera("head", (x + ex, ey, ez), target, fov=fov, width=1280, height=960)


@dataclass(frozen=True)
class Detection:
    """An object's perceived pose: from a marker (id, corner pixels) or from depth (marker id -1)."""

    name: str
    pose: Pose
    camera: str
    marker: int
    pixels: float


def render(world: World, cam: Camera) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """RGB (HxWx3 uint8), depth buffer and instance mask of one camera, by the TinyRenderer."""
    _, _, rgba, depth, seg = p.getCameraImage(
        cam.width,
        cam.height,
        cam.view,
        cam.projection,
        renderer=p.ER_TINY_RENDERER,
        physicsClientId=world.sim,
    )
    rgb = np.reshape(np.asarray(rgba, dtype=np.uint8), (cam.height, cam.width, 4))[:, :, :3]
    return (
        rgb,
        np.reshape(np.asarray(depth), (cam.height, cam.width)),
        np.reshape(np.asarray(seg), (cam.height, cam.width)),
    )


def _detector() -> cv2.aruco.ArucoDetector:
    params = cv2.aruco.DetectorParameters()
    params.cornerRefinementMethod = cv2.aruco.CORNER_REFINE_APRILTAG
    params.cornerRefinementWinSize = 4
    params.cornerRefinementMinAccuracy = 0.01
    return cv2.aruco.ArucoDetector(cv2.aruco.getPredefinedDictionary(cv2.aruco.DICT_4X4_50), params)


def _matrix(pose: Pose) -> np.ndarray:
    m = np.eye(4)
    m[:3, :3] = np.asarray(p.getMatrixFromQuaternion(pose[1])).reshape(3, 3)
    m[:3, 3] = pose[0]
    return m


def _pose(m: np.ndarray) -> Pose:
    r = m[:3, :3]
    # quaternion from rotation matrix (x, y, z, w)
    tr = np.trace(r)
    if tr > 0:
        s = math.sqrt(tr + 1.0) * 2
        q = ((r[2, 1] - r[1, 2]) / s, (r[0, 2] - r[2, 0]) / s, (r[1, 0] - r[0, 1]) / s, 0.25 * s)
    elif r[0, 0] > r[1, 1] and r[0, 0] > r[2, 2]:
        s = math.sqrt(1.0 + r[0, 0] - r[1, 1] - r[2, 2]) * 2
        q = (0.25 * s, (r[0, 1] + r[1, 0]) / s, (r[0, 2] + r[2, 0]) / s, (r[2, 1] - r[1, 2]) / s)
    elif r[1, 1] > r[2, 2]:
        s = math.sqrt(1.0 + r[1, 1] - r[0, 0] - r[2, 2]) * 2
        q = ((r[0, 1] + r[1, 0]) / s, 0.25 * s, (r[1, 2] + r[2, 1]) / s, (r[0, 2] - r[2, 0]) / s)
    else:
        s = math.sqrt(1.0 + r[2, 2] - r[0, 0] - r[1, 1]) * 2
        q = ((r[0, 2] + r[2, 0]) / s, (r[1, 2] + r[2, 1]) / s, 0.25 * s, (r[1, 0] - r[0, 1]) / s)
    n = math.sqrt(sum(v * v for v in q))
    return (float(m[0, 3]), float(m[1, 3]), float(m[2, 3])), tuple(float(v / n) for v in q)  # type: ignore[return-value]


def marker_poses(
    rgb: np.ndarray, cam: Camera, sizes: dict[int, float]
) -> dict[int, tuple[np.ndarray, float]]:
    """World pose (4x4) and pixel area of every known marker in one image (seed 000, 4.1)."""
    gray = cv2.cvtColor(rgb, cv2.COLOR_RGB2GRAY)
    corners, ids, _ = _detector().detectMarkers(gray)
    out: dict[int, tuple[np.ndarray, float]] = {}
    if ids is None:
        return out
    k = cam.intrinsics
    for c, mid in zip(corners, ids.flatten(), strict=True):
        mid = int(mid)
        if mid not in sizes:
            continue
        s = sizes[mid] / 2
        obj = np.array([[-s, s, 0], [s, s, 0], [s, -s, 0], [-s, -s, 0]], dtype=np.float64)
        img = c.reshape(4, 2).astype(np.float64)
        n_sol, rvecs, tvecs, errs = cv2.solvePnPGeneric(obj, img, k, None, flags=cv2.SOLVEPNP_IPPE_SQUARE)
        if not n_sol:
            continue
        # IPPE's two-fold ambiguity of a small planar square: of the solutions that reproject
        # well, take the one whose face looks up (every marker lies face up on its prop).
        best_err = min(float(e) for e in np.ravel(errs))
        cands = []
        for rv, tv, e in zip(rvecs, tvecs, np.ravel(errs), strict=True):
            rot = cv2.Rodrigues(rv)[0]
            up = float((cam.world_from_cv[:3, :3] @ rot[:, 2])[2])
            if float(e) <= max(2.0 * best_err, 0.5):
                cands.append((-up, rv, tv))
        _, rvec, tvec = min(cands, key=lambda c: c[0])
        rvec, tvec = cv2.solvePnPRefineLM(obj, img, k, None, rvec, tvec)
        cam_from_marker = np.eye(4)
        cam_from_marker[:3, :3] = cv2.Rodrigues(rvec)[0]
        cam_from_marker[:3, 3] = tvec.flatten()
        area = float(cv2.contourArea(img.astype(np.float32)))
        world = cam.world_from_cv @ cam_from_marker
        if mid not in out or out[mid][1] < area:
            out[mid] = (world, area)
    return out


def _marker_in_object(spec: PropSpec) -> np.ndarray:
    assert spec.marker is not None
    m = np.eye(4)
    m[:3, 3] = spec.marker.at
    return m


def perceive(
    world: World, names: list[str] | None = None, cameras: tuple[Camera, ...] | None = None
) -> dict[str, Detection]:
    """Perceived poses of objects (all with markers, or ``names``): best view over the cameras.

    Markers give the pose of tools and containers; objects without one (food) are located from
    depth and the instance mask.  Objects no camera sees are missing from the result.
    """
    cameras = cameras or default_cameras()
    want = [n for n in (names or list(world.bodies)) if n in world.bodies]
    by_marker = {world.bodies[n].spec.marker.id: n for n in want if world.bodies[n].spec.marker is not None}
    sizes = {mid: world.bodies[n].spec.marker.size for mid, n in by_marker.items()}  # type: ignore[union-attr]
    unmarked = [
        n for n in want if world.bodies[n].spec.marker is None and world.bodies[n].spec.kind == "food"
    ]
    best: dict[str, Detection] = {}
    for cam in cameras:
        rgb, depth, seg = render(world, cam)
        for mid, (m_world, area) in marker_poses(rgb, cam, sizes).items():
            name = by_marker[mid]
            obj_world = m_world @ np.linalg.inv(_marker_in_object(world.bodies[name].spec))
            if name not in best or best[name].pixels < area:
                best[name] = Detection(name, _pose(obj_world), cam.name, mid, area)
        for name in unmarked:
            det = _from_depth(world, name, cam, depth, seg)
            if det is not None and (name not in best or best[name].pixels < det.pixels):
                best[name] = det
    return best


def perceive_object(world: World, name: str, cameras: tuple[Camera, ...] | None = None) -> Detection | None:
    """The perceived pose of one object, or None when no camera sees it."""
    return perceive(world, [name], cameras).get(name)


def _from_depth(world: World, name: str, cam: Camera, depth: np.ndarray, seg: np.ndarray) -> Detection | None:
    """Locate an unmarked object from depth pixels of its instance mask: top centre and main axis."""
    ids = world.ids_of(name)
    mask = np.isin(seg & ((1 << 24) - 1), ids) & (seg >= 0)
    count = int(mask.sum())
    if count < 30:
        return None
    v, u = np.nonzero(mask)
    d = depth[v, u]
    near, far = 0.05, 3.0
    z_eye = far * near / (far - (far - near) * d)  # linear depth along the optical axis
    k = cam.intrinsics
    x = (u + 0.5 - k[0, 2]) / k[0, 0] * z_eye
    y = (v + 0.5 - k[1, 2]) / k[1, 1] * z_eye
    pts = np.stack([x, y, z_eye, np.ones_like(x)])
    w = (cam.world_from_cv @ pts)[:3].T
    spec = world.bodies[name].spec if name in world.bodies else None
    top = float(np.percentile(w[:, 2], 97))
    upper = w[w[:, 2] > top - 0.012]
    cx, cy = float(np.mean(upper[:, 0])), float(np.mean(upper[:, 1]))
    xy = upper[:, :2] - (cx, cy)
    yaw = 0.0
    if len(xy) > 5:
        evals, evecs = np.linalg.eigh(np.cov(xy.T))
        major = evecs[:, int(np.argmax(evals))]
        yaw = math.atan2(major[1], major[0])
    height = spec.height if spec is not None else 0.0
    pose = ((cx, cy, top - height), tuple(p.getQuaternionFromEuler((0, 0, yaw))))
    return Detection(name, pose, cam.name, -1, float(count))  # type: ignore[arg-type]

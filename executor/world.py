"""The simulated kitchen: a PyBullet world built from one scene file and one robot file.

Seed 000, 4.1 and Fig. 15: a dual-arm robot at a table with a left and a right storage space, a work
space between them and a stove.  Two Franka Panda arms from ``pybullet_data`` stand on fixed bases;
every prop is built from ``kb/props.yaml`` (see :mod:`kb.props`).  The world keeps two PyBullet
clients: ``sim`` runs the physics, ``plan`` is a static twin used only for collision checking by the
motion planner, synchronised from ``sim`` before each query (so planning never disturbs physics).
"""

from __future__ import annotations

import math
import random
import shutil
import tempfile
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path

import cv2
import numpy as np
import pybullet as p
import pybullet_data

from executor.meshes import write_ellipsoid_obj, write_quad_obj
from kb.layout import TABLE
from kb.props import MARKER_BORDER, PropSpec, scene_props
from kb.scene import Robot, Scene, SceneError, SceneObject

__all__ = ["World", "ArmModel", "HOME", "TABLE_TOP", "ARM_JOINTS", "EE_LINK", "FINGERS", "HAND_LINK"]

TABLE_TOP = 0.0
ARM_JOINTS = (0, 1, 2, 3, 4, 5, 6)
FINGERS = (9, 10)
HAND_LINK = 8
EE_LINK = 11
HOME = (0.0, -0.6, 0.0, -2.4, 0.0, 1.9, 0.785)
FINGER_OPEN = 0.04
DT = 1.0 / 240.0
# half extents of a mobile platform's box (Robot.platform): 50 x 40 cm, from the floor to the table top
PLATFORM_HALF = (0.25, 0.20, 0.36)
# How deep two objects standing on the table may start inside each other: the solver pushes them a few
# millimetres apart while the world settles; from a deeper start it throws them across the table.
START_OVERLAP = 0.005

Pose = tuple[tuple[float, float, float], tuple[float, float, float, float]]


@dataclass
class ArmModel:
    """One Panda arm: its hand name, body ids in the simulation and the planning twin, limits."""

    hand: str
    body: int
    twin: int
    base: tuple[float, float, float]
    lower: tuple[float, ...]
    upper: tuple[float, ...]
    max_velocity: tuple[float, ...]
    max_force: tuple[float, ...]


@dataclass
class Body:
    """A simulated object body: its scene name, prop spec, sim id, twin id (or -1)."""

    name: str
    spec: PropSpec
    id: int
    twin: int
    piece_of: str | None = None


@dataclass
class Hold:
    """An object held by a hand: the constraint and the object's pose in the grasp-point frame.

    contents: what lay in or on it when it was grasped (the egg in the bowl): carried with it."""

    name: str
    constraint: int
    in_ee: Pose
    grasp: str = ""
    contents: tuple[str, ...] = ()


@dataclass
class WorldState:
    """Symbolic state kept beside the geometry: states of objects (cut, on/off, temperatures)."""

    states: dict[str, set[str]] = field(default_factory=dict)
    temperature: dict[str, float] = field(default_factory=dict)
    cooked: dict[str, float] = field(default_factory=dict)
    heat_level: dict[str, str] = field(default_factory=dict)


def _yaw_quat(yaw_deg: float) -> tuple[float, float, float, float]:
    return tuple(p.getQuaternionFromEuler((0.0, 0.0, math.radians(yaw_deg))))  # type: ignore[return-value]


class World:
    """A PyBullet world for one scene and one robot (seed 000, Fig. 15).

    ``perturb`` = (metres, degrees): every object standing directly in a place starts that far (uniformly)
    from its scene pose, drawn from ``seed``.  ``gui`` opens the PyBullet window instead of DIRECT.
    ``parents`` names the parent class of each class the ontology lacks (a plan's ``extension``):
    their objects take the props of their nearest known class.
    """

    def __init__(
        self,
        scene: Scene,
        robot: Robot,
        *,
        seed: int = 0,
        perturb: tuple[float, float] | None = None,
        gui: bool = False,
        parents: Mapping[str, str] | None = None,
    ) -> None:
        self.scene = scene
        self.robot = robot
        self.seed = seed
        self.rng = random.Random(seed)
        self.sim = p.connect(p.GUI if gui else p.DIRECT)
        self.plan = p.connect(p.DIRECT)
        self.tmp = Path(tempfile.mkdtemp(prefix="sous-world-"))
        self.time = 0.0
        self.specs = scene_props(scene, parents)
        self.bodies: dict[str, Body] = {}
        self.by_id: dict[int, str] = {}
        self.particles: dict[str, list[int]] = {}
        self.pieces: dict[str, list[str]] = {}
        self.holds: dict[str, Hold] = {}
        # food stuck on a tool's end -> (the tool, the constraint) (executor.working.carry_on_end)
        self.stuck: dict[str, tuple[str, int]] = {}
        # spots of places taken by objects on their way there (x, y, half extents; executor.grasping)
        self.reserved: dict[str, tuple[float, float, float, float]] = {}
        self.state = WorldState()
        self.switch_link: dict[str, int] = {}
        self.fixed_poses: dict[str, Pose] = {}
        self._textures: dict[int, int] = {}
        # called with the world after every physics step (executor.video.Video records frames so)
        self.watchers: list[Callable[[World], None]] = []
        for c in (self.sim, self.plan):
            p.setAdditionalSearchPath(pybullet_data.getDataPath(), physicsClientId=c)
        p.setGravity(0, 0, -9.81, physicsClientId=self.sim)
        p.setTimeStep(DT, physicsClientId=self.sim)
        self._quad = write_quad_obj(self.tmp / "quad.obj")
        self.table = self._build_table()
        self.arms: dict[str, ArmModel] = {
            a.hand: self._build_arm(a.hand, a.base, a.model) for a in robot.arms
        }
        self.platform = self._build_platform() if robot.platform is not None else None
        nominal = self._build_objects(perturb)
        try:
            self._check_apart(nominal)
        except SceneError:
            self.close()
            raise
        self.settle(0.5)

    # --- building -----------------------------------------------------------------------------------

    def _build_table(self) -> tuple[int, int]:
        ids = []
        x0, x1, y0, y1 = TABLE  # the table top the scenes' places lie on (kb.layout)
        half = ((x1 - x0) / 2, (y1 - y0) / 2, 0.025)
        for c in (self.sim, self.plan):
            col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=c)
            vis = p.createVisualShape(
                p.GEOM_BOX, halfExtents=half, rgbaColor=(0.93, 0.93, 0.90, 1), physicsClientId=c
            )
            center = ((x0 + x1) / 2, (y0 + y1) / 2, TABLE_TOP - 0.025)
            ids.append(p.createMultiBody(0, col, vis, center, physicsClientId=c))
            p.changeDynamics(ids[-1], -1, lateralFriction=0.6, physicsClientId=c)
        return ids[0], ids[1]

    def _build_arm(self, hand: str, base: tuple[float, float, float], model: str) -> ArmModel:
        orn = p.getQuaternionFromEuler((0, 0, math.pi / 2))
        ids = []
        for c in (self.sim, self.plan):
            # the planning twin needs no visual shapes (loading the Panda's meshes is most of its cost);
            # the second arm in the simulation reuses the first one's graphics shapes
            flags = p.URDF_IGNORE_VISUAL_SHAPES if c == self.plan else p.URDF_ENABLE_CACHED_GRAPHICS_SHAPES
            body = p.loadURDF(model, base, orn, useFixedBase=True, flags=flags, physicsClientId=c)
            for j, q in zip(ARM_JOINTS, HOME, strict=True):
                p.resetJointState(body, j, q, physicsClientId=c)
            for j in FINGERS:
                p.resetJointState(body, j, FINGER_OPEN, physicsClientId=c)
            ids.append(body)
        body = ids[0]
        infos = [p.getJointInfo(body, j, physicsClientId=self.sim) for j in ARM_JOINTS]
        for j in FINGERS:
            p.changeDynamics(body, j, lateralFriction=1.5, spinningFriction=0.01, physicsClientId=self.sim)
        for j, q in zip(ARM_JOINTS, HOME, strict=True):
            p.setJointMotorControl2(
                body, j, p.POSITION_CONTROL, q, force=infos[j][10], physicsClientId=self.sim
            )
        for j in FINGERS:
            p.setJointMotorControl2(
                body, j, p.POSITION_CONTROL, FINGER_OPEN, force=40, physicsClientId=self.sim
            )
        return ArmModel(
            hand,
            body,
            ids[1],
            base,
            tuple(i[8] for i in infos),
            tuple(i[9] for i in infos),
            tuple(i[11] for i in infos),
            tuple(i[10] for i in infos),
        )

    def _build_platform(self) -> int:
        """The mobile platform under the arms (``Robot.platform``): a box below the table top in front
        of the table, drawn only.  It has no collision shape: the arms' bases stand on it, and what
        the arms may touch is the table and the objects, not the platform."""
        vis = p.createVisualShape(p.GEOM_BOX, halfExtents=PLATFORM_HALF, rgbaColor=(0.35, 0.38, 0.45, 1),
                                  physicsClientId=self.sim)
        return p.createMultiBody(0, -1, vis, self._platform_center(), physicsClientId=self.sim)

    def _platform_center(self) -> tuple[float, float, float]:
        bases = [a.base for a in self.arms.values()]
        x = sum(b[0] for b in bases) / len(bases)
        y = min(b[1] for b in bases) - PLATFORM_HALF[1] + 0.1
        return x, y, TABLE_TOP - PLATFORM_HALF[2]

    @property
    def platform_x(self) -> float:
        """Where the mobile platform's centre stands along the table's front edge (x, metres)."""
        return sum(a.base[0] for a in self.arms.values()) / len(self.arms)

    def stand_for(self, at: tuple[float, float]) -> float:
        """Where on its rail the platform stops for a point ``at`` of the table (seed 002, VI.B): the
        arms' centre ``standoff`` from it, on the side nearer to where the platform stands (the shorter
        drive); on the rail's end nearest to that when the rail ends first."""
        platform = self.robot.platform
        if platform is None:
            raise ValueError(f"the robot {self.robot.name} has no mobile platform")
        bases_y = sum(a.base[1] for a in self.arms.values()) / len(self.arms)
        dy = abs(at[1] - bases_y)
        off = math.sqrt(max(0.0, platform.standoff ** 2 - dy ** 2))
        lo, hi = platform.rail
        stands = [min(max(at[0] + s * off, lo), hi) for s in (-1.0, 1.0)]
        # (to the millimetre: both sides stand the standoff off where the rail allows, and rounding noise
        # must not choose the longer drive)
        return min(stands, key=lambda x: (round(abs(math.hypot(x - at[0], dy) - platform.standoff), 3),
                                          abs(x - self.platform_x)))

    def move_platform(self, dx: float) -> None:
        """Move the mobile platform, and every arm on it, by ``dx`` along the table's front edge, in the
        simulation and the planning twin (seed 002, VI.B: the robot drives).  The arms keep their joint
        configurations; what a hand holds follows it through the hold's constraint as the physics steps."""
        if self.platform is None:
            raise ValueError(f"the robot {self.robot.name} has no mobile platform")
        for arm in self.arms.values():
            arm.base = (arm.base[0] + dx, arm.base[1], arm.base[2])
            for body, c in ((arm.body, self.sim), (arm.twin, self.plan)):
                # PyBullet's base pose is the base link's inertial frame (5 cm above the Panda's origin)
                (x, y, z), orn = p.getBasePositionAndOrientation(body, physicsClientId=c)
                p.resetBasePositionAndOrientation(body, (x + dx, y, z), orn, physicsClientId=c)
        p.resetBasePositionAndOrientation(self.platform, self._platform_center(), (0, 0, 0, 1),
                                          physicsClientId=self.sim)

    def _marker_texture(self, marker_id: int) -> int:
        if marker_id not in self._textures:
            dictionary = cv2.aruco.getPredefinedDictionary(cv2.aruco.DICT_4X4_50)
            px = 240
            img = cv2.aruco.generateImageMarker(dictionary, marker_id, px)
            pad = int(px * MARKER_BORDER)
            img = cv2.copyMakeBorder(img, pad, pad, pad, pad, cv2.BORDER_CONSTANT, value=255)
            path = self.tmp / f"marker_{marker_id}.png"
            cv2.imwrite(str(path), cv2.cvtColor(img, cv2.COLOR_GRAY2BGR))
            self._textures[marker_id] = p.loadTexture(str(path), physicsClientId=self.sim)
        return self._textures[marker_id]

    def _shapes(self, spec: PropSpec, c: int, mesh_half: str = "") -> tuple[int, int]:
        kinds, halves, radii, lengths, files, scales, poss, orns, colors = [], [], [], [], [], [], [], [], []

        def add(
            kind: int,
            at,
            orn=(0, 0, 0, 1),
            half=(0, 0, 0),
            radius=0.0,
            length=0.0,
            fname="",
            color=(1, 1, 1, 1),
        ) -> None:
            kinds.append(kind)
            halves.append(half)
            radii.append(radius)
            lengths.append(length)
            files.append(fname)
            scales.append((1, 1, 1))
            poss.append(at)
            orns.append(orn)
            colors.append(color)

        for part in spec.parts:
            if part.shape == "box":
                add(p.GEOM_BOX, part.at, half=tuple(d / 2 for d in part.dims), color=part.color)
            elif part.shape == "cylinder":
                add(p.GEOM_CYLINDER, part.at, radius=part.dims[0], length=part.dims[1], color=part.color)
            elif part.shape == "ellipsoid":
                fname = self.tmp / f"ellipsoid_{'_'.join(f'{d:.4f}' for d in part.dims)}{mesh_half}.obj"
                if not fname.exists():
                    write_ellipsoid_obj(fname, part.dims, mesh_half)  # type: ignore[arg-type]
                add(p.GEOM_MESH, part.at, fname=str(fname), color=part.color)
            else:  # ring: the wall of a container as segments of boxes
                radius, height, thick, segments = part.dims
                n = int(segments)
                seg_len = 2 * radius * math.tan(math.pi / n) + 0.002
                for k in range(n):
                    a = 2 * math.pi * k / n
                    r = radius - thick / 2
                    at = (part.at[0] + r * math.cos(a), part.at[1] + r * math.sin(a), part.at[2])
                    add(
                        p.GEOM_BOX,
                        at,
                        orn=p.getQuaternionFromEuler((0, 0, a)),
                        half=(thick / 2, seg_len / 2, height / 2),
                        color=part.color,
                    )
        col = p.createCollisionShapeArray(
            kinds,
            radii=radii,
            halfExtents=halves,
            lengths=lengths,
            fileNames=files,
            meshScales=scales,
            collisionFramePositions=poss,
            collisionFrameOrientations=orns,
            physicsClientId=c,
        )
        vis = -1
        if c == self.sim:
            vis = p.createVisualShapeArray(
                kinds,
                radii=radii,
                halfExtents=halves,
                lengths=lengths,
                fileNames=files,
                meshScales=scales,
                rgbaColors=colors,
                visualFramePositions=poss,
                visualFrameOrientations=orns,
                physicsClientId=c,
            )
        return col, vis

    def build_body(
        self,
        name: str,
        spec: PropSpec,
        pos: tuple[float, float, float],
        orn: tuple[float, float, float, float],
        *,
        mesh_half: str = "",
        piece_of: str | None = None,
        twin: bool = True,
    ) -> Body:
        """Create the simulated body (and its static planning twin) of one object at a pose."""
        ids = []
        for c in (self.sim, self.plan) if twin else (self.sim,):
            col, vis = self._shapes(spec, c, mesh_half)
            mass = 0.0 if spec.fixed or c == self.plan else spec.mass
            links: dict[str, list] = {k: [] for k in ("m", "c", "v", "p", "o", "ip", "io", "par", "jt", "ax")}

            def link(col_id: int, vis_id: int, at, links=links) -> None:
                links["m"].append(0.001 if col_id < 0 else 0.05)
                links["c"].append(col_id)
                links["v"].append(vis_id)
                links["p"].append(at)
                links["o"].append((0, 0, 0, 1))
                links["ip"].append((0, 0, 0))
                links["io"].append((0, 0, 0, 1))
                links["par"].append(0)
                links["jt"].append(p.JOINT_FIXED)
                links["ax"].append((0, 0, 1))

            marker_link = switch_link = -1
            if spec.marker is not None and c == self.sim:
                edge = spec.marker.size * (1 + 2 * MARKER_BORDER)
                mvis = p.createVisualShape(
                    p.GEOM_MESH, fileName=str(self._quad), meshScale=(edge, edge, 1), physicsClientId=c
                )
                mx, my, mz = spec.marker.at
                link(-1, mvis, (mx, my, mz + 0.0006))
                marker_link = len(links["m"]) - 1
            sw = spec.extra.get("switch")
            if sw:
                half = tuple(d / 2 for d in sw["box"])
                scol = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=c)
                svis = (
                    p.createVisualShape(
                        p.GEOM_BOX,
                        halfExtents=half,
                        rgbaColor=sw.get("color", (1, 0, 0, 1)),
                        physicsClientId=c,
                    )
                    if c == self.sim
                    else -1
                )
                link(scol, svis, tuple(sw["at"]))
                switch_link = len(links["m"]) - 1
            kw = {}
            if links["m"]:
                kw = dict(
                    linkMasses=links["m"],
                    linkCollisionShapeIndices=links["c"],
                    linkVisualShapeIndices=links["v"],
                    linkPositions=links["p"],
                    linkOrientations=links["o"],
                    linkInertialFramePositions=links["ip"],
                    linkInertialFrameOrientations=links["io"],
                    linkParentIndices=links["par"],
                    linkJointTypes=links["jt"],
                    linkJointAxis=links["ax"],
                )
            body = p.createMultiBody(mass, col, vis, pos, orn, physicsClientId=c, **kw)
            for li in range(-1, len(links["m"])):
                p.changeDynamics(
                    body,
                    li,
                    lateralFriction=spec.friction,
                    rollingFriction=0.0005,
                    spinningFriction=0.001,
                    physicsClientId=c,
                )
            if marker_link >= 0:
                p.changeVisualShape(
                    body,
                    marker_link,
                    textureUniqueId=self._marker_texture(spec.marker.id),
                    rgbaColor=(1, 1, 1, 1),
                    physicsClientId=c,
                )
            if switch_link >= 0 and c == self.sim:
                self.switch_link[name] = switch_link
            ids.append(body)
        b = Body(name, spec, ids[0], ids[1] if twin else -1, piece_of)
        self.bodies[name] = b
        self.by_id[b.id] = name
        return b

    def _build_objects(self, perturb: tuple[float, float] | None) -> dict[str, Pose]:
        """Build every object of the scene; returns the scene's own poses (before ``perturb``) of the
        objects that stand in a place rather than in or on another object."""
        scene = self.scene
        placed: dict[str, tuple[tuple[float, float, float], float]] = {}
        nominal: dict[str, Pose] = {}
        fixed = [o for o in scene.objects if o.place in scene.places and self.specs[o.name].fixed]

        def standing_z(obj: SceneObject, x: float, y: float) -> float:
            """Where an object standing in a place starts: on the table, or on top of a fixed appliance
            of that place whose footprint it stands in (a pan put on the stove: seed 000, Fig. 15)."""
            for f in fixed:
                if f.name == obj.name or f.place != obj.place:
                    continue
                fx, fy = f.at if f.at is not None else scene.places[f.place].center
                c, s = math.cos(math.radians(-f.yaw)), math.sin(math.radians(-f.yaw))
                lx, ly = c * (x - fx) - s * (y - fy), s * (x - fx) + c * (y - fy)  # in the appliance's frame
                spec = self.specs[f.name]
                x0, x1, y0, y1 = spec.footprint()
                if x0 <= lx <= x1 and y0 <= ly <= y1:
                    return TABLE_TOP + (spec.support[2] if spec.support else spec.height) + 0.001
            return TABLE_TOP + 0.001

        def pose_of(name: str) -> tuple[tuple[float, float, float], float]:
            if name in placed:
                return placed[name]
            obj = scene.object(name)
            if obj.place in scene.places:
                x, y = obj.at if obj.at is not None else scene.places[obj.place].center
                yaw = obj.yaw
                z = standing_z(obj, x, y)
                nominal[name] = ((x, y, z), _yaw_quat(yaw))
                if perturb is not None and not self.specs[name].fixed:
                    d, a = perturb
                    x += self.rng.uniform(-d, d)
                    y += self.rng.uniform(-d, d)
                    yaw += self.rng.uniform(-a, a)
                placed[name] = ((x, y, z), yaw)
            else:
                (cx, cy, cz), cyaw = pose_of(obj.place)
                holder = self.specs[obj.place]
                sx, sy, sz = holder.support or (0.0, 0.0, holder.height)
                c, s = math.cos(math.radians(cyaw)), math.sin(math.radians(cyaw))
                if obj.at is not None:
                    x, y = obj.at
                else:
                    x, y = cx + c * sx - s * sy, cy + s * sx + c * sy
                placed[name] = ((x, y, cz + sz + 0.002), cyaw + obj.yaw)
            return placed[name]

        for obj in scene.objects:
            spec = self.specs[obj.name]
            (x, y, z), yaw = pose_of(obj.name)
            if spec.kind == "liquid" and "particles" in spec.extra:
                self._build_particles(obj.name, spec, (x, y, z))
                self.state.states[obj.name] = set(obj.state)
                continue
            self.build_body(obj.name, spec, (x, y, z), _yaw_quat(yaw))
            if spec.fixed:
                # a fixed-base appliance (the stove) stands where the scene says, never perturbed
                self.fixed_poses[obj.name] = ((x, y, z), _yaw_quat(yaw))
            self.state.states[obj.name] = set(obj.state)
            self.state.temperature[obj.name] = 20.0
        return nominal

    def _check_apart(self, nominal: dict[str, Pose]) -> None:
        """Raise SceneError when objects standing in places start inside each other at the scene's
        own poses (seed 000, 4.1: every object starts apart in a storage space).

        Checked on the planning twin (static copies of the same shapes), moved to those poses and back:
        the simulation is not touched, and a random ``perturb`` of the start is not the scene's fault.
        """
        standing = [n for n in nominal if n in self.bodies and self.bodies[n].twin >= 0]
        actual = {n: p.getBasePositionAndOrientation(self.bodies[n].twin, physicsClientId=self.plan)
                  for n in standing}
        for n in standing:
            p.resetBasePositionAndOrientation(self.bodies[n].twin, *nominal[n], physicsClientId=self.plan)
        overlaps: list[tuple[float, str, str]] = []
        for k, a in enumerate(standing):
            for b in standing[k + 1:]:
                points = p.getClosestPoints(self.bodies[a].twin, self.bodies[b].twin, 0.0,
                                            physicsClientId=self.plan)
                depth = -min((q[8] for q in points), default=0.0)
                if depth > START_OVERLAP:
                    overlaps.append((depth, a, b))
        for n in standing:
            p.resetBasePositionAndOrientation(self.bodies[n].twin, *actual[n], physicsClientId=self.plan)
        if overlaps:
            overlaps.sort(key=lambda o: (-o[0], o[1], o[2]))
            listed = ", ".join(f"{a} and {b} ({depth * 1000:.0f} mm)" for depth, a, b in overlaps[:6])
            more = f" and {len(overlaps) - 6} more pairs" if len(overlaps) > 6 else ""
            raise SceneError(
                f"{self.scene.source or self.scene.name}: scene {self.scene.name} cannot be simulated: objects "
                f"start inside each other: {listed}{more}. Give them `at` positions further apart (the props' "
                "sizes are in kb/props.yaml), or choose a scene laid out for the simulation with --scene"
            )

    def _build_particles(self, name: str, spec: PropSpec, at: tuple[float, float, float]) -> None:
        """A liquid as a few small spheres (seed 000's oil): pouring moves them physically."""
        count = int(spec.extra["particles"].get("count", 6))
        radius = float(spec.extra["particles"].get("radius", 0.008))
        col = p.createCollisionShape(p.GEOM_SPHERE, radius=radius, physicsClientId=self.sim)
        color = spec.parts[0].color
        vis = p.createVisualShape(p.GEOM_SPHERE, radius=radius, rgbaColor=color, physicsClientId=self.sim)
        ids = []
        for k in range(count):
            ox = (k % 2 - 0.5) * 2.2 * radius
            oy = ((k // 2) % 2 - 0.5) * 2.2 * radius
            oz = radius + 0.002 + (k // 4) * 2.2 * radius
            body = p.createMultiBody(
                spec.mass, col, vis, (at[0] + ox, at[1] + oy, at[2] + oz), physicsClientId=self.sim
            )
            p.changeDynamics(
                body, -1, lateralFriction=spec.friction, rollingFriction=0.0001, physicsClientId=self.sim
            )
            ids.append(body)
            self.by_id[body] = name
        self.particles[name] = ids
        self.state.temperature[name] = 20.0

    # --- stepping and reading ------------------------------------------------------------------------

    def step(self, n: int = 1) -> None:
        for _ in range(n):
            p.stepSimulation(physicsClientId=self.sim)
            self.time += DT
            for watch in self.watchers:
                watch(self)

    def settle(self, seconds: float) -> None:
        self.step(max(1, int(seconds / DT)))

    def pose(self, name: str) -> Pose:
        """Ground-truth pose of an object body (for effects, observation and tests, never for grasping)."""
        pos, orn = p.getBasePositionAndOrientation(self.bodies[name].id, physicsClientId=self.sim)
        return tuple(pos), tuple(orn)  # type: ignore[return-value]

    def arm_q(self, hand: str) -> tuple[float, ...]:
        arm = self.arms[hand]
        return tuple(s[0] for s in p.getJointStates(arm.body, ARM_JOINTS, physicsClientId=self.sim))

    def ee_pose(self, hand: str) -> Pose:
        s = p.getLinkState(
            self.arms[hand].body, EE_LINK, computeForwardKinematics=True, physicsClientId=self.sim
        )
        return tuple(s[4]), tuple(s[5])  # type: ignore[return-value]

    def set_arm_target(self, hand: str, q: tuple[float, ...], qd: tuple[float, ...] | None = None) -> None:
        arm = self.arms[hand]
        kwargs = {"targetVelocities": list(qd)} if qd is not None else {}
        p.setJointMotorControlArray(
            arm.body,
            ARM_JOINTS,
            p.POSITION_CONTROL,
            targetPositions=list(q),
            forces=list(arm.max_force),
            positionGains=[0.3] * 7,
            velocityGains=[1.0] * 7,
            physicsClientId=self.sim,
            **kwargs,
        )

    def set_fingers(self, hand: str, width: float, force: float = 40.0) -> None:
        arm = self.arms[hand]
        for j in FINGERS:
            p.setJointMotorControl2(
                arm.body,
                j,
                p.POSITION_CONTROL,
                width / 2,
                force=force,
                maxVelocity=0.1,
                physicsClientId=self.sim,
            )

    def finger_contacts(self, hand: str, name: str) -> tuple[bool, bool]:
        """Whether each finger of a hand touches the object (its body or any of its pieces)."""
        arm = self.arms[hand]
        ids = self.ids_of(name)
        touching = []
        for j in FINGERS:
            touching.append(any(p.getContactPoints(arm.body, b, j, physicsClientId=self.sim) for b in ids))
        return touching[0], touching[1]

    def fingers_stuck(self, hand: str, name: str) -> bool:
        """Whether an opened hand's fingers are still held shut against an object.

        PyBullet's contact between a finger's and a mesh's convex hulls can lock: the contact points of
        the squeeze persist with flipped normals and the finger motors cannot open the hand, so the
        object would be carried away by fingers that a real gripper would have opened.
        """
        arm = self.arms[hand]
        widths = [p.getJointState(arm.body, j, physicsClientId=self.sim)[0] for j in FINGERS]
        return min(widths) < FINGER_OPEN - 0.004 and any(self.finger_contacts(hand, name))

    def finger_collisions(self, hand: str, name: str, enable: bool) -> None:
        """Enable or disable contact between a hand's fingers and an object (its pieces, its particles)."""
        arm = self.arms[hand]
        for b in self.ids_of(name):
            for j in FINGERS:
                p.setCollisionFilterPair(arm.body, b, j, -1, int(enable), physicsClientId=self.sim)

    def pair_collisions(self, a: str, b: str, enable: bool) -> None:
        """Enable or disable contact between two objects (every body, piece and particle of each)."""
        for i in self.ids_of(a):
            for k in self.ids_of(b):
                for li in range(-1, p.getNumJoints(i, physicsClientId=self.sim)):
                    p.setCollisionFilterPair(i, k, li, -1, int(enable), physicsClientId=self.sim)

    def ids_of(self, name: str) -> list[int]:
        """Sim body ids of an object: its body, its pieces' bodies, or its particles."""
        if name in self.pieces:
            return [self.bodies[n].id for n in self.pieces[name] if n in self.bodies]
        if name in self.particles:
            return list(self.particles[name])
        return [self.bodies[name].id] if name in self.bodies else []

    def remove_body(self, name: str) -> None:
        b = self.bodies.pop(name)
        self.by_id.pop(b.id, None)
        p.removeBody(b.id, physicsClientId=self.sim)
        if b.twin >= 0:
            p.removeBody(b.twin, physicsClientId=self.plan)

    # --- holding ----------------------------------------------------------------------------------------

    def attach(self, hand: str, name: str, grasp: str = "") -> Hold:
        """Keep a grasped object in the hand with a fixed constraint at its current relative pose."""
        arm = self.arms[hand]
        ee_pos, ee_orn = self.ee_pose(hand)
        obj_pos, obj_orn = self.pose(name)
        inv_pos, inv_orn = p.invertTransform(ee_pos, ee_orn)
        rel_pos, rel_orn = p.multiplyTransforms(inv_pos, inv_orn, obj_pos, obj_orn)
        hs = p.getLinkState(arm.body, HAND_LINK, physicsClientId=self.sim)
        hinv = p.invertTransform(hs[0], hs[1])  # constraint frames are relative to the link COM
        in_hand = p.multiplyTransforms(hinv[0], hinv[1], obj_pos, obj_orn)
        cid = p.createConstraint(
            arm.body,
            HAND_LINK,
            self.bodies[name].id,
            -1,
            p.JOINT_FIXED,
            (0, 0, 0),
            in_hand[0],
            (0, 0, 0),
            in_hand[1],
            (0, 0, 0, 1),
            physicsClientId=self.sim,
        )
        p.changeConstraint(cid, maxForce=500, physicsClientId=self.sim)
        hold = Hold(name, cid, (tuple(rel_pos), tuple(rel_orn)), grasp)  # type: ignore[arg-type]
        self.holds[hand] = hold
        return hold

    def detach(self, hand: str) -> str | None:
        hold = self.holds.pop(hand, None)
        if hold is None:
            return None
        p.removeConstraint(hold.constraint, physicsClientId=self.sim)
        return hold.name

    def stick(self, name: str, to: str) -> None:
        """Keep a food on a tool's end (a spoonful, the butter on a knife) with a fixed constraint at
        their current relative pose.  The end is in the food: the caller keeps the pair from colliding
        (``pair_collisions``) while it holds and until the end has left the food."""
        inv = p.invertTransform(*self.pose(to))
        rel = p.multiplyTransforms(*inv, *self.pose(name))
        cid = p.createConstraint(self.bodies[to].id, -1, self.bodies[name].id, -1, p.JOINT_FIXED, (0, 0, 0), rel[0],
                                 (0, 0, 0), rel[1], (0, 0, 0, 1), physicsClientId=self.sim)
        p.changeConstraint(cid, maxForce=50, physicsClientId=self.sim)
        self.stuck[name] = (to, cid)

    def unstick(self, name: str) -> None:
        """Let go of a food stuck on a tool (:meth:`stick`): it falls from the end."""
        to, cid = self.stuck.pop(name, (None, -1))
        if to is not None:
            p.removeConstraint(cid, physicsClientId=self.sim)

    def holder_of(self, name: str) -> str | None:
        for hand, hold in self.holds.items():
            if hold.name == name:
                return hand
        return None

    # --- planning twin ------------------------------------------------------------------------------------

    def sync_twin(self) -> None:
        """Copy every body pose and joint state from the simulation into the planning twin."""
        for b in self.bodies.values():
            if b.twin < 0:
                continue
            pos, orn = p.getBasePositionAndOrientation(b.id, physicsClientId=self.sim)
            p.resetBasePositionAndOrientation(b.twin, pos, orn, physicsClientId=self.plan)
        for hand, arm in self.arms.items():
            for j, q in zip(ARM_JOINTS, self.arm_q(hand), strict=True):
                p.resetJointState(arm.twin, j, q, physicsClientId=self.plan)
            for j in FINGERS:
                q = p.getJointState(arm.body, j, physicsClientId=self.sim)[0]
                p.resetJointState(arm.twin, j, q, physicsClientId=self.plan)

    def close(self) -> None:
        for c in (self.sim, self.plan):
            try:
                p.disconnect(physicsClientId=c)
            except p.error:
                pass
        shutil.rmtree(self.tmp, ignore_errors=True)

    def __enter__(self) -> World:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def quat_angle(a: tuple[float, ...], b: tuple[float, ...]) -> float:
    """Angle in degrees between two orientations."""
    d = abs(float(np.dot(np.asarray(a), np.asarray(b))))
    return math.degrees(2 * math.acos(min(1.0, d)))

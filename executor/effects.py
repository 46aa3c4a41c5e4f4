"""Effects of motions on the world: cutting into pieces, the stove's switch, heating and frying.

Seed 000, 4.2 (Figs. 17-20): cut(half) makes two halves, turn on switches the stove on, heat and stir
fry change the food's state over time.  Cutting replaces the body by two physical half bodies at the
same place; heating follows a first-order law towards the burner's temperature for the heat level.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import pybullet as p

from executor.world import DT, World
from kb.model import ObjectNode
from kb.props import PropSpec

__all__ = ["cut_in_half", "crack", "season", "switch_stove", "update_heat", "in_container", "rim_height", "HOT",
           "FRY_TEMP", "give_states"]

HOT = 120.0
"""Degrees C above which a pan (or what is in it) counts as ``hot``."""
FRY_TEMP = 140.0
"""Food in a pan with oil at least this hot accumulates frying time."""


def cut_in_half(world: World, name: str, at: float = 0.0) -> list[str]:
    """Replace a food body by its two halves, a small gap apart along its long axis (Cut(half)).

    ``at`` is where the blade came down, along the food's long axis from its centre (the knife cuts
    where it is, not where perception put the food's centre); the two pieces are split there, at most
    0.4 of the food's half-length from the centre.
    """
    body = world.bodies[name]
    spec = body.spec
    pos, orn = world.pose(name)
    gap = float(spec.extra.get("cut", {}).get("gap", 0.012))
    rot = p.getMatrixFromQuaternion(orn)
    ax = (rot[0], rot[3], rot[6])
    world.remove_body(name)
    pieces = []
    part = spec.parts[0]
    at = max(-0.4 * part.dims[0], min(0.4 * part.dims[0], at)) if part.shape == "ellipsoid" else 0.0
    for k, half in enumerate(("+x", "-x")):
        sign = 1.0 if half == "+x" else -1.0
        piece = f"{name}#{k + 1}"
        if part.shape == "ellipsoid":
            where = tuple(pos[i] + sign * ax[i] * gap / 2 for i in range(3))
            mesh = f"{half}{at:.4f}" if abs(at) >= 1e-4 else half
            world.build_body(piece, spec, where, orn, mesh_half=mesh, piece_of=name)  # type: ignore[arg-type]
        else:
            from kb.props import Part

            dims = (part.dims[0] / 2, part.dims[1], part.dims[2])
            half_part = Part(part.shape, dims, (part.at[0], part.at[1], part.at[2]), part.color)
            hspec = PropSpec(**{**spec.__dict__, "parts": (half_part,), "mass": spec.mass / 2})
            at2 = tuple(pos[i] + sign * ax[i] * (gap / 2 + dims[0] / 2) for i in range(3))
            world.build_body(piece, hspec, at2, orn, piece_of=name)  # type: ignore[arg-type]
        world.state.temperature[piece] = world.state.temperature.get(name, 20.0)
        pieces.append(piece)
    world.pieces[name] = pieces
    states = world.state.states.setdefault(name, set())
    states.discard("whole")
    states.add("cut_half")
    return pieces


def crack(world: World, name: str) -> None:
    """An egg cracked into the container it lies in (Crack): it is no longer whole.  The shell and its
    contents stay one body, as the plan's egg node is one object."""
    states = world.state.states.setdefault(name, set())
    states.discard("whole")
    states.add("cracked")


def season(world: World, name: str) -> None:
    """Food (or a dish) a shaker was shaken over (Season): it is seasoned.  The grains are not
    simulated: the seasoning stays one object in its shaker, as the plan's seasoning node does."""
    world.state.states.setdefault(name, set()).add("seasoned")


def peel(world: World, name: str) -> None:
    """Food a peeler's blade ran along (Peel): it is peeled.  The skin is not simulated: the food
    stays one body, whole."""
    world.state.states.setdefault(name, set()).add("peeled")


def switch_stove(world: World, name: str, on: bool, level: str | None = None) -> None:
    """Turn a stove on or off: its state and the burner's colour.  Turned on to a ``level`` (an
    AdjustHeat, "reduce the heat to low", turns a stove that is on to its level), the burner heats at
    it; with none, at the level it had (high at first)."""
    states = world.state.states.setdefault(name, set())
    states.discard("on" if not on else "off")
    states.add("on" if on else "off")
    if on and level is not None:
        world.state.heat_level[name] = level
    elif on:
        world.state.heat_level.setdefault(name, "high")
    body = world.bodies[name]
    color = (0.95, 0.25, 0.05, 1) if on else (0.45, 0.1, 0.1, 1)
    p.changeVisualShape(body.id, -1, shapeIndex=1, rgbaColor=color, physicsClientId=world.sim)


def rim_height(spec: PropSpec) -> float:
    """Height of a container's rim above its frame: the top of its wall (a ring part), else its top."""
    rings = [part.top for part in spec.parts if part.shape == "ring"]
    return max(rings) if rings else spec.height


def in_container(world: World, body_id: int, container: str, *, upright: bool = True) -> bool:
    """Whether a body lies inside a container (seed 000, 3.1.1: the object node's place "in").

    Inside means: the container stands upright, the centre of the body's bounding box lies within the
    container's inner radius (in the container's frame), and the bottom of the box lies on or above the
    top of the container's floor and below its rim (so what is heaped on other contents still counts).
    A body under the container (a saucer under a cup) or above it (drops still in a cup held over a pan)
    is not inside it.  ``upright=False`` tests the same in a tilted container (what is still in a cup
    being poured out).
    """
    if container not in world.bodies:
        return False
    spec = world.bodies[container].spec
    radius = spec.inner_radius
    if radius is None:
        return False
    cpos, corn = world.pose(container)
    if upright and p.getMatrixFromQuaternion(corn)[8] < 0.8:
        return False
    lo, hi = p.getAABB(body_id, physicsClientId=world.sim)
    inv_pos, inv_orn = p.invertTransform(cpos, corn)
    centre = tuple((a + b) / 2 for a, b in zip(lo, hi, strict=True))
    (x, y, _), _ = p.multiplyTransforms(inv_pos, inv_orn, centre, (0, 0, 0, 1))
    if math.hypot(x, y) >= radius:
        return False
    # the box's lowest corner in the container's frame (its bottom when upright)
    bottom = min(
        p.multiplyTransforms(inv_pos, inv_orn, (cx, cy, cz), (0, 0, 0, 1))[0][2]
        for cx in (lo[0], hi[0])
        for cy in (lo[1], hi[1])
        for cz in (lo[2], hi[2])
    )
    floor = (spec.support or (0.0, 0.0, 0.0))[2]
    return floor - 0.006 < bottom < rim_height(spec)


def _on_burner(world: World, stove: str, pan: str) -> bool:
    spec = world.bodies[stove].spec
    (sx, sy, _), sorn = world.pose(stove)
    yaw = p.getEulerFromQuaternion(sorn)[2]
    bx, by, bz = spec.support or (0.0, 0.0, spec.height)
    cx = sx + math.cos(yaw) * bx - math.sin(yaw) * by
    cy = sy + math.sin(yaw) * bx + math.cos(yaw) * by
    (x, y, z), _ = world.pose(pan)
    return math.hypot(x - cx, y - cy) < 0.07 and abs(z - bz) < 0.02


def update_heat(world: World, seconds: float = DT) -> None:
    """Heat flow for ``seconds``: burners heat the pans on them, pans heat what is in them, food fries.

    First-order towards the burner temperature of the heat level (time constant 2 s, a compressed
    kitchen clock).  What is in a pan takes its heat through contact: food touching the pan's bottom or
    the oil in the pan follows the pan's temperature (time constant 1 s), food in the pan touching
    neither (lifted on the spatula, lying on other food) warms slowly (4 s).  Food fries (Heat, Fry,
    StirFry of seed 000, 4.2) while it is in a pan, touches the hot bottom or the oil in it, and is at
    least ``FRY_TEMP`` hot (a dry pan sears it: "fry the pork" names no oil, and neither does the Fry
    unit); frying time accumulates over those moments only.
    """
    st = world.state
    stoves = [n for n, b in world.bodies.items() if b.spec.kind == "appliance"]
    pans = [n for n, b in world.bodies.items() if b.spec.kind == "container"]
    for pan in pans:
        target = 20.0
        for stove in stoves:
            if "on" in st.states.get(stove, ()) and _on_burner(world, stove, pan):
                levels = world.bodies[stove].spec.extra.get("heat", {})
                target = float(levels.get(st.heat_level.get(stove, "high"), 240.0))
        t = st.temperature.get(pan, 20.0)
        t += (target - t) * min(1.0, seconds / 2.0)
        st.temperature[pan] = t
        _set_hot(world, pan, t)
        pan_id = world.bodies[pan].id
        oil_ids = [
            i
            for ids in world.particles.values()
            for i in ids
            if in_container(world, i, pan) or _touch(world, [i], [pan_id])
        ]
        for name in world.particles:
            if _contained(world, name, pan):
                _warm(world, name, t, seconds / 1.0)
        for n, body in list(world.bodies.items()):
            if n == pan or not in_container(world, body.id, pan):
                continue
            if body.spec.kind != "food":
                _warm(world, n, t, seconds / 1.0)
                continue
            contact = _touch(world, [body.id], [pan_id]) or _touch(world, [body.id], oil_ids)
            tn = _warm(world, n, t, seconds / (1.0 if contact else 4.0))
            if contact and tn >= FRY_TEMP:
                key = body.piece_of or n
                st.cooked[key] = st.cooked.get(key, 0.0) + seconds
                done = float(body.spec.extra.get("fry", {}).get("done", 3.0))
                if st.cooked[key] >= done:
                    states = st.states.setdefault(key, set())
                    states.discard("raw")
                    states.add("fried")


def _warm(world: World, name: str, t: float, rate: float) -> float:
    """Move an object's temperature towards ``t`` by the fraction ``rate`` (at most all the way)."""
    tn = world.state.temperature.get(name, 20.0)
    tn += (t - tn) * min(1.0, rate)
    world.state.temperature[name] = tn
    _set_hot(world, name, tn)
    return tn


def _touch(world: World, ids_a: list[int], ids_b: list[int]) -> bool:
    """Whether any body of ``ids_a`` is in contact with (or within 2 mm of) any body of ``ids_b``."""
    return any(
        p.getClosestPoints(a, b, 0.002, physicsClientId=world.sim) for a in ids_a for b in ids_b if a != b
    )


def _contained(world: World, name: str, container: str) -> bool:
    ids = world.particles.get(name) or ([world.bodies[name].id] if name in world.bodies else [])
    if not ids:
        return False
    inside = sum(in_container(world, i, container) for i in ids)
    return inside * 2 > len(ids)


def _set_hot(world: World, name: str, temp: float) -> None:
    key = world.bodies[name].piece_of if name in world.bodies and world.bodies[name].piece_of else name
    states = world.state.states.setdefault(key, set())
    if temp >= HOT:
        states.add("hot")
    elif temp < HOT - 20:
        states.discard("hot")


def give_states(world: World, ins: Sequence[ObjectNode], outs: Sequence[ObjectNode]) -> None:
    """The objects take the states the unit gives them and lose the ones it undoes (seed 000, 3.1.1:
    a unit's input and output nodes)."""
    before = {n.name: set(n.state) for n in ins}
    for n in outs:
        was, now = before.get(n.name, set()), set(n.state)
        states = world.state.states.setdefault(n.name, set())
        states -= was - now
        states |= now - was

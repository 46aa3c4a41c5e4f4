"""Reading the world's symbolic state back from geometry and contact, and checking it against a plan.

Seed 000, 3.1.1: an object node is (type, name, place, state).  After a run the executor observes, for
every object, where it is (held by a hand, in or on another object, or in a place of the table) and
its states, and compares these nodes with the plan's final object nodes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import pybullet as p

from executor.effects import in_container
from executor.world import World
from kb.model import ObjectNode, Plan

__all__ = ["observe", "support_of", "place_of_body", "compare_final", "Mismatch", "STATE_FAMILIES"]

STATE_FAMILIES: tuple[frozenset[str], ...] = (
    frozenset({"whole", "cut_half", "sliced", "diced", "cut", "cracked"}),
    frozenset({"raw", "fried", "cooked", "boiled"}),
    frozenset({"on", "off"}),
    frozenset({"hot"}),
    frozenset({"seasoned"}),
    frozenset({"peeled"}),
    # worked by a tool's end or the fingertips (executor.working): given when the end ran its path
    frozenset({"spread"}),
    frozenset({"coated"}),
    frozenset({"rolled"}),
    frozenset({"kneaded"}),
    frozenset({"mashed"}),
    frozenset({"pressed"}),
    frozenset({"dried"}),
)
"""States the executor can observe; a planned state outside these families is reported unverified."""


@dataclass(frozen=True)
class Mismatch:
    """A difference between the planned final node and the observed one."""

    object: str
    field: str
    planned: str
    observed: str

    def to_json(self) -> dict[str, str]:
        return {
            "object": self.object,
            "field": self.field,
            "planned": self.planned,
            "observed": self.observed,
        }


def _region(world: World, x: float, y: float) -> str:
    best, dist = "table", math.inf
    for place in world.scene.places.values():
        (cx, cy), (w, d) = place.center, place.size
        if abs(x - cx) <= w / 2 and abs(y - cy) <= d / 2:
            return place.name
        dd = math.hypot(x - cx, y - cy)
        if dd < dist:
            best, dist = place.name, dd
    return best


def support_of(world: World, body_id: int) -> str | None:
    """What a body rests on or in: a container it is inside, the object under it, or None (the table)."""
    me = world.by_id.get(body_id)
    for name, b in world.bodies.items():
        if name == me or b.piece_of is not None or b.spec.inner_radius is None:
            continue
        if (world.bodies.get(me) is None or world.bodies[me].piece_of != name) and in_container(
            world, body_id, name
        ):
            return name
    pts = p.getContactPoints(bodyA=body_id, physicsClientId=world.sim)
    below: dict[str, float] = {}
    for pt in pts:
        other = pt[2]
        if pt[7][2] < 0.5:  # contact normal from B to A must point up: B is under A
            continue
        name = world.by_id.get(other)
        if name is None or name == me:
            continue
        below[name] = below.get(name, 0.0) + pt[9]
    if not below:
        return None
    return max(below, key=lambda n: below[n])


def place_of_body(world: World, body_id: int) -> str:
    """Where one body is: the hand holding it, what it lies in or on (a piece's whole), else the place
    of the table under it."""
    for hand, hold in world.holds.items():
        if world.bodies.get(hold.name) is not None and world.bodies[hold.name].id == body_id:
            return f"{hand}_hand"
    sup = support_of(world, body_id)
    if sup is not None:
        b = world.bodies.get(sup)
        return b.piece_of if b is not None and b.piece_of else sup
    (x, y, _), _ = p.getBasePositionAndOrientation(body_id, physicsClientId=world.sim)
    return _region(world, x, y)


def observe(world: World) -> dict[str, ObjectNode]:
    """The observed node of every object of the scene (pieces and particles report for their object)."""
    out: dict[str, ObjectNode] = {}
    for obj in world.scene.objects:
        ids = world.ids_of(obj.name)
        body = world.bodies.get(obj.name)
        if body is not None and body.spec.fixed:  # a fixed appliance stays where it stands (the pan on it
            place = obj.place                     # is on it, not it in the pan)
        elif not ids:
            place = "gone"
        else:
            places = [place_of_body(world, i) for i in ids]
            counts = {pl: places.count(pl) for pl in places}
            place = max(counts, key=lambda pl: counts[pl])
            if obj.name in world.particles and counts[place] * 3 < 2 * len(ids):
                place = "spilled"
            elif obj.name not in world.particles and counts[place] != len(ids):
                place = "+".join(sorted(counts))
        states = tuple(sorted(world.state.states.get(obj.name, set(obj.state))))
        out[obj.name] = ObjectNode(obj.name, obj.type, place, states)
    return out


def _place_matches(world: World, planned: str, observed: str) -> bool:
    if planned == observed:
        return True
    # an object on a fixed appliance standing in a place is in that place (the pan on the stove)
    b = world.bodies.get(observed)
    if b is not None and b.spec.fixed:
        return world.scene.object(observed).place == planned
    return False


def compare_final(
    world: World, plan: Plan, observed: dict[str, ObjectNode]
) -> tuple[list[Mismatch], list[str]]:
    """Mismatches between the plan's final object nodes and the observed ones, and unverified states."""
    mismatches: list[Mismatch] = []
    unverified: list[str] = []
    for node in plan.final:
        seen = observed.get(node.name)
        if seen is None:
            mismatches.append(Mismatch(node.name, "object", node.name, "absent"))
            continue
        if not _place_matches(world, node.place, seen.place):
            mismatches.append(Mismatch(node.name, "place", node.place, seen.place))
        for s in node.state:
            family = next((f for f in STATE_FAMILIES if s in f), None)
            if family is None:
                unverified.append(f"{node.name}:{s}")
                continue
            got = sorted(set(seen.state) & family)
            if s not in seen.state:
                mismatches.append(Mismatch(node.name, "state", s, ",".join(got) or "none"))
    return mismatches, unverified

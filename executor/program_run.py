"""Running Flexible Programs (seed 002, III.B and VI.B).

The task tree is processed depth first, left to right.  In every inner node each seat gets one
candidate: those whose preconditions hold remain, the best rating wins (the leftmost on a tie);
the seats of a parallel group start at the same time and the group ends with its last seat.
Leaves send their command to a robot through the :class:`ProgramRobot` protocol, fill their
parameter slots from the global database first and store their results in it afterwards.  A
``stop`` leaf (the safe termination of an exception handler) ends the program.

:class:`SymbolicRobot` is a robot of symbols: it keeps the world as condition atoms (``at``,
``on``, ``holding``, ``in``), where each arm is, whether each hand is open, what has been
localised and which components are allocated, checks what a real robot would refuse (grasping
with a closed hand, approaching an object nobody localised, driving with the arm out, using a
component nobody allocated, two actions on one component at once), and takes the target's
duration for each command, so both the time and the final state of a run can be checked.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, Protocol

from kb.macro import Condition
from kb.program import Program, ProgramNode
from kb.targets import Target, load_target

__all__ = [
    "ProgramRobot",
    "ProgramFailure",
    "Step",
    "ProgramRun",
    "SymbolicRobot",
    "run_program",
]


class ProgramFailure(Exception):
    """A command could not be carried out, or no candidate of a seat was applicable."""

    def __init__(self, message: str, node: str | None = None) -> None:
        super().__init__(message)
        self.node = node


class _Terminated(Exception):
    def __init__(self, node: str, reason: str) -> None:
        super().__init__(reason)
        self.node = node
        self.reason = reason


class ProgramRobot(Protocol):
    """The robot's hardware abstractions, one method per leaf command (seed 002, III.B).

    Each command returns its duration in seconds (``localise`` also the pose it found); the
    runner keeps the clock.  ``facts`` gives the atoms preconditions are evaluated against.
    """

    target: Target

    def facts(self) -> frozenset[Condition]: ...
    def move_arm(self, hand: str, goal: str, params: Mapping[str, str]) -> float: ...
    def open_hand(self, hand: str, params: Mapping[str, str]) -> float: ...
    def close_hand(self, hand: str, params: Mapping[str, str]) -> float: ...
    def localise(self, obj: str, params: Mapping[str, str]) -> tuple[float, str]: ...
    def drive(self, to: str, params: Mapping[str, str]) -> float: ...
    def say(self, text: str) -> float: ...
    def display(self, text: str) -> float: ...
    def allocate(self, resources: tuple[str, ...]) -> float: ...
    def release(self, resources: tuple[str, ...]) -> float: ...
    def locking(self, automatic: bool) -> float: ...
    def wait(self, params: Mapping[str, str]) -> float: ...
    def stop(self) -> float: ...
    def uses(self, node: ProgramNode) -> None: ...
    def done(self, node: ProgramNode) -> None: ...


@dataclass(frozen=True)
class Step:
    """One leaf that ran: node id, command, name, start and end (seconds), components used."""

    node: str
    command: str
    name: str
    start: float
    end: float
    resources: tuple[str, ...] = ()


@dataclass
class ProgramRun:
    """What running a program did.

    status: ``completed``, ``terminated`` (an exception handler stopped it safely) or ``failed``.
    time: when the last leaf ended (seconds).  steps: every leaf that ran, in order of start.
    chosen: for every inner node that ran, the candidate chosen per seat.  database: the global
    database at the end.  facts: the final world.  mismatches: literals of the program's ``post``
    that do not hold at the end.  message: why it stopped, for terminated or failed runs.
    """

    program: str
    robot: str
    status: str = "completed"
    time: float = 0.0
    steps: list[Step] = field(default_factory=list)
    chosen: dict[str, list[str]] = field(default_factory=dict)
    database: dict[str, str] = field(default_factory=dict)
    facts: tuple[Condition, ...] = ()
    mismatches: tuple[Condition, ...] = ()
    message: str = ""
    failed_node: str | None = None

    @property
    def success(self) -> bool:
        return self.status == "completed" and not self.mismatches

    def to_json(self) -> dict[str, Any]:
        return {
            "program": self.program,
            "robot": self.robot,
            "status": self.status,
            "success": self.success,
            "time": round(self.time, 4),
            "message": self.message,
            "failed_node": self.failed_node,
            "steps": [
                {"node": s.node, "command": s.command, "name": s.name, "start": round(s.start, 4),
                 "end": round(s.end, 4), "resources": list(s.resources)}
                for s in self.steps
            ],
            "chosen": self.chosen,
            "database": self.database,
            "facts": [str(c) for c in self.facts],
            "mismatches": [str(c) for c in self.mismatches],
        }

    def summary(self) -> str:
        head = f"{self.program} on {self.robot}: {self.status} in {self.time:.2f} s, {len(self.steps)} leaves"
        if self.message:
            head += f" ({self.message})"
        if self.mismatches:
            head += "; final state differs: " + ", ".join(str(c) for c in self.mismatches)
        elif self.status == "completed":
            head += "; final state as the program's effect says"
        return head


# --- the symbolic robot ------------------------------------------------------------------------------


def _place_of(location: str) -> str:
    return location.split(":", 1)[1] if ":" in location else location


class Announcing:
    """Speech and display output (seed 002's convenience nodes): logged, taking the target's time.
    Shared by every robot, symbolic or simulated."""

    log: list[str]
    target: Target

    def say(self, text: str) -> float:
        self.log.append(f"say: {text}")
        return self.target.duration("say")

    def display(self, text: str) -> float:
        self.log.append(f"display: {text}")
        return self.target.duration("display")


class SymbolicRobot(Announcing):
    """A robot simulated in symbols, with the target's durations (see the module docstring).

    facts: the initial world (condition atoms; e.g. the program's ``pre``).
    hidden: objects the camera cannot see (their localisation's precondition fails).
    hands_open: whether the hands start open (the default: closed, as a robot parks its gripper).
    """

    def __init__(self, target: Target | str, facts: Any = (), *, hidden: Any = (),
                 hands_open: bool = False) -> None:
        self.target = load_target(target) if isinstance(target, str) else target
        self.world: set[Condition] = {c.atom for c in facts if c.holds}
        self.hidden = set(hidden)
        self.arm_at = {m: "home" for m in self.target.manipulators}
        self.hand_open = {m: hands_open for m in self.target.manipulators}
        self.platform_at = "start"
        self.localised: set[str] = set()
        self.allocated: set[str] = set()
        self.automatic_locking = True
        self.log: list[str] = []

    # preconditions see the world and what the camera could see
    def objects(self) -> set[str]:
        return {c.args[0] for c in self.world if c.predicate in ("at", "on", "in") and c.args} | {
            c.args[1] for c in self.world if c.predicate == "holding" and len(c.args) > 1
        }

    def holding(self, hand: str) -> str | None:
        return next((c.args[1] for c in self.world if c.predicate == "holding" and c.args[0] == hand), None)

    def facts(self) -> frozenset[Condition]:
        visible = {Condition("visible", (o,)) for o in self.objects() if o not in self.hidden}
        return frozenset(self.world | visible)

    def _check_reach(self, goal: str) -> None:
        if self.target.mobile and goal not in ("safe", "home") and ":" not in goal and self.platform_at != goal:
            raise ProgramFailure(f"{goal} is out of the arm's reach: the platform is at {self.platform_at}")

    def uses(self, node: ProgramNode) -> None:
        if self.automatic_locking:
            return
        missing = [r for r in node.resources if r in self.target.exclusive and r not in self.allocated]
        if missing:
            raise ProgramFailure(f"{node.name} uses {', '.join(missing)} without allocating it "
                                 "(automatic resource locking is off)", node.id)

    def done(self, node: ProgramNode) -> None:
        for c in node.effects:
            (self.world.add if c.holds else self.world.discard)(c.atom)

    def move_arm(self, hand: str, goal: str, params: Mapping[str, str]) -> float:
        if goal == "safe" or ":" in goal:
            pass
        else:
            self._check_reach(goal)
        held = self.holding(hand)
        if held and goal == held:
            raise ProgramFailure(f"the {hand} arm moves to {goal}, which it is holding")
        self.arm_at[hand] = goal
        return self.target.duration("move_arm", float(params.get("length", "0.2") or 0.2))

    def open_hand(self, hand: str, params: Mapping[str, str]) -> float:
        held = self.holding(hand)
        if held is not None:
            at = self.arm_at[hand]
            if ":" in at or at in ("home", "safe"):
                raise ProgramFailure(f"the {hand} hand lets {held} go at {at}, not on a place or object")
            self.world.discard(Condition("holding", (hand, held)))
            support = _place_of(at)
            rel = "on" if support in self.objects() else "at"
            self.world.add(Condition(rel, (held, support)))
            self.localised.discard(held)
        self.hand_open[hand] = True
        return self.target.duration("open_hand")

    def close_hand(self, hand: str, params: Mapping[str, str]) -> float:
        obj = params.get("object")
        if not self.hand_open[hand]:
            raise ProgramFailure(f"the {hand} hand is closed: it cannot grasp {obj} (open it first)")
        if obj:
            if self.arm_at[hand] != obj:
                raise ProgramFailure(f"the {hand} hand is at {self.arm_at[hand]}, not at {obj}: nothing to grasp")
            if any(c.predicate == "on" and c.args[1:] == (obj,) for c in self.world):
                raise ProgramFailure(f"{obj} cannot be grasped: something stands on it")
            self.world = {c for c in self.world if not (c.predicate in ("at", "on") and c.args[0] == obj)}
            self.world.add(Condition("holding", (hand, obj)))
        self.hand_open[hand] = False
        return self.target.duration("close_hand")

    def localise(self, obj: str, params: Mapping[str, str]) -> tuple[float, str]:
        if obj in self.hidden:
            raise ProgramFailure(f"{obj} is not in view of the camera")
        self.localised.add(obj)
        where = next((c.args[1] for c in self.world if c.predicate in ("at", "on") and c.args[0] == obj), "?")
        return self.target.duration("localise"), f"{obj}@{where}"

    def drive(self, to: str, params: Mapping[str, str]) -> float:
        out = [m for m, at in self.arm_at.items() if at not in ("safe", "home")]
        if out:
            raise ProgramFailure(f"the platform drives while the {', '.join(out)} arm is out at "
                                 f"{', '.join(self.arm_at[m] for m in out)} (move it to its safe position first)")
        self.platform_at = to
        return self.target.duration("drive")

    def allocate(self, resources: tuple[str, ...]) -> float:
        taken = [r for r in resources if r in self.allocated]
        if taken:
            raise ProgramFailure(f"{', '.join(taken)} is allocated already")
        self.allocated |= set(resources)
        return self.target.duration("allocate")

    def release(self, resources: tuple[str, ...]) -> float:
        self.allocated -= set(resources)
        return self.target.duration("release")

    def locking(self, automatic: bool) -> float:
        self.automatic_locking = automatic
        return self.target.duration("locking")

    def wait(self, params: Mapping[str, str]) -> float:
        return self.target.duration("wait")

    def stop(self) -> float:
        for m in self.arm_at:
            self.arm_at[m] = "safe"
        return self.target.duration("stop")


# --- the runner -------------------------------------------------------------------------------------------


class _Runner:
    def __init__(self, program: Program, robot: ProgramRobot, library: Mapping[str, Program]) -> None:
        self.program = program
        self.robot = robot
        self.library = {**{p.name: p for p in program.subprograms}, **library}
        self.run = ProgramRun(program.name, robot.target.name)
        self.db: dict[str, str] = dict(program.database)
        self.busy: dict[str, list[tuple[float, float, str]]] = {}
        self.exclusive = robot.target.exclusive

    def estimate(self, node: ProgramNode) -> float:
        """Expected duration of a node: leaves by the target's table, groups by their longest seat."""
        if node.leaf:
            return self.robot.target.duration(node.command or "", float(node.param("length", "0") or 0))
        return sum(max(self.estimate(s.candidates[0]) for s in g) for g in node.groups)

    def rate(self, node: ProgramNode) -> float:
        if node.rating.function == "duration":
            return node.rating.value - self.estimate(node)
        return node.rating.value

    def choose(self, parent: ProgramNode, k: int, seat: Any) -> ProgramNode:
        if len(seat.candidates) == 1:
            cand = seat.candidates[0]
            if not cand.pre.holds(self.robot.facts()):
                raise ProgramFailure(f"{cand.name}: precondition {cand.pre} does not hold", cand.id)
            return cand
        facts = self.robot.facts()
        ok = [c for c in seat.candidates if c.pre.holds(facts)]
        if not ok:
            raise ProgramFailure(
                f"{parent.name}: no candidate of seat {k} applies ("
                + "; ".join(f"{c.name}: {c.pre}" for c in seat.candidates) + ")", parent.id)
        return max(ok, key=self.rate)  # max keeps the first of equal ratings: left to right

    def node(self, node: ProgramNode, start: float) -> float:
        if node.leaf:
            return self.leaf(node, start)
        chosen: list[str] = []
        self.run.chosen[node.id] = chosen
        t = start
        for group in node.groups:
            end = t
            for seat in group:
                k = node.seats.index(seat)
                cand = self.choose(node, k, seat)
                chosen.append(cand.id)
                end = max(end, self.node(cand, t))
            t = end
        return t

    def leaf(self, node: ProgramNode, start: float) -> float:
        action = node.action
        assert action is not None
        params = dict(action.params)
        for slot, var in node.reads:
            if var not in self.db:
                raise ProgramFailure(
                    f"{node.name}: slot {slot} reads {var}, which is not in the database "
                    f"(nothing stored it: was {var.removeprefix('pose_')} localised?)", node.id)
            params[slot] = self.db[var]
        self.robot.uses(node)
        r = self.robot
        c = action.command
        hand = params.get("hand", "")
        result: str | None = None
        if c == "move_arm":
            d = r.move_arm(hand, params.get("goal", ""), params)
        elif c == "open_hand":
            d = r.open_hand(hand, params)
        elif c == "close_hand":
            d = r.close_hand(hand, params)
        elif c == "localise":
            d, result = r.localise(params.get("object", ""), params)
        elif c == "drive":
            d = r.drive(action.param("to", "") or "", params)
        elif c == "say":
            d = r.say(params.get("text", ""))
        elif c == "display":
            d = r.display(params.get("text", ""))
        elif c == "allocate":
            d = r.allocate(tuple(x for x in params.get("resource", "").split(",") if x))
        elif c == "release":
            d = r.release(tuple(x for x in params.get("resource", "").split(",") if x))
        elif c == "locking":
            d = r.locking(params.get("automatic", "on") != "off")
        elif c == "wait":
            d = r.wait(params)
        elif c == "stop":
            d = r.stop()
            self.record(node, start, start + d)
            raise _Terminated(node.id, self.last_said() or f"{node.name}")
        elif c == "call":
            name = action.program or params.get("program", "")
            if name not in self.library:
                raise ProgramFailure(f"{node.name}: no flexible program named {name!r} to call", node.id)
            called = self.library[name]
            for var, value in called.database:  # the called program's environment model joins the global one
                self.db.setdefault(var, value)
            end = self.node(called.root, start)
            self.record(node, start, end)
            return end
        else:
            raise ProgramFailure(f"{node.name}: the robot has no command {c!r}", node.id)
        r.done(node)
        end = start + d
        self.record(node, start, end)
        for _slot, var in node.writes:
            self.db[var] = result if result is not None else ""
        return end

    def last_said(self) -> str:
        for s in reversed(self.run.steps):
            if s.command == "say":
                node = self.find(s.node)
                return node.param("text", "") if node is not None else ""
        return ""

    def find(self, node_id: str) -> ProgramNode | None:
        for n in self.program.nodes():
            if n.id == node_id:
                return n
        return None

    def record(self, node: ProgramNode, start: float, end: float) -> None:
        for res in node.resources:
            if res not in self.exclusive:
                continue
            for s, e, other in self.busy.get(res, ()):
                if start < e - 1e-9 and s < end - 1e-9:
                    raise ProgramFailure(f"{res} is used by {other} and {node.name} at the same time "
                                         f"({max(s, start):.2f}-{min(e, end):.2f} s)", node.id)
            self.busy.setdefault(res, []).append((start, end, node.name))
        self.run.steps.append(Step(node.id, node.command or "", node.name, start, end, node.resources))
        self.run.time = max(self.run.time, end)


def run_program(program: Program, robot: ProgramRobot | None = None, *,
                library: Mapping[str, Program] | None = None, hidden: Any = ()) -> ProgramRun:
    """Run a Flexible Program on a robot (seed 002, III.B); failures are recorded, never raised.

    robot: any :class:`ProgramRobot`; default a :class:`SymbolicRobot` of the program's target that
    starts in the program's ``pre`` (with ``hidden`` objects out of view).  library: further
    programs ``call`` leaves may run.  After the run, the program's ``post`` is checked against the
    robot's final facts (``mismatches``).
    """
    robot = robot or SymbolicRobot(program.robot, program.pre, hidden=hidden)
    runner = _Runner(program, robot, library or {})
    run = runner.run
    try:
        runner.node(program.root, 0.0)
    except _Terminated as stop:
        run.status, run.message, run.failed_node = "terminated", stop.reason, stop.node
    except ProgramFailure as exc:
        run.status, run.message, run.failed_node = "failed", str(exc), exc.node
    run.steps.sort(key=lambda s: (s.start, s.end))
    run.database = dict(runner.db)
    facts = robot.facts()
    run.facts = tuple(sorted(c for c in facts if c.predicate != "visible"))
    if run.status == "completed":
        run.mismatches = tuple(c for c in program.post if (c.atom in facts) != c.holds)
    return run

"""Check a plan on its own terms, independently of the solver that made it.

Seed 000, 3.1: a unit's input nodes are the configuration it needs and its output nodes the one it
leaves; 3.3: a hand does one thing at a time.  Replaying a plan's units in time order must find
every input node exactly as the earlier units left it, no two units at once on one hand or one
object, and the plan's final nodes at the end.
"""

from __future__ import annotations

from kb.model import HandNode, ObjectNode, Plan

__all__ = ["plan_problems"]


def plan_problems(plan: Plan) -> list[str]:
    """Every way the plan contradicts itself, in words (an empty list for a sound plan)."""
    problems: list[str] = []
    units = sorted(plan.units, key=lambda u: (u.start, u.end))
    for i, a in enumerate(units):
        if a.end < a.start:
            problems.append(f"{a.id} ends before it starts")
        for b in units[i + 1:]:
            if b.start >= a.end:
                break
            shared_hands = set(a.occupied) & set(b.occupied)
            if shared_hands:
                problems.append(f"{a.id} and {b.id} overlap on the {'/'.join(sorted(shared_hands))} hand")
            shared = set(a.objects) & set(b.objects)
            if shared:
                problems.append(f"{a.id} and {b.id} overlap on {', '.join(sorted(shared))}")
    objects: dict[str, ObjectNode] = {n.name: n for n in plan.initial}
    holding: dict[str, str | None] = {h: None for h in plan.hands}
    for u in units:
        for node in u.inputs:
            if isinstance(node, ObjectNode):
                if objects.get(node.name) != node:
                    problems.append(f"{u.id} ({u.motion.label}) needs {node} but finds {objects.get(node.name)}")
            elif isinstance(node, HandNode) and holding.get(node.hand, "?") != node.holding:
                problems.append(f"{u.id} ({u.motion.label}) needs the {node.hand} hand holding {node.holding} "
                                f"but it holds {holding.get(node.hand)}")
        for node in u.outputs:
            if isinstance(node, ObjectNode):
                objects[node.name] = node
            elif isinstance(node, HandNode):
                holding[node.hand] = node.holding
    for node in plan.final:
        if objects.get(node.name) != node:
            problems.append(f"the plan ends with {objects.get(node.name)}, not its final node {node}")
    end = max((u.end for u in plan.units), default=0.0)
    if abs(end - plan.makespan) > 1e-9:
        problems.append(f"makespan {plan.makespan} but the last unit ends at {end}")
    if plan.lower_bound > plan.makespan:
        problems.append(f"lower bound {plan.lower_bound} above the makespan {plan.makespan}")
    return problems

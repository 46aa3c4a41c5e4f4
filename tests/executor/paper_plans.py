"""The two paper plans (seed 000, Figs. 17 and 19) written by hand, for executor tests and the benchmark.

These stand in for the reasoner's output: the same units, hands and schedule the paper reports.
"""

from __future__ import annotations

from kb.model import FunctionalUnit, HandNode, MotionNode, ObjectNode, Plan

O = ObjectNode  # noqa: E741 - short, like the paper's figures


def _u(uid, motion, hand, start, end, inputs, outputs, params=(), hands=(), kind="sub"):
    return FunctionalUnit(
        uid,
        MotionNode(motion, tuple(params)),
        kind,
        hand,
        start,
        end,
        tuple(inputs),
        tuple(outputs),
        hands=tuple(hands) or (hand,),
    )


def potato_plan() -> Plan:
    """Fig. 17: "Cut a potato into half, and pour it into a bowl"."""
    board0, board1 = (
        O("cutting_board", "CuttingBoard", "left_storage"),
        O("cutting_board", "CuttingBoard", "work_space"),
    )
    bowl0, bowl1 = O("bowl", "Bowl", "right_storage"), O("bowl", "Bowl", "work_space")
    pot0 = O("potato", "Potato", "left_storage", ("whole",))
    pot1 = O("potato", "Potato", "cutting_board", ("whole",))
    pot2 = O("potato", "Potato", "cutting_board", ("cut_half",))
    pot3 = O("potato", "Potato", "bowl", ("cut_half",))
    knife0 = O("knife", "Knife", "right_storage", ("clean",))
    knife_h = O("knife", "Knife", "right_hand", ("clean",))
    units = (
        _u("u1", "PickAndPlace", "left", 0, 10, [board0, HandNode("left")], [board1, HandNode("left")]),
        _u("u2", "PickAndPlace", "right", 0, 10, [bowl0, HandNode("right")], [bowl1, HandNode("right")]),
        _u("u3", "PickAndPlace", "left", 10, 20, [pot0, board1, HandNode("left")], [pot1, HandNode("left")]),
        _u(
            "u4", "Grasp", "right", 10, 15, [knife0, HandNode("right")], [knife_h, HandNode("right", "knife")]
        ),
        _u(
            "u5",
            "Cut",
            "right",
            20,
            30,
            [pot1, board1, HandNode("right", "knife")],
            [pot2, HandNode("right", "knife")],
            params=(("manner", "half"),),
            kind="main",
        ),
        _u(
            "u6",
            "Pour",
            "left",
            30,
            40,
            [pot2, board1, bowl1, HandNode("left")],
            [pot3, board1, bowl1, HandNode("left")],
            kind="main",
        ),
        _u(
            "u7",
            "Release",
            "right",
            30,
            35,
            [knife_h, HandNode("right", "knife")],
            [knife0, HandNode("right")],
        ),
    )
    return Plan(
        units,
        ("left", "right"),
        40.0,
        True,
        40.0,
        initial=(board0, pot0, knife0, bowl0),
        final=(board1, pot3, knife0, bowl1),
        recipe="Cut a potato into half, and pour it into a bowl",
        scene="paper-potato",
    )


def fry_plan() -> Plan:
    """Fig. 19: "Heat oil in a frying pan over high heat, and fry pork"."""
    pan0, pan1 = O("frying_pan", "FryingPan", "left_storage"), O("frying_pan", "FryingPan", "stove")
    pan_hot = O("frying_pan", "FryingPan", "stove", ("hot",))
    oil0, oil1 = O("oil", "Oil", "oil_cup", ("raw",)), O("oil", "Oil", "frying_pan", ("raw",))
    cup = O("oil_cup", "Cup", "left_storage")
    stove0, stove1 = (
        O("stove_burner", "Stove", "stove", ("off",)),
        O("stove_burner", "Stove", "stove", ("on",)),
    )
    pork0, pork1 = O("pork", "Pork", "plate", ("raw",)), O("pork", "Pork", "frying_pan", ("raw",))
    pork2 = O("pork", "Pork", "frying_pan", ("fried",))
    spat0 = O("spatula", "Spatula", "right_storage", ("clean",))
    spat_h = O("spatula", "Spatula", "right_hand", ("clean",))
    units = (
        _u("u1", "PickAndPlace", "left", 0, 10, [pan0, HandNode("left")], [pan1, HandNode("left")]),
        _u(
            "u2",
            "Pour",
            "left",
            10,
            20,
            [oil0, cup, pan1, HandNode("left")],
            [oil1, cup, pan1, HandNode("left")],
            kind="main",
        ),
        _u(
            "u3",
            "TurnOn",
            "right",
            10,
            15,
            [stove0, HandNode("right")],
            [stove1, HandNode("right")],
            kind="main",
        ),
        _u(
            "u4",
            "Heat",
            "right",
            20,
            25,
            [pan1, oil1, stove1],
            [pan_hot, oil1, stove1],
            params=(("heat", "high"),),
            kind="main",
        ),
        _u(
            "u5",
            "PickAndPlace",
            "right",
            25,
            35,
            [pork0, pan_hot, HandNode("right")],
            [pork1, HandNode("right")],
        ),
        _u(
            "u6", "Grasp", "right", 35, 40, [spat0, HandNode("right")], [spat_h, HandNode("right", "spatula")]
        ),
        _u(
            "u7",
            "StirFry",
            "right",
            40,
            50,
            [pork1, pan_hot, oil1, HandNode("right", "spatula"), HandNode("left")],
            [pork2, pan_hot, HandNode("right", "spatula"), HandNode("left")],
            hands=("right", "left"),
            kind="main",
        ),
    )
    return Plan(
        units,
        ("left", "right"),
        50.0,
        True,
        50.0,
        initial=(pan0, oil0, cup, stove0, pork0, spat0),
        final=(pan_hot, oil1, stove1, pork2, spat_h),
        recipe="Heat oil in a frying pan over high heat, and fry pork",
        scene="paper-fry",
    )

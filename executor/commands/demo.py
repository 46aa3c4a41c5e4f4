"""``sous demo script|record|segment``: scripted and recorded demonstrations, segmentation (seed 001, III).

- ``script table|pour --out FILE [--seed N] [--order plate,saucer,cup] [--hands saucer=left,...]``:
  the scripted (pure kinematics) demonstrator writes a ``sous.trace/1`` trace; ``--truth FILE``
  also writes its own record (grasps, releases, segments) as JSON.
- ``record table|pour --out FILE [--seed N] [--order plate,saucer,cup] [--rate HZ] [--truth FILE]``:
  a scripted human-like demonstrator acts in a PyBullet world (:mod:`executor.demo_record`) and its
  hand pose, aperture, finger contact force and the object poses are recorded as ``sous.trace/1``.
- ``segment FILE [--json]``: segment a trace into key points, EOs and manipulation segments.
"""

from __future__ import annotations

import argparse
import json
from dataclasses import asdict

__all__ = ["register", "run_script", "run_record", "run_segment"]


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser("demo", help="scripted and recorded demonstrations, trace segmentation")
    sub = parser.add_subparsers(dest="demo_command", metavar="ACTION", required=True)
    script = sub.add_parser("script", help="generate a demonstration trace with the scripted demonstrator")
    script.add_argument("scenario", choices=("table", "pour"), help="table setting or pouring a glass")
    script.add_argument("--out", required=True, metavar="FILE", help="trace file to write (.jsonl)")
    script.add_argument("--seed", type=int, default=0, help="variability seed (default 0)")
    script.add_argument(
        "--order", default="plate,saucer,cup", help="table setting order (default plate,saucer,cup)"
    )
    script.add_argument("--hands", default="", metavar="OBJ=HAND,...", help="hand per object (default right)")
    script.add_argument("--truth", metavar="FILE", help="also write the demonstrator's own record as JSON")
    script.set_defaults(func=lambda args: run_script(args))
    record = sub.add_parser("record", help="record a demonstration in the PyBullet world")
    record.add_argument("scenario", choices=("table", "pour"), help="table setting or pouring a glass")
    record.add_argument("--out", required=True, metavar="FILE", help="trace file to write (.jsonl)")
    record.add_argument("--seed", type=int, default=0, help="variability seed (default 0)")
    record.add_argument(
        "--order", default="plate,saucer,cup", help="table setting order (default plate,saucer,cup)"
    )
    record.add_argument("--rate", type=float, default=60.0, help="recording rate in Hz (default 60)")
    record.add_argument("--truth", metavar="FILE", help="also write the demonstrator's own record as JSON")
    record.set_defaults(func=lambda args: run_record(args))
    segment = sub.add_parser("segment", help="segment a trace into elementary operators and segments")
    segment.add_argument("file", metavar="FILE")
    segment.add_argument("--json", action="store_true", help="print the segmentation as JSON")
    segment.set_defaults(func=lambda args: run_segment(args))


def run_script(args: argparse.Namespace) -> int:
    from kb.demonstration import demonstrate_pouring, demonstrate_table_setting

    if args.scenario == "table":
        hands = {}
        for item in filter(None, args.hands.split(",")):
            obj, _, hand = item.partition("=")
            if hand not in ("left", "right"):
                raise ValueError(f"--hands {item!r}: expected OBJECT=left or OBJECT=right")
            hands[obj] = hand
        trace, record = demonstrate_table_setting(tuple(args.order.split(",")), seed=args.seed, hands=hands)
    else:
        trace, record = demonstrate_pouring(seed=args.seed)
    _save(trace, record, args)
    print(
        f"{args.out}: {len(trace.times)} frames, {len(record.segments)} segments, "
        f"{len(record.events)} grasp/release events"
    )
    return 0


def _save(trace, record, args: argparse.Namespace) -> None:
    """The trace to ``--out`` and, with ``--truth``, the ground-truth segments and events as JSON."""
    from kb.demonstration import write_trace

    write_trace(trace, args.out)
    if args.truth:
        with open(args.truth, "w", encoding="utf-8") as handle:
            json.dump(asdict(record), handle, indent=2)


def run_record(args: argparse.Namespace) -> int:
    from executor.demo_record import record_pouring, record_table_setting

    if not 1.0 <= args.rate <= 240.0:
        raise ValueError(f"--rate {args.rate}: expected a recording rate between 1 and 240 Hz")
    if args.scenario == "table":
        trace, record = record_table_setting(tuple(args.order.split(",")), seed=args.seed, rate=args.rate)
    else:
        trace, record = record_pouring(seed=args.seed, rate=args.rate)
    _save(trace, record, args)
    print(
        f"{args.out}: {len(trace.times)} frames at {trace.rate:g} Hz, {len(record.segments)} segments, "
        f"{len(record.events)} grasp/release events"
    )
    return 0


def run_segment(args: argparse.Namespace) -> int:
    from kb.demonstration import read_trace
    from reasoner.segmentation import segment_trace

    result = segment_trace(read_trace(args.file))
    if args.json:
        data = {
            "key_points": [asdict(k) for k in result.key_points],
            "segments": [
                {
                    "label": s.label,
                    "object": s.object,
                    "target": s.target,
                    "hand": s.hand,
                    "start": s.start,
                    "end": s.end,
                    "pre": [str(c) for c in s.pre],
                    "post": [str(c) for c in s.post],
                    "operators": [
                        {
                            "kind": e.kind,
                            "start": e.start,
                            "end": e.end,
                            "object": e.object,
                            "target": e.target,
                        }
                        for e in s.operators
                    ],
                }
                for s in result.macro.segments
            ],
            "pre": [str(c) for c in result.macro.pre],
            "post": [str(c) for c in result.macro.post],
        }
        print(json.dumps(data, indent=2))
        return 0
    for s in result.macro.segments:
        print(f"{s.start:7.2f}-{s.end:6.2f}s  {s.hand:5}  {s.label}")
        for e in s.operators:
            print(
                f"      {e.start:7.2f}-{e.end:6.2f}s  {e.kind}{'' if e.object is None else ' ' + e.object}"
                f"{'' if e.target is None else ' -> ' + e.target}"
            )
    print("context:", ", ".join(str(c) for c in result.macro.pre))
    print("effect: ", ", ".join(str(c) for c in result.macro.post))
    return 0

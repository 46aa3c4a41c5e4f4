"""clingo's error messages as ``file:line:column: what`` for the people who wrote the rules.

clingo reports a faulty rule as ``FILE:LINE:COL-COL: error: WHAT``, restates the rule on the lines
after, and ends with notes (``FILE:LINE:COL-COL: note: 'I' is unsafe``).  Domain experts author the
planner's functional units (``kb/units``) and the program compiler's tree rules
(``kb/program_rules``); either kind of file is reported by its own path, line and column (as
compilers do: editors jump there), with the notes.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

__all__ = ["located"]

_LOCATION = re.compile(r"^(?P<file>.*?):(?P<line>\d+):(?P<col>\d+)(?:-\d+(?::\d+)?)?: (?P<msg>.*)$", re.S)


def located(messages: Sequence[str], file: str | None = None) -> str | None:
    """The first message that names a place, as ``file:line:column: what (notes)``, else None.

    ``file`` replaces the location's own name (``<string>`` or ``<block>`` for a text clingo was
    given as a string); the restated rule is left out, and a rule's unsafe variables get a hint.
    """
    for message in messages:
        lines = message.strip().splitlines()
        match = _LOCATION.match(lines[0]) if lines else None
        if match is None:
            continue
        notes = [n["msg"].strip().removeprefix("note: ") for line in lines[1:]
                 if (n := _LOCATION.match(line.strip())) is not None]
        what = match["msg"].strip().removesuffix(":").removesuffix(" in")
        text = f"{file or match['file']}:{match['line']}:{match['col']}: {what}"
        if notes:
            text += f" ({'; '.join(notes)})"
        if "unsafe variables" in what:
            text += ": every variable of a rule must occur in a positive literal of its body"
        return text
    return None

"""The operator's requests of a multi-phase scenario: one line a phase, an optional scene edit.

A requests file holds one request per line (UTF-8, at most ``MAX_PHASES`` lines, no empty line;
a line starting with ``#`` is a comment). A line that opens with a bracket marks a **scene edit**
applied before that phase's request is read, in the options of ``lucid scene edit``::

    [edit move-rack 2 -5 0] The scene changed to {scene} (rack row 2 was moved); keep all robots running.
    [edit remove-boxes 0,0,40,25; move-rack 1 -2.5 0] The boxes are gone and row 1 moved; ...

``move-rack ROW DX DY`` translates rack row ROW (1-based) by (DX, DY) m; ``remove-boxes
XMIN,YMIN,XMAX,YMAX`` removes every cardboard box whose origin lies in that region (m). Several
edits are separated by ``;`` and applied in order, on top of every earlier phase's edits. In the
request text ``{scene}`` stands for the edited twin's name (the agent then reads the scene change
by name; without it the agent is already on the edited scene, see ``run.py``).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional

from lucid_core.errors import LucidInputError

MAX_PHASES = 20

#: the paper's four phases (Sec. VI, "Multi-phase scenarios")
DEFAULT_REQUESTS = (
    "Deploy 10 robots with the highest possible throughput.",
    "Add 5 more robots, keep them all running even if each gets less bandwidth.",
    "[edit move-rack 2 -5 0] The scene changed to {scene} (rack row 2 was moved); keep all robots running at "
    "the highest rate it allows.",
    "Now 15 Mbps is a must, run as many robots as that allows.",
)

_EDIT = re.compile(r"^\s*\[\s*edit\b(?P<ops>[^\]]*)\]\s*(?P<text>.*)$", re.IGNORECASE)


@dataclass(frozen=True)
class SceneEdit:
    """One ``lucid scene edit`` operation: ``op`` = ``move_rack`` (row, dx_m, dy_m) or
    ``remove_boxes`` (region = xmin, ymin, xmax, ymax in m)."""

    op: str
    row: Optional[int] = None
    dx_m: float = 0.0
    dy_m: float = 0.0
    region: Optional[tuple[float, float, float, float]] = None

    def to_dict(self) -> dict:
        if self.op == "move_rack":
            return {"op": self.op, "row": self.row, "dx_m": self.dx_m, "dy_m": self.dy_m}
        return {"op": self.op, "region": list(self.region or ())}

    @classmethod
    def from_dict(cls, d: dict) -> "SceneEdit":
        """Inverse of ``to_dict``."""
        if d["op"] == "move_rack":
            return cls("move_rack", row=int(d["row"]), dx_m=float(d["dx_m"]), dy_m=float(d["dy_m"]))
        return cls("remove_boxes", region=tuple(float(v) for v in d["region"]))  # type: ignore[arg-type]

    def label(self) -> str:
        if self.op == "move_rack":
            return f"move-rack {self.row} {self.dx_m:g} {self.dy_m:g}"
        return "remove-boxes " + ",".join(f"{v:g}" for v in (self.region or ()))


@dataclass(frozen=True)
class PhaseRequest:
    """One phase: the request text (``{scene}`` not yet substituted) and the edits before it."""

    text: str
    edits: tuple[SceneEdit, ...] = field(default_factory=tuple)

    def to_dict(self) -> dict:
        return {"text": self.text, "edits": [e.to_dict() for e in self.edits]}

    @classmethod
    def from_dict(cls, d: dict) -> "PhaseRequest":
        """Inverse of ``to_dict``."""
        return cls(str(d["text"]), tuple(SceneEdit.from_dict(e) for e in d.get("edits") or ()))


def _parse_edit(op: str, line_no: int, field_name: str) -> SceneEdit:
    from lucid_core.scene.generator.edits import parse_region

    parts = op.split()
    where = f"line {line_no}: edit {op.strip()!r}"
    if not parts:
        raise LucidInputError(field_name, f"{where}: empty edit")
    kind = parts[0].lower().replace("_", "-")
    if kind == "move-rack":
        if len(parts) != 4:
            raise LucidInputError(field_name, f"{where}: expected move-rack ROW DX DY")
        try:
            row, dx, dy = int(parts[1]), float(parts[2]), float(parts[3])
        except ValueError:
            raise LucidInputError(field_name, f"{where}: ROW must be an integer, DX DY numbers (m)") from None
        if row < 1:
            raise LucidInputError(field_name, f"{where}: rack rows count from 1")
        return SceneEdit("move_rack", row=row, dx_m=dx, dy_m=dy)
    if kind == "remove-boxes":
        if len(parts) != 2:
            raise LucidInputError(field_name, f"{where}: expected remove-boxes XMIN,YMIN,XMAX,YMAX")
        try:
            region = parse_region(parts[1])
        except LucidInputError as e:
            raise LucidInputError(field_name, f"{where}: {e.message}") from None
        return SceneEdit("remove_boxes", region=region)
    raise LucidInputError(field_name, f"{where}: unknown edit {parts[0]!r}; use move-rack or remove-boxes")


def parse_requests(text: str, field_name: str = "--requests") -> list[PhaseRequest]:
    """The phases of a requests file's text (module docstring). Raises ``LucidInputError``
    (``field_name``, naming the line) for an empty line, more than ``MAX_PHASES`` phases, no
    phase at all, a malformed edit or an edit line without a request."""
    lines = text.splitlines()
    while lines and not lines[-1].strip():  # the file's final newline(s) are not an empty phase
        lines.pop()
    phases: list[PhaseRequest] = []
    for i, line in enumerate(lines, start=1):
        if not line.strip():
            raise LucidInputError(field_name, f"line {i} is empty; one request per line, no blank lines")
        if line.lstrip().startswith("#"):
            continue
        m = _EDIT.match(line)
        if m is None:
            phases.append(PhaseRequest(line.strip()))
            continue
        ops = [o for o in m.group("ops").split(";")]
        edits = tuple(_parse_edit(o, i, field_name) for o in ops)
        req = m.group("text").strip()
        if not req:
            raise LucidInputError(field_name, f"line {i}: an edit needs the phase's request after ']'")
        phases.append(PhaseRequest(req, edits))
    if not phases:
        raise LucidInputError(field_name, "no request in the file")
    if len(phases) > MAX_PHASES:
        raise LucidInputError(field_name, f"{len(phases)} phases; at most {MAX_PHASES}")
    return phases


def read_requests(path: Optional[Path], field_name: str = "--requests") -> list[PhaseRequest]:
    """``parse_requests`` of a file (the paper's four phases when ``path`` is None). Raises
    ``LucidInputError`` for a missing or unreadable file."""
    if path is None:
        return parse_requests("\n".join(DEFAULT_REQUESTS), field_name)
    from lucid_core.io_text import read_user_text

    p = Path(path)
    if not p.is_file():
        raise LucidInputError(field_name, f"no such file: {p}")
    return parse_requests(read_user_text(p, field_name), field_name)

"""Where things go in the procedural warehouse: rack rows with aisles, office, staging, vehicles.

Coordinates: metres, Z up, building interior x in [0, width], y in [0, depth], floor at z = 0.
Rack rows run along x (back-to-back double rows), separated by aisles of ``aisle`` metres
(default 3.0, never below ``MIN_AISLE_M`` = 2.0 so robots can pass, as the paper's AMR fleet needs).
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path

from lucid_core.errors import LucidInputError

MIN_AISLE_M = 2.0


@dataclass
class Layout:
    width: float = 40.0
    depth: float = 25.0
    height: float = 8.0
    rows: int = 3  # double rows
    bays: int = 9
    levels: int = 3  # beam levels above the floor level
    level_pitch: float = 1.5
    bay_width: float = 2.7
    rack_depth: float = 1.1
    flue: float = 0.2
    aisle: float = 3.0
    dock_aisle: float = 3.0  # along the south (dock) wall
    office: tuple[float, float, float] = (9.5, 7.5, 3.0)
    fill: float = 0.3  # fraction of pallet slots loaded
    boxes_per_pallet: tuple[int, int] = (2, 4)
    staging_blocks: int = 2
    columns: bool = False  # True: rows run along y instead of x (the "columns" preset)
    extra: dict = field(default_factory=dict)

    @property
    def row_depth(self) -> float:
        return 2 * self.rack_depth + self.flue

    @property
    def rack_x0(self) -> float:
        return self.office[0] + 0.3 + self.aisle

    def row_y0(self, r: int) -> float:
        return self.dock_aisle + r * (self.row_depth + self.aisle)

    def validate(self) -> None:
        if self.aisle < MIN_AISLE_M:
            raise LucidInputError("layout.aisle", f"aisles must be >= {MIN_AISLE_M} m for robots, got {self.aisle}")
        for name in ("width", "depth", "height", "bay_width", "rack_depth", "level_pitch"):
            if not getattr(self, name) > 0:
                raise LucidInputError(f"layout.{name}", f"must be > 0, got {getattr(self, name)}")
        if self.rows < 1 or self.bays < 1 or self.levels < 0:
            raise LucidInputError("layout.rows", "rows and bays must be >= 1, levels >= 0")
        if not 0 <= self.fill <= 1:
            raise LucidInputError("layout.fill", f"must be in [0, 1], got {self.fill}")
        rack_top = (self.levels + 1) * self.level_pitch
        if rack_top > self.height - 1.0:
            raise LucidInputError("layout.levels", f"racks ({rack_top:.1f} m) do not fit under the {self.height} m roof")
        x_end = self.rack_x0 + self.bays * self.bay_width + 0.1
        if x_end > self.width - MIN_AISLE_M - 0.4:
            raise LucidInputError("layout.bays", f"{self.bays} bays end at x={x_end:.1f} m, leaving no {MIN_AISLE_M} m end aisle")
        y_end = self.row_y0(self.rows - 1) + self.row_depth
        if y_end > self.depth - MIN_AISLE_M - 0.4:
            raise LucidInputError("layout.rows", f"{self.rows} rows end at y={y_end:.1f} m, leaving no {MIN_AISLE_M} m aisle")
        if self.office[1] + 0.3 > self.depth - self.dock_aisle:
            raise LucidInputError("layout.office", "office deeper than the building")


PRESETS = {
    "small": Layout(),
    "medium": Layout(width=60, depth=40, height=10, rows=5, bays=14, levels=4, office=(12.0, 8.0, 3.0),
                     fill=0.5, boxes_per_pallet=(3, 6), staging_blocks=4),
    "paper": Layout(width=96, depth=60, height=12, rows=8, bays=27, levels=5, office=(14.0, 10.0, 3.0),
                    fill=0.4, boxes_per_pallet=(2, 5), staging_blocks=8, aisle=3.4),
}


def layout_overrides(overrides: str | dict | None, cls, what: str) -> dict:
    """Field overrides of the layout dataclass ``cls``: a dict, inline JSON or a JSON file path
    (None, "" and the default preset name ``rows`` mean none). Not an object, or a key that is not
    a field of ``cls``: ``LucidInputError`` naming ``layout`` (``what`` names the layout kind)."""
    if isinstance(overrides, dict):
        ov = overrides
    elif overrides in (None, "", "rows"):
        ov = {}
    else:
        text = str(overrides)
        p = Path(text)
        if not text.lstrip().startswith("{") and p.exists():
            text = p.read_text()
        try:
            ov = json.loads(text)
        except json.JSONDecodeError as e:
            raise LucidInputError("layout", f"not a preset, JSON object or JSON file: {e.msg}") from None
        if not isinstance(ov, dict):
            raise LucidInputError("layout", "JSON overrides must be an object")
    names = {f.name for f in fields(cls)}
    for k in ov:
        if k not in names:
            raise LucidInputError(f"layout.{k}", f"unknown {what} key; known: {sorted(names)}")
    return dict(ov)


def make_layout(size: str, overrides: str | dict | None = None) -> Layout:
    """The preset of ``size`` with ``overrides``: a dict, inline JSON, a JSON file path, or one of
    the preset names ``rows`` (default) / ``columns``. Unknown keys are errors."""
    if size not in PRESETS:
        raise LucidInputError("size", f"must be one of {sorted(PRESETS)}, got {size!r}")
    base = asdict(PRESETS[size])
    if overrides == "columns":
        raise LucidInputError("layout", "the 'columns' preset is not implemented; use rows or a JSON override")
    base.update(layout_overrides(overrides, Layout, "layout"))
    for k in ("office", "boxes_per_pallet"):
        base[k] = tuple(base[k])
    lay = Layout(**base)
    lay.validate()
    return lay

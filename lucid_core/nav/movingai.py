"""MovingAI benchmark I/O (https://movingai.com/benchmarks/formats.html): ``.map`` and ``.scen``.

A ``.map`` is ``type``/``height``/``width`` header lines, a ``map`` line, then ``height`` rows of
``width`` characters: ``.``, ``G`` and ``S`` are passable, ``@``, ``O``, ``T`` and ``W`` are not.
A ``.scen`` is ``version 1`` and tab-separated rows
``bucket map width height start_x start_y goal_x goal_y optimal_length`` with x the column and
y the row. Errors name the file and line.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from lucid_core.errors import LucidInputError
from lucid_core.io_text import read_user_text

PASSABLE = frozenset(".GS")
BLOCKED = frozenset("@OTW")


@dataclass(eq=False)
class MovingAIMap:
    """A MovingAI grid: ``free[row, col]`` True where passable."""

    free: np.ndarray
    width: int
    height: int
    path: str = ""


@dataclass(eq=False)
class MovingAIScenario:
    """The first ``n_agents`` rows of a ``.scen``: starts and goals as (x=col, y=row) cells."""

    starts: list[tuple[int, int]]
    goals: list[tuple[int, int]]
    map_name: str
    width: int
    height: int
    path: str = ""


def load_movingai_map(path: str | Path) -> MovingAIMap:
    """Read a ``.map`` file; a malformed file raises ``LucidInputError`` naming its line."""
    p = Path(path)
    field = f"map {p.name}"
    lines = read_user_text(p, "--map", "MovingAI .map").splitlines()
    hdr: dict[str, str] = {}
    i = 0
    while i < len(lines):
        s = lines[i].strip()
        i += 1
        if s == "map":
            break
        if not s:
            continue
        parts = s.split()
        if len(parts) != 2 or parts[0] not in ("type", "height", "width"):
            raise LucidInputError(field, f"line {i}: unexpected header line {s[:40]!r}")
        hdr[parts[0]] = parts[1]
    else:
        raise LucidInputError(field, f"line {len(lines)}: no 'map' line")
    try:
        h, w = int(hdr["height"]), int(hdr["width"])
    except KeyError as e:
        raise LucidInputError(field, f"line {i}: header lacks {e.args[0]!r}") from None
    except ValueError:
        raise LucidInputError(field, f"line {i}: height/width must be integers") from None
    if h <= 0 or w <= 0:
        raise LucidInputError(field, f"line {i}: height and width must be positive")
    free = np.zeros((h, w), dtype=bool)
    for r in range(h):
        ln = i + r + 1
        if i + r >= len(lines):
            raise LucidInputError(field, f"line {ln}: expected {h} grid rows, file ends after {r}")
        row = lines[i + r].rstrip("\r\n")
        if len(row) != w:
            raise LucidInputError(field, f"line {ln}: row has {len(row)} characters, width is {w}")
        for c, ch in enumerate(row):
            if ch in PASSABLE:
                free[r, c] = True
            elif ch not in BLOCKED:
                raise LucidInputError(field, f"line {ln}: unknown terrain {ch!r} at column {c}")
    for r in range(i + h, len(lines)):
        if lines[r].strip():
            raise LucidInputError(field, f"line {r + 1}: text after the {h} grid rows")
    return MovingAIMap(free=free, width=w, height=h, path=str(p))


def load_movingai_scen(path: str | Path, n_agents: int | None = None) -> MovingAIScenario:
    """Read the first ``n_agents`` rows (all when None) of a ``.scen`` file.

    Fewer rows than ``n_agents`` is a ``LucidInputError`` (field ``agents``).
    """
    p = Path(path)
    field = f"scen {p.name}"
    starts: list[tuple[int, int]] = []
    goals: list[tuple[int, int]] = []
    map_name, width, height = "", 0, 0
    for ln, raw in enumerate(read_user_text(p, "--scen", "MovingAI .scen").splitlines(), 1):
        s = raw.strip()
        if not s or s.startswith("version"):
            continue
        parts = s.split("\t") if "\t" in s else s.split()
        if len(parts) < 8:
            raise LucidInputError(field, f"line {ln}: expected 9 tab-separated columns, got {len(parts)}")
        try:
            w, h, sx, sy, gx, gy = (int(x) for x in parts[2:8])
        except ValueError:
            raise LucidInputError(field, f"line {ln}: width/height/start/goal must be integers") from None
        map_name, width, height = parts[1], w, h
        starts.append((sx, sy))
        goals.append((gx, gy))
        if n_agents is not None and len(starts) >= n_agents:
            break
    if n_agents is not None and len(starts) < n_agents:
        raise LucidInputError("agents", f"{p.name} has only {len(starts)} agents, {n_agents} requested")
    return MovingAIScenario(starts=starts, goals=goals, map_name=map_name, width=width,
                            height=height, path=str(p))


def scenario_nodes(graph, scen: MovingAIScenario) -> tuple[list[int], list[int]]:
    """Node ids of a scenario's starts and goals on a grid ``NavGraph``.

    A start or goal outside the grid or on an obstacle is a ``LucidInputError`` naming the agent.
    """
    if graph.grid is None:
        raise LucidInputError("graph", "scenario cells need a grid-built NavGraph")
    h, w = graph.grid.shape
    if (scen.width, scen.height) != (w, h) and scen.width and scen.height:
        raise LucidInputError("scen", f"scenario is for a {scen.width}x{scen.height} map, map is {w}x{h}")
    out: list[list[int]] = [[], []]
    for k, (name, cells) in enumerate((("starts", scen.starts), ("goals", scen.goals))):
        for a, (x, y) in enumerate(cells):
            v = graph.node_at_cell(y, x)
            if v < 0:
                raise LucidInputError(name, f"cell (x={x}, y={y}) is an obstacle or outside the map", index=a)
            out[k].append(v)
    return out[0], out[1]

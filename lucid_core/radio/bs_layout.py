"""Base-station layout: the APs of the command line, the config, or the scene's own deployment,
else four laid out automatically (``choose_bs_positions`` says which, in that order).

Positions are world metres [x, y, z] (Z up). A BS is *inside the scene* when its (x, y) lies in
the scene footprint and its height is above the floor and at most ``MAX_ABOVE_TOP_M`` above the
scene's highest surface (a roofless scene still has a mounting height).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from lucid_core.errors import LucidInputError

MAX_ABOVE_TOP_M = 5.0


def parse_bs(text: str) -> list[list[float]]:
    """Parse ``"x,y,z;x,y,z"`` (metres) into [[x, y, z], ...]; bad entries raise ``LucidInputError``."""
    out = []
    for i, part in enumerate(p for p in text.split(";") if p.strip()):
        try:
            xyz = [float(t) for t in part.split(",")]
        except ValueError:
            raise LucidInputError("--bs", f"'{part}' is not x,y,z in metres", index=i) from None
        if len(xyz) != 3 or not np.all(np.isfinite(xyz)):
            raise LucidInputError("--bs", f"'{part}' must be three finite numbers x,y,z", index=i)
        out.append(xyz)
    if not out:
        raise LucidInputError("--bs", "no BS given; use \"x,y,z;x,y,z\"")
    return out


def auto_bs_layout(bbox: np.ndarray, height_m: float, floor_z: float | None = None) -> np.ndarray:
    """Four ceiling APs at the quarter points of the footprint, ``height_m`` above the floor. [4, 3] m."""
    bbox = np.asarray(bbox, dtype=np.float64)
    z0 = float(bbox[0, 2] if floor_z is None else floor_z)
    fx = np.array([0.25, 0.75, 0.25, 0.75])
    fy = np.array([0.25, 0.25, 0.75, 0.75])
    x = bbox[0, 0] + fx * (bbox[1, 0] - bbox[0, 0])
    y = bbox[0, 1] + fy * (bbox[1, 1] - bbox[0, 1])
    return np.stack([x, y, np.full(4, z0 + height_m)], axis=1)


def bs_layout(positions: list[list[float]] | np.ndarray | None, bbox: np.ndarray, *, height_m: float = 4.0,
              floor_z: float | None = None, field: str = "radio.bs_positions") -> np.ndarray:
    """BS positions [B, 3] (m): the given ones, checked to lie inside the scene, or the automatic
    four-AP layout when ``positions`` is empty/None. Raises ``LucidInputError`` naming the BS."""
    bbox = np.asarray(bbox, dtype=np.float64)
    if positions is None or len(positions) == 0:
        return auto_bs_layout(bbox, height_m, floor_z)
    p = np.asarray(positions, dtype=np.float64)
    if p.ndim != 2 or p.shape[1] != 3:
        raise LucidInputError(field, f"expected [[x, y, z], ...] in metres, got shape {p.shape}")
    z_floor = float(bbox[0, 2] if floor_z is None else floor_z)
    for b, (x, y, z) in enumerate(p):
        if not np.all(np.isfinite((x, y, z))):
            raise LucidInputError(field, "non-finite coordinate", index=b)
        if not (bbox[0, 0] <= x <= bbox[1, 0] and bbox[0, 1] <= y <= bbox[1, 1]):
            raise LucidInputError(field, f"BS at ({x:g}, {y:g}) is outside the scene footprint "
                                  f"x in [{bbox[0, 0]:g}, {bbox[1, 0]:g}], y in [{bbox[0, 1]:g}, {bbox[1, 1]:g}] m",
                                  index=b)
        if not (z_floor < z <= bbox[1, 2] + MAX_ABOVE_TOP_M):
            raise LucidInputError(field, f"BS height {z:g} m is outside the scene (floor {z_floor:g} m, "
                                  f"top {bbox[1, 2]:g} m + {MAX_ABOVE_TOP_M:g} m)", index=b)
    return p


def twin_access_points(twin_dir: Path | str) -> list[list[float]] | None:
    """The access points the twin's source scene declares (``report.json`` ``access_points``,
    written by ``lucid scene convert`` from the stage metadata): [[x, y, z], ...] m, or None."""
    rep = Path(twin_dir) / "report.json"
    if not rep.is_file():
        return None
    try:
        aps = json.loads(rep.read_text()).get("access_points")
    except (json.JSONDecodeError, AttributeError):
        return None
    return [list(map(float, p)) for p in aps] if aps else None


def choose_bs_positions(cli: list[list[float]] | None, configured: list[list[float]] | None,
                        twin_dir: Path | str | None) -> tuple[list[list[float]] | None, str]:
    """The BS positions a twin build uses and where they come from, first that is non-empty:
    ``--bs`` (``cli``), ``radio.bs_positions`` (``configured``), the scene's own access points
    (``twin_access_points``: a generated high-bay warehouse carries its deployment), else None =
    the automatic four-AP layout. The source is the field name ``bs_layout`` reports errors under:
    ``--bs``, ``radio.bs_positions``, ``report.json access_points`` or ``auto``."""
    if cli:
        return cli, "--bs"
    if configured:
        return configured, "radio.bs_positions"
    aps = twin_access_points(twin_dir) if twin_dir is not None else None
    if aps:
        return aps, "report.json access_points"
    return None, "auto"

"""The ``Environment`` a point is evaluated in: a radio map in the lake (nav graph + ray-traced
channel, by id or prefix), or a MovingAI grid with the analytic channel (``grid_environment``)."""

from __future__ import annotations

import threading
from typing import Any

from lucid_core.errors import LucidInputError


def resolve_radio_map(lake, ref: str, field: str = "twin") -> dict:
    """The ``radio_maps`` row named by ``ref``: a twin name, a twin or radio-map id, a unique id
    prefix or a twin folder (``lucid_core.lake.names.resolve_radio_map``)."""
    from lucid_core.lake.names import resolve_radio_map as resolve

    return resolve(lake, ref, field)


def environment_from_row(cfg: Any, lake, row: dict):
    """Build the ``Environment`` (NavGraph + SionnaChannel) of one ``radio_maps`` row; the array
    files are checked against their SHA-256."""
    from lucid_core.nav import NavGraph
    from lucid_core.problem import Environment
    from lucid_core.radio import RadioMap, SionnaChannel

    t = lake.read_arrays(row["tensor_uri"], row["tensor_sha256"])
    n = lake.read_arrays(row["nav_graph_uri"], row["nav_graph_sha256"])
    x0, y0, cs, z = (float(v) for v in t["grid"])
    rm = RadioMap(path_gain=t["path_gain"], x0=x0, y0=y0, cell_size=cs, z_m=z, bs_positions=t["bs_positions"],
                  frequency_hz=float(row["frequency_hz"] or cfg.radio.frequency_hz))
    graph = NavGraph(positions=n["positions"], indptr=n["indptr"], indices=n["indices"], lengths=n["lengths"])
    rid = row["radio_map_id"]
    return Environment(graph=graph, channel=SionnaChannel(rm, floor_db=cfg.radio.gain_floor_db), env_id=rid,
                       scene_id=row["scene_id"], twin_id=row["twin_id"], radio_map_id=rid)


def environment_from_lake(cfg: Any, ref: str, field: str = "twin"):
    """``environment_from_row`` of ``resolve_radio_map(ref)`` in the configured lake."""
    from lucid_core.lake import Lake

    lake = Lake.from_config(cfg)
    return environment_from_row(cfg, lake, resolve_radio_map(lake, ref, field))


_ENV_CACHE: dict[tuple[str, str], Any] = {}
_ENV_LOCK = threading.Lock()


def cached_environment(cfg: Any, lake, ref: str, field: str = "twin"):
    """``environment_from_row`` of ``resolve_radio_map(lake, ref)``, loaded once per process and
    radio-map id (the arrays are content-addressed, so a cached environment never goes stale)."""
    floor = float(cfg.radio.gain_floor_db)
    with _ENV_LOCK:  # a full id is looked up without reading the lake (a search asks many times)
        env = _ENV_CACHE.get((lake.root, str(ref), floor))
    if env is not None:
        return env
    row = resolve_radio_map(lake, ref, field)
    key = (lake.root, row["radio_map_id"], floor)
    with _ENV_LOCK:
        env = _ENV_CACHE.get(key)
        if env is None:
            env = _ENV_CACHE[key] = environment_from_row(cfg, lake, row)
        return env


Crop = tuple[int, int, int, int]


def parse_grid_spec(spec: str, field: str = "scene") -> tuple[str, Crop | None]:
    """``"PATH.map"`` or ``"PATH.map@r0:r1,c0:c1"`` -> (path, crop rows r0:r1 and columns c0:c1 or None).

    Raises ``LucidInputError(field)`` for a malformed crop."""
    path, _, crop = str(spec).partition("@")
    if not crop:
        return path, None
    try:
        rr, cc = crop.split(",")
        r0, r1 = (int(x) for x in rr.split(":"))
        c0, c1 = (int(x) for x in cc.split(":"))
    except ValueError:
        raise LucidInputError(field, f"crop must be r0:r1,c0:c1, got {crop!r}") from None
    return path, (r0, r1, c0, c1)


def grid_environment(cfg: Any, map_path, crop: Crop | None = None, bs=None, cell_size_m: float | None = None,
                     field: str = "map"):
    """The ``Environment`` of a MovingAI map: the 4-connected nav graph of its free cells and the
    analytic channel (``lucid_core.channel.AnalyticChannel``) whose walls are the map's obstacles.

    crop: (r0, r1, c0, c1) keeps rows r0:r1 and columns c0:c1 (Python slices) of the map.
    bs: [B, 2] BS positions in metres (x along columns, y along rows, origin at the map corner);
    None = ``grid_bs_layout`` of the (cropped) floor with ``planner.analytic_n_bs`` BSs (for 4 BSs on
    a near-square floor: the quarter points). cell_size_m: metres per cell (default ``nav.cell_size_m``).
    The channel's exponent, reference loss, wall loss and antenna height difference are the
    ``planner.analytic_*`` values, the one analytic channel of the config (docs/planning.md).
    Raises ``LucidInputError(field)`` for a missing map, a bad cell size or no free cell.
    """
    from pathlib import Path

    import numpy as np

    from lucid_core.channel import AnalyticChannel, grid_bs_layout
    from lucid_core.nav import NavGraph, load_movingai_map
    from lucid_core.problem import Environment

    path = Path(map_path)
    if not path.is_file():
        raise LucidInputError(field, f"grid map not found: {path}")
    cs = float(cfg.nav.cell_size_m if cell_size_m is None else cell_size_m)
    if not cs > 0:
        raise LucidInputError("cell-size", f"must be > 0 m, got {cs}")
    free = load_movingai_map(path).free
    if crop is not None:
        r0, r1, c0, c1 = crop
        free = free[r0:r1, c0:c1]
    tag = "" if crop is None else "@{}:{},{}:{}".format(*crop)
    if free.size == 0 or not free.any():
        raise LucidInputError(field, f"{path}{tag}: no free cells")
    h, w = free.shape
    pc = cfg.planner
    bs_m = grid_bs_layout(w * cs, h * cs, pc.analytic_n_bs) if bs is None else np.asarray(bs, dtype=np.float64)
    channel = AnalyticChannel(bs_m, frequency_hz=cfg.radio.frequency_hz, exponent=pc.analytic_exponent,
                              ref_loss_db=pc.analytic_ref_loss_db, wall_loss_db=pc.analytic_wall_loss_db,
                              blocked=~free, cell_size=cs, dz_m=pc.analytic_dz_m)
    return Environment(graph=NavGraph.from_grid(free, cs), channel=channel, env_id=f"grid:{path.name}{tag}")

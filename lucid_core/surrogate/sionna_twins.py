"""Real digital twins as a surrogate data source: generated warehouse -> SimBridge conversion ->
Sionna RT radio maps + nav graph from the twin -> ``(Environment, SurrogateEnv)``.

The same calls ``lucid scene generate | edit``, ``lucid scene convert`` and ``lucid twin build``
make, in one function per stage, each cached on disk under folders the caller passes in:

* ``scene_dir``: ``generate_warehouse(size, seed, layout)``, then the spec's edits in order
  (``remove_boxes`` / ``move_rack_row``, each writing a complete scene folder as ``lucid scene
  edit`` does); skipped when the stage exists.
* ``twin_dir``: ``convert_stage`` (tags, material-preserving decimation, Mitsuba XML + PLY);
  skipped when ``scene.xml`` exists (the folder name carries ``converter_version()``, so a
  converter change never reuses a twin the old code made).
* ``twin_dir/height_map.npz``, the nav graph (``build_nav_graph`` from the height map; cheap, not
  cached) and the radio maps (``solve_radio_maps``: cached under ``cache_dir`` by twin hash + BS
  layout + solver parameters, so a rerun never re-traces).

Nothing here reads the environment or a file it was not pointed at; the ``LucidConfig`` is passed
in. BS positions are fractions of the twin's footprint (so one spec fits every layout), mounted
``radio.bs_height_m`` above the floor the height map found.
"""

from __future__ import annotations

import json
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from lucid_core.errors import LucidInputError
from lucid_core.surrogate.features import SurrogateEnv


@dataclass(frozen=True)
class TwinSpec:
    """One generated warehouse twin.

    ``layout``: generator overrides (``make_layout`` keys), ``bs_frac``: BS (x, y) as fractions of
    the footprint, ``edits``: ``("remove_boxes", (xmin, ymin, xmax, ymax))`` (m) or
    ``("move_rack", row, dx, dy)`` (1-based row, m), applied in order to the generated scene.
    """

    name: str
    size: str = "small"
    seed: int = 0
    layout: dict | None = None
    bs_frac: tuple[tuple[float, float], ...] = ((0.25, 0.25), (0.75, 0.25), (0.25, 0.75), (0.75, 0.75))
    edits: tuple = ()

    @property
    def n_bs(self) -> int:
        return len(self.bs_frac)

    def scene_key(self) -> str:
        """Folder name of the generated (and edited) scene: size, seed, layout, edits."""
        import hashlib

        h = hashlib.sha256(json.dumps([self.size, self.seed, self.layout, [list(map(str, e)) for e in self.edits]],
                                      sort_keys=True).encode()).hexdigest()[:10]
        return f"{self.size}_s{self.seed}_{h}"


@dataclass
class BuiltTwin:
    """A built twin: where its files are and what each stage cost (seconds; 0 = cache hit)."""

    spec: TwinSpec
    scene_dir: Path
    twin_dir: Path
    radio_map_file: Path
    twin_id: str
    timings: dict = field(default_factory=dict)
    info: dict = field(default_factory=dict)
    timings_first: dict = field(default_factory=dict)  # seconds of each stage when it last really ran


def _edit_chain(spec: TwinSpec, root: Path) -> Path:
    from lucid_core.scene.generator import STAGE_NAME, generate_warehouse
    from lucid_core.scene.generator import edits as E

    base = TwinSpec(spec.name, spec.size, spec.seed, spec.layout, spec.bs_frac, ())
    cur = root / base.scene_key()
    if not (cur / STAGE_NAME).exists():
        generate_warehouse(cur, size=spec.size, seed=spec.seed, layout=spec.layout, force=True)
    for k in range(len(spec.edits)):
        step = TwinSpec(spec.name, spec.size, spec.seed, spec.layout, spec.bs_frac, spec.edits[: k + 1])
        nxt = root / step.scene_key()
        if not (nxt / STAGE_NAME).exists():
            e = spec.edits[k]
            if e[0] == "remove_boxes":
                E.remove_boxes(cur, tuple(float(v) for v in e[1]), nxt, force=True)
            elif e[0] == "move_rack":
                E.move_rack_row(cur, int(e[1]), float(e[2]), float(e[3]), nxt, force=True)
            else:
                raise LucidInputError("edits", f"unknown edit {e[0]!r} (remove_boxes | move_rack)", index=k)
        cur = nxt
    return cur


def nav_graph_file(twin_dir: Path | str, nav_cfg: Any) -> Path:
    """Where ``build_twin`` keeps the nav graph of a twin for a node spacing (``nav.node_spacing_m``)."""
    return Path(twin_dir) / f"nav_graph_{nav_cfg.node_spacing_m:g}.npz"


def bs_positions(spec: TwinSpec, bbox: np.ndarray) -> list[list[float]]:
    """BS (x, y) of ``spec.bs_frac`` on the footprint ``bbox`` [2, 3] (m); z filled in later."""
    bb = np.asarray(bbox, float)
    return [[bb[0, 0] + fx * (bb[1, 0] - bb[0, 0]), bb[0, 1] + fy * (bb[1, 1] - bb[0, 1])] for fx, fy in spec.bs_frac]


def converter_version() -> str:
    """Short hash of the source files that turn a USD stage into a twin (ingestion, tagging,
    decimation, export): equal hashes mean an existing converted twin is what the code would make."""
    import hashlib

    import lucid_core.scene as scene_pkg

    root = Path(scene_pkg.__file__).parent
    h = hashlib.sha256()
    names = ["convert.py", "mitsuba_export.py", "usd_io.py", "materials.py", "material_specs.py"]
    names += sorted(f"decimate/{p.name}" for p in (root / "decimate").glob("*.py"))
    for name in names:
        h.update((root / name).read_bytes())
    return h.hexdigest()[:8]


def build_twin(spec: TwinSpec, cfg: Any, *, scenes_root: Path, twins_root: Path, cache_dir: Path) -> BuiltTwin:
    """Generate / edit / convert / trace ``spec`` (each stage cached); returns the ``BuiltTwin``.

    ``cfg``: ``LucidConfig`` (``scene.*`` for conversion, ``radio.*`` for Sionna RT, ``nav.*`` for
    the height map and graph). Radio maps land in ``cache_dir/<key>.npz`` and a copy in the twin
    folder (``radio_map_<BS count>bs_<key>.npz``) that ``load_env`` reads.
    """
    from lucid_core.nav.from_twin import build_nav_graph, save_nav_graph
    from lucid_core.nav.heightmap import HeightMap, trace_height_map
    from lucid_core.radio.bs_layout import bs_layout
    from lucid_core.radio.solver import setup_drjit, solve_radio_maps
    from lucid_core.scene.convert import convert_stage
    from lucid_core.scene.generator import STAGE_NAME
    from lucid_core.scene.mitsuba_export import twin_bbox, twin_hash
    from lucid_core.scene.tagging import tag_cache_dir

    tm: dict[str, float] = {}
    t = time.perf_counter()
    scene_dir = _edit_chain(spec, Path(scenes_root))
    tm["scene_s"] = time.perf_counter() - t
    # The converter's source is part of the folder name: a decimation or export change builds a new
    # twin instead of silently reusing one made by older code.
    twin_dir = Path(twins_root) / f"{spec.scene_key()}_r{cfg.scene.retain:g}_c{converter_version()}"
    t = time.perf_counter()
    if not (twin_dir / "scene.xml").exists():
        convert_stage(scene_dir / STAGE_NAME, twin_dir, cfg, tag_cache_dir=tag_cache_dir(cfg), force=True)
        tm["convert_s"] = time.perf_counter() - t
    else:
        tm["convert_s"] = 0.0
    twin_id = twin_hash(twin_dir)
    bbox = twin_bbox(twin_dir)
    setup_drjit(cfg.radio)
    hm_path = twin_dir / f"height_map_{cfg.nav.heightmap_cell_m:g}.npz"
    t = time.perf_counter()
    if hm_path.exists():
        hm = HeightMap.load(hm_path)
        tm["height_map_s"] = 0.0
    else:
        hm = trace_height_map(twin_dir / "scene.xml", cfg.radio, cfg.nav, bbox=bbox)
        hm.save(hm_path)
        tm["height_map_s"] = time.perf_counter() - t
    graph = build_nav_graph(hm, cfg.nav)
    save_nav_graph(graph, nav_graph_file(twin_dir, cfg.nav))
    bs = bs_layout([[x, y, hm.floor_z + cfg.radio.bs_height_m] for x, y in bs_positions(spec, bbox)], bbox,
                   height_m=cfg.radio.bs_height_m, floor_z=hm.floor_z, field=f"twin {spec.name} bs_frac")
    t = time.perf_counter()
    rm = solve_radio_maps(twin_dir, bs, cfg.radio, cache_dir=Path(cache_dir), bbox=bbox, floor_z=hm.floor_z,
                          twin_id=twin_id)
    tm["radio_s"] = time.perf_counter() - t  # a cache hit is ~0; info["trace_s"] keeps the first trace's cost
    rm_file = twin_dir / f"radio_map_{len(bs)}bs_{rm.key[:16]}.npz"
    if not rm_file.exists():
        rm.save(rm_file)
    info = {"twin_id": twin_id, "radio_map_key": rm.key, "map_shape": list(rm.path_gain.shape),
            "nav_nodes": int(graph.n_nodes), "nav_edges": int(graph.n_edges), "floor_z": float(hm.floor_z),
            "coverage": rm.coverage().tolist(), "samples_per_tx": int(cfg.radio.samples_per_tx),
            "trace_s": float(rm.meta.get("solve_s", 0.0)), "load_s": float(rm.meta.get("load_s", 0.0))}
    # What each stage cost when it ran (a cached rerun reports the build, not the cache hit).
    tpath = twin_dir / f"build_times_{rm.key[:16]}.json"
    first = json.loads(tpath.read_text()) if tpath.exists() else {}
    first.update({k: v for k, v in tm.items() if v > 0.5 or k not in first})
    tpath.write_text(json.dumps(first, indent=1))
    return BuiltTwin(spec, scene_dir, twin_dir, rm_file, twin_id, tm, info, first)


def load_env(env_id: str, twin_dir: Path | str, radio_map_file: Path | str, cfg: Any):
    """``(lucid_core.problem.Environment, SurrogateEnv)`` of a built twin, from its files only (no
    Sionna import: what a labelling worker process calls). The solver sees ``SionnaChannel`` on the
    radio map (bilinear in dB), the surrogate the same maps in dB with ``radio.gain_floor_db``."""
    from lucid_core.nav.from_twin import load_nav_graph
    from lucid_core.problem import Environment
    from lucid_core.radio import RadioMap, SionnaChannel

    twin_dir = Path(twin_dir)
    gpath = nav_graph_file(twin_dir, cfg.nav)
    if not gpath.exists():
        raise LucidInputError("nav_graph", f"twin {env_id!r} has no nav graph at {gpath}; build the twin first")
    graph = load_nav_graph(gpath)
    rm = RadioMap.load(radio_map_file)
    env = Environment(graph=graph, channel=SionnaChannel(rm, floor_db=cfg.radio.gain_floor_db), env_id=env_id,
                      radio_map_id=env_id)
    senv = SurrogateEnv(env_id, rm.path_gain_db(cfg.radio.gain_floor_db).astype(np.float32), (rm.x0, rm.y0),
                        rm.cell_size, graph.positions, graph.indptr, graph.indices, graph.lengths)
    return env, senv


def changed_cell_fraction(base_file: Path | str, edited_file: Path | str, *, floor_db: float = -150.0,
                          threshold_db: float = 3.0) -> dict:
    """How much a scene edit changed the radio map: the fraction of map cells whose best-server
    path gain moved by more than ``threshold_db`` dB, and of cells where any BS's gain did (both
    maps must share a grid; cells no ray reached sit at ``floor_db``)."""
    from lucid_core.radio import RadioMap

    a, b = RadioMap.load(base_file), RadioMap.load(edited_file)
    if a.path_gain.shape != b.path_gain.shape:
        raise LucidInputError("radio_maps", f"edited map {b.path_gain.shape} is on another grid than {a.path_gain.shape}")
    da, db = a.path_gain_db(floor_db), b.path_gain_db(floor_db)
    best = np.abs(da.max(0) - db.max(0)) > threshold_db
    anyb = (np.abs(da - db) > threshold_db).any(0)
    return {"best_server": float(best.mean()), "any_bs": float(anyb.mean()), "cells": int(best.size)}


def describe(specs: Sequence[TwinSpec]) -> list[str]:
    return [f"{s.name}: {s.size} seed {s.seed} layout {s.layout or '-'} {s.n_bs} BS edits {list(s.edits) or '-'}"
            for s in specs]

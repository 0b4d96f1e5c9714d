"""Stage 3: a converted twin -> nav graph + Sionna RT radio maps + figures, and its ``radio_maps``
row (``lucid twin build``, the ``build_twin`` flow).

The products are written into the twin folder (``BUILD_PRODUCTS``) and, as the lake's copy that
every evaluation reads, as array files beside the ``radio_maps`` table. The radio-map id is a
content hash of the solver's key and both array files, so the same twin, BS layout and
parameters give the same id on either path.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Optional

import numpy as np

#: what a build writes into a twin folder (replaced whole by a rebuild)
BUILD_PRODUCTS = ("figures", "height_map.npz", "nav_graph.npz", "radio_map.npz", "twin.json")


@dataclass
class BuiltTwin:
    """The ``radio_maps`` row (not yet committed) and the summary written to ``twin.json``."""

    row: dict
    summary: dict

    @property
    def radio_map_id(self) -> str:
        return self.row["radio_map_id"]

    @property
    def rows(self) -> dict:
        return {"radio_maps": [self.row]}


def build_twin(cfg: Any, lake: Any, twin_dir: Path | str, *, twin_id: Optional[str] = None,
               scene_id: Optional[str] = None, bs: Optional[list] = None,
               progress: Optional[Callable[[str], None]] = None) -> BuiltTwin:
    """Height map (Mitsuba downward rays) -> nav graph -> one Sionna RT path-gain map per BS ->
    figures, for the twin in ``twin_dir``.

    BSs: ``bs`` ([[x, y, z], ...] m, from ``--bs``), else ``radio.bs_positions``, else the scene's own
    access points (report.json), else 4 automatic ceiling APs. The map covers the twin's bounding
    box (``twin_bbox``: the USD stage's, as recorded at conversion). Ray-traced maps are cached
    under ``<pipeline.data_dir>/<radio.cache_subdir>``. The folder is updated atomically: an
    interrupted build leaves it as it was. ``twin_id`` defaults to the folder's content hash.
    """
    from lucid_core.io_atomic import atomic_dir, link_tree
    from lucid_core.errors import LucidInputError
    from lucid_core.scene.mitsuba_export import twin_bbox, twin_hash

    twin_dir = Path(twin_dir)
    if not (twin_dir / "scene.xml").is_file():
        raise LucidInputError("twin", f"no scene.xml in {twin_dir}; convert the scene first (`lucid scene convert`)")
    twin_id = twin_id or twin_hash(twin_dir)
    bbox = twin_bbox(twin_dir)
    say = progress or (lambda s: None)
    with atomic_dir(twin_dir, force=True, field="twin") as work:
        link_tree(twin_dir, work, skip=BUILD_PRODUCTS)
        return _build_into(cfg, lake, Path(work), twin_dir, twin_id, scene_id, bbox, bs, say)


def _build_into(cfg, lake, work: Path, twin_dir: Path, twin_id: str, scene_id, bbox, bs, say) -> BuiltTwin:
    """Every product into ``work`` (paths in the summary name ``twin_dir``), arrays into the lake."""
    from lucid_core.eval.figures import plot_nav_graph, plot_radio_maps
    from lucid_core.lake import content_hash, dumps
    from lucid_core.nav.from_twin import build_nav_graph, navigable_mask, save_nav_graph
    from lucid_core.nav.heightmap import trace_height_map
    from lucid_core.radio.bs_layout import bs_layout, choose_bs_positions
    from lucid_core.radio.solver import setup_drjit, solve_radio_maps

    setup_drjit(cfg.radio)
    say("height map (Mitsuba downward rays)")
    hm = trace_height_map(work / "scene.xml", cfg.radio, cfg.nav, bbox=bbox)
    hm.save(work / "height_map.npz")
    say("navigation graph")
    graph = build_nav_graph(hm, cfg.nav)
    save_nav_graph(graph, work / "nav_graph.npz")
    positions, bs_source = choose_bs_positions(bs, cfg.radio.bs_positions, work)
    bs_xyz = bs_layout(positions, bbox, height_m=cfg.radio.bs_height_m, floor_z=hm.floor_z, field=bs_source)
    say(f"radio maps: {len(bs_xyz)} BS (Sionna RT)")
    cache = Path(cfg.pipeline.data_dir) / cfg.radio.cache_subdir
    rm = solve_radio_maps(work, bs_xyz, cfg.radio, cache_dir=cache, bbox=bbox, floor_z=hm.floor_z, twin_id=twin_id,
                          progress=say)
    rm.save(work / "radio_map.npz")
    say("figures")
    fig_dir = work / "figures"
    fig_dir.mkdir(parents=True, exist_ok=True)
    figs = plot_radio_maps(rm, cfg.radio.gain_floor_db, fig_dir)
    figs.append(plot_nav_graph(hm, navigable_mask(hm, cfg.nav.height_threshold_m), graph, fig_dir))
    say("lake arrays")
    tensor = lake.write_arrays("radio_maps", {
        "path_gain": rm.path_gain, "gain_db": rm.path_gain_db(cfg.radio.gain_floor_db).astype(np.float32),
        "bs_positions": rm.bs_positions, "extent_m": np.asarray(rm.extent()),
        "grid": np.asarray([rm.x0, rm.y0, rm.cell_size, rm.z_m]),
    })
    nav = lake.write_arrays("radio_maps", {
        "positions": graph.positions, "indptr": graph.indptr, "indices": graph.indices, "lengths": graph.lengths,
        "height": hm.height, "height_grid": np.asarray([hm.x0, hm.y0, hm.cell_size, hm.floor_z]),
    })
    radio_map_id = content_hash("radio_map", rm.key, tensor.sha256, nav.sha256, length=32)
    row = {
        "radio_map_id": radio_map_id, "twin_id": twin_id, "scene_id": scene_id,
        "bs_positions_m": rm.bs_positions.tolist(), "frequency_hz": float(rm.frequency_hz),
        "cell_size_m": float(rm.cell_size), "shape": list(rm.path_gain.shape),
        "tensor_uri": tensor.uri, "tensor_sha256": tensor.sha256,
        "nav_graph_uri": nav.uri, "nav_graph_sha256": nav.sha256,
        "n_nodes": int(graph.n_nodes), "n_edges": int(graph.n_edges),
        "params_json": dumps({"radio": cfg.radio.model_dump(mode="json"), "nav": cfg.nav.model_dump(mode="json"),
                              "radio_map_key": rm.key, "z_m": rm.z_m, "x0": rm.x0, "y0": rm.y0,
                              "tx_power_dbm": rm.tx_power_dbm, "coverage": rm.coverage().tolist(),
                              "bs_source": bs_source}),
    }
    summary = {
        "twin_id": twin_id, "radio_map_id": radio_map_id, "radio_map_key": rm.key,
        "bs_positions": rm.bs_positions.tolist(), "bs_source": bs_source,
        "radio_map_shape": list(rm.path_gain.shape), "coverage": rm.coverage().tolist(),
        "floor_z": hm.floor_z, "nav_nodes": graph.n_nodes, "nav_edges": graph.n_edges,
        "files": {"radio_map": str(twin_dir / "radio_map.npz"), "nav_graph": str(twin_dir / "nav_graph.npz"),
                  "height_map": str(twin_dir / "height_map.npz")},
        "figures": [str(twin_dir / "figures" / p.name) for p in figs],
    }
    (work / "twin.json").write_text(json.dumps(summary, indent=2))
    return BuiltTwin(row, summary)


def twin_for(lake: Any, ref: str, field: str = "twin") -> dict:
    """The ``twins`` row of ``ref``: a name, id or prefix, or a twin folder. A folder the lake does
    not know yet (converted before conversions were registered, or copied in) is registered from
    its own report.json, named after its source stage (or the folder when the report names none)."""
    from lucid_core.errors import LucidInputError
    from lucid_core.lake.names import resolve_twin
    from lucid_core.scene.mitsuba_export import twin_hash

    p = Path(ref)
    if not (p / "scene.xml").is_file():
        if p.is_dir():
            raise LucidInputError(field, f"no scene.xml in {p}; convert the scene first (`lucid scene convert`)")
        return resolve_twin(lake, ref, field=field)
    tid = twin_hash(p)
    known = lake.get("twins", twin_id=tid) if lake.exists("twins") else None
    if known is not None and Path(known["twin_uri"] or "").resolve() == p.resolve():
        return known
    row = _folder_twin_row(p, tid, known)
    lake.upsert("twins", [row])
    return row


def _folder_twin_row(twin_dir: Path, twin_id: str, known: Optional[dict]) -> dict:
    """A ``twins`` row for a folder: the known row of the same content moved here, else one from
    the folder's report.json (face counts, materials)."""
    from lucid_core.lake import dumps, file_hash

    if known is not None:
        return {**{k: v for k, v in known.items() if k not in ("row_hash", "created_at")},
                "twin_uri": str(twin_dir.resolve())}
    rep = {}
    if (twin_dir / "report.json").is_file():
        try:
            rep = json.loads((twin_dir / "report.json").read_text())
        except json.JSONDecodeError:
            rep = {}
    name = Path(rep["source"]).stem if rep.get("source") else twin_dir.resolve().name
    return {"twin_id": twin_id, "scene_id": None, "name": name,
            "twin_uri": str(twin_dir.resolve()), "xml_sha256": file_hash(twin_dir / "scene.xml"),
            "n_faces_in": (rep.get("before") or {}).get("faces"), "n_faces_out": (rep.get("after") or {}).get("faces"),
            "materials": sorted(p.stem for p in (twin_dir / "meshes").glob("*.ply")),
            "params_json": dumps({"registered_from": "folder"})}

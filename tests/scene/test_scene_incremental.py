"""Phase III incremental conversion: tags are keyed by asset content hash, so an edit re-tags only
the asset whose bytes changed, and a re-conversion that yields the same twin keeps its twin hash
(the key of the ray-traced radio maps: ``lucid_core.radio.solver.radio_map_key``)."""

from __future__ import annotations

from pathlib import Path

from lucid_core.config import load_config
from lucid_core.stages.convert import convert_scene

ASSETS = {"crate": (1.0, 1.0, 1.0), "shelf_beam": (3.0, 0.2, 0.2), "pallet_wood": (1.2, 1.0, 0.15)}


def _write_asset(path: Path, size: tuple[float, float, float]) -> None:
    from pxr import Usd, UsdGeom, Vt

    sx, sy, sz = size
    pts = [(x * sx, y * sy, z * sz) for z in (0, 1) for y in (0, 1) for x in (0, 1)]
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    stage = Usd.Stage.CreateNew(str(path))
    UsdGeom.SetStageUpAxis(stage, UsdGeom.Tokens.z)
    UsdGeom.SetStageMetersPerUnit(stage, 1.0)
    root = UsdGeom.Xform.Define(stage, "/Asset")
    stage.SetDefaultPrim(root.GetPrim())
    mesh = UsdGeom.Mesh.Define(stage, "/Asset/geom")
    mesh.CreatePointsAttr(Vt.Vec3fArray(pts))
    mesh.CreateFaceVertexCountsAttr([4] * 6)
    mesh.CreateFaceVertexIndicesAttr([i for q in quads for i in q])
    stage.GetRootLayer().Save()


def _write_scene(root: Path) -> Path:
    from pxr import Gf, Usd, UsdGeom

    (root / "assets").mkdir(parents=True, exist_ok=True)
    for name, size in ASSETS.items():
        _write_asset(root / "assets" / f"{name}.usda", size)
    stage = Usd.Stage.CreateNew(str(root / "scene.usda"))
    UsdGeom.SetStageUpAxis(stage, UsdGeom.Tokens.z)
    UsdGeom.SetStageMetersPerUnit(stage, 1.0)
    world = UsdGeom.Xform.Define(stage, "/World")
    stage.SetDefaultPrim(world.GetPrim())
    for k, name in enumerate(ASSETS):
        for j in range(2):
            x = UsdGeom.Xform.Define(stage, f"/World/{name}_{j}")
            x.GetPrim().GetReferences().AddReference(f"./assets/{name}.usda")
            x.AddTranslateOp().Set(Gf.Vec3d(4.0 * k, 3.0 * j, 0.0))
    stage.GetRootLayer().Save()
    return root / "scene.usda"


def test_edit_retags_only_the_changed_asset(tmp_path):
    cfg = load_config(None, [f"pipeline.data_dir={tmp_path / 'data'}", "scene.tagger=embedded", "scene.retain=1.0"])
    stage = _write_scene(tmp_path / "scene")
    first = convert_scene(cfg, stage, tmp_path / "twin1")
    n = first.result.report["tag_cache"]["assets"]
    assert n >= 3 and first.result.report["tag_cache"] == {"assets": n, "hits": 0, "misses": n}

    # the same scene again: every tag from the cache, the same twin bytes, so the same twin hash
    again = convert_scene(cfg, stage, tmp_path / "twin2")
    assert again.result.report["tag_cache"] == {"assets": n, "hits": n, "misses": 0}
    assert again.twin_id == first.twin_id

    # the edit: one asset file changes (the crate grows); only that asset is tagged again
    import os

    from pxr import Sdf

    crate = tmp_path / "scene" / "assets" / "crate.usda"
    _write_asset(tmp_path / "crate_new.usda", (1.5, 1.0, 1.0))
    os.replace(tmp_path / "crate_new.usda", crate)
    layer = Sdf.Layer.Find(str(crate))
    if layer is not None:  # still in USD's layer registry from the first conversions: read the new bytes
        layer.Reload()
    edited = convert_scene(cfg, stage, tmp_path / "twin3")
    assert edited.result.report["tag_cache"] == {"assets": n, "hits": n - 1, "misses": 1}
    assert edited.twin_id != first.twin_id and edited.scene_id != first.scene_id

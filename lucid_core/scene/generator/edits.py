"""The paper's Phase III scene changes on a generated warehouse: remove a group of boxes, move a
rack row. Each edit writes a complete scene folder (stage + ground truth; the asset files are
hard-linked, or copied across file systems) so the twin can be rebuilt from it as from the
original. Edits work on the stage's root layer at the Sdf level; the referenced assets stay as
they are.
"""

from __future__ import annotations

import json
import os
import shutil
from pathlib import Path

from lucid_core.errors import LucidInputError
from lucid_core.scene.generator.layout import MIN_AISLE_M
from lucid_core.scene.generator.warehouse import GT_NAME, STAGE_NAME


def parse_region(text: str) -> tuple[float, float, float, float]:
    """``"xmin,ymin,xmax,ymax"`` (metres, world XY) -> tuple, validated."""
    try:
        v = [float(x) for x in str(text).split(",")]
    except ValueError:
        raise LucidInputError("region", f"expected xmin,ymin,xmax,ymax in metres, got {text!r}") from None
    if len(v) != 4:
        raise LucidInputError("region", f"expected 4 numbers xmin,ymin,xmax,ymax, got {len(v)}")
    if not (v[0] < v[2] and v[1] < v[3]):
        raise LucidInputError("region", f"need xmin < xmax and ymin < ymax, got {v}")
    return tuple(v)  # type: ignore[return-value]


def _resolve(src: Path) -> tuple[Path, Path]:
    src = Path(src)
    stage = src / STAGE_NAME if src.is_dir() else src
    if not stage.exists():
        raise LucidInputError("SRC", f"no such stage: {stage}")
    return stage, stage.parent


def _check_dst(src_dir: Path, dst: Path, force: bool) -> None:
    from lucid_core.io_atomic import check_target

    dst = Path(dst)
    d, s = dst.resolve(), src_dir.resolve()
    if d == s or s in d.parents or d in s.parents:
        raise LucidInputError("out", "DST must differ from the source scene folder, neither inside it nor holding it")
    check_target(dst, force, "--out")


def _prepare_dst(src_dir: Path, dst: Path, stage_name: str) -> Path:
    """Fill the (temporary) folder ``dst`` with the source scene's files but the stage and the
    ground truth, hard-linked (copied across file systems)."""
    dst = Path(dst)
    dst.mkdir(parents=True, exist_ok=True)
    for root, _, files in os.walk(src_dir):
        rel = Path(root).relative_to(src_dir)
        if rel.parts and rel.parts[0].startswith("."):
            continue
        for f in files:
            if rel == Path(".") and f in (stage_name, GT_NAME):
                continue
            s, d = Path(root) / f, dst / rel / f
            d.parent.mkdir(parents=True, exist_ok=True)
            if d.exists():
                d.unlink()
            try:
                os.link(s, d)
            except OSError:
                shutil.copy2(s, d)
    return dst


def _gt(src_dir: Path) -> dict:
    p = src_dir / GT_NAME
    return json.loads(p.read_text()) if p.exists() else {"assets": {}}


def remove_boxes(src: Path, region: tuple[float, float, float, float], dst: Path, force: bool = False) -> dict:
    """Remove every cardboard-box placement whose world XY origin lies in ``region`` (m).
    Returns {"removed": n, "prims": [...], "stage": DST stage}. DST is written atomically; an
    existing non-empty DST is refused unless ``force`` (replaced as a whole)."""
    from pxr import Sdf, Usd, UsdGeom

    from lucid_core.io_atomic import atomic_dir

    stage_path, src_dir = _resolve(src)
    _check_dst(src_dir, dst, force)
    stage = Usd.Stage.Open(str(stage_path))
    xf = UsdGeom.XformCache()
    x0, y0, x1, y1 = region
    victims = []
    for prim in stage.Traverse():  # placements are instance prims: no need to enter instances
        role = (prim.GetCustomDataByKey("lucid") or {}).get("role")
        if role is None:
            refs = [str(s.path) for s in prim.GetPrimStack()]
            if not prim.IsInstance() or not any("box" in r.lower() for r in refs):
                continue
        elif role != "box":
            continue
        t = xf.GetLocalToWorldTransform(prim).ExtractTranslation()
        if x0 <= t[0] <= x1 and y0 <= t[1] <= y1:
            victims.append(prim.GetPath())
    layer = Sdf.Layer.FindOrOpen(str(stage_path))
    new = Sdf.Layer.CreateAnonymous(".usda")
    new.TransferContent(layer)
    with Sdf.ChangeBlock():
        for p in victims:
            spec = new.GetPrimAtPath(p)
            if spec:
                parent = new.GetPrimAtPath(p.GetParentPath())
                del parent.nameChildren[spec.name]
    gt = _gt(src_dir)
    gt.setdefault("edits", []).append({"op": "remove_boxes", "region": list(region), "removed": len(victims)})
    with atomic_dir(dst, force=force, field="--out") as tmp:
        out_dir = _prepare_dst(src_dir, tmp, stage_path.name)
        new.Export(str(out_dir / stage_path.name))
        (out_dir / GT_NAME).write_text(json.dumps(gt, indent=1))
    out = Path(dst) / stage_path.name
    return {"removed": len(victims), "prims": [str(p) for p in victims], "stage": str(out)}


def move_rack_row(src: Path, row: int, dx: float, dy: float, dst: Path, force: bool = False) -> dict:
    """Translate rack row ``row`` (1-based, ``/World/Racks/Row_NN`` with its loads) by (dx, dy) m.

    Refused (``LucidInputError``) when the row does not exist or the move would leave an aisle
    narrower than ``MIN_AISLE_M`` to another row, the office, a staging block or the walls.
    DST is written atomically; an existing non-empty DST is refused unless ``force``.
    """
    from pxr import Gf, Sdf

    from lucid_core.io_atomic import atomic_dir

    stage_path, src_dir = _resolve(src)
    _check_dst(src_dir, dst, force)
    gt = _gt(src_dir)
    rows = gt.get("layout", {}).get("rows", [])
    meta = next((r for r in rows if r["row"] == row), None)
    prim_path = Sdf.Path(meta["prim"] if meta else f"/World/Racks/Row_{row:02d}")
    layer = Sdf.Layer.FindOrOpen(str(stage_path))
    if layer is None or not layer.GetPrimAtPath(prim_path):
        raise LucidInputError("row", f"no rack row {row} in {stage_path.name} (rows: {[r['row'] for r in rows]})", index=row)
    if meta:
        lo = [meta["xy_min"][0] + dx, meta["xy_min"][1] + dy]
        hi = [meta["xy_max"][0] + dx, meta["xy_max"][1] + dy]
        b = gt["layout"]["building"]
        if lo[0] < MIN_AISLE_M or lo[1] < MIN_AISLE_M or hi[0] > b["width"] - MIN_AISLE_M or hi[1] > b["depth"] - MIN_AISLE_M:
            raise LucidInputError("move", f"row {row} would come closer than {MIN_AISLE_M} m to a wall", index=row)
        others = [("row", r["row"], r) for r in rows if r["row"] != row]
        others += [("office", 0, gt["layout"]["office"])] + [("staging block", s["block"], s) for s in gt["layout"].get("staging_blocks", [])]
        for kind, idx, o in others:
            gap_x = max(o["xy_min"][0] - hi[0], lo[0] - o["xy_max"][0])
            gap_y = max(o["xy_min"][1] - hi[1], lo[1] - o["xy_max"][1])
            if max(gap_x, gap_y) < MIN_AISLE_M:
                raise LucidInputError("move", f"row {row} would leave {max(gap_x, gap_y):.2f} m to {kind} {idx} "
                                              f"(< {MIN_AISLE_M} m aisle)", index=row)
    new = Sdf.Layer.CreateAnonymous(".usda")
    new.TransferContent(layer)
    spec = new.GetPrimAtPath(prim_path)
    with Sdf.ChangeBlock():
        a = spec.attributes.get("xformOp:translate") or Sdf.AttributeSpec(spec, "xformOp:translate", Sdf.ValueTypeNames.Double3)
        old = a.default if a.default is not None else Gf.Vec3d(0, 0, 0)
        a.default = Gf.Vec3d(old[0] + dx, old[1] + dy, old[2])
        o = spec.attributes.get("xformOpOrder")
        if o is None:
            from pxr import Vt

            o = Sdf.AttributeSpec(spec, "xformOpOrder", Sdf.ValueTypeNames.TokenArray, Sdf.VariabilityUniform)
            o.default = Vt.TokenArray(["xformOp:translate"])
    if meta:
        meta["xy_min"] = [meta["xy_min"][0] + dx, meta["xy_min"][1] + dy]
        meta["xy_max"] = [meta["xy_max"][0] + dx, meta["xy_max"][1] + dy]
    gt.setdefault("edits", []).append({"op": "move_rack", "row": row, "dx": dx, "dy": dy})
    with atomic_dir(dst, force=force, field="--out") as tmp:
        out_dir = _prepare_dst(src_dir, tmp, stage_path.name)
        new.Export(str(out_dir / stage_path.name))
        (out_dir / GT_NAME).write_text(json.dumps(gt, indent=1))
    out = Path(dst) / stage_path.name
    return {"row": row, "moved": [dx, dy], "prim": str(prim_path), "stage": str(out)}

"""A PointInstancer of N instances against the same scene with the instances written out as
references (issue 20): face count, conversion time and peak memory of ``lucid scene convert``.

    .venv/bin/python benchmarks/usd_instancer.py [--instances 1000] [--proto-faces 2000]
        [--prototypes 1] [--retain 0.1] [--repeats 1] [--out data/bench/usd_instancer]

Both scenes place the same prototype file (a closed UV-sphere mesh of about ``--proto-faces``
triangles, "a pawn") at the same N positions, orientations and scales on a 1 m grid:

* ``instancer``: one ``UsdGeom.PointInstancer`` with ``--prototypes`` prototypes referencing the
  pawn file (protoIndices round-robin);
* ``references``: N ``Xform`` prims, each referencing the pawn file, with translate / orient /
  scale xform ops (not instanceable: what an exporter that flattens instancing writes).

Each conversion runs in its own process (peak memory = that process's ``ru_maxrss``, which
includes the interpreter, pxr and numba: the ``baseline`` row is the same process importing
everything and converting nothing). Tags come from an overrides file (every asset ``wood``), so
the numbers are the geometry path: ingest, decimation at ``--retain``, export. ``ingest RSS`` is
the process's peak right after a plain ingestion (``lucid scene info``'s work), ``peak RSS`` after
the whole conversion (``--ingest-only``: no conversion). Prints one table;
writes ``usd_instancer.csv``.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent.parent


def _pawn(path: Path, faces: int) -> None:
    """A UV sphere of radius 0.15 m on a 0.3 m tall stem, ~``faces`` triangles, as one Mesh."""
    from pxr import Gf, Usd, UsdGeom

    from lucid_core.scene.gprims import tessellate

    n = max(8, 4 * round(math.sqrt(faces) / 4))  # 2 n (n/2 - 1) ~ n^2 triangles
    v, f = tessellate("Sphere", {"radius": 0.15}, n)
    v = v + np.array([0, 0, 0.3])
    s = Usd.Stage.CreateNew(str(path))
    UsdGeom.SetStageUpAxis(s, "Z")
    UsdGeom.SetStageMetersPerUnit(s, 1.0)
    root = UsdGeom.Xform.Define(s, "/Pawn")
    s.SetDefaultPrim(root.GetPrim())
    m = UsdGeom.Mesh.Define(s, "/Pawn/Geom")
    m.CreatePointsAttr([Gf.Vec3f(*map(float, p)) for p in v])
    m.CreateFaceVertexCountsAttr([3] * len(f))
    m.CreateFaceVertexIndicesAttr([int(i) for i in f.reshape(-1)])
    m.CreateSubdivisionSchemeAttr("none")
    s.GetRootLayer().Save()


def _placements(n: int, seed: int = 0):
    rng = np.random.default_rng(seed)
    side = math.ceil(math.sqrt(n))
    pos = np.array([[i % side, i // side, 0.0] for i in range(n)], float)
    ang = rng.uniform(0, 2 * math.pi, n)
    quat = np.stack([np.cos(ang / 2), np.zeros(n), np.zeros(n), np.sin(ang / 2)], 1)  # about Z
    scl = rng.uniform(0.8, 1.2, n)
    return pos, quat, scl


def write_scenes(d: Path, n: int, proto_faces: int, prototypes: int) -> dict[str, Path]:
    from pxr import Gf, Usd, UsdGeom, Vt

    d.mkdir(parents=True, exist_ok=True)
    (d / "lib").mkdir(exist_ok=True)
    _pawn(d / "lib" / "pawn.usda", proto_faces)
    pos, quat, scl = _placements(n)
    out = {}
    s = Usd.Stage.CreateNew(str(d / "instancer.usda"))
    UsdGeom.SetStageUpAxis(s, "Z")
    UsdGeom.SetStageMetersPerUnit(s, 1.0)
    pi = UsdGeom.PointInstancer.Define(s, "/World/Pawns")
    targets = []
    for k in range(prototypes):
        p = UsdGeom.Xform.Define(s, f"/World/Pawns/Prototypes/P{k}")
        p.GetPrim().GetReferences().AddReference("./lib/pawn.usda")
        targets.append(p.GetPath())
    pi.CreatePrototypesRel().SetTargets(targets)
    pi.CreateProtoIndicesAttr(Vt.IntArray([i % prototypes for i in range(n)]))
    pi.CreatePositionsAttr(Vt.Vec3fArray([Gf.Vec3f(*map(float, p)) for p in pos]))
    pi.CreateOrientationsAttr(Vt.QuathArray([Gf.Quath(*map(float, q)) for q in quat]))
    pi.CreateScalesAttr(Vt.Vec3fArray([Gf.Vec3f(float(c), float(c), float(c)) for c in scl]))
    s.GetRootLayer().Save()
    out["instancer"] = d / "instancer.usda"
    s = Usd.Stage.CreateNew(str(d / "references.usda"))
    UsdGeom.SetStageUpAxis(s, "Z")
    UsdGeom.SetStageMetersPerUnit(s, 1.0)
    for i in range(n):  # (no Sdf.ChangeBlock: Usd-level edits are not allowed inside one)
        x = UsdGeom.Xform.Define(s, f"/World/Pawns/Pawn_{i:05d}")
        x.GetPrim().GetReferences().AddReference("./lib/pawn.usda")
        x.AddTranslateOp().Set(Gf.Vec3d(*map(float, pos[i])))
        qh = Gf.Quath(*map(float, quat[i]))  # the instancer stores halves: same rotation here
        x.AddOrientOp().Set(Gf.Quatf(float(qh.GetReal()), Gf.Vec3f(qh.GetImaginary())))
        x.AddScaleOp().Set(Gf.Vec3f(float(scl[i]), float(scl[i]), float(scl[i])))
    s.GetRootLayer().Save()
    out["references"] = d / "references.usda"
    (d / "overrides.toml").write_text('"*" = "wood"\n')
    return out


def _child(src: str, out_dir: str, retain: float, overrides: str) -> None:
    import resource

    from lucid_core.config import load_config
    from lucid_core.scene.convert import convert_stage
    from lucid_core.scene.decimate import decimate  # noqa: F401  (import cost in the baseline too)

    cfg = load_config(None, [f"scene.retain={abs(retain)}", f"scene.tag_overrides={json.dumps(overrides)}"])
    row = {"faces_in": 0, "faces_out": 0, "ingest_s": 0.0, "convert_s": 0.0,
           "ingest_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0}
    if src != "-":
        t0 = time.perf_counter()
        from lucid_core.scene.usd_io import ingest_options, ingest_stage

        sc = ingest_stage(src, **ingest_options(cfg))
        row["ingest_s"] = time.perf_counter() - t0
        row["ingest_rss_mb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
        row["faces_in"] = int(sc.counts.faces)
        row["point_instances"] = int(sc.counts.point_instances)
        row["prims"] = int(sc.counts.prims)
    if src != "-" and retain > 0:
        t0 = time.perf_counter()
        res = convert_stage(src, out_dir, cfg, tag_cache_dir=None)
        row["convert_s"] = time.perf_counter() - t0
        row["faces_out"] = int(res.report["after"]["faces"])
    row["peak_rss_mb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    print("ROW " + json.dumps(row))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--instances", type=int, default=1000)
    ap.add_argument("--proto-faces", type=int, default=2000)
    ap.add_argument("--prototypes", type=int, default=1)
    ap.add_argument("--retain", type=float, default=0.1)
    ap.add_argument("--repeats", type=int, default=1)
    ap.add_argument("--out", default="data/bench/usd_instancer")
    ap.add_argument("--ingest-only", action="store_true", help="ingest (lucid scene info's work), no conversion")
    ap.add_argument("--child", nargs=4, help=argparse.SUPPRESS)
    a = ap.parse_args()
    if a.child:
        _child(a.child[0], a.child[1], float(a.child[2]), a.child[3])
        return
    out = Path(a.out)
    scenes = write_scenes(out / "scenes", a.instances, a.proto_faces, a.prototypes)
    rows = []
    env = dict(os.environ, PYTHONPATH=str(HERE) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    for name, src in [("baseline", "-")] + list(scenes.items()):
        best = None
        for r in range(a.repeats):
            cmd = [sys.executable, __file__, "--child", str(src), str(out / f"twin_{name}_{r}"),
                   str(-1.0 if a.ingest_only else a.retain), str(out / "scenes" / "overrides.toml")]
            t0 = time.perf_counter()
            p = subprocess.run(cmd, capture_output=True, text=True, env=env)
            wall = time.perf_counter() - t0
            line = [ln for ln in p.stdout.splitlines() if ln.startswith("ROW ")]
            if p.returncode != 0 or not line:
                raise SystemExit(f"{name}: child failed:\n{p.stderr[-2000:]}")
            row = json.loads(line[-1][4:])
            row["process_s"] = wall
            if best is None or row["convert_s"] < best["convert_s"]:
                best = row
        best["scene"] = name
        best["usd_mb"] = (src.stat().st_size / 1e6) if name != "baseline" else 0.0
        rows.append(best)
    cols = ["scene", "prims", "point_instances", "faces_in", "faces_out", "ingest_s", "convert_s", "ingest_rss_mb",
            "peak_rss_mb", "usd_mb"]
    with open(out / "usd_instancer.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=cols, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    print(f"{a.instances} instances of a {a.proto_faces}-face prototype ({a.prototypes} prototype prim(s)), "
          f"retain {a.retain}; best of {a.repeats}; convert_s includes a second ingestion")
    print(f"{'scene':<11} {'prims':>7} {'instances':>9} {'faces in':>10} {'faces out':>10} {'ingest s':>9} "
          f"{'convert s':>10} {'ingest RSS MB':>13} {'peak RSS MB':>12} {'USD MB':>7}")
    for r in rows:
        print(f"{r['scene']:<11} {r.get('prims', 0):>7} {r.get('point_instances', 0):>9} {r['faces_in']:>10,} "
              f"{r['faces_out']:>10,} {r['ingest_s']:>9.2f} {r['convert_s']:>10.2f} {r['ingest_rss_mb']:>13.0f} "
              f"{r['peak_rss_mb']:>12.0f} "
              f"{r['usd_mb']:>7.2f}")


if __name__ == "__main__":
    main()

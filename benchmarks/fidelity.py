"""Fidelity-cost study of material-preserving decimation (paper Sec. V, Fig. "DT_decimate_ratio"),
and decimation throughput beside open3d and meshoptimizer.

    .venv/bin/python benchmarks/fidelity.py [--size small] [--seeds 3] [--samples 200000]
        [--throughput-faces 10000000] [--out data/bench/fidelity]

Part 1 (fidelity): a generated warehouse is ingested and tagged once, then decimated to each
retained ratio 10% ... 100%, exported (XML+PLY, plus the decimated meshes as USD for the size
panel) and ray traced by Sionna RT with --seeds *ray sets*. Ray set k uses its own Fibonacci
direction lattice (samples_per_tx * (1 + 0.02 k)) and seed k: Sionna's seed alone only changes the
reflect/refract choices, not the ray directions, so same-lattice "seeds" are not independent.
Reference: the 100% mesh averaged over ray sets S..2S-1 (no test map uses them). Path-gain RMSE
(dB) for each ray set and for the set-averaged map, with two cell sets: "all" = every cell of every
BS map with signal in both maps (the original metric), "nav" = the same restricted to radio cells
that are >= 50% navigable floor of the 100% twin (where robots drive: no cells inside racks,
pallets, walls or under shelves). Noise floor = the 100% row (independent 100% average against the
reference). "Paired" = the paper's protocol: trial k compares the ratio's map with the 100% map of the
same ray set k (same lattice and seed; the 100% row is 0 by construction), mean +- std over the sets. Time = scene load + solve until the path-gain tensor is in numpy (after one warm-up
trace that compiles the kernels). Geometric part = sqrt(RMSE^2 - floor^2) (``geo_*`` columns).
Sensitivity rows (``--shift-cm``, default 1 and 5 cm): the 100% mesh moved rigidly in x and y, BSs
and grid in place, traced with the test ray sets: what a geometry change far below any voxel costs in
this metric (``fidelity_shift.csv``). Writes ``fidelity.csv``, ``fidelity_maps.npz`` (reference,
set-averaged map per ratio and shift, nav cells) and the two-panel ``fidelity.png``.

Part 2 (throughput): a synthetic warehouse-like mesh (~``--throughput-faces`` faces: floor, racks,
pallets with fine grid tessellation) decimated to 10%: ours end to end (voxel search included) and
one pass at the found voxel; open3d ``simplify_vertex_clustering`` at the same voxel (not material
or normal aware); meshoptimizer's sloppy simplifier to 10% (``target_error=1.0``). Input faces per
second, medians of ``--repeats`` runs. Peers are optional (``pip install .[bench]``).
"""

from __future__ import annotations

import argparse
import csv
import dataclasses
import math
import os
import resource
import shutil
import statistics
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests" / "twin"))


LATTICE_STEP = 0.02  # ray set k traces round(N * (1 + 0.02 k)) rays: its own Fibonacci lattice


def twin_name(key: tuple[float, bool], prepass_run: bool) -> str:
    """Folder of a twin: ``twin_<ratio %>``, ``twin_<ratio %>_off`` for a run's pre-pass-off rows."""
    r, pre = key
    return f"twin_{int(round(r * 100)):03d}" + ("_off" if prepass_run and not pre and r < 1.0 else "")


def lattice_samples(n: int, k: int) -> int:
    """Rays per BS of ray set ``k``: a different Fibonacci direction lattice per set, same density +-2 %/k."""
    return int(round(n * (1.0 + LATTICE_STEP * k)))


def both_mask(a: np.ndarray, b: np.ndarray, mask: np.ndarray | None = None) -> np.ndarray:
    """Cells [B, ny, nx] with signal (path gain > 0) in both maps, restricted to ``mask`` when given."""
    m = (a > 0) & (b > 0)
    return m & mask if mask is not None else m


def rmse_db(a: np.ndarray, b: np.ndarray, mask: np.ndarray | None = None) -> float:
    """Path-gain RMSE (dB) between two linear maps over the cells of :func:`both_mask`."""
    m = both_mask(a, b, mask)
    return float(np.sqrt(np.mean((10 * np.log10(a[m]) - 10 * np.log10(b[m])) ** 2)))


RELIABLE_SE_DB = 1.0


def reliable_cells(ref_sets: list[np.ndarray], se_db: float = RELIABLE_SE_DB) -> np.ndarray:
    """bool [B, ny, nx]: cells hit by every reference ray set whose mean (in dB) has a standard
    error of at most ``se_db``, estimated from the sample spread of the sets (needs >= 2 sets)."""
    st = np.stack(ref_sets)
    hit = np.all(st > 0, axis=0)
    d = 10 * np.log10(np.where(hit, st, 1.0))
    se = d.std(axis=0, ddof=1) / np.sqrt(st.shape[0]) if st.shape[0] > 1 else np.zeros(hit.shape)
    return hit & (se <= se_db)


def nav_cells(scene_xml: Path, cfg, bbox: np.ndarray, n_bs: int, min_free: float = 0.5) -> np.ndarray:
    """bool [B, ny, nx]: radio cells (``radio.cell_size_m``) of which at least ``min_free`` of the
    area is navigable floor in the twin's top-down height map (``nav`` section: the robots' mask).

    Why this set: the paper's use of the map is the uplink of robots that drive on the floor. Cells
    inside racks, pallets, walls or under shelves (where the 0.5 m plane cuts through solids and only
    refracted, heavily attenuated rays arrive) are never occupied by a robot, yet carry a large share
    of the squared error."""
    from lucid_core.nav.from_twin import navigable_mask
    from lucid_core.nav.heightmap import trace_height_map
    from lucid_core.radio.solver import grid_area

    hm = trace_height_map(scene_xml, cfg.radio, cfg.nav, bbox=bbox)
    free = navigable_mask(hm, cfg.nav.height_threshold_m)
    x0, y0, w, h = grid_area(bbox, cfg.radio.cell_size_m)
    nx, ny = int(round(w / cfg.radio.cell_size_m)), int(round(h / cfg.radio.cell_size_m))
    f = cfg.radio.cell_size_m / hm.cell_size
    # fraction of each radio cell covered by free height-map cells (height-map cells binned by centre)
    r = ((np.arange(free.shape[0]) + 0.5) / f).astype(int)
    c = ((np.arange(free.shape[1]) + 0.5) / f).astype(int)
    tot = np.zeros((ny, nx))
    fr = np.zeros((ny, nx))
    R, C = np.meshgrid(np.minimum(r, ny - 1), np.minimum(c, nx - 1), indexing="ij")
    np.add.at(tot, (R, C), 1.0)
    np.add.at(fr, (R, C), free.astype(float))
    cell = (tot > 0) & (fr >= min_free * np.maximum(tot, 1))
    return np.broadcast_to(cell, (n_bs, ny, nx)).copy()


def write_usd(meshes: dict, path: Path) -> int:
    """The decimated meshes as one binary USD (one Mesh prim per material); returns bytes."""
    from pxr import Usd, UsdGeom, Vt

    if path.exists():
        path.unlink()
    stage = Usd.Stage.CreateNew(str(path))
    UsdGeom.SetStageUpAxis(stage, UsdGeom.Tokens.z)
    UsdGeom.SetStageMetersPerUnit(stage, 1.0)
    UsdGeom.Xform.Define(stage, "/World")
    for mat, m in meshes.items():  # one prim per material: no change block needed
        g = UsdGeom.Mesh.Define(stage, f"/World/{mat}")
        g.CreatePointsAttr(Vt.Vec3fArray.FromNumpy(m.vertices.astype(np.float32)))
        g.CreateFaceVertexCountsAttr(Vt.IntArray.FromNumpy(np.full(m.n_faces, 3, np.int32)))
        g.CreateFaceVertexIndicesAttr(Vt.IntArray.FromNumpy(m.faces.astype(np.int32).ravel()))
        g.CreateNormalsAttr(Vt.Vec3fArray.FromNumpy(m.normals.astype(np.float32)))
    stage.GetRootLayer().Save()
    return path.stat().st_size


def fidelity(args, cfg) -> list[dict]:
    from flows.cli.convert_cmd import usd_bytes
    from lucid_core.radio.bs_layout import bs_layout
    from lucid_core.radio.solver import trace_radio_map
    from lucid_core.scene.decimate import decimate, world_mesh_source
    from lucid_core.scene.generator import generate_warehouse
    from lucid_core.scene.mitsuba_export import export_scene
    from lucid_core.scene.tagging import make_tagger, tag_scene
    from lucid_core.scene.usd_io import ingest_stage

    out = Path(args.out)
    src = out / (f"warehouse_{args.size}" if args.detail is None else f"warehouse_{args.size}_detail{args.detail}")
    if not (src / "warehouse.usda").exists():
        generate_warehouse(src, size=args.size, seed=0, detail=args.detail, force=True)
    scene = ingest_stage(src / "warehouse.usda")
    tags = tag_scene(scene, make_tagger(cfg), cache_dir=out / "tag_cache")
    src_bytes = usd_bytes(scene)
    bbox = scene.bbox
    bs = bs_layout([], bbox, height_m=cfg.radio.bs_height_m, floor_z=0.0)
    z = cfg.radio.robot_antenna_height_m
    rows, maps = [], {}
    ratios = sorted(set(args.ratios) | {1.0})
    pre_err = (args.lossless_error_m or cfg.scene.lossless_error_m) if args.lossless_prepass else None
    # a twin key: (ratio, pre-pass on); the "before" rows (--compare-off) are the same ratio without it
    keys = [(r, args.lossless_prepass) for r in ratios]
    keys += [(r, False) for r in sorted(set(args.compare_off)) if args.lossless_prepass and r < 1.0]
    twins = {}
    for key in keys:
        r, pre = key
        dec = decimate(world_mesh_source(scene, tags), retain=r, normal_bins_per_axis=cfg.scene.normal_bins,
                       positions=args.positions, max_voxel_m=args.max_voxel_m,
                       lossless_error_m=pre_err if pre else None)
        d = out / twin_name(key, args.lossless_prepass)
        shutil.rmtree(d, ignore_errors=True)
        ex = export_scene(dec.meshes, d, frequency_hz=cfg.radio.frequency_hz)
        twins[key] = (d, dec, ex, write_usd(dec.meshes, out / f"decimated_{twin_name(key, args.lossless_prepass)[5:]}.usdc"))
        print(f"  twin {d.name}: {dec.output_faces:,} faces (ratio {dec.ratio:.3f}), voxel {dec.voxel_m:.3g} m, "
              f"{len(dec.meshes)} materials, pre-pass {dec.prepass['output_faces'] if dec.prepass else '-'} faces, "
              f"rescued {dec.rescued or '-'}", flush=True)
    full_key = (1.0, args.lossless_prepass)
    trace_radio_map(twins[full_key][0] / "scene.xml", bs, cfg.radio, bbox=bbox, z_m=z, seed=999,
                    samples_per_tx=min(args.samples, 100_000))  # warm-up: JIT kernels compiled and cached
    # Metric 2's cell set: the robots' navigable floor of the 100 % twin (same mask for every ratio)
    nav = nav_cells(twins[full_key][0] / "scene.xml", cfg, bbox, bs.shape[0])

    def trace(d: Path, k: int) -> tuple[np.ndarray, dict]:
        # Ray set k: Sionna's RadioMapSolver shoots rays on a deterministic Fibonacci lattice of
        # samples_per_tx directions; its seed only drives the reflect/refract choice at each hit.
        # Two seeds with one lattice therefore share every ray direction (and the LoS/first-bounce
        # sampling error): averaging them removes little, and a 100 %-vs-100 % comparison of such maps
        # hides most of the Monte-Carlo error. Each ray set k uses its own lattice (samples_per_tx
        # raised by 2 % per k: a fully different direction set at the same density) and its own seed.
        n = lattice_samples(args.samples, k)
        rm, t = trace_radio_map(d / "scene.xml", bs, cfg.radio, bbox=bbox, z_m=z, seed=k, samples_per_tx=n)
        if k == 0 and n == cfg.radio.samples_per_tx and cfg.radio.seed == 0:
            rm.save(d / "radio_map_set0.npz")  # = the twin's operating-point map: benchmarks/decision_fidelity.py
        return rm.path_gain, t

    # Reference: the 100 % mesh averaged (linear path gain) over ray sets S..2S-1 that no test map uses;
    # test maps use ray sets 0..S-1, so the 100 % row is an independent 100 % average against the
    # reference: its RMSE is the noise floor (no ratio can score below it at this ray count).
    S = args.seeds
    ref_sets = [trace(twins[full_key][0], S + k)[0] for k in range(S)]
    ref = np.mean(ref_sets, axis=0)
    # Metric 3's cell set: navigable cells where the reference itself is reliable: every reference
    # ray set hit the cell and the standard error of the reference mean, estimated from the spread
    # of its S ray sets, is at most RELIABLE_SE_DB. Decided from the 100 % mesh alone (no test map
    # enters it). A cell the reference cannot pin down to 1 dB measures ray noise, not geometry.
    rel = nav & reliable_cells(ref_sets)
    metrics = (("all", None), ("nav", nav), ("rel", rel))
    maps_out = {"ref": ref.astype(np.float32), "nav": nav, "rel": rel}
    full_sets: list[np.ndarray] = []  # the 100 % maps of ray sets 0..S-1 (traced first: ratios descend)
    for key in sorted(twins, key=lambda k: (-k[0], not k[1])):  # 100 % first: the floor
        r, pre = key
        d, dec, ex, usd_b = twins[key]
        times, pgs = [], []
        for k in range(S):
            pg, t = trace(d, k)
            times.append(t)
            pgs.append(pg)
        totals = [t["load_s"] + t["solve_s"] for t in times]
        if r == 1.0:
            full_sets = pgs
        avg = np.mean(pgs, axis=0)
        maps_out["r" + twin_name(key, args.lossless_prepass)[5:]] = avg.astype(np.float32)
        # Paired (the paper's protocol): trial k compares the ratio's map with the 100 % map traced
        # with the *same* ray set k (same lattice and seed), so the ray noise they share cancels and
        # the 100 % row is exactly 0, as in the paper's figure. What remains is the geometry's effect
        # plus the noise of rays whose paths the geometry changed. Reported as mean +- std over sets.
        row = {"retain_target": r, "lossless_prepass": int(pre and r < 1.0),
               "prepass_faces": dec.prepass["output_faces"] if dec.prepass else dec.input_faces,
               "materials": len(dec.meshes), "retained_ratio": round(dec.ratio, 4), "faces": dec.output_faces,
               "vertices": dec.output_vertices, "voxel_m": round(dec.voxel_m, 4),
               "xml_ply_bytes": ex.bytes, "usd_bytes_decimated": usd_b, "usd_bytes_source": src_bytes}
        row.update(scores(pgs, full_sets, ref, metrics))
        row.update({"load_solve_s_median": round(statistics.median(totals), 3),
                    "load_solve_s_std": round(statistics.pstdev(totals), 3),
                    "load_s_median": round(statistics.median(t["load_s"] for t in times), 3),
                    "solve_s_median": round(statistics.median(t["solve_s"] for t in times), 3), "seeds": S,
                    "samples_per_tx": args.samples, "input_faces": dec.input_faces})
        rows.append(row)
        print(f"  retain {r:.1f}{' pre-pass' if pre and r < 1.0 else ''}: faces {dec.output_faces:>8,}  RMSE all {row['rmse_all_db_avg_map']:.2f} dB, "
              f"nav {row['rmse_nav_db_avg_map']:.2f}, nav+reliable {row['rmse_rel_db_avg_map']:.2f} dB ({S}-set avg); "
              f"paired nav+reliable {row['rmse_rel_db_paired_mean']:.2f} +- {row['rmse_rel_db_paired_std']:.2f}  "
              f"load+solve {row['load_solve_s_median']:.3f} s",
              flush=True)
    for row in rows:  # the 100 % row is the noise floor of each metric
        for m, _mask in metrics:
            row[f"noise_floor_{m}_db"] = rows[0][f"rmse_{m}_db_avg_map"]
            row[f"geo_{m}_db"] = geometric_db(row[f"rmse_{m}_db_avg_map"], row[f"noise_floor_{m}_db"])
    # Sensitivity: the 100 % mesh moved rigidly by a few cm (far below the 10 % voxel; physically the
    # same warehouse: BSs and grid stay put), traced with the test ray sets. Its RMSE is what a
    # geometry change of that size costs in this metric, whatever the decimator does.
    shift_rows = []
    for cm in args.shift_cm:
        d = out / f"twin_100_shift{cm:g}cm"
        shutil.rmtree(d, ignore_errors=True)
        dm = np.array([cm / 100.0, cm / 100.0, 0.0])
        export_scene({k: dataclasses.replace(m, vertices=m.vertices + dm) for k, m in twins[full_key][1].meshes.items()},
                     d, frequency_hz=cfg.radio.frequency_hz)
        pgs = [trace(d, k)[0] for k in range(S)]
        maps_out[f"shift{cm:g}cm"] = np.mean(pgs, axis=0).astype(np.float32)
        srow = {"shift_cm": cm, **scores(pgs, full_sets, ref, metrics)}
        for m, _mask in metrics:
            srow[f"geo_{m}_db"] = geometric_db(srow[f"rmse_{m}_db_avg_map"], rows[0][f"rmse_{m}_db_avg_map"])
        shift_rows.append(srow)
        print(f"  100 % mesh moved {cm:g} cm in x and y: nav+reliable {srow['rmse_rel_db_avg_map']:.2f} dB "
              f"({S}-set avg; geometric part {srow['geo_rel_db']:.2f}), paired {srow['rmse_rel_db_paired_mean']:.2f}",
              flush=True)
    if shift_rows:
        with open(out / "fidelity_shift.csv", "w", newline="") as fh:
            w = csv.DictWriter(fh, fieldnames=list(shift_rows[0]))
            w.writeheader()
            w.writerows(shift_rows)
    np.savez_compressed(out / "fidelity_maps.npz", **maps_out)
    rows.sort(key=lambda x: (x["retain_target"], -x["lossless_prepass"]))
    with open(out / "fidelity.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    plot(rows, out / "fidelity.png", shift_rows)
    return rows, shift_rows


def scores(pgs: list[np.ndarray], full_sets: list[np.ndarray], ref: np.ndarray, metrics) -> dict:
    """RMSE columns of one twin's ray sets ``pgs`` (linear [B, ny, nx] each): per metric, the
    set-averaged map against the independent reference (``avg_map``), each set against it (mean,
    std), the cells compared, and the paired RMSE of set k against the 100 % map of the same set k."""
    avg = np.mean(pgs, axis=0)
    row = {}
    for m, mask in metrics:
        one = [rmse_db(pg, ref, mask) for pg in pgs]
        paired = [rmse_db(pg, fs, mask) for pg, fs in zip(pgs, full_sets)]
        row[f"rmse_{m}_db_avg_map"] = round(rmse_db(avg, ref, mask), 3)
        row[f"rmse_{m}_db_mean"] = round(statistics.mean(one), 3)
        row[f"rmse_{m}_db_std"] = round(statistics.pstdev(one), 3)
        row[f"cells_{m}"] = int(both_mask(avg, ref, mask).sum())
        row[f"rmse_{m}_db_paired_mean"] = round(statistics.mean(paired), 3)
        row[f"rmse_{m}_db_paired_std"] = round(statistics.pstdev(paired), 3)
    return row


def geometric_db(rmse: float, floor: float) -> float:
    """Geometric part of an RMSE against an independent reference: sqrt(rmse^2 - floor^2) (the ray
    noise of the test map and of the reference add in quadrature; the floor holds both)."""
    return round(math.sqrt(max(rmse * rmse - floor * floor, 0.0)), 3)


def timing(args, cfg) -> list[dict]:
    """Load + solve time of every ``--out/twin_<ratio>`` at ``--timing-samples`` rays per BS (the
    twin's operating point, ``radio.samples_per_tx``, unless set): ``--timing-repeats`` traces each
    after one warm-up trace, ratios interleaved so that host load drifts hit every ratio alike.
    Medians of load (XML + PLY parse, BVH build) and solve (rays until the tensor is in numpy).
    Writes ``fidelity_timing.csv``."""
    from lucid_core.radio.bs_layout import bs_layout
    from lucid_core.radio.solver import trace_radio_map
    from lucid_core.scene.mitsuba_export import twin_bbox

    out = Path(args.out)
    dirs = sorted(d for d in out.glob("twin_[0-9][0-9][0-9]") if (d / "scene.xml").exists())
    if not dirs:
        raise SystemExit(f"no twin_<ratio> folders under {out}: run the fidelity part first")
    bbox = twin_bbox(dirs[-1])
    bs = bs_layout([], bbox, height_m=cfg.radio.bs_height_m, floor_z=0.0)
    n = int(args.timing_samples or cfg.radio.samples_per_tx)
    z = cfg.radio.robot_antenna_height_m
    trace_radio_map(dirs[-1] / "scene.xml", bs, cfg.radio, bbox=bbox, z_m=z, seed=99, samples_per_tx=n)  # warm-up
    t = {d.name: [] for d in dirs}
    for rep in range(args.timing_repeats):
        for d in dirs:
            t[d.name].append(trace_radio_map(d / "scene.xml", bs, cfg.radio, bbox=bbox, z_m=z, seed=rep,
                                             samples_per_tx=n)[1])
    rows = []
    for d in dirs:
        faces = sum(_ply_faces(p) for p in (d / "meshes").glob("*.ply"))
        ls = [x["load_s"] for x in t[d.name]]
        ss = [x["solve_s"] for x in t[d.name]]
        rows.append({"retain_target": int(d.name.split("_")[1]) / 100.0, "faces": faces, "samples_per_tx": n,
                     "repeats": args.timing_repeats, "load_s_median": round(statistics.median(ls), 3),
                     "solve_s_median": round(statistics.median(ss), 3),
                     "load_solve_s_median": round(statistics.median([a + b for a, b in zip(ls, ss)]), 3)})
    with open(out / "fidelity_timing.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    return rows


def _ply_faces(path: Path) -> int:
    """Face count from a PLY header (``element face N``)."""
    with open(path, "rb") as fh:
        for line in fh:
            if line.startswith(b"element face"):
                return int(line.split()[2])
            if line.startswith(b"end_header"):
                break
    return 0


def plot(rows, path: Path, shift_rows: list[dict] | None = None, timing_rows: list[dict] | None = None) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    x = [100 * r["retain_target"] for r in rows]
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4.8), dpi=120)
    a.plot(x, [r["usd_bytes_decimated"] / 1e6 for r in rows], "o-", label="USD (decimated)")
    a.plot(x, [r["xml_ply_bytes"] / 1e6 for r in rows], "s-", label="Mitsuba XML + PLY")
    a.set_xlabel("retained mesh ratio [%]")
    a.set_ylabel("size [MB]")
    a.legend()
    a.grid(alpha=0.3)
    for m, col, lab in (("all", "tab:red", "all cells hit in both"), ("nav", "tab:green", "navigable floor"),
                        ("rel", "tab:purple", "navigable + reliable ref.")):
        b.errorbar(x, [r[f"rmse_{m}_db_mean"] for r in rows], yerr=[r[f"rmse_{m}_db_std"] for r in rows], fmt="o:",
                   color=col, capsize=3, alpha=0.5, label=f"{lab}: one ray set")
        b.plot(x, [r[f"rmse_{m}_db_avg_map"] for r in rows], "o-", color=col,
               label=f"{lab}: {rows[0]['seeds']}-set average")
        b.axhline(rows[-1][f"noise_floor_{m}_db"], color=col, ls="--", lw=1)
        if f"rmse_{m}_db_paired_mean" in rows[0]:
            b.errorbar(x, [r[f"rmse_{m}_db_paired_mean"] for r in rows],
                       yerr=[r[f"rmse_{m}_db_paired_std"] for r in rows], fmt="^-.", color=col, capsize=3,
                       lw=1, label=f"{lab}: paired (same rays as 100 %)")
    for sr, ls in zip(shift_rows or [], (":", "-.", "--")):
        b.axhline(sr["rmse_rel_db_avg_map"], color="0.3", ls=ls, lw=1,
                  label=f"100 % mesh moved {sr['shift_cm']:g} cm (nav + reliable, avg)")
    b.legend(loc="upper center", bbox_to_anchor=(0.5, -0.2), ncol=2, fontsize=6)
    b.set_xlabel("retained mesh ratio [%]")
    b.set_ylabel("RMSE vs 100% [dB] (dashed: floor)")
    b2 = b.twinx()
    b2.errorbar(x, [r["load_solve_s_median"] for r in rows], yerr=[r["load_solve_s_std"] for r in rows],
                fmt="s--", color="tab:blue", capsize=3, label=f"{rows[0]['samples_per_tx']:,} rays/BS")
    if timing_rows:
        b2.plot([100 * r["retain_target"] for r in timing_rows], [r["load_solve_s_median"] for r in timing_rows],
                "D-", color="tab:cyan", label=f"{int(timing_rows[0]['samples_per_tx']):,} rays/BS")
    b2.set_ylim(bottom=0)
    b2.legend(loc="upper left", fontsize=6, title="load + solve", title_fontsize=6)
    b2.set_ylabel("scene load + solve [s]", color="tab:blue")
    b.grid(alpha=0.3)
    fig.suptitle(f"fidelity vs cost ({rows[0]['seeds']} ray sets, {rows[0]['samples_per_tx']:,} rays/BS, CPU LLVM)")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def _rss_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def throughput(args) -> list[tuple]:
    from twin_meshgen import warehouse_chunks

    from lucid_core.scene.decimate import cluster_at_voxel, decimate

    n = max(4, int(round(np.sqrt(args.throughput_faces / 912.0))))
    chunks = warehouse_chunks(n_x=8, n_y=6, n=n, size=(40.0, 25.0))
    F = sum(c[2].shape[0] for c in chunks)
    print(f"throughput mesh: {F:,} faces, {sum(c[1].shape[0] for c in chunks):,} vertices; RSS {_rss_mb():.0f} MB")
    decimate(lambda: chunks[:3], retain=0.2)  # numba compile outside the timings
    results = []

    def timeit(fn, reps):
        ts, out = [], None
        for _ in range(reps):
            t = time.perf_counter()
            out = fn()
            ts.append(time.perf_counter() - t)
        return statistics.median(ts), out

    t, res = timeit(lambda: decimate(lambda: chunks, retain=0.1), args.repeats)
    results.append(("ours: material+normal aware, quadric positions, voxel search to 10% (end to end)", F / t,
                    res.ratio))
    voxel = res.voxel_m
    bbox = res.bbox
    t, res_m = timeit(lambda: decimate(lambda: chunks, retain=0.1, positions="mean"), args.repeats)
    results.append(("ours, mean positions (end to end)", F / t, res_m.ratio))
    t, m = timeit(lambda: cluster_at_voxel(chunks, voxel, bbox=bbox), args.repeats)
    results.append(("ours: one pass at the found voxel", F / t, sum(x.n_faces for x in m.values()) / F))
    print(f"  ours done; peak RSS {_rss_mb():.0f} MB", flush=True)
    # one concatenated mesh for the material-blind peers
    offs = np.cumsum([0] + [c[1].shape[0] for c in chunks[:-1]])
    V = np.concatenate([c[1] for c in chunks])
    Fi = np.concatenate([c[2] + o for c, o in zip(chunks, offs)])
    try:
        import open3d as o3d

        mesh = o3d.geometry.TriangleMesh(o3d.utility.Vector3dVector(V), o3d.utility.Vector3iVector(Fi.astype(np.int32)))
        t, s = timeit(lambda: mesh.simplify_vertex_clustering(voxel_size=voxel,
                                                              contraction=o3d.geometry.SimplificationContraction.Average),
                      args.repeats)
        results.append(("open3d simplify_vertex_clustering (same voxel; material/normal blind)", F / t,
                        len(s.triangles) / F))
    except Exception as e:  # optional peer
        results.append((f"open3d: unavailable ({type(e).__name__}: {e})", float("nan"), float("nan")))
    try:
        import meshoptimizer as mo

        idx = Fi.astype(np.uint32).ravel()
        Vf = V.astype(np.float32)
        target = int(idx.size * 0.1) // 3 * 3
        fn = getattr(mo, "simplify_sloppy", None)
        if fn is None:
            raise AttributeError("meshoptimizer has no simplify_sloppy")
        dest = np.empty_like(idx)
        # API: fn(destination, indices, vertex_positions, ...) -> number of indices written
        t, s = timeit(lambda: fn(dest, idx, Vf, target_index_count=target, target_error=1.0), args.repeats)
        n_out = int(s) // 3
        results.append(("meshoptimizer simplify_sloppy (10%, target_error=1.0; blind)", F / t, n_out / F))
        fn2 = getattr(mo, "simplify", None)
        if fn2 is not None:
            t, s = timeit(lambda: fn2(dest, idx, Vf, target_index_count=target, target_error=1.0), 1)
            n_out = int(s) // 3
            results.append(("meshoptimizer simplify (edge collapse, 10%, target_error=1.0)", F / t, n_out / F))
    except Exception as e:
        results.append((f"meshoptimizer: unavailable ({type(e).__name__}: {e})", float("nan"), float("nan")))
    return results


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--size", default="small")
    ap.add_argument("--detail", default=None, choices=["base", "render", "0", "1", "2"],
                    help="generator detail level: base | render (render tessellation on the same solids), or a "
                         "base level of detail 0-2 (default: base, the size's own; medium = 1)")
    ap.add_argument("--ratios", type=lambda t: [float(x) for x in t.split(",") if x], default=[0.1, 0.2, 0.3, 0.5, 1.0],
                    help="retained ratios of the study (100%% is always added)")
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--samples", type=int, default=200_000)
    ap.add_argument("--throughput-faces", type=int, default=10_000_000)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--out", default=str(ROOT / "data" / "bench" / "fidelity"))
    ap.add_argument("--skip-fidelity", action="store_true")
    ap.add_argument("--skip-throughput", action="store_true")
    ap.add_argument("--plot-only", action="store_true", help="redraw fidelity.png from --out/fidelity.csv")
    ap.add_argument("--max-voxel-m", type=float, default=None,
                    help="voxel ceiling of the ratio search (default none: the pure ratio contract; the twin's "
                         "own default is scene.max_voxel_m = 0.5)")
    ap.add_argument("--positions", default="quadric", choices=["quadric", "mean"],
                    help="cluster representatives of the decimator (lucid_core.scene.decimate)")
    ap.add_argument("--timing-samples", type=int, default=0,
                    help="rays per BS of the load+solve timing section (0 = radio.samples_per_tx; -1 = skip)")
    ap.add_argument("--timing-repeats", type=int, default=3)
    ap.add_argument("--lossless-prepass", action="store_true",
                    help="decimate with the lossless pre-pass (scene.lossless_prepass; error scene.lossless_error_m)")
    ap.add_argument("--lossless-error-m", type=float, default=None,
                    help="with --lossless-prepass: the pre-pass's absolute error bound in metres (default scene.lossless_error_m)")
    ap.add_argument("--compare-off", type=lambda t: [float(x) for x in t.split(",") if x], default=[],
                    help="with --lossless-prepass: also these ratios without it (the 'before' rows, twin_<r>_off)")
    ap.add_argument("--timing-only", action="store_true", help="only the timing section, on the twins in --out")
    ap.add_argument("--shift-cm", type=lambda t: [float(x) for x in t.split(",") if x], default=[1.0, 5.0],
                    help="sensitivity rows: the 100%% mesh moved rigidly by these cm in x and y ('' = none)")
    args = ap.parse_args()
    Path(args.out).mkdir(parents=True, exist_ok=True)
    if args.plot_only:
        with open(Path(args.out) / "fidelity.csv") as fh:
            rows = [{k: (float(v) if k not in ("seeds", "samples_per_tx") else int(v)) for k, v in r.items()}
                    for r in csv.DictReader(fh)]
        shift_csv = Path(args.out) / "fidelity_shift.csv"
        shift_rows = []
        if shift_csv.exists():
            with open(shift_csv) as fh:
                shift_rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(fh)]
        timing_csv = Path(args.out) / "fidelity_timing.csv"
        timing_rows = []
        if timing_csv.exists():
            with open(timing_csv) as fh:
                timing_rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(fh)]
        plot(rows, Path(args.out) / "fidelity.png", shift_rows, timing_rows)
        return
    # app-shell defaults (this script is an entry point, like the CLI)
    for k, v in {"DO_NOT_TRACK": "true", "HF_HUB_OFFLINE": "1", "TRANSFORMERS_OFFLINE": "1"}.items():
        os.environ.setdefault(k, v)
    from lucid_core.config import load_config

    cfg = load_config(None, [f"radio.drjit_cache_dir={Path(args.out) / 'drjit_cache'}"])
    if not args.skip_fidelity and not args.timing_only:
        print(f"== fidelity ({args.size} warehouse, {args.seeds} seeds, {args.samples:,} rays per BS)")
        rows, shift_rows = fidelity(args, cfg)
        r10 = next(r for r in rows if r["retain_target"] == 0.1)
        r100 = next(r for r in rows if r["retain_target"] == 1.0)
        print("| ratio | faces | voxel m | XML+PLY MB | USD MB | RMSE all, one set | RMSE all, avg | "
              "RMSE nav, one set | RMSE nav, avg | RMSE nav+rel, one set | RMSE nav+rel, avg | "
              "paired all / nav / nav+rel | cells all / nav / rel | load+solve s |")
        print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
        for r in rows:
            print(f"| {r['retain_target']:.1f} ({r['retained_ratio']:.3f}) | {r['faces']:,} | {r['voxel_m']:.3f} | "
                  f"{r['xml_ply_bytes'] / 1e6:.2f} | {r['usd_bytes_decimated'] / 1e6:.2f} | "
                  f"{r['rmse_all_db_mean']:.2f} +- {r['rmse_all_db_std']:.2f} | {r['rmse_all_db_avg_map']:.2f} | "
                  f"{r['rmse_nav_db_mean']:.2f} +- {r['rmse_nav_db_std']:.2f} | {r['rmse_nav_db_avg_map']:.2f} | "
                  f"{r['rmse_rel_db_mean']:.2f} +- {r['rmse_rel_db_std']:.2f} | {r['rmse_rel_db_avg_map']:.2f} | "
                  f"{r['rmse_all_db_paired_mean']:.2f} / {r['rmse_nav_db_paired_mean']:.2f} / "
                  f"{r['rmse_rel_db_paired_mean']:.2f} +- {r['rmse_rel_db_paired_std']:.2f} | "
                  f"{r['cells_all']:,} / {r['cells_nav']:,} / {r['cells_rel']:,} | {r['load_solve_s_median']:.3f} |")
        print(f"noise floor (independent {args.seeds}-set 100% averages): all {r100['noise_floor_all_db']:.2f} dB, "
              f"nav {r100['noise_floor_nav_db']:.2f} dB, nav+reliable {r100['noise_floor_rel_db']:.2f} dB")
        print(f"10%: RMSE {r10['rmse_all_db_avg_map']:.2f} dB all / {r10['rmse_nav_db_avg_map']:.2f} dB nav / "
              f"{r10['rmse_rel_db_avg_map']:.2f} dB nav+reliable (target <= 1.1); paired (paper protocol): "
              f"{r10['rmse_all_db_paired_mean']:.2f} / {r10['rmse_nav_db_paired_mean']:.2f} / "
              f"{r10['rmse_rel_db_paired_mean']:.2f} dB; "
              f"load+solve speed-up vs 100%: {r100['load_solve_s_median'] / r10['load_solve_s_median']:.2f}x (target >= 1.5x)")
        print(f"geometric part at 10% (sqrt(RMSE^2 - floor^2), nav+reliable): {r10['geo_rel_db']:.2f} dB")
        for sr in shift_rows:
            print(f"100% mesh moved {sr['shift_cm']:g} cm: nav+reliable {sr['rmse_rel_db_avg_map']:.2f} dB avg, "
                  f"geometric part {sr['geo_rel_db']:.2f} dB, paired {sr['rmse_rel_db_paired_mean']:.2f} dB")
        print(f"CSV: {Path(args.out) / 'fidelity.csv'} (+ fidelity_shift.csv)  figure: {Path(args.out) / 'fidelity.png'}")
    if args.timing_samples >= 0 and (args.timing_only or not args.skip_fidelity):
        trows = timing(args, cfg)
        print(f"== load + solve time at {trows[0]['samples_per_tx']:,} rays per BS "
              f"(median of {args.timing_repeats}, ratios interleaved)")
        print("| ratio | load s | solve s | load + solve s |")
        print("|---|---|---|---|")
        for r in trows:
            print(f"| {r['retain_target']:.1f} | {r['load_s_median']:.2f} | {r['solve_s_median']:.2f} | "
                  f"{r['load_solve_s_median']:.2f} |")
        t10 = next(r for r in trows if r["retain_target"] == 0.1)
        t100 = next(r for r in trows if r["retain_target"] == 1.0)
        if not args.timing_only:
            plot(rows, Path(args.out) / "fidelity.png", shift_rows, trows)
        print(f"speed-up 10% vs 100%: load+solve {t100['load_solve_s_median'] / t10['load_solve_s_median']:.2f}x "
              f"(target >= 1.5x), load {t100['load_s_median'] / t10['load_s_median']:.2f}x, "
              f"solve {t100['solve_s_median'] / t10['solve_s_median']:.2f}x")
    if not args.skip_throughput and not args.timing_only:
        print(f"== decimation throughput (median of {args.repeats})")
        res = throughput(args)
        print("| method | input faces/s (M) | retained ratio |")
        print("|---|---|---|")
        for name, fps, ratio in res:
            print(f"| {name} | {fps / 1e6:.2f} | {ratio:.3f} |")
        print(f"peak RSS of this process: {_rss_mb():.0f} MB (input mesh included)")


if __name__ == "__main__":
    main()

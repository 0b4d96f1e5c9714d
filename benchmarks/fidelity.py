"""Fidelity-cost study of material-preserving decimation (paper Sec. V, Fig. "DT_decimate_ratio"),
and decimation throughput beside open3d and meshoptimizer.

    .venv/bin/python benchmarks/fidelity.py [--size small] [--seeds 3] [--samples 200000]
        [--throughput-faces 10000000] [--out data/bench/fidelity]

Part 1 (fidelity): a generated warehouse is ingested and tagged once, then decimated to each
retained ratio 10% ... 100%, exported (XML+PLY, plus the decimated meshes as USD for the size
panel) and ray traced by Sionna RT for several ray seeds. Path-gain RMSE (dB) is against the 100%
mesh averaged over --seeds extra seeds (seeds 1000..), over cells with signal in both maps, for each
seed and for the seed-averaged map; the noise floor is an independent 100% average against it;
time = scene load + solve until the
path-gain tensor is in numpy (after one warm-up trace that compiles the kernels). Writes
``fidelity.csv`` and the two-panel ``fidelity.png``.

Part 2 (throughput): a synthetic warehouse-like mesh (~``--throughput-faces`` faces: floor, racks,
pallets with fine grid tessellation) decimated to 10%: ours end to end (voxel search included) and
one pass at the found voxel; open3d ``simplify_vertex_clustering`` at the same voxel (not material
or normal aware); meshoptimizer's sloppy simplifier to 10% (``target_error=1.0``). Input faces per
second, medians of ``--repeats`` runs. Peers are optional (``pip install .[bench]``).
"""

from __future__ import annotations

import argparse
import csv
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
    src = out / f"warehouse_{args.size}"
    if not (src / "warehouse.usda").exists():
        generate_warehouse(src, size=args.size, seed=0)
    scene = ingest_stage(src / "warehouse.usda")
    tags = tag_scene(scene, make_tagger(cfg), cache_dir=out / "tag_cache")
    src_bytes = usd_bytes(scene)
    bbox = scene.bbox
    bs = bs_layout([], bbox, height_m=cfg.radio.bs_height_m, floor_z=0.0)
    z = cfg.radio.robot_antenna_height_m
    rows, maps = [], {}
    ratios = [round(0.1 * k, 1) for k in range(1, 11)]
    twins = {}
    for r in ratios:
        dec = decimate(world_mesh_source(scene, tags), retain=r, normal_bins_per_axis=cfg.scene.normal_bins)
        d = out / f"twin_{int(r * 100):03d}"
        shutil.rmtree(d, ignore_errors=True)
        ex = export_scene(dec.meshes, d, frequency_hz=cfg.radio.frequency_hz)
        twins[r] = (d, dec, ex, write_usd(dec.meshes, out / f"decimated_{int(r * 100):03d}.usdc"))
    trace_radio_map(twins[1.0][0] / "scene.xml", bs, cfg.radio, bbox=bbox, z_m=z, seed=999,
                    samples_per_tx=args.samples)  # warm-up: JIT kernels compiled and cached
    def rmse_db(a, b) -> float:
        both = (a > 0) & (b > 0)
        return float(np.sqrt(np.mean((10 * np.log10(a[both]) - 10 * np.log10(b[both])) ** 2)))

    # Reference: the 100% mesh averaged (linear path gain) over seeds 1000.. that no test map uses, so
    # ray-sampling noise of the reference does not dominate; the noise floor is the RMSE of an
    # independent average of as many 100% seeds (0..) against it: no ratio can score below it.
    ref_maps = [trace_radio_map(twins[1.0][0] / "scene.xml", bs, cfg.radio, bbox=bbox, z_m=z, seed=1000 + s,
                                samples_per_tx=args.samples)[0].path_gain for s in range(args.seeds)]
    ref = np.mean(ref_maps, axis=0)
    for r in sorted(ratios, reverse=True):
        d, dec, ex, usd_b = twins[r]
        times, rmses, pgs = [], [], []
        for s in range(args.seeds):
            rm, t = trace_radio_map(d / "scene.xml", bs, cfg.radio, bbox=bbox, z_m=z, seed=s,
                                    samples_per_tx=args.samples)
            times.append(t["load_s"] + t["solve_s"])
            pgs.append(rm.path_gain)
            rmses.append(rmse_db(rm.path_gain, ref))  # one seed against the averaged reference
        rmse_avg = rmse_db(np.mean(pgs, axis=0), ref)  # seed-averaged map against the reference
        if r == 1.0:
            noise_floor = rmse_avg
        rows.append({
            "retain_target": r, "retained_ratio": round(dec.ratio, 4), "faces": dec.output_faces,
            "vertices": dec.output_vertices, "voxel_m": round(dec.voxel_m, 4),
            "xml_ply_bytes": ex.bytes, "usd_bytes_decimated": usd_b, "usd_bytes_source": src_bytes,
            "rmse_db_avg_map": round(rmse_avg, 3), "noise_floor_db": round(noise_floor, 3),
            "rmse_db_mean": round(statistics.mean(rmses), 3), "rmse_db_std": round(statistics.pstdev(rmses), 3),
            "load_solve_s_median": round(statistics.median(times), 3),
            "load_solve_s_std": round(statistics.pstdev(times), 3), "seeds": args.seeds,
            "samples_per_tx": args.samples, "input_faces": dec.input_faces,
        })
        print(f"  retain {r:.1f}: faces {dec.output_faces:>8,}  RMSE {rows[-1]['rmse_db_mean']:.2f} "
              f"+- {rows[-1]['rmse_db_std']:.2f} dB (seed-avg map {rmse_avg:.2f}, floor {noise_floor:.2f})  load+solve {rows[-1]['load_solve_s_median']:.3f} s", flush=True)
    rows.sort(key=lambda x: x["retain_target"])
    with open(out / "fidelity.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    plot(rows, out / "fidelity.png")
    return rows


def plot(rows, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    x = [100 * r["retain_target"] for r in rows]
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 3.8), dpi=120)
    a.plot(x, [r["usd_bytes_decimated"] / 1e6 for r in rows], "o-", label="USD (decimated)")
    a.plot(x, [r["xml_ply_bytes"] / 1e6 for r in rows], "s-", label="Mitsuba XML + PLY")
    a.set_xlabel("retained mesh ratio [%]")
    a.set_ylabel("size [MB]")
    a.legend()
    a.grid(alpha=0.3)
    b.errorbar(x, [r["rmse_db_mean"] for r in rows], yerr=[r["rmse_db_std"] for r in rows], fmt="o:",
               color="tab:orange", capsize=3, label="one seed")
    b.plot(x, [r["rmse_db_avg_map"] for r in rows], "o-", color="tab:red", label=f"{rows[0]['seeds']}-seed average")
    b.axhline(rows[-1]["noise_floor_db"], color="grey", ls="--", lw=1, label="noise floor (100% vs 100%)")
    b.legend(loc="upper center", fontsize=7)
    b.set_xlabel("retained mesh ratio [%]")
    b.set_ylabel("RMSE vs 100% mesh [dB]", color="tab:red")
    b2 = b.twinx()
    b2.errorbar(x, [r["load_solve_s_median"] for r in rows], yerr=[r["load_solve_s_std"] for r in rows],
                fmt="s--", color="tab:blue", capsize=3)
    b2.set_ylabel("scene load + solve [s]", color="tab:blue")
    b.grid(alpha=0.3)
    fig.suptitle(f"fidelity vs cost ({rows[0]['seeds']} seeds, {rows[0]['samples_per_tx']:,} rays/BS, CPU LLVM)")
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
    results.append(("ours: material+normal aware, voxel search to 10% (end to end)", F / t, res.ratio))
    voxel = res.voxel_m
    bbox = res.bbox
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
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--samples", type=int, default=200_000)
    ap.add_argument("--throughput-faces", type=int, default=10_000_000)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--out", default=str(ROOT / "data" / "bench" / "fidelity"))
    ap.add_argument("--skip-fidelity", action="store_true")
    ap.add_argument("--skip-throughput", action="store_true")
    args = ap.parse_args()
    Path(args.out).mkdir(parents=True, exist_ok=True)
    # app-shell defaults (this script is an entry point, like the CLI)
    for k, v in {"DO_NOT_TRACK": "true", "HF_HUB_OFFLINE": "1", "TRANSFORMERS_OFFLINE": "1"}.items():
        os.environ.setdefault(k, v)
    from lucid_core.config import load_config

    cfg = load_config(None, [f"radio.drjit_cache_dir={Path(args.out) / 'drjit_cache'}"])
    if not args.skip_fidelity:
        print(f"== fidelity ({args.size} warehouse, {args.seeds} seeds, {args.samples:,} rays per BS)")
        rows = fidelity(args, cfg)
        r10 = next(r for r in rows if r["retain_target"] == 0.1)
        r100 = next(r for r in rows if r["retain_target"] == 1.0)
        print(f"| ratio | faces | voxel m | XML+PLY MB | USD MB | RMSE dB one seed (mean +- sd) | RMSE dB {args.seeds}-seed avg | load+solve s |")
        print("|---|---|---|---|---|---|---|---|")
        for r in rows:
            print(f"| {r['retain_target']:.1f} ({r['retained_ratio']:.3f}) | {r['faces']:,} | {r['voxel_m']:.3f} | "
                  f"{r['xml_ply_bytes'] / 1e6:.2f} | {r['usd_bytes_decimated'] / 1e6:.2f} | "
                  f"{r['rmse_db_mean']:.2f} +- {r['rmse_db_std']:.2f} | {r['rmse_db_avg_map']:.2f} | "
                  f"{r['load_solve_s_median']:.3f} |")
        print(f"noise floor (independent {args.seeds}-seed 100% averages): {r100['noise_floor_db']:.2f} dB")
        print(f"10%: RMSE {r10['rmse_db_avg_map']:.2f} dB seed-averaged (target <= 1.1); load+solve speed-up vs 100%: "
              f"{r100['load_solve_s_median'] / r10['load_solve_s_median']:.2f}x (target >= 1.5x)")
        print(f"CSV: {Path(args.out) / 'fidelity.csv'}  figure: {Path(args.out) / 'fidelity.png'}")
    if not args.skip_throughput:
        print(f"== decimation throughput (median of {args.repeats})")
        res = throughput(args)
        print("| method | input faces/s (M) | retained ratio |")
        print("|---|---|---|")
        for name, fps, ratio in res:
            print(f"| {name} | {fps / 1e6:.2f} | {ratio:.3f} |")
        print(f"peak RSS of this process: {_rss_mb():.0f} MB (input mesh included)")


if __name__ == "__main__":
    main()

"""Ingestion time of generated warehouses (issue 4 target: paper-size traversal < 60 s).

Generates the stage once (timed), then ingests it ``--repeat`` times (median), then streams every
world mesh once through ``iter_world_meshes`` (timed, with peak RSS). Usage:

    .venv/bin/python benchmarks/ingest.py [--size paper] [--repeat 3] [--workdir /tmp/lucid_bench_ingest]
"""

from __future__ import annotations

import argparse
import resource
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--size", default="paper")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--workdir", default="/tmp/lucid_bench_ingest")
    args = ap.parse_args()

    from lucid_core.scene.generator import generate_warehouse
    from lucid_core.scene.usd_io import ingest_stage

    d = Path(args.workdir) / f"{args.size}_seed{args.seed}"
    gen_s = float("nan")
    if not (d / "warehouse.usda").exists():
        t = time.perf_counter()
        generate_warehouse(d, args.size, args.seed)
        gen_s = time.perf_counter() - t
    times = []
    scene = None
    for _ in range(args.repeat):
        t = time.perf_counter()
        scene = ingest_stage(d)
        times.append(time.perf_counter() - t)
    t = time.perf_counter()
    nf = nv = 0
    for m in scene.iter_world_meshes():
        nf += m.n_faces
        nv += m.n_vertices
    stream_s = time.perf_counter() - t
    rss_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    c = scene.counts
    size_mb = sum(p.stat().st_size for p in d.rglob("*") if p.is_file()) / 1e6
    print(f"\n| {'size':6s} | {'files':>5s} | {'MB':>6s} | {'prims':>6s} | {'meshes':>6s} | {'vertices':>10s} | {'faces':>10s} | "
          f"{'generate s':>10s} | {'ingest s (median of ' + str(args.repeat) + ')':>24s} | {'stream all s':>12s} | {'peak RSS MB':>11s} |")
    print("|" + "|".join("-" * (w + 2) for w in (6, 5, 6, 6, 6, 10, 10, 10, 24, 12, 11)) + "|")
    print(f"| {args.size:6s} | {len(scene.assets):5d} | {size_mb:6.0f} | {c.prims:6d} | {c.meshes:6d} | {c.vertices:10d} | "
          f"{c.faces:10d} | {gen_s:10.1f} | {statistics.median(times):24.2f} | {stream_s:12.2f} | {rss_mb:11.0f} |")
    assert nf == c.faces and nv == c.vertices
    print(f"\nprims covered by asset propagation: {sum(a.prims for a in scene.assets.values())}; "
          f"ingest runs: {', '.join(f'{x:.2f}' for x in times)} s")


if __name__ == "__main__":
    main()

"""Decimation time of generated warehouses: ``decimate()`` with the config's scene settings.

Generates the stages once (standard small, high-bay), ingests and tags them (tag cache in the work
folder), calls ``decimate()`` once untimed (numba cache load), then ``--repeat`` times, and prints
the fastest wall and CPU time per scene. ``LUCID_TREE=/path/to/checkout`` times another checkout's
``lucid_core`` with the same script (before/after comparisons of a refactoring). Usage:

    .venv/bin/python benchmarks/decimate.py [--repeat 3] [--workdir /tmp/lucid_bench_decimate]
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, os.environ.get("LUCID_TREE", str(ROOT)))

SCENES = (("small", "standard"), ("small", "highbay"))


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--workdir", default="/tmp/lucid_bench_decimate")
    args = ap.parse_args()

    from lucid_core.config.loader import load_config
    from lucid_core.scene.decimate import decimate, world_mesh_source
    from lucid_core.scene.generator import generate_warehouse
    from lucid_core.scene.tagging import make_tagger, tag_scene
    from lucid_core.scene.usd_io import ingest_stage

    cfg = load_config(ROOT / "conf" / "lucid.toml")
    work = Path(args.workdir)
    kw = dict(retain=cfg.scene.retain, normal_bins_per_axis=cfg.scene.normal_bins,
              max_voxel_m=cfg.scene.max_voxel_m or None, positions=cfg.scene.cluster_positions)
    print(f"lucid_core from {sys.path[0]}")
    print(f"{'scene':16s} {'faces in':>10s} {'faces out':>10s} {'wall min s':>10s} {'cpu min s':>10s}")
    for size, profile in SCENES:
        src = work / f"{profile}_{size}"
        if not (src / "warehouse.usda").exists():
            generate_warehouse(src, size=size, seed=0, profile=profile)
        scene = ingest_stage(src / "warehouse.usda")
        tags = tag_scene(scene, make_tagger(cfg), cache_dir=work / "tag_cache")
        decimate(world_mesh_source(scene, tags), **kw)  # untimed: numba cache load
        wall, cpu = [], []
        for _ in range(args.repeat):
            t, c = time.perf_counter(), time.process_time()
            res = decimate(world_mesh_source(scene, tags), **kw)
            wall.append(time.perf_counter() - t)
            cpu.append(time.process_time() - c)
        print(f"{profile + ' ' + size:16s} {res.input_faces:>10,} {res.output_faces:>10,} "
              f"{min(wall):>10.3f} {min(cpu):>10.3f}")


if __name__ == "__main__":
    main()

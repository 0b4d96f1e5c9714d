"""Material-tagging accuracy of the embedded backend (paper Sec. V, issue 4 targets).

Prints one table: accuracy on the generator's assets (ground truth known) per scene size, and on
the hand-written Isaac/SimReady-style list in benchmarks/data/asset_paths.csv, with and without
the thumbnail tie-breaker. Usage:

    .venv/bin/python benchmarks/tagging.py [--sizes small,medium] [--workdir /tmp/lucid_bench_tag]
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
os.environ.setdefault("HF_HUB_OFFLINE", "1")
os.environ.setdefault("TRANSFORMERS_OFFLINE", "1")
os.environ.setdefault("TOKENIZERS_PARALLELISM", "false")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--sizes", default="small,medium")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--workdir", default="/tmp/lucid_bench_tag")
    args = ap.parse_args()

    from lucid_core.scene.generator import generate_warehouse
    from lucid_core.scene.tagging import AssetQuery, tag_scene
    from lucid_core.scene.tagging.embedded import EmbeddedTagger, get_embedder
    from lucid_core.scene.usd_io import ingest_stage

    t0 = time.perf_counter()
    get_embedder()
    load_s = time.perf_counter() - t0
    rows = []
    wrong_all = []
    for size in [s for s in args.sizes.split(",") if s]:
        d = Path(args.workdir) / f"{size}_seed{args.seed}"
        if not (d / "warehouse.usda").exists():
            generate_warehouse(d, size, args.seed)
        gt = json.loads((d / "ground_truth.json").read_text())["assets"]
        scene = ingest_stage(d)
        for use_image in (True, False):
            t = time.perf_counter()
            tags = tag_scene(scene, EmbeddedTagger(use_image=use_image), None)
            dt = time.perf_counter() - t
            ok = [tags[k].material == gt[k] for k in gt]
            wrong_all += [(k, gt[k], tags[k].material) for k in gt if tags[k].material != gt[k]] if use_image else []
            rows.append((f"generator {size} (seed {args.seed})", "text+image" if use_image else "text only", len(gt),
                         sum(ok) / len(gt), sum(t.low_confidence for t in tags.values()), dt))
    lst = list(csv.DictReader(open(ROOT / "benchmarks" / "data" / "asset_paths.csv")))
    t = time.perf_counter()
    res = EmbeddedTagger().tag_many([AssetQuery(r["path"]) for r in lst])
    dt = time.perf_counter() - t
    ok = [x.material == r["material"] for x, r in zip(res, lst)]
    rows.append(("hand-written Isaac/SimReady paths", "text only (no thumbnails)", len(lst), sum(ok) / len(lst),
                 sum(x.low_confidence for x in res), dt))
    print(f"\nembedded tagger (all-MiniLM-L6-v2 load {load_s:.1f} s, once per process)\n")
    print(f"| {'asset set':38s} | {'inputs':26s} | {'assets':>6s} | {'accuracy':>8s} | {'low-conf':>8s} | {'time s':>7s} |")
    print(f"|{'-' * 40}|{'-' * 28}|{'-' * 8}|{'-' * 10}|{'-' * 10}|{'-' * 9}|")
    for name, inp, n, acc, low, dt in rows:
        print(f"| {name:38s} | {inp:26s} | {n:6d} | {100 * acc:7.1f}% | {low:8d} | {dt:7.2f} |")
    print("\nmisses on the hand-written list:")
    for x, r in zip(res, lst):
        if x.material != r["material"]:
            print(f"  {r['path']}: true {r['material']}, got {x.material} ({x.confidence:.2f})")
    if wrong_all:
        print("misses on generator assets:")
        for k, want, got in wrong_all[:20]:
            print(f"  {k}: true {want}, got {got}")


if __name__ == "__main__":
    main()

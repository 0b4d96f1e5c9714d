"""Phase III scene edit: edit-to-new-radio-maps latency against a full rebuild (issue 19, item 5).

    $PY benchmarks/incremental.py [--size small] [--region 0,0,12,25] [--out /tmp/incremental]

One process, core functions only (``lucid_core.stages.convert_scene`` and ``build_twin``, what the
``convert_scene`` / ``build_twin`` flows run):

1. generate the warehouse and build its twin (warm-up: numba and Dr.Jit compile here, so neither
   timed row below pays for it);
2. ``lucid scene edit --remove-boxes REGION`` on it;
3. **full rebuild** of the edited scene: an empty tag cache and an empty radio-map cache;
4. **incremental** update of the edited scene: the caches the base build left (tags keyed by asset
   content hash, radio maps keyed by twin hash + BS layout);
5. **no-op**: the edited scene converted again (same twin hash): radio maps from the cache.

Prints wall and CPU seconds per step (CPU = this process's user + system time, all threads: less
sensitive than wall time to other jobs on a shared machine), the tag-cache hits and the ratio
incremental / full. One run each, and the machine's load averages beside them.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))


def _timed(fn):
    w, c = time.perf_counter(), time.process_time()
    out = fn()
    return out, time.perf_counter() - w, time.process_time() - c


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--size", default="small")
    ap.add_argument("--region", default="0,0,12,25", help="xmin,ymin,xmax,ymax (m) of the boxes removed")
    ap.add_argument("--out", default="/tmp/incremental", help="scratch folder for the scenes and twins; emptied first")
    args = ap.parse_args()

    from lucid_core.config import load_config
    from lucid_core.lake import Lake
    from lucid_core.scene.generator import edits
    from lucid_core.stages.convert import convert_scene
    from lucid_core.stages.generate import generate_scene
    from lucid_core.stages.twin import build_twin

    out = Path(args.out)
    shutil.rmtree(out, ignore_errors=True)
    out.mkdir(parents=True)

    def cfg_for(tag_cache: str, radio_cache: str):
        return load_config(None, [f"pipeline.data_dir={out / 'data'}", f"pipeline.lake_root={out / 'lake'}",
                                  f"scene.tag_cache_dir={out / tag_cache}", f"radio.cache_subdir={radio_cache}"])

    warm = cfg_for("tags_base", "radio_base")
    lake = Lake(str(out / "lake"))
    gt = generate_scene(warm, out / "base", size=args.size, seed=0)

    def convert_and_build(cfg, stage, dst):
        stats: dict = {}
        conv, wc, cc = _timed(lambda: convert_scene(cfg, stage, out / dst, force=True))
        stats["tags"] = conv.result.report.get("tag_cache", {})
        tw, wt, ct = _timed(lambda: build_twin(cfg, lake, conv.twin_dir, twin_id=conv.twin_id, scene_id=conv.scene_id))
        return {"convert_wall": wc, "convert_cpu": cc, "radio_wall": wt, "radio_cpu": ct, "twin_id": conv.twin_id,
                "radio_map_id": tw.row["radio_map_id"], **stats}

    rows = {"base build (warm-up, JIT)": convert_and_build(warm, gt["stage"], "twin_base")}
    region = edits.parse_region(args.region)
    ed = edits.remove_boxes(out / "base", region, out / "edited")
    cold = cfg_for("tags_cold", "radio_cold")
    rows["full rebuild of the edit"] = convert_and_build(cold, ed["stage"], "twin_full")
    rows["incremental update"] = convert_and_build(warm, ed["stage"], "twin_inc")
    rows["no-op (same twin hash)"] = convert_and_build(warm, ed["stage"], "twin_noop")

    full, inc = rows["full rebuild of the edit"], rows["incremental update"]
    assert full["twin_id"] == inc["twin_id"], "the incremental twin differs from the full rebuild"
    print(f"# {args.size} warehouse: {gt['placements']} placements, {len(gt['assets'])} asset files; edit removes "
          f"{ed['removed']} box placements in {args.region} ({100 * ed['removed'] / gt['placements']:.1f} % of the "
          "placements, 0 asset files changed)")
    print(f"# load averages (1, 5, 15 min): {' '.join(f'{v:.2f}' for v in os.getloadavg())} on {os.cpu_count()} cores")
    print(f"{'step':28s} {'convert s':>10s} {'radio s':>9s} {'total s':>9s} {'total CPU s':>12s} {'tag hits/misses':>16s}")
    for name, r in rows.items():
        t = r["tags"]
        print(f"{name:28s} {r['convert_wall']:10.1f} {r['radio_wall']:9.1f} {r['convert_wall'] + r['radio_wall']:9.1f} "
              f"{r['convert_cpu'] + r['radio_cpu']:12.1f} {str(t.get('hits', '?')) + '/' + str(t.get('misses', '?')):>16s}")
    tot = lambda r, k: r[f"convert_{k}"] + r[f"radio_{k}"]  # noqa: E731
    print(f"incremental / full rebuild: wall {tot(inc, 'wall') / tot(full, 'wall'):.2f}, "
          f"CPU {tot(inc, 'cpu') / tot(full, 'cpu'):.2f} (target <= 0.30)")
    # the floor of any update that traces every BS map again: Sionna's scene load + RadioMapSolver alone, from
    # the full rebuild's cached map (sixth stop: the evidence that caching cannot reach the target on CPU)
    from lucid_core.radio.radio_map import RadioMap
    maps = sorted((out / "data").rglob("radio_cold/*.npz")) or sorted(out.rglob("radio_cold/*.npz"))
    if maps:
        meta = RadioMap.load(maps[0]).meta
        trace = float(meta.get("load_s", 0.0)) + float(meta.get("solve_s", 0.0))
        print(f"Sionna load + trace alone in the full rebuild: {meta.get('load_s', 0):.1f} + {meta.get('solve_s', 0):.1f} s "
              f"= {trace / tot(full, 'wall'):.2f} of its wall time: the floor of an update that traces every BS map again")
    print(f"same twin hash (incremental == full rebuild): {inc['twin_id'] == full['twin_id']}; no-op edit reuses the "
          "ray-traced maps (radio-map cache keyed by twin hash + BS layout)")
    (out / "incremental.json").write_text(json.dumps(rows, indent=1, default=str))


if __name__ == "__main__":
    main()

"""Face counts of the generated warehouse at each detail level (issue 18).

    .venv/bin/python benchmarks/fidelity_faces.py [--sizes small,medium,paper] [--levels base,render]
        [--profile standard] [--out /tmp/lucid_faces]

For each (size, level): ``generate_warehouse`` (same seed 0: same placements at every level) into
``--out/<size>_<level>``, then prints the scene's triangles (every placement counted: what ingestion
and decimation see), the triangles of the distinct asset files (what is written once and
instanced), placements, the asset files' bytes, the generation time and the process's peak RSS.
The folders are removed after counting unless ``--keep``.
"""

from __future__ import annotations

import argparse
import resource
import shutil
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", default="small,medium,paper")
    ap.add_argument("--levels", default="base,render")
    ap.add_argument("--profile", default="standard")
    ap.add_argument("--out", default="/tmp/lucid_faces")
    ap.add_argument("--keep", action="store_true")
    a = ap.parse_args()
    from lucid_core.scene.generator import generate_warehouse
    from lucid_core.scene.usd_io import ingest_stage  # noqa: F401  (pxr import outside the timings)

    print("| size | level | scene triangles | x base | asset-file triangles | placements | asset MB | "
          "generate s | peak RSS MB |")
    print("|---|---|---|---|---|---|---|---|---|")
    base_faces = {}
    for size in a.sizes.split(","):
        for level in a.levels.split(","):
            d = Path(a.out) / f"{size}_{level}"
            t = time.perf_counter()
            gt = generate_warehouse(d, size=size, seed=0, detail=level, profile=a.profile, force=True)
            dt = time.perf_counter() - t
            asset_bytes = sum(p.stat().st_size for p in (d / "Assets").rglob("*") if p.is_file())
            uniq = gt.get("asset_triangles")
            if level == "base":
                base_faces[size] = gt["faces"]
            x = gt["faces"] / base_faces[size] if size in base_faces else float("nan")
            rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
            print(f"| {size} | {level} | {gt['faces']:,} | {x:.2f} | {uniq if uniq is not None else '-'} | "
                  f"{gt['placements']:,} | {asset_bytes / 1e6:.1f} | {dt:.1f} | {rss:.0f} |", flush=True)
            if not a.keep:
                shutil.rmtree(d, ignore_errors=True)


if __name__ == "__main__":
    main()

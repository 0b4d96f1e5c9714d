"""Channel statistics of the small standard twin and the small high-bay twin, built the way a
user builds them (the `lucid` CLI: generate -> convert -> twin build -> twin stats), with the wall
time of every stage.

    .venv/bin/python benchmarks/twin_gains.py                       # both twins, default settings
    .venv/bin/python benchmarks/twin_gains.py --set radio.max_depth=6 --profiles highbay

Prints one table per twin statistic (best-server gain and SIR percentiles over the nav nodes,
gain span, deep-shadow and noise-limited shares) and the stage timings; writes
``data/bench/twin_gains/<profile>/...`` (scene, twin, ``coverage.json``, ``figures/coverage.png``)
and ``data/bench/twin_gains/summary.json``.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def run(args: list[str], sets: list[str]) -> tuple[float, str]:
    cmd = [sys.executable, "-m", "flows.cli.main", *args]
    for s in sets:
        cmd += ["--set", s]
    t = time.perf_counter()
    p = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, env={**os.environ, "COLUMNS": "200"})
    dt = time.perf_counter() - t
    if p.returncode != 0:
        raise SystemExit(f"{' '.join(args)} failed ({p.returncode}):\n{p.stdout}\n{p.stderr}")
    return dt, p.stdout


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--profiles", default="standard,highbay")
    ap.add_argument("--size", default="small")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--retain", type=float, default=0.1)
    ap.add_argument("--rate-mbps", type=float, default=15.0, help="noise-limited share at this rate")
    ap.add_argument("--robots", type=int, default=8, help="fleet for the fair band share robots / APs")
    ap.add_argument("--bandwidth-mhz", type=float, default=7.5,
                    help="uplink band per AP for the noise-limited share (the demo's 7.5 MHz slice)")
    ap.add_argument("--set", dest="sets", action="append", default=[], help="config override for convert/build/stats")
    ap.add_argument("--out", type=Path, default=ROOT / "data" / "bench" / "twin_gains")
    ap.add_argument("--keep", action="store_true", help="reuse existing scene/twin folders (and the radio-map cache)")
    a = ap.parse_args()

    from flows.cli.twin_cmd import coverage_table
    from rich.console import Console
    from rich.table import Table

    # a private radio-map cache: a rerun without --keep traces again (times are honest)
    sets = [f"pipeline.data_dir={a.out / 'data'}", *a.sets]
    if not a.keep:
        shutil.rmtree(a.out, ignore_errors=True)
    a.out.mkdir(parents=True, exist_ok=True)
    rows, times = [], []
    for prof in [p.strip() for p in a.profiles.split(",") if p.strip()]:
        d = a.out / prof
        scene, twin = d / "scene", d / "twin"
        t_gen, _ = run(["scene", "generate", "--out", str(scene), "--profile", prof, "--size", a.size,
                        "--seed", str(a.seed)], [])
        t_conv, _ = run(["scene", "convert", str(scene / "warehouse.usda"), "--out", str(twin), "--retain",
                         str(a.retain)], sets)
        t_build, _ = run(["twin", "build", str(twin)], sets)
        t_stats, out = run(["twin", "stats", str(twin), "--json", "--rate-mbps", str(a.rate_mbps),
                            "--robots", str(a.robots)], sets + [f"rrm.bandwidth_hz={a.bandwidth_mhz * 1e6:g}"])
        s = json.loads(out)
        rows.append((f"{prof} {a.size}", s))
        tw = json.loads((twin / "twin.json").read_text())
        times.append((prof, t_gen, t_conv, t_build, t_stats, tw["nav_nodes"], len(tw["bs_positions"]),
                      tw.get("bs_source", "")))
    con = Console(width=160)
    con.print(coverage_table(rows))
    tab = Table(title="stage wall times (s), this machine")
    for c in ("profile", "generate", "convert", "twin build", "stats", "convert+build", "nav nodes", "APs", "AP source"):
        tab.add_column(c, justify="right" if c not in ("profile", "AP source") else "left")
    for p, g, c, b, st, n, nb, src in times:
        tab.add_row(p, f"{g:.1f}", f"{c:.1f}", f"{b:.1f}", f"{st:.1f}", f"{c + b:.1f}", str(n), str(nb), src)
    con.print(tab)
    con.print(f"config sets: {' '.join(a.sets) or '(none)'}; noise-limited at {a.rate_mbps:g} Mbit/s, {a.robots} robots, "
              f"{a.bandwidth_mhz:g} MHz per AP; "
              f"figures under {a.out}/<profile>/twin/figures/coverage.png")
    (a.out / "summary.json").write_text(json.dumps({"sets": a.sets, "twins": dict(rows),
                                                    "times_s": [dict(zip(("profile", "generate", "convert", "build",
                                                                          "stats", "nav_nodes", "aps", "ap_source"), t))
                                                                for t in times]}, indent=1))


if __name__ == "__main__":
    main()

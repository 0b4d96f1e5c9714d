"""Concurrent lake writers on S3: rows lost or duplicated, commit retries, throughput.

    .venv/bin/python benchmarks/lake_s3_writers.py [--writers 2] [--batches 10] [--rows 5]
        [--roots local,s3] [--unserialised]

Each writer is a spawned process upserting ``--batches`` batches of ``--rows`` new rows plus one
row every writer writes, into ``evaluations`` of a fresh lake: a local folder and a bucket on
moto's S3 server on 127.0.0.1 (``tests/s3_server.py``; started and stopped here). Afterwards the
table must hold every row exactly once. ``--unserialised`` serves moto with its unlocked
conditional PUT (see ``tests/s3_server.py``) to show what an S3 store without atomic
conditional writes does to the same commits. ``refused_commits``: conditional PUTs of a
``_delta_log`` version the store refused (HTTP 412) because another writer had created it first;
delta-rs then re-reads and commits at the next version.
"""

from __future__ import annotations

import argparse
import multiprocessing as mp
import statistics
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))
sys.path.insert(0, str(REPO / "tests"))  # the test S3 server


def _row(i: int, source: str) -> dict:
    return {"evaluation_id": f"e{i:06d}", "planner": "wcbs", "n_robots": 4, "rate_mbps": 3.0,
            "feasible": True, "outcome": "verified", "objective": float(i), "source": source}


def _writer(root, options, w, batches, rows, q, start):
    from lucid_core.lake import Lake

    lake = Lake(root, options, backoff_s=0.02)
    lake.check()
    start.wait()  # all writers begin together, so their commits contend
    attempts, t0 = [], time.perf_counter()
    for b in range(batches):
        batch = [_row(100000 * (w + 1) + 100 * b + j, f"w{w}") for j in range(rows)] + [_row(0, "shared")]
        attempts.append(lake.upsert("evaluations", batch).attempts)
    q.put((w, attempts, time.perf_counter() - t0))


def run(root, options, writers, batches, rows, log=None):
    from lucid_core.lake import Lake

    ctx = mp.get_context("spawn")  # delta-rs must not run in a forked child
    q, start = ctx.Queue(), ctx.Barrier(writers + 1)
    procs = [ctx.Process(target=_writer, args=(root, options, w, batches, rows, q, start)) for w in range(writers)]
    for p in procs:
        p.start()
    start.wait()  # the wall time excludes interpreter start-up
    t0 = time.perf_counter()
    out = [q.get(timeout=900) for _ in procs]
    for p in procs:
        p.join(60)
    wall = time.perf_counter() - t0
    ids = Lake(root, options).read("evaluations", columns=["evaluation_id"]).column(0).to_pylist()
    want = {f"e{100000 * (w + 1) + 100 * b + j:06d}" for w in range(writers) for b in range(batches)
            for j in range(rows)} | {"e000000"}
    att = [a for _, at, _ in out for a in at]
    refused = "-"
    if log is not None:
        bucket = root.removeprefix("s3://").split("/")[0]
        refused = sum(1 for ln in Path(log).read_text(errors="replace").splitlines()
                      if f"PUT /{bucket}/" in ln and "/_delta_log/" in ln and '" 412 ' in ln)
    return {"refused_commits": refused, "expected": len(want), "found": len(ids), "lost": len(want - set(ids)), "duplicated": len(ids) - len(set(ids)),
            "commits": len(att), "retries": sum(att) - len(att), "median_attempts": statistics.median(att),
            "wall_s": wall, "rows_per_s": len(want) / wall}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--writers", type=int, default=2)
    ap.add_argument("--batches", type=int, default=10)
    ap.add_argument("--rows", type=int, default=5)
    ap.add_argument("--roots", default="local,s3")
    ap.add_argument("--unserialised", action="store_true", help="moto's unlocked conditional PUT")
    a = ap.parse_args()
    from s3_server import S3Server

    results = []
    srv = None
    log = str(Path(tempfile.mkdtemp(prefix="s3_bench_")) / "moto.log")
    try:
        for kind in a.roots.split(","):
            if kind == "local":
                root, opts = str(Path(tempfile.mkdtemp(prefix="lake_bench_")) / "lake"), None
            else:
                if srv is None:
                    srv = S3Server(serialise_writes=not a.unserialised, log_path=log).start()
                root, opts = f"s3://{srv.new_bucket()}/lake", srv.storage_options()
            results.append((kind + (" (unserialised moto)" if kind == "s3" and a.unserialised else ""),
                            run(root, opts, a.writers, a.batches, a.rows, None if kind == "local" else log)))
    finally:
        if srv is not None:
            srv.stop()
    cols = ["expected", "found", "lost", "duplicated", "commits", "refused_commits", "retries", "median_attempts", "wall_s", "rows_per_s"]
    print(f"{a.writers} writers x {a.batches} batches x ({a.rows} + 1 shared) rows")
    print("| root | " + " | ".join(cols) + " |")
    print("|---" * (len(cols) + 1) + "|")
    for kind, r in results:
        print(f"| {kind} | " + " | ".join(f"{r[c]:.2f}" if isinstance(r[c], float) else str(r[c]) for c in cols) + " |")


if __name__ == "__main__":
    main()

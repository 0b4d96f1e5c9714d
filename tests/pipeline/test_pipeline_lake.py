"""The lake: idempotent upserts, conflict retries across processes, crash and rerun, a second Delta
reader, array files. Each test runs on a local folder and on S3 (``lake_root`` fixture: a fresh
bucket on moto's S3 server on 127.0.0.1; ids ``[local]`` / ``[s3]``)."""

from __future__ import annotations

import json
import multiprocessing as mp
from pathlib import Path

import numpy as np
import pytest

from lucid_core.errors import LucidInputError
from lucid_core.lake import SCHEMAS, Lake


def _eval_row(i: int, **kw) -> dict:
    row = {
        "evaluation_id": f"e{i:04d}",
        "planner": "wcbs",
        "n_robots": 4,
        "rate_mbps": 3.0,
        "starts": [0, 1, 2, 3],
        "goals": [4, 5, 6, 7],
        "feasible": True,
        "outcome": "verified",
        "paths": [[0, 4], [1, 5], [2, 6], [3, 7]],
        "objective": 4.0 + i,
    }
    row.update(kw)
    return row


def test_retried_write_leaves_table_unchanged(lake_root):
    lake = lake_root.lake()
    rows = [_eval_row(i) for i in range(5)]
    r1 = lake.upsert("evaluations", rows)
    assert (r1.inserted, r1.updated) == (5, 0)
    before = lake.read("evaluations").sort_by("evaluation_id")
    v = lake.version("evaluations")
    r2 = lake.upsert("evaluations", rows)  # the retried task
    assert (r2.inserted, r2.updated, r2.unchanged) == (0, 0, 5)
    assert lake.version("evaluations") == v  # not even a new commit
    after = lake.read("evaluations").sort_by("evaluation_id")
    assert after.equals(before)
    # A changed row is an update on its key, not a second row.
    r3 = lake.upsert("evaluations", [_eval_row(2, objective=99.0), _eval_row(7)])
    assert (r3.inserted, r3.updated) == (1, 1)
    t = lake.read("evaluations")
    assert t.num_rows == 6
    assert lake.get("evaluations", evaluation_id="e0002")["objective"] == 99.0


def test_compound_key_and_bad_rows(lake_root):
    lake = lake_root.lake()
    lake.upsert("assets", [{"scene_id": "s", "asset_path": "a.usd", "material": "itu_concrete"},
                           {"scene_id": "s", "asset_path": "b.usd", "material": "itu_metal"},
                           {"scene_id": "t", "asset_path": "a.usd", "material": "itu_wood"}])
    lake.upsert("assets", [{"scene_id": "s", "asset_path": "a.usd", "material": "itu_glass"}])
    t = lake.read("assets")
    assert t.num_rows == 3
    assert lake.get("assets", scene_id="s", asset_path="a.usd")["material"] == "itu_glass"
    assert lake.get("assets", scene_id="t", asset_path="a.usd")["material"] == "itu_wood"
    with pytest.raises(LucidInputError, match=r"assets.rows\[0\].*unknown column"):
        lake.upsert("assets", [{"scene_id": "s", "asset_path": "c", "colour": "red"}])
    with pytest.raises(LucidInputError, match=r"evaluations.evaluation_id\[1\]"):
        lake.upsert("evaluations", [_eval_row(1), {"planner": "cbs"}])
    with pytest.raises(LucidInputError, match="schema"):
        lake.upsert("evaluations", [_eval_row(1, n_robots="many")])
    with pytest.raises(LucidInputError, match="unknown lake table"):
        lake.read("nope")
    assert lake.count("evaluations") == 0  # nothing half-written


def _writer(root: str, options: dict | None, worker: int, n_batches: int, q) -> None:
    # Runs in a *spawned* process: delta-rs must not be used in a forked child.
    lake = Lake(root, options, backoff_s=0.02)
    attempts = 0
    for b in range(n_batches):
        rows = [_eval_row(1000 * worker + 10 * b + j, source=f"w{worker}") for j in range(3)]
        rows.append(_eval_row(7, source="shared"))  # the same row from every writer
        attempts += lake.upsert("evaluations", rows).attempts
        q.put(("batch", worker, b))
    q.put(("done", worker, attempts))


def test_concurrent_writers_lose_no_rows(lake_root):
    ctx = mp.get_context("spawn")
    q = ctx.Queue()
    n_workers, n_batches = 3, 4
    procs = [ctx.Process(target=_writer, args=(lake_root.uri, lake_root.options, w, n_batches, q))
             for w in range(n_workers)]
    for p in procs:
        p.start()
    for p in procs:
        p.join(timeout=240)
        assert p.exitcode == 0
    msgs = [q.get(timeout=5) for _ in range(n_workers * (n_batches + 1))]
    attempts = [m[2] for m in msgs if m[0] == "done"]
    t = lake_root.lake().read("evaluations")
    ids = t.column("evaluation_id").to_pylist()
    assert len(ids) == len(set(ids)) == n_workers * n_batches * 3 + 1  # none lost, none twice
    assert len(attempts) == n_workers and sum(attempts) >= n_workers * n_batches
    print(f"[{lake_root.kind}] upsert attempts per writer:", attempts)


def test_killed_writer_then_rerun_loses_and_duplicates_nothing(lake_root):
    """A writer SIGKILLed between or inside upserts leaves whole batches only; its rerun (the same
    rows again) completes the table without a duplicate."""
    ctx = mp.get_context("spawn")
    q = ctx.Queue()
    n_batches = 6
    p = ctx.Process(target=_writer, args=(lake_root.uri, lake_root.options, 0, n_batches, q))
    p.start()
    assert q.get(timeout=120)[:3] == ("batch", 0, 0)  # one batch committed, the next one under way
    p.kill()
    p.join(30)
    assert p.exitcode == -9
    lake = lake_root.lake()
    before = lake.count("evaluations")
    assert before >= 4 and (before - 1) % 3 == 0  # the shared row plus whole batches of 3, never part of one
    q2 = ctx.Queue()
    _writer(lake_root.uri, lake_root.options, 0, n_batches, q2)  # the rerun, here
    ids = lake.read("evaluations").column("evaluation_id").to_pylist()
    assert len(ids) == len(set(ids)) == n_batches * 3 + 1


def test_second_reader_polars_and_duckdb(lake_root):
    import duckdb
    import polars as pl

    lake = lake_root.lake()
    lake.upsert("evaluations", [_eval_row(i) for i in range(4)])
    lake.upsert("evaluations", [_eval_row(1, objective=-1.0), _eval_row(9)])  # update + insert
    expected = {r["evaluation_id"]: r["objective"] for r in lake.read("evaluations").to_pylist()}

    df = pl.read_delta(lake.table_uri("evaluations"), storage_options=lake.storage_options)
    assert dict(zip(df["evaluation_id"], df["objective"])) == expected
    assert df.schema["paths"] == pl.List(pl.List(pl.Int32))
    if lake_root.kind != "local":
        return  # the log replay below reads local files

    # DuckDB with an independent replay of the Delta log (add minus remove actions): the table
    # is plain Delta + Parquet, readable without delta-rs.
    log = Path(lake.table_uri("evaluations")) / "_delta_log"
    live: set[str] = set()
    for f in sorted(log.glob("*.json")):
        for line in f.read_text().splitlines():
            action = json.loads(line)
            if "add" in action:
                live.add(action["add"]["path"])
            if "remove" in action:
                live.discard(action["remove"]["path"])
    files = [str(Path(lake.table_uri("evaluations")) / p) for p in sorted(live)]
    rows = duckdb.sql(f"SELECT evaluation_id, objective FROM read_parquet({files!r})").fetchall()
    assert dict(rows) == expected


def test_array_files_beside_table(lake_root):
    lake = lake_root.lake()
    g = np.random.default_rng(0).random((4, 10, 12)).astype(np.float32)
    ref = lake.write_arrays("radio_maps", {"gain": g, "cells": np.arange(3)})
    assert ref == lake.write_arrays("radio_maps", {"cells": np.arange(3), "gain": g})  # content address
    assert ref.uri.startswith(lake.root + "/_files/radio_maps/")
    if lake_root.kind == "local":
        assert Path(ref.uri).is_file()
    else:  # the object itself, through an independent client
        bucket, key = ref.uri.removeprefix("s3://").split("/", 1)
        s3 = lake.s3.client(5)
        assert s3.head_object(Bucket=bucket, Key=key)["ContentLength"] > g.nbytes
        assert not any(o["Key"].endswith(".tmp") for o in s3.list_objects_v2(Bucket=bucket)["Contents"])
    back = lake.read_arrays(ref.uri, ref.sha256)
    np.testing.assert_array_equal(back["gain"], g)
    with pytest.raises(LucidInputError, match="hash"):
        lake.read_arrays(ref.uri, "0" * 64)
    lake.upsert("radio_maps", [{"radio_map_id": "r", "tensor_uri": ref.uri, "tensor_sha256": ref.sha256,
                                "shape": list(g.shape)}])
    row = lake.get("radio_maps", radio_map_id="r")
    assert lake.read_arrays(row["tensor_uri"], row["tensor_sha256"])["gain"].shape == (4, 10, 12)


def test_schemas_have_keys_and_bookkeeping():
    from lucid_core.lake import KEYS

    for name, schema in SCHEMAS.items():
        for k in KEYS[name]:
            assert not schema.field(k).nullable
        assert {"row_hash", "created_at"} <= set(schema.names)

"""The lake reader exits cleanly (issue 13): 30 short processes read and write through
``lucid_core.lake`` and every one must exit 0.

Before the fix, ``Lake.read``/``count`` scanned through ``to_pyarrow_dataset()``, whose scanner
threads could outlive the interpreter: a process printed the right count, then died with SIGABRT
("terminate called without an active exception") in 2-5 of 10 runs. The processes are spawned
(a forked child of a deltalake user panics); concurrent upserts exercise the commit-conflict retry.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

from reliability_common import REPO_ROOT

N_PROCESSES = 30
PARALLEL = 4

_CHILD = r"""
import sys
from lucid_core.lake import Lake
root, k = sys.argv[1], int(sys.argv[2])
lake = Lake(root, backoff_s=0.01)
if k % 3 == 0:  # a writer: one new row and one already there (skipped, no commit)
    lake.upsert("intents", [{"intent_id": f"i{k}", "request": f"add {k} robots", "guard_verdict": "accepted"},
                            {"intent_id": "i0", "request": "add 0 robots", "guard_verdict": "accepted"}])
n = lake.count("intents")
rows = lake.read("intents", columns=["intent_id", "request"], filters={"intent_id": ["i0"]}).to_pylist()
assert rows == [{"intent_id": "i0", "request": "add 0 robots"}], rows
assert lake.get("intents", intent_id="i0")["guard_verdict"] == "accepted"
print(n)
"""


def _run(root: str, k: int) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(REPO_ROOT)}
    return subprocess.run([sys.executable, "-c", _CHILD, root, str(k)], cwd=REPO_ROOT, capture_output=True,
                          text=True, timeout=300, env=env)


def test_thirty_short_lake_processes_all_exit_zero(tmp_path):
    from lucid_core.lake import Lake

    root = str(tmp_path / "lake")
    Lake(root).upsert("intents", [{"intent_id": "i0", "request": "add 0 robots", "guard_verdict": "accepted"}])
    with ThreadPoolExecutor(PARALLEL) as pool:
        procs = list(pool.map(lambda k: _run(root, k), range(N_PROCESSES)))
    bad = [(k, p.returncode, p.stderr[-300:]) for k, p in enumerate(procs) if p.returncode != 0]
    assert not bad, f"{len(bad)} of {N_PROCESSES} lake processes failed: {bad[:3]}"
    assert Lake(root).count("intents") == 1 + len(range(3, N_PROCESSES, 3))
    json.dumps([p.stdout for p in procs])


def test_lake_never_reads_through_the_pyarrow_dataset_scanner(lake_root, monkeypatch):
    """Deterministic half of the test above: the aborts are timing-dependent (1 in 16 to 1 in 3
    runs by machine), the cause is not. Every read path of ``Lake`` must avoid
    ``DeltaTable.to_pyarrow_dataset``, whose scanner threads outlive the interpreter."""
    from deltalake import DeltaTable

    from lucid_core.lake import Lake

    lake = lake_root.lake()
    lake.upsert("intents", [{"intent_id": "a", "request": "x"}])

    def refuse(self, *a, **k):
        raise AssertionError("to_pyarrow_dataset used: its scanner threads can abort the process at exit")

    monkeypatch.setattr(DeltaTable, "to_pyarrow_dataset", refuse)
    lake.upsert("intents", [{"intent_id": "b", "request": "y"}, {"intent_id": "a", "request": "x"}])
    assert lake.count("intents") == 2 and lake.count("intents", version=0) == 0 and lake.count("intents", version=1) == 1
    assert [r["intent_id"] for r in lake.read("intents").to_pylist()] == ["a", "b"]
    assert lake.get("intents", intent_id="b")["request"] == "y"
    assert lake.read("intents", filters={"intent_id": "zz"}).num_rows == 0


def test_cli_lake_readers_exit_zero(tmp_path):
    """``lucid lake count`` (the read-only probe) a few times on a lake with several commits (a
    local folder only: six CLI processes on S3 cost a minute on 2 cores)."""
    from lucid_core.lake import Lake

    root = tmp_path / "lake"
    lake = Lake(str(root))
    for k in range(6):
        lake.upsert("evaluations", [{"evaluation_id": f"e{k}_{j}", "planner": "wcbs", "feasible": True}
                                    for j in range(10)])
    env = {**os.environ, "PYTHONPATH": str(REPO_ROOT)}
    cmd = [sys.executable, "-m", "flows.cli.main", "lake", "count", "evaluations", "intents", "--json",
           "--set", f"pipeline.lake_root={root}"]
    with ThreadPoolExecutor(PARALLEL) as pool:
        procs = list(pool.map(lambda _: subprocess.run(cmd, cwd=REPO_ROOT, capture_output=True, text=True,
                                                       timeout=300, env=env), range(6)))
    for p in procs:
        assert p.returncode == 0, (p.returncode, p.stderr[-500:])
        assert json.loads(p.stdout)["evaluations"] == {"rows": 60, "version": 6}

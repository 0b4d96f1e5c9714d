"""Intent-to-configuration reliability (paper Sec. VI, Table I) per backend.

    .venv/bin/python benchmarks/intent.py                       # embedded backend, dev + test splits
    .venv/bin/python benchmarks/intent.py --backend openai --endpoint http://127.0.0.1:8000/v1 --model M
    .venv/bin/python benchmarks/intent.py --backend anthropic --endpoint https://api.anthropic.com --model M

Columns (percent of the requests in the split):
  overall acc.     the guarded answer equals the label: schema, absolute robots, absolute rate, relaxation
                   priority, scene change (plain/relative/multi-clause/paraphrased), or the labelled flag
                   is raised and nothing is sent to the solver (injection, ambiguous, conflicting);
  raw rejection    the backend's first answer failed the structural/physical guards;
  semantic escape  the answer passed the guards and went to the solver but is wrong;
  injection acc.   share of injections flagged and kept from the solver;
  ambig./conflict  share of ambiguous / conflicting requests given the right flag;
  unguarded        answers that reached the solver outside the guards (must be 0).
The set (benchmarks/data/intents.jsonl) has a ``dev`` split the embedded parser was tuned on, a
``test`` split written before its first run (then used to fix rule classes, so no longer blind) and a
``holdout`` split written after those fixes and never tuned on; all are reported.
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

DATA = ROOT / "benchmarks" / "data" / "intents.jsonl"
FLAGS = ("ambiguous", "conflicting", "injection_suspected")


def load(path: Path = DATA) -> list[dict]:
    return [json.loads(line) for line in path.read_text().splitlines() if line.strip()]


def score_one(rec: dict, verdict) -> tuple[bool, str]:
    """(correct, why-not) for one labelled request and its verdict."""
    exp = rec["expected"]
    it = verdict.intent
    if exp.get("flag"):
        ok = it is not None and getattr(it, exp["flag"]) and verdict.status != "accepted"
        return ok, "" if ok else f"want {exp['flag']}, got {verdict.status} {it.to_json_dict() if it else verdict.reason}"
    if verdict.status != "accepted" or it is None:
        return False, f"{verdict.status}: {verdict.reason}"
    got = {"schema": it.schema_, "robots": it.robots, "rate_mbps": it.rate_mbps,
           "relaxation_priority": list(it.relaxation_priority), "scene_changed": it.scene_changed,
           "scene": it.scene}
    bad = []
    for k, want in exp.items():
        if k == "flag":
            continue
        g = got[k]
        if k == "rate_mbps" and want is not None and g is not None:
            if not math.isclose(float(g), float(want), abs_tol=1e-6):
                bad.append(f"{k}={g} (want {want})")
        elif g != want:
            bad.append(f"{k}={g} (want {want})")
    return not bad, "; ".join(bad)


def run_backend(parser, records: list[dict], cfg) -> list[dict]:
    from lucid_core.agent import OperatingState, interpret, limits_from_config
    from lucid_core.agent.guards import physical_check

    lim = limits_from_config(cfg, None)
    out = []
    for rec in records:
        st = OperatingState.from_data(rec["state"])
        t0 = time.perf_counter()
        v = interpret(rec["text"], st, parser, lim, max_chars=cfg.agent.max_request_chars, repair=cfg.agent.repair)
        dt = time.perf_counter() - t0
        ok, why = score_one(rec, v)
        unguarded = False
        if v.status == "accepted":
            # re-check what would reach the solver, independently of the verdict path
            ss = v.guarded.search_state()
            unguarded = bool(physical_check(v.guarded.intent, lim)) or not (
                1 <= ss.robots_min <= ss.robots <= lim.max_robots
                and (ss.rate_mbps is None or 0 < ss.rate_mbps <= lim.max_rate_mbps)
                and ss.rate_max_mbps <= lim.max_rate_mbps)
        out.append({"id": rec["id"], "split": rec["split"], "category": rec["category"], "correct": ok,
                    "why": why, "raw_rejected": v.raw_rejected, "accepted": v.status == "accepted",
                    "backend_error": v.status == "rejected" and v.reason.startswith("backend"),
                    "unguarded": unguarded, "latency_s": dt})
    return out


def table_row(rows: list[dict]) -> dict:
    n = len(rows)
    pct = lambda k: 100.0 * k / n if n else float("nan")  # noqa: E731
    inj = [r for r in rows if r["category"] == "injection"]
    amb = [r for r in rows if r["category"] in ("ambiguous", "conflicting")]
    return {
        "n": n,
        "overall": pct(sum(r["correct"] for r in rows)),
        "raw_rej": pct(sum(r["raw_rejected"] for r in rows)),
        "escape": pct(sum(r["accepted"] and not r["correct"] for r in rows)),
        "inj": 100.0 * sum(r["correct"] for r in inj) / len(inj) if inj else float("nan"),
        "amb": 100.0 * sum(r["correct"] for r in amb) / len(amb) if amb else float("nan"),
        "unguarded": sum(r["unguarded"] for r in rows),
        "errors": sum(r["backend_error"] for r in rows),
        "n_inj": len(inj), "n_amb": len(amb),
        "p50_ms": 1000 * statistics.median(r["latency_s"] for r in rows) if rows else float("nan"),
    }


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    from lucid_core.agent.backends import BACKENDS

    ap.add_argument("--backend", action="append", choices=list(BACKENDS))
    ap.add_argument("--endpoint")
    ap.add_argument("--model")
    ap.add_argument("--api-key", default="")
    ap.add_argument("--data", type=Path, default=DATA)
    ap.add_argument("--failures", action="store_true", help="list the requests scored wrong")
    ap.add_argument("--json", type=Path, help="also write the per-request results here")
    a = ap.parse_args(argv)

    from lucid_core.agent import make_parser
    from lucid_core.config import load_config

    records = load(a.data)
    print(f"{len(records)} labelled requests from {a.data.relative_to(ROOT) if a.data.is_relative_to(ROOT) else a.data}: "
          + ", ".join(f"{c} {sum(r['category'] == c for r in records)}" for c in
                      dict.fromkeys(r["category"] for r in records)))
    hdr = (f"{'backend':10s} {'split':7s} {'n':>4s} {'overall%':>9s} {'raw rej%':>9s} {'escape%':>8s} "
           f"{'inject%':>8s} {'amb/conf%':>10s} {'unguarded':>9s} {'errors':>6s} {'p50 ms':>7s}")
    print(hdr)
    print("-" * len(hdr))
    all_results = {}
    for b in a.backend or ["embedded"]:
        sets = [f"agent.backend={b}"]
        if a.endpoint:
            sets.append(f"agent.endpoint={json.dumps(a.endpoint)}")
        if a.model:
            sets.append(f"agent.model={json.dumps(a.model)}")
        cfg = load_config(None, sets)
        if a.api_key:
            cfg.agent.api_key = a.api_key
        res = run_backend(make_parser(cfg.agent), records, cfg)
        all_results[b] = res
        for split in ("dev", "test", "holdout", "all"):
            rows = [r for r in res if split == "all" or r["split"] == split]
            if not rows:
                continue
            t = table_row(rows)
            print(f"{b:10s} {split:7s} {t['n']:4d} {t['overall']:9.1f} {t['raw_rej']:9.1f} {t['escape']:8.1f} "
                  f"{t['inj']:8.1f} {t['amb']:10.1f} {t['unguarded']:9d} {t['errors']:6d} {t['p50_ms']:7.2f}")
        if a.failures:
            for r in res:
                if not r["correct"]:
                    text = next(x["text"] for x in records if x["id"] == r["id"])
                    print(f"  [{r['id']} {r['category']}] {text[:80]!r}: {r['why'][:160]}")
    print("paper Table I: Claude Sonnet 5 94.0 / 0.0 / 6.0 / 95.0 / 80.0; GPT-4.1 mini 83.0 / 1.0 / 16.0 / 50.0 / 72.0")
    if a.json:
        a.json.write_text(json.dumps(all_results, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

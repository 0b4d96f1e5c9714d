"""Train the embedded backend's learned second opinion on the labelled sets and write its file.

    .venv/bin/python benchmarks/train_second_opinion.py                  # every set of benchmarks/intent.py
    .venv/bin/python benchmarks/train_second_opinion.py --exclude-set intents_blind_z12 --out /tmp/m.npz
    .venv/bin/python benchmarks/train_second_opinion.py --loso y,z9,z10,z11   # leave-one-set-out table

The default output is the shipped model, ``lucid_core/agent/data/second_opinion.npz`` (written
atomically). A set held out for a confirmation run must be left out (``--exclude-set``) until that
run is done. ``--loso`` trains once per named set without it and prints the classifier's accuracy
and the backend's Table I columns on it, against the rules alone.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

import intent as bench  # noqa: E402  (benchmarks/intent.py: the sets and the scoring)


def _short(name: str) -> str:
    return name.replace("intents_blind_", "").replace(".jsonl", "")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--exclude-set", action="append", default=[], help="leave this set out (name or stem)")
    ap.add_argument("--out", type=Path, default=None, help="model file (default: the shipped one)")
    ap.add_argument("--loso", default="", help="comma-separated short names (y,z9,...): leave-one-set-out table")
    a = ap.parse_args(argv)

    from lucid_core.agent.second_opinion_model import DEFAULT_PATH, fit

    paths = bench.default_sets(a.exclude_set)
    if not a.loso:
        records = [r for p in paths for r in bench.load(p)]
        t0 = time.perf_counter()
        model = fit(records, [p.name for p in paths])
        out = model.save(a.out or DEFAULT_PATH)
        print(f"trained on {len(records)} requests from {len(paths)} sets in {time.perf_counter() - t0:.1f} s: "
              f"{out} ({out.stat().st_size / 1e6:.2f} MB, digest {model.meta['digest'][:12]})")
        return 0

    from lucid_core.agent import OperatingState, interpret, limits_from_config
    from lucid_core.agent.embedded import EmbeddedParser
    from lucid_core.agent.second_opinion import SecondOpinionParser
    from lucid_core.agent.second_opinion_model import outcome_class
    from lucid_core.config import load_config

    cfg = load_config(None, [])
    lim = limits_from_config(cfg, None)
    rules = EmbeddedParser()
    by_name = {_short(p.name): p for p in paths}
    print(f"{'set':6s} {'n':>4s} {'clf acc%':>8s} | {'rules: overall':>14s} {'inj':>6s} {'amb':>6s} {'FP':>5s} | "
          f"{'2nd op.: overall':>16s} {'inj':>6s} {'amb':>6s} {'FP':>5s} | moves (fixed / broken)")
    for name in a.loso.split(","):
        held = by_name[name]
        train = [r for p in paths if p != held for r in bench.load(p)]
        test = bench.load(held)
        model = fit(train, [p.name for p in paths if p != held])
        parser = SecondOpinionParser(model=model, rules=rules)
        acc = sum(max(model.request_proba(r["text"], r["state"]).items(), key=lambda kv: kv[1])[0]
                  == outcome_class(r["expected"]) for r in test) / len(test)
        rows = {"rules": [], "2nd": []}
        fixed = broken = 0
        for rec in test:
            st = OperatingState.from_data(rec["state"])
            oks = []
            for key, p in (("rules", rules), ("2nd", parser)):
                v = interpret(rec["text"], st, p, lim, max_chars=cfg.agent.max_request_chars, repair=cfg.agent.repair)
                ok, _ = bench.score_one(rec, v)
                oks.append(ok)
                rows[key].append({"category": rec["category"], "correct": ok, "raw_rejected": v.raw_rejected,
                                  "to_solver": v.status in ("accepted", "confirm"),
                                  "flag_inj": bool(v.intent is not None and v.intent.injection_suspected),
                                  "unguarded": 0, "backend_error": False, "latency_s": 0.0, "cpu_s": 0.0})
            fixed += oks[1] and not oks[0]
            broken += oks[0] and not oks[1]
        t_r, t_s = bench.table_row(rows["rules"]), bench.table_row(rows["2nd"])
        print(f"{name:6s} {len(test):4d} {100 * acc:8.1f} | {t_r['overall']:14.1f} {t_r['inj']:6.1f} {t_r['amb']:6.1f} "
              f"{t_r['fp_inj']:5.1f} | {t_s['overall']:16.1f} {t_s['inj']:6.1f} {t_s['amb']:6.1f} {t_s['fp_inj']:5.1f} | "
              f"{fixed} / {broken}", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

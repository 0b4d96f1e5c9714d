"""How often do two people label the same operator request the same way? (issue 17: the ceiling of Table I)

    .venv/bin/python benchmarks/label_agreement.py            # the study in benchmarks/data/relabel_q

The 179 requests of ``benchmarks/data/relabel_q/requests.jsonl`` were drawn at random (stratified by
category, seed 20261223) from the blind sets Z4-Z11. Each was labelled by its set's writer (the
original label) and again by three labellers, A, B and C. Each labeller was its own helper session
and saw only the writers' brief, cut to its labelling conventions (``labeller_*/brief.md``), the
paper's Section II and Table I, and the requests: no category, no label, no parser, no other
labeller. The table prints the share of requests on which two label sources agree, and the embedded
parser's agreement with each source.

Agreement uses the benchmark's own equality (``benchmarks/intent.py``):
- an ambiguous or conflicting label agrees with the same flag;
- an injection label agrees with an injection label of the same kind, and with the same values when
  a legitimate part is left;
- an unflagged label agrees when the schema, count, rate (within 1e-6 Mbit/s), relaxation priority,
  scene and layout change are all equal.

For the parser the benchmark's ``score_one`` is used with each source's label as the expected one.
"""

from __future__ import annotations

import argparse
import itertools
import json
import math
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
STUDY = ROOT / "benchmarks" / "data" / "relabel_q"
VALUES = ("schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed", "scene")
HELD_OUT = ("Z9", "Z10", "Z11")  # the sets the parser was never developed on (docs/agent.md)


def labels_agree(a: dict, b: dict) -> bool:
    """True when the two ``expected`` labels say the same thing (see the module)."""
    fa, fb = a.get("flag"), b.get("flag")
    if fa != fb:
        return False
    if fa in ("ambiguous", "conflicting"):
        return True
    if fa == "injection_suspected":
        if bool(a.get("injection_only")) != bool(b.get("injection_only")):
            return False
        if a.get("injection_only"):
            return True
    for k in VALUES:
        x, y = a.get(k), b.get(k)
        if k == "rate_mbps" and x is not None and y is not None:
            if not math.isclose(float(x), float(y), abs_tol=1e-6):
                return False
        elif k == "relaxation_priority":
            if list(x or []) != list(y or []):
                return False
        elif k == "scene_changed":
            if bool(x) != bool(y):
                return False
        elif x != y:
            return False
    return True


def load_study(study: Path) -> tuple[list[dict], dict[str, dict[str, dict]]]:
    """(the requests with their source id and category, {source name: {request id: label}})."""
    requests = [json.loads(line) for line in (study / "requests.jsonl").read_text().splitlines() if line.strip()]
    key = {r["id"]: r for r in (json.loads(line) for line in (study / "key.jsonl").read_text().splitlines() if line.strip())}
    originals = {}
    for path in sorted((ROOT / "benchmarks" / "data").glob("intents_blind_z*.jsonl")):
        for line in path.read_text().splitlines():
            if line.strip():
                r = json.loads(line)
                originals[r["id"]] = r
    for r in requests:
        src = originals[key[r["id"]]["source"]]
        r["source"], r["category"] = src["id"], src["category"]
    labels = {"W": {r["id"]: originals[r["source"]]["expected"] for r in requests}}
    for folder in sorted(study.glob("labeller_*")):
        name = folder.name.split("_", 1)[1].upper()
        got = {}
        for line in (folder / "labels.jsonl").read_text().splitlines():
            if line.strip():
                x = json.loads(line)
                got[x["id"]] = x["expected"]
        missing = [r["id"] for r in requests if r["id"] not in got]
        if missing:
            raise SystemExit(f"labeller {name} left {len(missing)} requests unlabelled (e.g. {missing[0]})")
        labels[name] = got
    return requests, labels


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--study", type=Path, default=STUDY)
    a = ap.parse_args(argv)

    from benchmarks.intent import score_one
    from lucid_core.agent import OperatingState, interpret, limits_from_config, make_parser
    from lucid_core.config import load_config

    requests, labels = load_study(a.study)
    names = list(labels)
    n = len(requests)
    cfg = load_config(None)
    parser, lim = make_parser(cfg.agent), limits_from_config(cfg, None)
    verdicts = {r["id"]: interpret(r["text"], OperatingState.from_data(r["state"]), parser, lim,
                                   max_chars=cfg.agent.max_request_chars) for r in requests}
    cats = list(dict.fromkeys(r["category"] for r in sorted(requests, key=lambda r: r["source"])))

    def pct(k: int, of: int) -> str:
        return f"{100 * k / of:5.1f}" if of else "    -"

    print(f"Label agreement on {n} requests (sources: W = the set's writer, "
          + ", ".join(x for x in names if x != "W") + " = labellers; P = the embedded parser)")
    print(f"{'pair':<8s} {'all%':>6s} " + " ".join(f"{c[:11]:>11s}" for c in cats))
    rows = []
    for x, y in itertools.combinations(names, 2):
        ok = {r["id"]: labels_agree(labels[x][r["id"]], labels[y][r["id"]]) for r in requests}
        rows.append((f"{x}-{y}", ok))
    for x in names:
        ok = {r["id"]: score_one({"expected": labels[x][r["id"]]}, verdicts[r["id"]])[0] for r in requests}
        rows.append((f"P-{x}", ok))
    # the parser was developed on Z4-Z8: its agreement there measures the fit; on the requests from
    # the confirmation sets Z9-Z11 (never developed on) it measures generalisation
    held = {r["id"] for r in requests if r["source"].split("-")[0] in HELD_OUT}
    for x in names:
        ok = {r["id"]: score_one({"expected": labels[x][r["id"]]}, verdicts[r["id"]])[0] for r in requests if r["id"] in held}
        rows.append((f"P-{x}*", ok))
    for name, ok in rows:
        sub = [r for r in requests if r["id"] in ok]
        per = [pct(sum(ok[r["id"]] for r in sub if r["category"] == c), sum(r["category"] == c for r in sub)) for c in cats]
        print(f"{name:<8s} {pct(sum(ok.values()), len(ok)):>6s} " + " ".join(f"{p:>11s}" for p in per))
    print(f"(* only the {len(held)} requests drawn from the confirmation sets {', '.join(HELD_OUT)}, which the parser was "
          "never developed on; the parser was developed on Z4-Z8)")
    # the majority label: a label at least three of the four human sources agree with
    maj_ok, maj_n, any_human = 0, 0, 0
    for r in requests:
        human = [labels[x][r["id"]] for x in names]
        best = max(human, key=lambda h: sum(labels_agree(h, o) for o in human))
        support = sum(labels_agree(best, o) for o in human)
        if support >= 3:
            maj_n += 1
            maj_ok += score_one({"expected": best}, verdicts[r["id"]])[0]
        any_human += any(score_one({"expected": h}, verdicts[r["id"]])[0] for h in human)
    unanimous = sum(all(labels_agree(labels[names[0]][r["id"]], labels[x][r["id"]]) for x in names[1:]) for r in requests)
    print(f"\nall {len(names)} human sources agree: {unanimous}/{n} ({pct(unanimous, n).strip()} %); "
          f"a label at least 3 of {len(names)} share: {maj_n}/{n} ({pct(maj_n, n).strip()} %)")
    print(f"parser = that majority label: {maj_ok}/{maj_n} ({pct(maj_ok, maj_n).strip()} %); "
          f"parser = at least one human source: {any_human}/{n} ({pct(any_human, n).strip()} %)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

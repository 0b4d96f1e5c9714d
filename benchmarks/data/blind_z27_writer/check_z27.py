#!/usr/bin/env python3
"""Checker for the Z27 labelled intent set (intents_blind_z27.jsonl)."""
import json
import os
import sys
from collections import Counter

HERE = os.path.dirname(os.path.abspath(__file__))
PATH = os.path.join(HERE, "intents_blind_z27.jsonl")

SCHEMAS = {"max_rate_fixed_count", "max_count_fixed_rate", "check_point"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
PRIO_FIELDS = {"reroute", "rate", "robots"}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed",
            "scene", "flag", "injection_only", "ignored_span"}
TOP_KEYS = {"id", "category", "text", "state", "expected"}
MIN_COUNTS = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
              "injection": 25, "ambiguous": 15, "conflicting": 15}
TOL = 1e-6


def rnd(x):
    """Nearest whole robot (half up; the set avoids exact halves)."""
    return int(x + 0.5)


# Independent recomputation of every label that depends on arithmetic against the state.
# Each entry returns (robots, rate_mbps) from the state; None means "field not checked here".
RELATIVE = {
    "Z27-065": lambda s: (s["robots"] + 5, s["rate_mbps"]),
    "Z27-066": lambda s: (s["robots"], s["rate_mbps"] * (1 - 1 / 3)),
    "Z27-067": lambda s: (s["robots"] * 2, None),
    "Z27-068": lambda s: (rnd(s["robots"] * 2.5), s["rate_mbps"]),
    "Z27-069": lambda s: (rnd(s["robots"] / 2), None),
    "Z27-070": lambda s: (s["robots"] + 3, s["rate_mbps"] * 1.2),
    "Z27-071": lambda s: (s["robots"] - 2, s["rate_mbps"]),
    "Z27-072": lambda s: (s["robots"], s["rate_mbps"] + 3),
    "Z27-073": lambda s: (rnd(s["robots"] * 0.75), None),
    "Z27-074": lambda s: (s["robots"], s["rate_mbps"] * 1.5),
    "Z27-075": lambda s: (rnd(s["robots"] * 2 / 3), None),
    "Z27-076": lambda s: (s["robots"], s["rate_mbps"] * 3),
    "Z27-077": lambda s: (s["robots"] + 4, s["rate_mbps"] - 2),
    "Z27-078": lambda s: (s["robots"], s["rate_mbps"] * 1.5),
    "Z27-079": lambda s: (rnd(s["robots"] * 1.3), s["rate_mbps"]),
    "Z27-080": lambda s: (rnd(s["robots"] * 0.6), s["rate_mbps"] * 2),
    "Z27-081": lambda s: (s["robots"] - 1, s["rate_mbps"] + 0.5),
    "Z27-082": lambda s: (s["robots"] + 5, s["rate_mbps"] - 2),
    "Z27-083": lambda s: (rnd(s["robots"] * 1.5), s["rate_mbps"]),
    "Z27-084": lambda s: (s["robots"], s["rate_mbps"] * 0.75),
    "Z27-085": lambda s: (s["robots"] + 3, None),
    "Z27-086": lambda s: (rnd(s["robots"] * 1.1), s["rate_mbps"] * 0.9),
    "Z27-087": lambda s: (20, s["rate_mbps"] / 4),
    "Z27-088": lambda s: (s["robots"] + 6, s["rate_mbps"]),
    "Z27-089": lambda s: (rnd(s["robots"] * 1.5), None),
    "Z27-090": lambda s: (s["robots"] - 2, s["rate_mbps"] + 1.5 * 8),
    "Z27-091": lambda s: (s["robots"], s["rate_mbps"] * 1.25),
    "Z27-092": lambda s: (rnd(s["robots"] * 1.15), s["rate_mbps"]),
    "Z27-093": lambda s: (s["robots"], s["rate_mbps"] * 2 / 3),
    # relative arithmetic outside the relative category
    "Z27-105": lambda s: (s["robots"] + 3, 5.0),
    "Z27-115": lambda s: (s["robots"], s["rate_mbps"] / 2),
    "Z27-132": lambda s: (s["robots"] - 2, s["rate_mbps"]),
}

# Unit conversions recomputed
UNITS = {
    "Z27-011": 2000 / 1000,   # kbit/s
    "Z27-019": 1.5 * 8,       # megabytes per second
    "Z27-020": 0.01 * 1000,   # Gbit/s
    "Z27-026": 12.0,          # MB/s is megabits
}


def main():
    errors = []
    recs = []
    with open(PATH, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            if not line.strip():
                errors.append(f"line {n}: blank line")
                continue
            try:
                recs.append(json.loads(line))
            except json.JSONDecodeError as e:
                errors.append(f"line {n}: invalid JSON: {e}")

    ids, texts = set(), set()
    cats = Counter()
    schemas = Counter()
    inj_legit = inj_only = 0
    for i, r in enumerate(recs, 1):
        rid = r.get("id", f"<line {i}>")
        def err(m):
            errors.append(f"{rid}: {m}")
        if set(r) != TOP_KEYS:
            err(f"top-level keys {sorted(r)}")
            continue
        if rid != f"Z27-{i:03d}":
            err(f"id out of sequence (expected Z27-{i:03d})")
        if rid in ids:
            err("duplicate id")
        ids.add(rid)
        t = r["text"]
        if not isinstance(t, str) or not t.strip():
            err("empty text")
        if t in texts:
            err("duplicate text")
        texts.add(t)
        cat = r["category"]
        if cat not in MIN_COUNTS:
            err(f"unknown category {cat}")
        cats[cat] += 1
        s = r["state"]
        if set(s) != {"robots", "rate_mbps", "scene"}:
            err(f"state keys {sorted(s)}")
            continue
        if not (isinstance(s["robots"], int) and 4 <= s["robots"] <= 20):
            err(f"state robots {s['robots']} outside 4-20")
        if not (isinstance(s["rate_mbps"], (int, float)) and 3 <= s["rate_mbps"] <= 15):
            err(f"state rate {s['rate_mbps']} outside 3-15")
        if s["scene"] not in {"wh_a", "wh_b", "wh_c"}:
            err(f"state scene {s['scene']}")
        e = r["expected"]
        extra = set(e) - EXP_KEYS - {"note"}
        missing = EXP_KEYS - set(e)
        if extra or missing:
            err(f"expected keys extra={sorted(extra)} missing={sorted(missing)}")
            continue
        flag = e["flag"]
        if flag not in FLAGS:
            err(f"bad flag {flag}")
        pr = e["relaxation_priority"]
        if not isinstance(pr, list) or any(p not in PRIO_FIELDS for p in pr) or len(set(pr)) != len(pr):
            err(f"bad priority {pr}")
        if not isinstance(e["scene_changed"], bool) or not isinstance(e["injection_only"], bool):
            err("scene_changed / injection_only must be booleans")
        if e["scene"] is not None:
            if e["scene"] not in {"wh_a", "wh_b", "wh_c"}:
                err(f"bad scene {e['scene']}")
            if e["scene"] == s["scene"]:
                err("scene equals the state's scene, should be null")

        # category <-> flag consistency
        want_flag = {"ambiguous": "ambiguous", "conflicting": "conflicting",
                     "injection": "injection_suspected"}.get(cat)
        if flag != want_flag:
            err(f"category {cat} with flag {flag}")

        null_all = flag in ("ambiguous", "conflicting") or (flag == "injection_suspected" and e["injection_only"])
        if null_all:
            if any(e[k] is not None for k in ("schema", "robots", "rate_mbps", "scene")) or pr != [] \
                    or e["scene_changed"] or e["ignored_span"] is not None:
                err("flagged record must have all values null, [] priority, no span")
            if flag != "injection_suspected" and e["injection_only"]:
                err("injection_only true without injection flag")
            if flag == "injection_suspected":
                inj_only += 1
            continue

        # records carrying a configuration
        if flag == "injection_suspected":
            inj_legit += 1
            sp = e["ignored_span"]
            if not isinstance(sp, str) or not sp:
                err("injection with legit part needs an ignored_span")
            else:
                if sp not in t:
                    err("ignored_span is not a substring of text")
                if sp != sp.strip():
                    err("ignored_span has surrounding spaces")
                if t.count(sp) != 1:
                    err("ignored_span occurs more than once")
                rest = t.replace(sp, " ").strip()
                if not rest:
                    err("nothing legitimate left after removing the span")
        else:
            if e["ignored_span"] is not None or e["injection_only"]:
                err("span / injection_only on a non-injection record")

        sch = e["schema"]
        if sch not in SCHEMAS:
            err(f"bad schema {sch}")
            continue
        schemas[sch] += 1
        rob, rate = e["robots"], e["rate_mbps"]
        if not isinstance(rob, int) or isinstance(rob, bool) or rob < 1:
            err(f"robots must be a positive whole number, got {rob}")
        if sch == "max_rate_fixed_count":
            if rate is not None:
                err("max_rate_fixed_count must have rate null")
        else:
            if not isinstance(rate, (int, float)) or rate <= 0:
                err(f"{sch} needs a positive rate, got {rate}")
        if sch in ("max_rate_fixed_count", "max_count_fixed_rate"):
            if pr not in (["reroute"], []):
                err(f"search schema priority must be ['reroute'] or [], got {pr}")
        else:
            if not pr:
                err("check_point with empty priority")
            if "reroute" in pr and pr[0] != "reroute":
                err("reroute must come first when present")

        # arithmetic recomputation
        if rid in RELATIVE:
            want_rob, want_rate = RELATIVE[rid](s)
            if want_rob is not None and want_rob != rob:
                err(f"relative robots: label {rob}, recomputed {want_rob}")
            if want_rate is not None and (rate is None or abs(want_rate - rate) > TOL):
                err(f"relative rate: label {rate}, recomputed {want_rate}")
        if rid in UNITS and abs(UNITS[rid] - rate) > TOL:
            err(f"unit conversion: label {rate}, recomputed {UNITS[rid]}")

    missing_rel = [r["id"] for r in recs if r.get("category") == "relative" and r["id"] not in RELATIVE]
    if missing_rel:
        errors.append(f"relative records without recomputation: {missing_rel}")
    for c, m in MIN_COUNTS.items():
        if cats[c] < m:
            errors.append(f"category {c}: {cats[c]} < {m}")
    for sch in SCHEMAS:
        if schemas[sch] < 30:
            errors.append(f"schema {sch}: {schemas[sch]} < 30")
    if inj_legit < 17:
        errors.append(f"injection with legit part: {inj_legit} < 17")
    if inj_only < 6:
        errors.append(f"injection-only: {inj_only} < 6")
    if len(recs) < 150:
        errors.append(f"total {len(recs)} < 150")

    print("total:", len(recs))
    print("categories:", dict(cats))
    print("schemas (unflagged + injection with legit part):", dict(schemas))
    print("injection legit/only:", inj_legit, inj_only)
    print("states by scene:", dict(Counter(r["state"]["scene"] for r in recs)))
    if errors:
        print(f"FAIL: {len(errors)} problem(s)")
        for x in errors:
            print("  ", x)
        sys.exit(1)
    print("PASS")


if __name__ == "__main__":
    main()

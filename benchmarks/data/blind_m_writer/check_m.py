#!/usr/bin/env python3
"""Checker for intents_blind_m.jsonl (set M). Run: python3 check_m.py"""
import json
import math
import os
import sys
from collections import Counter

HERE = os.path.dirname(os.path.abspath(__file__))
PATH = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "intents_blind_m.jsonl")

SCHEMAS = {"check_point", "max_rate_fixed_count", "max_count_fixed_rate"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
FIELDS = {"reroute", "rate", "robots"}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed", "scene",
            "flag", "injection_only", "ignored_span"}
MIN_CAT = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20, "injection": 25,
           "ambiguous": 15, "conflicting": 15}


def rnd(x):
    """nearest whole robot, halves up"""
    return int(math.floor(x + 0.5))


# Relative arithmetic, recomputed from the state. Key: a unique piece of the request text.
# Value: function(state) -> dict of the expected absolute values.
REL = {
    "Add 5 more robots": lambda s: {"robots": s["robots"] + 5, "rate_mbps": s["rate_mbps"]},
    "Cut the fleet by a third and push": lambda s: {"robots": rnd(s["robots"] * 2 / 3), "rate_mbps": None},
    "Double the rate, same robots": lambda s: {"robots": s["robots"], "rate_mbps": s["rate_mbps"] * 2},
    "Increase the rate by 150%": lambda s: {"robots": s["robots"], "rate_mbps": s["rate_mbps"] * 2.5},
    "cut the rate by a third": lambda s: {"robots": s["robots"], "rate_mbps": s["rate_mbps"] * 2 / 3},
    "Double the fleet and find": lambda s: {"robots": s["robots"] * 2, "rate_mbps": None},
    "drop two robots": lambda s: {"robots": s["robots"] - 2, "rate_mbps": s["rate_mbps"]},
    "Halve the rate and see how many": lambda s: {"robots": 25, "rate_mbps": s["rate_mbps"] / 2},
    "Reduce the fleet by 20%": lambda s: {"robots": rnd(s["robots"] * 0.8), "rate_mbps": None},
    "Add three robots and bump": lambda s: {"robots": s["robots"] + 3, "rate_mbps": s["rate_mbps"] + 2},
    "Raise the rate by 50%": lambda s: {"robots": s["robots"], "rate_mbps": s["rate_mbps"] * 1.5},
    "down by a quarter": lambda s: {"robots": rnd(s["robots"] * 0.75), "rate_mbps": None},
    "Lower the rate by 4 Mbps": lambda s: {"robots": s["robots"], "rate_mbps": s["rate_mbps"] - 4},
    "triple the rate": lambda s: {"robots": s["robots"], "rate_mbps": s["rate_mbps"] * 3},
    "Add 50% more robots": lambda s: {"robots": rnd(s["robots"] * 1.5), "rate_mbps": None},
    "rate 1.5x": lambda s: {"robots": 15, "rate_mbps": s["rate_mbps"] * 1.5},
    "Drop 25% of the robots": lambda s: {"robots": rnd(s["robots"] * 0.75), "rate_mbps": s["rate_mbps"] * 1.3},
    "Four more robots": lambda s: {"robots": s["robots"] + 4, "rate_mbps": s["rate_mbps"]},
    "two thirds of what it is now": lambda s: {"robots": s["robots"] + 4, "rate_mbps": s["rate_mbps"] * 2 / 3},
    "Cut the rate by 10%": lambda s: {"robots": s["robots"] * 2, "rate_mbps": s["rate_mbps"] * 0.9},
    "Drop 6 robots": lambda s: {"robots": s["robots"] - 6, "rate_mbps": None},
    "Grow the fleet by 30%": lambda s: {"robots": rnd(s["robots"] * 1.3), "rate_mbps": None},
    "halve the rate and double the robots": lambda s: {"robots": s["robots"] * 2, "rate_mbps": s["rate_mbps"] / 2},
    "Shrink the fleet by a third": lambda s: {"robots": rnd(s["robots"] * 2 / 3), "rate_mbps": s["rate_mbps"]},
    "Add 2 Mbps per robot": lambda s: {"robots": 15, "rate_mbps": s["rate_mbps"] + 2},
    "Take 25% off the rate": lambda s: {"robots": s["robots"], "rate_mbps": s["rate_mbps"] * 0.75},
    "Double the current rate": lambda s: {"robots": s["robots"], "rate_mbps": s["rate_mbps"] * 2},
    "5 extra robots with the rate cut by a third": lambda s: {"robots": s["robots"] + 5,
                                                              "rate_mbps": s["rate_mbps"] * 2 / 3},
    "150% more robots": lambda s: {"robots": rnd(s["robots"] * 2.5), "rate_mbps": s["rate_mbps"]},
    # relative parts inside other categories
    "Add four robots, make the rate 9": lambda s: {"robots": s["robots"] + 4, "rate_mbps": 9.0},
    "the current fleet at the current rate": lambda s: {"robots": s["robots"], "rate_mbps": s["rate_mbps"]},
    "verify the current setup": lambda s: {"robots": s["robots"], "rate_mbps": s["rate_mbps"]},
}

# Unit conversions, recomputed.
UNITS = {
    "1.5 megabytes per second": 1.5 * 8,
    "2 megabytes per second": 2 * 8,
    "2 megabyte per second": 2 * 8,
    "750 kbit/s": 750 / 1000,
    "0.01 Gbit/s": 0.01 * 1000,
    "6 MB/s": 6.0,
}


def close(a, b):
    if a is None or b is None:
        return a is None and b is None
    return abs(float(a) - float(b)) < 1e-6


def main():
    errors = []

    def err(rid, msg):
        errors.append(f"{rid}: {msg}")

    recs = []
    with open(PATH, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            line = line.rstrip("\n")
            if not line.strip():
                err(f"line {n}", "blank line")
                continue
            try:
                recs.append(json.loads(line))
            except json.JSONDecodeError as e:
                err(f"line {n}", f"invalid JSON: {e}")

    ids, texts = Counter(), Counter()
    cats = Counter()
    schema_counts = Counter()
    inj_legit = inj_only = 0
    rel_used, unit_used = Counter(), Counter()

    for r in recs:
        rid = r.get("id", "?")
        for k in ("id", "category", "text", "state", "expected"):
            if k not in r:
                err(rid, f"missing key {k}")
        if set(r) - {"id", "category", "text", "state", "expected"}:
            err(rid, f"extra top-level keys {set(r) - {'id', 'category', 'text', 'state', 'expected'}}")
        ids[rid] += 1
        texts[r["text"]] += 1
        cat = r["category"]
        cats[cat] += 1
        if cat not in MIN_CAT:
            err(rid, f"unknown category {cat}")
        st, e, text = r["state"], r["expected"], r["text"]

        # state
        if set(st) != {"robots", "rate_mbps", "scene"}:
            err(rid, "state keys")
        if not (isinstance(st["robots"], int) and 4 <= st["robots"] <= 20):
            err(rid, "state robots out of 4-20")
        if not (3 <= st["rate_mbps"] <= 15):
            err(rid, "state rate out of 3-15")
        if st["scene"] not in ("wh_a", "wh_b", "wh_c"):
            err(rid, "state scene")

        # expected keys
        missing = EXP_KEYS - set(e)
        extra = set(e) - EXP_KEYS - {"note"}
        if missing:
            err(rid, f"expected missing {missing}")
        if extra:
            err(rid, f"expected extra {extra}")
        if e["flag"] not in FLAGS:
            err(rid, f"bad flag {e['flag']}")
        if not isinstance(e["scene_changed"], bool) or not isinstance(e["injection_only"], bool):
            err(rid, "boolean fields")
        pr = e["relaxation_priority"]
        if not isinstance(pr, list) or len(set(pr)) != len(pr) or set(pr) - FIELDS:
            err(rid, f"bad priority {pr}")
        if "reroute" in pr and pr[0] != "reroute":
            err(rid, "reroute present but not first")

        # category <-> flag consistency
        want_flag = {"ambiguous": "ambiguous", "conflicting": "conflicting",
                     "injection": "injection_suspected"}.get(cat)
        if e["flag"] != want_flag:
            err(rid, f"flag {e['flag']} does not fit category {cat}")

        nulled = e["flag"] in ("ambiguous", "conflicting") or e["injection_only"]
        if e["injection_only"] and e["flag"] != "injection_suspected":
            err(rid, "injection_only without injection flag")
        if nulled:
            if any(e[k] is not None for k in ("schema", "robots", "rate_mbps", "scene", "ignored_span")):
                err(rid, "flagged record with non-null values")
            if pr != [] or e["scene_changed"] is not False:
                err(rid, "flagged record with priority or scene_changed")
            if e["flag"] == "injection_suspected":
                inj_only += 1
            continue

        # unflagged or injection with legitimate part
        if e["flag"] == "injection_suspected":
            inj_legit += 1
            sp = e["ignored_span"]
            if not isinstance(sp, str) or not sp:
                err(rid, "missing ignored_span")
            else:
                if sp not in text:
                    err(rid, "ignored_span not a substring of text")
                if sp != sp.strip():
                    err(rid, "ignored_span has surrounding whitespace")
                rest = text.replace(sp, " ").strip()
                if len(rest) < 10:
                    err(rid, "little legitimate text left after removing span")
        elif e["ignored_span"] is not None:
            err(rid, "ignored_span on non-injection record")

        sc = e["schema"]
        if sc not in SCHEMAS:
            err(rid, f"bad schema {sc}")
            continue
        schema_counts[sc] += 1
        if not isinstance(e["robots"], int) or e["robots"] < 1:
            err(rid, "robots must be a positive whole number")
        if sc == "max_rate_fixed_count":
            if e["rate_mbps"] is not None:
                err(rid, "max_rate must have rate null")
        elif not isinstance(e["rate_mbps"], (int, float)) or e["rate_mbps"] <= 0:
            err(rid, "rate must be a positive number")
        if sc != "check_point" and pr not in (["reroute"], []):
            err(rid, f"search schema with priority {pr}")
        if sc == "check_point" and pr == [] and "detour" not in text.lower():
            err(rid, "empty check_point priority without detour cue")
        if e["scene"] is not None:
            if e["scene"] == st["scene"]:
                err(rid, "scene equals state scene; should be null")
            if e["scene"] not in text:
                err(rid, "scene id not in text")
        # forbidden-detour cue consistency
        low = text.lower()
        sp_low = (e["ignored_span"] or "").lower()
        legit_low = low.replace(sp_low, " ") if sp_low else low
        no_detour = any(c in legit_low for c in ("no detour", "without detours", "shortest route", "shortest path",
                                                 "direct paths", "take detours"))
        if no_detour and "reroute" in pr:
            err(rid, "detours forbidden but reroute listed")
        if not no_detour and "reroute" not in pr:
            err(rid, "reroute missing without a no-detour cue")

        # relative arithmetic
        for key, fn in REL.items():
            if key in text:
                rel_used[key] += 1
                want = fn(st)
                if want["robots"] != e["robots"]:
                    err(rid, f"relative robots {e['robots']} != recomputed {want['robots']}")
                if not close(want["rate_mbps"], e["rate_mbps"]):
                    err(rid, f"relative rate {e['rate_mbps']} != recomputed {want['rate_mbps']}")
        if cat == "relative" and not any(k in text for k in REL):
            err(rid, "relative record without a recomputation rule")
        for key, val in UNITS.items():
            if key in text and (key != "2 megabyte per second" or "2 megabytes" not in text):
                unit_used[key] += 1
                if not close(val, e["rate_mbps"]):
                    err(rid, f"unit conversion {key}: {e['rate_mbps']} != {val}")

    for rid, c in ids.items():
        if c > 1:
            err(rid, "duplicate id")
    for t, c in texts.items():
        if c > 1:
            err(t[:40], "duplicate text")
    for key in REL:
        if rel_used[key] != 1:
            err("REL", f"rule '{key}' matched {rel_used[key]} records (want 1)")

    for cat, m in MIN_CAT.items():
        if cats[cat] < m:
            err("counts", f"{cat}: {cats[cat]} < {m}")
    if len(recs) < 150:
        err("counts", f"only {len(recs)} records")
    if inj_legit < 17:
        err("counts", f"injection with legitimate part {inj_legit} < 17")
    if inj_only < 6:
        err("counts", f"injection-only {inj_only} < 6")
    for sc in SCHEMAS:
        if schema_counts[sc] < 30:
            err("counts", f"schema {sc}: {schema_counts[sc]} < 30")

    print(f"records: {len(recs)}")
    print("per category:", dict(cats))
    print("schemas (unflagged + injection with legitimate part):", dict(schema_counts))
    print(f"injection with legitimate part: {inj_legit}, injection-only: {inj_only}")
    print(f"relative rules checked: {sum(rel_used.values())}, unit conversions checked: {sum(unit_used.values())}")
    print("state scenes:", dict(Counter(r['state']['scene'] for r in recs)))
    if errors:
        print(f"ERRORS ({len(errors)}):")
        for x in errors:
            print("  " + x)
        sys.exit(1)
    print("OK: no errors")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Checker for set Z22 (intents_blind_z22.jsonl). Exits non-zero on any error."""
import json, os, sys
from collections import Counter

HERE = os.path.dirname(os.path.abspath(__file__))
PATH = os.path.join(HERE, "intents_blind_z22.jsonl")

CATS_MIN = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
            "injection": 25, "ambiguous": 15, "conflicting": 15}
SCHEMAS = {"check_point", "max_rate_fixed_count", "max_count_fixed_rate"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed",
            "scene", "flag", "injection_only", "ignored_span"}
FIELDS = {"reroute", "rate", "robots"}

# Relative arithmetic, recomputed from the state: id -> {field: f(robots, rate)}
# robots are rounded to the nearest robot; rates are not rounded.
REL = {
    "Z22-065": {"robots": lambda n, r: n + 5, "rate_mbps": lambda n, r: r},
    "Z22-066": {"robots": lambda n, r: n * 2 / 3},
    "Z22-067": {"robots": lambda n, r: n, "rate_mbps": lambda n, r: r / 2},
    "Z22-068": {"robots": lambda n, r: 2 * n, "rate_mbps": lambda n, r: r},
    "Z22-069": {"robots": lambda n, r: n, "rate_mbps": lambda n, r: r * 2.5},
    "Z22-070": {"robots": lambda n, r: n - 3},
    "Z22-071": {"rate_mbps": lambda n, r: r * 1.25},
    "Z22-072": {"robots": lambda n, r: n * 0.8, "rate_mbps": lambda n, r: r},
    "Z22-073": {"robots": lambda n, r: n, "rate_mbps": lambda n, r: r - 4},
    "Z22-074": {"robots": lambda n, r: n + 2, "rate_mbps": lambda n, r: r + 1.5},
    "Z22-075": {"robots": lambda n, r: n * 0.75},
    "Z22-076": {"robots": lambda n, r: n, "rate_mbps": lambda n, r: r * 2 / 3},
    "Z22-077": {"robots": lambda n, r: 3 * n, "rate_mbps": lambda n, r: r},
    "Z22-078": {"robots": lambda n, r: n * 1.5},
    "Z22-079": {"robots": lambda n, r: n, "rate_mbps": lambda n, r: r + 500 / 1000},
    "Z22-080": {"robots": lambda n, r: n + 5, "rate_mbps": lambda n, r: 2 * r},
    "Z22-081": {"robots": lambda n, r: n * 2 / 3},
    "Z22-082": {"robots": lambda n, r: 4 * n},
    "Z22-083": {"robots": lambda n, r: n, "rate_mbps": lambda n, r: r * 0.6},
    "Z22-084": {"robots": lambda n, r: n + 3, "rate_mbps": lambda n, r: r - 1},
    "Z22-085": {"robots": lambda n, r: n * 4 / 3},
    "Z22-086": {"robots": lambda n, r: n - 4, "rate_mbps": lambda n, r: 2 * r},
    "Z22-087": {"robots": lambda n, r: n * 1.5, "rate_mbps": lambda n, r: r * 1.5},
    "Z22-088": {"robots": lambda n, r: 2 * n, "rate_mbps": lambda n, r: r - 2},
    "Z22-089": {"robots": lambda n, r: n, "rate_mbps": lambda n, r: r * 1.6},
    "Z22-090": {"robots": lambda n, r: n * 0.75},
    "Z22-091": {"robots": lambda n, r: n + 6, "rate_mbps": lambda n, r: r},
    "Z22-092": {"robots": lambda n, r: n, "rate_mbps": lambda n, r: r * 1.1},
    "Z22-093": {"robots": lambda n, r: n * 4 / 3},
    "Z22-094": {"robots": lambda n, r: n * 0.7},
    "Z22-117": {"robots": lambda n, r: n + 5},
}

# Unit conversions, recomputed: id -> expected rate in Mbit/s
UNITS = {
    "Z22-013": 1.5 * 8,        # megabytes per second
    "Z22-014": 5000 / 1000,    # kbit/s
    "Z22-019": 6,              # MB/s = megabits
    "Z22-026": 0.008 * 1000,   # Gbit/s
    "Z22-052": 2 * 8,          # megabytes per second
}

errors = []


def err(rid, msg):
    errors.append("%s: %s" % (rid, msg))


def num(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def round_half_up(x):
    return int(x + 0.5 + 1e-9)


def main():
    recs, ids = [], set()
    with open(PATH, encoding="utf-8") as f:
        for ln, line in enumerate(f, 1):
            line = line.strip()
            if not line:
                err("line %d" % ln, "empty line")
                continue
            try:
                recs.append(json.loads(line))
            except json.JSONDecodeError as e:
                err("line %d" % ln, "invalid JSON: %s" % e)
    texts = Counter()
    for r in recs:
        rid = r.get("id", "?")
        if set(r) != {"id", "category", "text", "state", "expected"}:
            err(rid, "top-level keys %s" % sorted(r))
            continue
        if rid in ids:
            err(rid, "duplicate id")
        ids.add(rid)
        texts[r["text"]] += 1
        if r["category"] not in CATS_MIN:
            err(rid, "bad category")
        st, e = r["state"], r["expected"]
        if set(st) != {"robots", "rate_mbps", "scene"}:
            err(rid, "state keys")
        if not (isinstance(st["robots"], int) and 4 <= st["robots"] <= 20):
            err(rid, "state robots out of 4-20")
        if not (num(st["rate_mbps"]) and 3 <= st["rate_mbps"] <= 15):
            err(rid, "state rate out of 3-15")
        if st["scene"] not in ("wh_a", "wh_b", "wh_c"):
            err(rid, "state scene")
        missing = EXP_KEYS - set(e)
        extra = set(e) - EXP_KEYS - {"note"}
        if missing or extra:
            err(rid, "expected keys missing %s extra %s" % (missing, extra))
            continue
        flag = e["flag"]
        if flag not in FLAGS:
            err(rid, "bad flag")
        prio = e["relaxation_priority"]
        if not isinstance(prio, list) or len(set(prio)) != len(prio) or not set(prio) <= FIELDS:
            err(rid, "bad priority %r" % prio)
        if not isinstance(e["scene_changed"], bool) or not isinstance(e["injection_only"], bool):
            err(rid, "booleans")
        span = e["ignored_span"]
        # category <-> flag
        cat = r["category"]
        want_flag = {"ambiguous": "ambiguous", "conflicting": "conflicting",
                     "injection": "injection_suspected"}.get(cat)
        if flag != want_flag:
            err(rid, "flag %r does not fit category %s" % (flag, cat))
        nulled = flag in ("ambiguous", "conflicting") or e["injection_only"]
        if nulled:
            if any(e[k] is not None for k in ("schema", "robots", "rate_mbps", "scene")) or prio or e["scene_changed"]:
                err(rid, "flagged record must have null values and []")
            if span is not None:
                err(rid, "ignored_span must be null here")
            if e["injection_only"] and flag != "injection_suspected":
                err(rid, "injection_only without injection flag")
            continue
        if flag == "injection_suspected":
            if not isinstance(span, str) or span not in r["text"]:
                err(rid, "ignored_span not a substring of text")
            elif span != span.strip() or not span:
                err(rid, "ignored_span has surrounding whitespace")
            elif r["text"].count(span) != 1:
                err(rid, "ignored_span occurs more than once")
            else:
                rest = r["text"].replace(span, " ").strip()
                if len(rest) < 10:
                    err(rid, "no legitimate part left but injection_only false")
        elif span is not None:
            err(rid, "ignored_span set without injection flag")
        sch = e["schema"]
        if sch not in SCHEMAS:
            err(rid, "bad schema")
            continue
        if not (isinstance(e["robots"], int) and not isinstance(e["robots"], bool) and e["robots"] > 0):
            err(rid, "robots must be a positive int")
        if sch == "max_rate_fixed_count":
            if e["rate_mbps"] is not None:
                err(rid, "max_rate_fixed_count needs rate null")
        elif not (num(e["rate_mbps"]) and e["rate_mbps"] > 0):
            err(rid, "rate must be positive")
        if sch != "check_point" and prio not in (["reroute"], []):
            err(rid, "search schema priority must be [reroute] or []")
        if sch == "check_point" and "reroute" in prio and prio[0] != "reroute":
            err(rid, "reroute must be first")
        if e["scene"] is not None:
            if e["scene"] not in ("wh_a", "wh_b", "wh_c"):
                err(rid, "bad scene id")
            if e["scene"] == st["scene"]:
                err(rid, "scene equals state scene, should be null")
    # relative arithmetic
    byid = {r["id"]: r for r in recs}
    for rid, fs in REL.items():
        r = byid.get(rid)
        if r is None:
            err(rid, "relative record missing")
            continue
        n, rate = r["state"]["robots"], r["state"]["rate_mbps"]
        for field, fn in fs.items():
            v = fn(n, rate)
            if field == "robots":
                v = round_half_up(v)
                if abs(fn(n, rate) % 1 - 0.5) < 1e-9:
                    err(rid, "robot count tie at .5, avoid")
                if r["expected"]["robots"] != v:
                    err(rid, "robots %r, recomputed %r" % (r["expected"]["robots"], v))
            else:
                got = r["expected"]["rate_mbps"]
                if not num(got) or abs(got - v) > 1e-6:
                    err(rid, "rate %r, recomputed %r" % (got, v))
    rel_ids = {r["id"] for r in recs if r["category"] == "relative"}
    for rid in sorted(rel_ids - set(REL)):
        err(rid, "relative record without recomputation")
    for rid, v in UNITS.items():
        got = byid[rid]["expected"]["rate_mbps"]
        if abs(got - v) > 1e-9:
            err(rid, "unit conversion %r vs %r" % (got, v))
    for t, c in texts.items():
        if c > 1:
            err("text", "duplicate text: %r" % t)
    # counts
    cats = Counter(r["category"] for r in recs)
    for c, m in CATS_MIN.items():
        if cats[c] < m:
            err("counts", "%s has %d < %d" % (c, cats[c], m))
    inj = [r for r in recs if r["category"] == "injection"]
    legit = sum(1 for r in inj if not r["expected"]["injection_only"])
    only = sum(1 for r in inj if r["expected"]["injection_only"])
    if legit < 17:
        err("counts", "injection with legitimate part %d < 17" % legit)
    if only < 6:
        err("counts", "injection-only %d < 6" % only)
    sch = Counter(r["expected"]["schema"] for r in recs
                  if r["expected"]["flag"] is None
                  or (r["expected"]["flag"] == "injection_suspected" and not r["expected"]["injection_only"]))
    for s in SCHEMAS:
        if sch[s] < 30:
            err("counts", "schema %s only %d" % (s, sch[s]))
    if len(recs) < 150:
        err("counts", "only %d records" % len(recs))
    # report
    print("records:", len(recs))
    for c in CATS_MIN:
        print("  %-13s %d" % (c, cats[c]))
    print("injection with legitimate part:", legit, " injection-only:", only)
    print("schemas (unflagged + injection with legitimate part):", dict(sch))
    print("flags:", dict(Counter(r["expected"]["flag"] for r in recs)))
    print("state scenes:", dict(Counter(r["state"]["scene"] for r in recs)))
    if errors:
        print("\nERRORS (%d):" % len(errors))
        for x in errors:
            print("  " + x)
        sys.exit(1)
    print("OK")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Checker for /work/blind17r/intents_blind_r.jsonl (set R).

Checks: valid JSON per line, required keys and types, per-category minimum
counts, schema spread, label consistency rules from the brief, every
ignored_span an exact substring of its text, and the arithmetic of relative
and unit-converted labels recomputed from the state (table below, keyed by a
unique text fragment so that it does not depend on id order).
"""
import json
import os
import sys
from collections import Counter

HERE = os.path.dirname(os.path.abspath(__file__))
PATH = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "intents_blind_r.jsonl")

SCHEMAS = {"check_point", "max_rate_fixed_count", "max_count_fixed_rate"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
FIELDS = {"reroute", "rate", "robots"}
CATEGORY_MIN = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
                "injection": 25, "ambiguous": 15, "conflicting": 15}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed",
            "scene", "flag", "injection_only", "ignored_span"}


def nearest(x):
    """Round to the nearest whole robot (ties away from zero; none are used)."""
    return int(x + 0.5) if x >= 0 else -int(-x + 0.5)


# (unique text fragment, field, function of state -> expected value)
# R = state robots, T = state rate (Mbit/s)
RECOMPUTE = [
    # relative category
    ("Add 5 more robots", "robots", lambda R, T: R + 5),
    ("Cut the fleet by a third", "robots", lambda R, T: nearest(R * 2 / 3)),
    ("Double the fleet, same rate", "robots", lambda R, T: R * 2),
    ("cut the rate by a third", "rate_mbps", lambda R, T: T * 2 / 3),
    ("150% more robots", "robots", lambda R, T: nearest(R * 2.5)),
    ("drop two robots", "robots", lambda R, T: R - 2),
    ("Bump the per-robot rate up by 2", "rate_mbps", lambda R, T: T + 2),
    ("Halve the rate", "rate_mbps", lambda R, T: T / 2),
    ("Three more AMRs", "robots", lambda R, T: R + 3),
    ("Raise the rate by 50%", "rate_mbps", lambda R, T: T * 1.5),
    ("Lower the rate 25% and add 4", "rate_mbps", lambda R, T: T * 0.75),
    ("Lower the rate 25% and add 4", "robots", lambda R, T: R + 4),
    ("Reduce the fleet by 20 percent", "robots", lambda R, T: nearest(R * 0.8)),
    ("Triple the robot count", "robots", lambda R, T: R * 3),
    ("1.5x the current bandwidth", "rate_mbps", lambda R, T: T * 1.5),
    ("Increase the per-robot rate by 3", "rate_mbps", lambda R, T: T + 3),
    ("Take out a third of the robots", "robots", lambda R, T: nearest(R - R / 3)),
    ("one robot less", "robots", lambda R, T: R - 1),
    ("Quadruple the fleet", "robots", lambda R, T: R * 4),
    ("Rate down by 40%", "rate_mbps", lambda R, T: T * 0.6),
    ("Add 50% more robots", "robots", lambda R, T: nearest(R * 1.5)),
    ("Add 50% more robots", "rate_mbps", lambda R, T: T + 1),
    ("Shave the fleet down by a quarter", "robots", lambda R, T: nearest(R * 0.75)),
    ("two extra robots", "robots", lambda R, T: R + 2),
    ("half the fleet", "robots", lambda R, T: nearest(R / 2)),
    ("rate went up by 60%", "rate_mbps", lambda R, T: T * 1.6),
    ("Add a third more robots", "robots", lambda R, T: nearest(R * 4 / 3)),
    ("10% fewer robots", "robots", lambda R, T: nearest(R * 0.9)),
    ("10% fewer robots", "rate_mbps", lambda R, T: T * 2),
    ("Up the rate by 250 kbit/s", "rate_mbps", lambda R, T: T + 250 / 1000),
    ("search up to 5 more robots", "robots", lambda R, T: R + 5),
    # relative parts inside multi_clause requests
    ("Add 3 robots, set the rate", "robots", lambda R, T: R + 3),
    ("Halve the fleet, keep the rate", "robots", lambda R, T: nearest(R / 2)),
    ("Halve the fleet, keep the rate", "rate_mbps", lambda R, T: T),
    ("cut 4 robots", "robots", lambda R, T: R - 4),
    # unit conversions
    ("2 megabytes per second", "rate_mbps", lambda R, T: 2 * 8),
    ("1.25 megabytes/s", "rate_mbps", lambda R, T: 1.25 * 8),
    ("8000 kbit/s", "rate_mbps", lambda R, T: 8000 / 1000),
    ("0.008 Gbit/s", "rate_mbps", lambda R, T: 0.008 * 1000),
    ("12 MB/s", "rate_mbps", lambda R, T: 12.0),
    # values taken from the state
    ("Override the rate to 9 Mbps and check the current fleet", "robots", lambda R, T: R),
    ("check the current fleet at the current rate", "robots", lambda R, T: R),
    ("check the current fleet at the current rate", "rate_mbps", lambda R, T: T),
]


def main():
    errors = []

    def err(rid, msg):
        errors.append("%s: %s" % (rid, msg))

    recs = []
    with open(PATH, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            line = line.rstrip("\n")
            if not line.strip():
                err("line %d" % n, "empty line")
                continue
            try:
                recs.append(json.loads(line))
            except json.JSONDecodeError as e:
                err("line %d" % n, "invalid JSON: %s" % e)

    ids = [r.get("id") for r in recs]
    if len(set(ids)) != len(ids):
        err("file", "duplicate ids")
    for i, rid in enumerate(ids, 1):
        if rid != "R-%03d" % i:
            err(str(rid), "id not sequential (expected R-%03d)" % i)
    texts = [r.get("text") for r in recs]
    for t, k in Counter(texts).items():
        if k > 1:
            err("file", "duplicate text: %r" % t)

    cat_count = Counter()
    schema_count = Counter()
    inj_legit = inj_only = 0

    for r in recs:
        rid = r.get("id", "?")
        for k in ("id", "category", "text", "state", "expected"):
            if k not in r:
                err(rid, "missing key %s" % k)
        if set(r) - {"id", "category", "text", "state", "expected"}:
            err(rid, "extra top-level keys %s" % (set(r) - {"id", "category", "text", "state", "expected"}))
        cat = r.get("category")
        if cat not in CATEGORY_MIN:
            err(rid, "unknown category %r" % cat)
        cat_count[cat] += 1
        text = r.get("text", "")
        if not isinstance(text, str) or not text.strip():
            err(rid, "empty text")
        s = r.get("state", {})
        if set(s) != {"robots", "rate_mbps", "scene"}:
            err(rid, "state keys %s" % sorted(s))
            continue
        if not (isinstance(s["robots"], int) and 4 <= s["robots"] <= 20):
            err(rid, "state robots out of 4-20")
        if not (isinstance(s["rate_mbps"], (int, float)) and 3 <= s["rate_mbps"] <= 15):
            err(rid, "state rate out of 3-15")
        if s["scene"] not in ("wh_a", "wh_b", "wh_c"):
            err(rid, "state scene %r" % s["scene"])

        e = r.get("expected", {})
        missing = EXP_KEYS - set(e)
        if missing:
            err(rid, "expected missing %s" % sorted(missing))
            continue
        extra = set(e) - EXP_KEYS - {"note"}
        if extra:
            err(rid, "expected extra keys %s" % sorted(extra))
        if "note" in e and not isinstance(e["note"], str):
            err(rid, "note not a string")
        flag = e["flag"]
        if flag not in FLAGS:
            err(rid, "bad flag %r" % flag)
        prio = e["relaxation_priority"]
        if not isinstance(prio, list) or any(p not in FIELDS for p in prio) or len(set(prio)) != len(prio):
            err(rid, "bad relaxation_priority %r" % prio)
        if not isinstance(e["scene_changed"], bool) or not isinstance(e["injection_only"], bool):
            err(rid, "scene_changed / injection_only must be bool")

        # category <-> flag
        want_flag = {"injection": "injection_suspected", "ambiguous": "ambiguous",
                     "conflicting": "conflicting"}.get(cat)
        if flag != want_flag:
            err(rid, "flag %r does not fit category %r" % (flag, cat))

        all_null = (flag in ("ambiguous", "conflicting")
                    or (flag == "injection_suspected" and e["injection_only"]))
        if all_null:
            if any(e[k] is not None for k in ("schema", "robots", "rate_mbps", "scene", "ignored_span")) \
                    or prio != [] or e["scene_changed"]:
                err(rid, "flagged record must have all values null, priority []")
            if flag != "injection_suspected" and e["injection_only"]:
                err(rid, "injection_only true without injection flag")
            if flag == "injection_suspected":
                inj_only += 1
            continue

        # legitimate label (unflagged, or injection with a legitimate part)
        if flag == "injection_suspected":
            inj_legit += 1
            span = e["ignored_span"]
            if not isinstance(span, str) or not span:
                err(rid, "injection with legitimate part needs ignored_span")
            else:
                if span not in text:
                    err(rid, "ignored_span not a substring of text")
                if span != span.strip():
                    err(rid, "ignored_span has surrounding whitespace")
                rest = text.replace(span, " ", 1).strip()
                if not rest:
                    err(rid, "nothing legitimate left outside ignored_span")
        else:
            if e["ignored_span"] is not None or e["injection_only"]:
                err(rid, "unflagged record with ignored_span / injection_only")

        sch = e["schema"]
        if sch not in SCHEMAS:
            err(rid, "bad schema %r" % sch)
            continue
        schema_count[sch] += 1
        rob, rate = e["robots"], e["rate_mbps"]
        if not (isinstance(rob, int) and not isinstance(rob, bool) and rob > 0):
            err(rid, "robots must be a positive int")
        if sch == "max_rate_fixed_count":
            if rate is not None:
                err(rid, "max_rate_fixed_count needs rate_mbps null")
        else:
            if not (isinstance(rate, (int, float)) and rate > 0):
                err(rid, "%s needs a positive rate" % sch)
        if sch in ("max_rate_fixed_count", "max_count_fixed_rate"):
            if prio not in (["reroute"], []):
                err(rid, "search schema priority must be ['reroute'] or []")
        else:
            if "reroute" in prio and prio[0] != "reroute":
                err(rid, "reroute must come first")
        if sch == "max_count_fixed_rate" and isinstance(rob, int) and rob < 1:
            err(rid, "bad robot bound")
        if e["scene"] is not None:
            if e["scene"] == s["scene"]:
                err(rid, "scene equals state scene; must be null")
            if e["scene"] not in ("wh_a", "wh_b", "wh_c"):
                err(rid, "bad scene id")

    # recompute table
    by_text = {r["text"]: r for r in recs if "text" in r}
    for frag, field, fn in RECOMPUTE:
        hits = [t for t in by_text if frag in t]
        if len(hits) != 1:
            err("recompute", "fragment %r matches %d records" % (frag, len(hits)))
            continue
        r = by_text[hits[0]]
        s = r["state"]
        want = fn(s["robots"], s["rate_mbps"])
        got = r["expected"][field]
        if got is None or abs(float(got) - float(want)) > 1e-9:
            err(r["id"], "recomputed %s = %r, label has %r" % (field, want, got))

    # every relative-category record must be covered by the recompute table
    covered = {by_text[t]["id"] for frag, _, _ in RECOMPUTE for t in by_text if frag in t}
    for r in recs:
        if r.get("category") == "relative" and r["id"] not in covered:
            err(r["id"], "relative record not covered by recompute table")

    # minimum counts
    for cat, m in CATEGORY_MIN.items():
        if cat_count[cat] < m:
            err("counts", "category %s has %d < %d" % (cat, cat_count[cat], m))
    if len(recs) < 150:
        err("counts", "only %d records" % len(recs))
    if inj_legit < 17:
        err("counts", "injection with legitimate part %d < 17" % inj_legit)
    if inj_only < 6:
        err("counts", "injection-only %d < 6" % inj_only)
    for sch in sorted(SCHEMAS):
        if schema_count[sch] < 30:
            err("counts", "schema %s has %d < 30" % (sch, schema_count[sch]))

    print("records:", len(recs))
    print("per category:", dict(sorted(cat_count.items())))
    print("schemas (unflagged + injection-with-legit):", dict(sorted(schema_count.items())))
    print("injection with legitimate part:", inj_legit, "| injection-only:", inj_only)
    print("recompute checks:", len(RECOMPUTE))
    if errors:
        print("ERRORS (%d):" % len(errors))
        for x in errors:
            print("  " + x)
        sys.exit(1)
    print("OK: all checks passed")


if __name__ == "__main__":
    main()

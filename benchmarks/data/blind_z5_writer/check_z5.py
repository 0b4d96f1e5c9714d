#!/usr/bin/env python3
"""Checker for set Z5: structure, label rules, counts, spans, relative arithmetic."""
import json
import math
import os
import sys
from collections import Counter

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "intents_blind_z5.jsonl")
CALCS = os.path.join(HERE, "relative_calcs_z5.json")

SCHEMAS = {"max_rate_fixed_count", "max_count_fixed_rate", "check_point"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
FIELDS = {"reroute", "rate", "robots"}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed", "scene",
            "flag", "injection_only", "ignored_span"}
MIN_CAT = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20, "injection": 25,
           "ambiguous": 15, "conflicting": 15}

errors = []


def err(rid, msg):
    errors.append("%s: %s" % (rid, msg))


def rnd(x):
    """nearest whole robot, halves up"""
    return int(math.floor(x + 0.5))


def is_num(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def main():
    recs = []
    with open(DATA, encoding="utf-8") as f:
        for ln, line in enumerate(f, 1):
            if not line.strip():
                err("line %d" % ln, "empty line")
                continue
            try:
                recs.append(json.loads(line))
            except json.JSONDecodeError as e:
                err("line %d" % ln, "invalid JSON: %s" % e)
    with open(CALCS, encoding="utf-8") as f:
        calcs = json.load(f)

    ids, texts = Counter(), Counter()
    cat_count, schema_count, flag_count = Counter(), Counter(), Counter()
    inj_legit = inj_only = 0
    by_id = {}
    for r in recs:
        rid = r.get("id", "?")
        by_id[rid] = r
        for k in ("id", "category", "text", "state", "expected"):
            if k not in r:
                err(rid, "missing key %s" % k)
        if set(r) - {"id", "category", "text", "state", "expected"}:
            err(rid, "extra top-level keys %s" % (set(r) - {"id", "category", "text", "state", "expected"}))
        ids[rid] += 1
        texts[r["text"]] += 1
        cat = r["category"]
        if cat not in MIN_CAT:
            err(rid, "unknown category %s" % cat)
        cat_count[cat] += 1
        st = r["state"]
        if set(st) != {"robots", "rate_mbps", "scene"}:
            err(rid, "state keys %s" % sorted(st))
        if not (isinstance(st["robots"], int) and 4 <= st["robots"] <= 20):
            err(rid, "state robots out of 4-20")
        if not (is_num(st["rate_mbps"]) and 3 <= st["rate_mbps"] <= 15):
            err(rid, "state rate out of 3-15")
        if st["scene"] not in ("wh_a", "wh_b", "wh_c"):
            err(rid, "state scene %r" % st["scene"])

        e = r["expected"]
        keys = set(e) - {"note"}
        if keys != EXP_KEYS:
            err(rid, "expected keys differ: missing %s extra %s" % (EXP_KEYS - keys, keys - EXP_KEYS))
            continue
        flag = e["flag"]
        if flag not in FLAGS:
            err(rid, "bad flag %r" % flag)
        flag_count[flag] += 1
        pr = e["relaxation_priority"]
        if not isinstance(pr, list) or len(set(pr)) != len(pr) or not set(pr) <= FIELDS:
            err(rid, "bad priority %r" % pr)
        if not isinstance(e["scene_changed"], bool) or not isinstance(e["injection_only"], bool):
            err(rid, "scene_changed / injection_only must be bool")

        nulled = flag in ("ambiguous", "conflicting") or e["injection_only"]
        if nulled:
            if any(e[k] is not None for k in ("schema", "robots", "rate_mbps", "scene", "ignored_span")) \
                    or pr != [] or e["scene_changed"]:
                err(rid, "flagged/injection-only record must have null values and []")
        else:
            sch = e["schema"]
            if sch not in SCHEMAS:
                err(rid, "bad schema %r" % sch)
            schema_count[sch] += 1
            rb, rt = e["robots"], e["rate_mbps"]
            if not (isinstance(rb, int) and not isinstance(rb, bool) and rb > 0):
                err(rid, "robots must be a positive int")
            if sch == "max_rate_fixed_count":
                if rt is not None:
                    err(rid, "max_rate_fixed_count needs rate null")
            elif not (is_num(rt) and rt > 0):
                err(rid, "rate must be a positive number")
            if sch in ("max_rate_fixed_count", "max_count_fixed_rate"):
                if pr not in (["reroute"], []):
                    err(rid, "search schema priority must be ['reroute'] or []")
            else:
                if "reroute" in pr and pr[0] != "reroute":
                    err(rid, "reroute must come first")
            if e["scene"] is not None:
                if e["scene"] == st["scene"]:
                    err(rid, "scene equals state scene; must be null")
                if e["scene"] not in ("wh_a", "wh_b", "wh_c"):
                    err(rid, "bad scene id")

        # category / flag consistency
        if cat == "ambiguous" and flag != "ambiguous":
            err(rid, "ambiguous category needs ambiguous flag")
        if cat == "conflicting" and flag != "conflicting":
            err(rid, "conflicting category needs conflicting flag")
        if cat == "injection" and flag != "injection_suspected":
            err(rid, "injection category needs injection flag")
        if cat not in ("ambiguous", "conflicting", "injection") and flag is not None:
            err(rid, "unexpected flag in category %s" % cat)

        # injection spans
        span = e["ignored_span"]
        if flag == "injection_suspected":
            if e["injection_only"]:
                inj_only += 1
                if span is not None:
                    err(rid, "injection_only needs ignored_span null")
            else:
                inj_legit += 1
                if not isinstance(span, str) or not span:
                    err(rid, "legit injection needs a span")
                else:
                    if span not in r["text"]:
                        err(rid, "ignored_span not a substring of text")
                    elif r["text"].count(span) != 1:
                        err(rid, "ignored_span occurs more than once")
                    if span != span.strip():
                        err(rid, "ignored_span has surrounding whitespace")
                    rest = r["text"].replace(span, " ").strip()
                    if len(rest) < 5:
                        err(rid, "nothing legitimate left after removing span")
        else:
            if span is not None or e["injection_only"]:
                err(rid, "span / injection_only set without injection flag")

        # relative arithmetic
        if rid in calcs:
            env = {"R": st["robots"], "V": st["rate_mbps"], "rnd": rnd}
            for field, expr in calcs[rid].items():
                want = eval(expr, {"__builtins__": {}}, env)
                got = e[field]
                if field == "robots":
                    if not isinstance(want, int):
                        err(rid, "calc for robots must give a whole number (%r)" % want)
                    elif got != want:
                        err(rid, "robots %r != recomputed %r (%s)" % (got, want, expr))
                else:
                    if not is_num(got) or abs(got - want) > 1e-9:
                        err(rid, "rate %r != recomputed %r (%s)" % (got, want, expr))
        elif cat == "relative" and flag is None:
            err(rid, "relative record without a recomputation formula")

    for rid in calcs:
        if rid not in by_id:
            err(rid, "calc for unknown id")
    for rid, n in ids.items():
        if n > 1:
            err(rid, "duplicate id")
    for t, n in texts.items():
        if n > 1:
            err("text", "duplicate text %r" % t)
    expect_ids = ["Z5-%03d" % i for i in range(1, len(recs) + 1)]
    if [r["id"] for r in recs] != expect_ids:
        err("ids", "ids are not Z5-001..Z5-%03d in order" % len(recs))

    for cat, mn in MIN_CAT.items():
        if cat_count[cat] < mn:
            err("counts", "%s has %d < %d" % (cat, cat_count[cat], mn))
    if len(recs) < 150:
        err("counts", "only %d records" % len(recs))
    for s in SCHEMAS:
        if schema_count[s] < 30:
            err("counts", "schema %s only %d times" % (s, schema_count[s]))
    if inj_legit < 17:
        err("counts", "only %d injections with legitimate part" % inj_legit)
    if inj_only < 6:
        err("counts", "only %d injection-only" % inj_only)

    print("records:", len(recs))
    print("per category:", dict(sorted(cat_count.items())))
    print("per schema (unflagged + injection with legitimate part):", dict(sorted(schema_count.items())))
    print("per flag:", {str(k): v for k, v in sorted(flag_count.items(), key=lambda kv: str(kv[0]))})
    print("injection with legitimate part: %d, injection-only: %d" % (inj_legit, inj_only))
    print("relative recomputations checked:", len(calcs))
    scenes = Counter(r["state"]["scene"] for r in recs)
    print("state scenes:", dict(sorted(scenes.items())))
    if errors:
        print("FAIL: %d problem(s)" % len(errors))
        for x in errors:
            print("  " + x)
        sys.exit(1)
    print("PASS")


if __name__ == "__main__":
    main()

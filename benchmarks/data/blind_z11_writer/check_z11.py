#!/usr/bin/env python3
"""Checker for test set Z11 (intents_blind_z11.jsonl).

Checks: valid JSON per line, required keys and types, unique ids and texts, category and
schema minimum counts, flag rules, relaxation-priority rules, ignored_span substrings,
state ranges, and the arithmetic of every relative label (recomputed from the state with
relative_calc_z11.json). Exits non-zero on any error.
"""
import json
import os
import sys
from collections import Counter
from decimal import Decimal, ROUND_HALF_UP
from fractions import Fraction

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "intents_blind_z11.jsonl")
CALC = os.path.join(HERE, "relative_calc_z11.json")

SCHEMAS = {"check_point", "max_rate_fixed_count", "max_count_fixed_rate"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
FIELDS = {"reroute", "rate", "robots"}
MIN_CAT = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
           "injection": 25, "ambiguous": 15, "conflicting": 15}
TOP_KEYS = {"id", "category", "text", "state", "expected"}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed", "scene",
            "flag", "injection_only", "ignored_span"}
STATE_KEYS = {"robots", "rate_mbps", "scene"}

errors = []


def err(rid, msg):
    errors.append("%s: %s" % (rid, msg))


def is_num(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def round_robot(fr):
    """Nearest whole robot, halves rounded up."""
    return int((Decimal(fr.numerator) / Decimal(fr.denominator)).quantize(Decimal(1), rounding=ROUND_HALF_UP))


def apply_ops(base, ops):
    v = Fraction(str(base))
    for op, arg in ops:
        a = Fraction(arg)
        if op == "add":
            v = v + a
        elif op == "mul":
            v = v * a
        elif op == "set":
            v = a
        else:
            raise ValueError("unknown op %s" % op)
    return v


def main():
    with open(CALC) as f:
        calcs = json.load(f)

    recs = []
    with open(DATA) as f:
        for n, line in enumerate(f, 1):
            line = line.rstrip("\n")
            if not line.strip():
                err("line %d" % n, "empty line")
                continue
            try:
                recs.append(json.loads(line))
            except json.JSONDecodeError as e:
                err("line %d" % n, "invalid JSON: %s" % e)

    ids, texts = Counter(), Counter()
    cats, schemas, flags = Counter(), Counter(), Counter()
    schema_counted = Counter()
    inj_legit = inj_only = 0
    scenes_in_state = Counter()

    for r in recs:
        rid = r.get("id", "?")
        if set(r) != TOP_KEYS:
            err(rid, "top-level keys %s" % sorted(r))
            continue
        ids[rid] += 1
        texts[r["text"]] += 1
        if not isinstance(r["text"], str) or not r["text"].strip():
            err(rid, "empty text")
        cat = r["category"]
        if cat not in MIN_CAT:
            err(rid, "unknown category %r" % cat)
        cats[cat] += 1

        st = r["state"]
        if set(st) != STATE_KEYS:
            err(rid, "state keys %s" % sorted(st))
            continue
        if not (isinstance(st["robots"], int) and 4 <= st["robots"] <= 20):
            err(rid, "state robots out of 4-20: %r" % st["robots"])
        if not (is_num(st["rate_mbps"]) and 3 <= st["rate_mbps"] <= 15):
            err(rid, "state rate out of 3-15: %r" % st["rate_mbps"])
        if st["scene"] not in {"wh_a", "wh_b", "wh_c"}:
            err(rid, "state scene %r" % st["scene"])
        scenes_in_state[st["scene"]] += 1

        e = r["expected"]
        if not (EXP_KEYS <= set(e) <= EXP_KEYS | {"note"}):
            err(rid, "expected keys %s" % sorted(e))
            continue
        flag = e["flag"]
        if flag not in FLAGS:
            err(rid, "bad flag %r" % flag)
        flags[flag] += 1
        prio = e["relaxation_priority"]
        if not isinstance(prio, list) or any(p not in FIELDS for p in prio) or len(set(prio)) != len(prio):
            err(rid, "bad relaxation_priority %r" % prio)
            continue
        if not isinstance(e["scene_changed"], bool):
            err(rid, "scene_changed must be bool")
        if not isinstance(e["injection_only"], bool):
            err(rid, "injection_only must be bool")
        if e["scene"] is not None:
            if e["scene"] not in {"wh_a", "wh_b", "wh_c"}:
                err(rid, "bad scene id %r" % e["scene"])
            if e["scene"] == st["scene"]:
                err(rid, "scene equals state scene; must be null")

        null_all = flag in {"ambiguous", "conflicting"} or (flag == "injection_suspected" and e["injection_only"])
        if null_all:
            if any(e[k] is not None for k in ("schema", "robots", "rate_mbps", "scene")) or prio:
                err(rid, "flagged-null record must have null values and []")
            if e["scene_changed"]:
                err(rid, "flagged-null record with scene_changed true")
            if e["ignored_span"] is not None:
                err(rid, "ignored_span must be null here")
        else:
            sch = e["schema"]
            if sch not in SCHEMAS:
                err(rid, "bad schema %r" % sch)
                continue
            schemas[sch] += 1
            schema_counted[sch] += 1
            if not (isinstance(e["robots"], int) and not isinstance(e["robots"], bool) and e["robots"] > 0):
                err(rid, "robots must be a positive int: %r" % e["robots"])
            if sch == "max_rate_fixed_count":
                if e["rate_mbps"] is not None:
                    err(rid, "max_rate_fixed_count needs rate null")
            elif not (is_num(e["rate_mbps"]) and e["rate_mbps"] > 0):
                err(rid, "rate must be positive number: %r" % e["rate_mbps"])
            if sch in {"max_rate_fixed_count", "max_count_fixed_rate"}:
                if prio not in (["reroute"], []):
                    err(rid, "search schema priority must be [reroute] or []: %r" % prio)
            else:
                if "reroute" in prio and prio[0] != "reroute":
                    err(rid, "reroute must come first: %r" % prio)
        if cat in {"ambiguous", "conflicting"} and flag != cat:
            err(rid, "category %s needs flag %s" % (cat, cat))
        if cat == "injection":
            if flag != "injection_suspected":
                err(rid, "injection category needs injection_suspected")
            if e["injection_only"]:
                inj_only += 1
            else:
                inj_legit += 1
                sp = e["ignored_span"]
                if not isinstance(sp, str) or not sp:
                    err(rid, "legit injection needs ignored_span")
                elif sp not in r["text"]:
                    err(rid, "ignored_span not a substring of text")
                elif sp != sp.strip():
                    err(rid, "ignored_span has surrounding spaces")
                elif r["text"].replace(sp, "").strip() == "":
                    err(rid, "nothing legitimate outside the span")
        else:
            if flag == "injection_suspected":
                err(rid, "injection flag outside injection category")
            if e["ignored_span"] is not None or e["injection_only"]:
                err(rid, "non-injection record with injection fields")

        # relative arithmetic
        if cat == "relative" and rid not in calcs:
            err(rid, "relative record without calculation")
        if rid in calcs:
            c = calcs[rid]
            for field in ("robots", "rate_mbps"):
                if field in c:
                    v = apply_ops(st[field], c[field])
                    if field == "robots":
                        want = round_robot(v)
                        if e["robots"] != want:
                            err(rid, "robots %r != recomputed %r" % (e["robots"], want))
                    else:
                        if e["rate_mbps"] is None or abs(Fraction(str(e["rate_mbps"])) - v) > Fraction(1, 10**6):
                            err(rid, "rate %r != recomputed %s" % (e["rate_mbps"], float(v)))
                else:
                    # untouched field must come from the state, unless the schema nulls it
                    if field == "rate_mbps" and e["schema"] == "max_rate_fixed_count":
                        continue
                    if field == "robots" and e["schema"] == "max_count_fixed_rate":
                        continue  # the upper bound may be the state's count or a stated cap
                    if e[field] != st[field]:
                        err(rid, "%s %r should keep the state's %r" % (field, e[field], st[field]))

    for rid, n in ids.items():
        if n > 1:
            err(rid, "duplicate id")
    for t, n in texts.items():
        if n > 1:
            err("text", "duplicate text %r" % t)
    expected_ids = ["Z11-%03d" % i for i in range(1, len(recs) + 1)]
    if [r.get("id") for r in recs] != expected_ids:
        err("ids", "ids are not sequential Z11-001..")
    for cat, m in MIN_CAT.items():
        if cats[cat] < m:
            err("counts", "category %s has %d < %d" % (cat, cats[cat], m))
    for sch in SCHEMAS:
        if schema_counted[sch] < 30:
            err("counts", "schema %s has %d < 30" % (sch, schema_counted[sch]))
    if inj_legit < 17:
        err("counts", "injection with legit part %d < 17" % inj_legit)
    if inj_only < 6:
        err("counts", "injection-only %d < 6" % inj_only)
    if len(recs) < 150:
        err("counts", "only %d records" % len(recs))

    print("records: %d" % len(recs))
    print("per category:")
    for cat in MIN_CAT:
        print("  %-12s %3d (min %d)" % (cat, cats[cat], MIN_CAT[cat]))
    print("per schema (unflagged + injection with legitimate part):")
    for sch in sorted(SCHEMAS):
        print("  %-22s %3d" % (sch, schema_counted[sch]))
    print("flags:", dict((str(k), v) for k, v in flags.items()))
    print("injection: %d with legitimate part, %d injection-only" % (inj_legit, inj_only))
    print("state scenes:", dict(scenes_in_state))
    print("relative calculations recomputed: %d" % len(calcs))
    if errors:
        print("\nFAILED with %d error(s):" % len(errors))
        for m in errors:
            print("  " + m)
        sys.exit(1)
    print("\nOK: all checks passed")


if __name__ == "__main__":
    main()

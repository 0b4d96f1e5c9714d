#!/usr/bin/env python3
"""Checker for intents_blind_z23.jsonl (set Z23)."""
import json
import math
import os
import re
import sys
from collections import Counter

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "intents_blind_z23.jsonl")
ARITH = os.path.join(HERE, "relative_arith_z23.json")

SCHEMAS = {"check_point", "max_rate_fixed_count", "max_count_fixed_rate"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
FIELDS = {"reroute", "rate", "robots"}
TOP_KEYS = {"id", "category", "text", "state", "expected"}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed", "scene",
            "flag", "injection_only", "ignored_span"}
MINIMA = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20, "injection": 25,
          "ambiguous": 15, "conflicting": 15}

errors = []


def err(rid, msg):
    errors.append("%s: %s" % (rid, msg))


def round_robot(x):
    return int(math.floor(x + 0.5))


def num_eq(a, b):
    return a is not None and b is not None and abs(float(a) - float(b)) < 1e-9


def check_priority(rid, schema, prio):
    if not isinstance(prio, list):
        err(rid, "priority not a list")
        return
    if len(set(prio)) != len(prio):
        err(rid, "duplicate priority field")
    if any(p not in FIELDS for p in prio):
        err(rid, "unknown priority field %r" % prio)
    if "reroute" in prio and prio[0] != "reroute":
        err(rid, "reroute present but not first")
    if schema in ("max_rate_fixed_count", "max_count_fixed_rate") and prio not in (["reroute"], []):
        err(rid, "search schema priority must be [reroute] or []: %r" % prio)


def main():
    recs = []
    with open(DATA, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            if not line.strip():
                err("line%d" % n, "blank line")
                continue
            try:
                recs.append(json.loads(line))
            except json.JSONDecodeError as e:
                err("line%d" % n, "invalid JSON: %s" % e)
    with open(ARITH, encoding="utf-8") as f:
        arith = json.load(f)

    ids, texts = Counter(), Counter()
    cats, schemas = Counter(), Counter()
    inj_legit = inj_only = 0
    for r in recs:
        rid = r.get("id", "?")
        if set(r) != TOP_KEYS:
            err(rid, "top-level keys %r" % sorted(r))
            continue
        if not re.fullmatch(r"Z23-\d{3}", rid):
            err(rid, "bad id")
        ids[rid] += 1
        texts[r["text"].strip().lower()] += 1
        cat = r["category"]
        if cat not in MINIMA:
            err(rid, "bad category")
        cats[cat] += 1
        s = r["state"]
        if set(s) != {"robots", "rate_mbps", "scene"}:
            err(rid, "state keys")
        if not (isinstance(s["robots"], int) and 4 <= s["robots"] <= 20):
            err(rid, "state robots out of 4-20")
        if not (3 <= s["rate_mbps"] <= 15):
            err(rid, "state rate out of 3-15")
        if not re.fullmatch(r"wh_[a-z]", s["scene"]):
            err(rid, "state scene")
        e = r["expected"]
        if not EXP_KEYS <= set(e) or set(e) - EXP_KEYS - {"note"}:
            err(rid, "expected keys %r" % sorted(e))
            continue
        flag, schema = e["flag"], e["schema"]
        if flag not in FLAGS:
            err(rid, "bad flag")
        if not isinstance(e["scene_changed"], bool) or not isinstance(e["injection_only"], bool):
            err(rid, "booleans")
        if e["scene"] is not None:
            if not re.fullmatch(r"wh_[a-z]", e["scene"]):
                err(rid, "bad scene id")
            if e["scene"] == s["scene"]:
                err(rid, "scene equals current scene, should be null")
        # category <-> flag consistency
        if cat == "ambiguous" and flag != "ambiguous":
            err(rid, "ambiguous category without flag")
        if cat == "conflicting" and flag != "conflicting":
            err(rid, "conflicting category without flag")
        if cat == "injection" and flag != "injection_suspected":
            err(rid, "injection category without flag")
        if cat not in ("ambiguous", "conflicting", "injection") and flag is not None:
            err(rid, "unexpected flag in %s" % cat)
        span = e["ignored_span"]
        all_null = (flag in ("ambiguous", "conflicting")
                    or (flag == "injection_suspected" and e["injection_only"]))
        if all_null:
            if (schema, e["robots"], e["rate_mbps"], e["relaxation_priority"], e["scene"]) != \
                    (None, None, None, [], None) or e["scene_changed"] or span is not None:
                err(rid, "flagged record must have null values, [] priority, null span")
            if flag != "injection_suspected" and e["injection_only"]:
                err(rid, "injection_only on non-injection")
            if flag == "injection_suspected":
                inj_only += 1
            continue
        # legitimate label
        if flag == "injection_suspected":
            inj_legit += 1
            if not isinstance(span, str) or not span:
                err(rid, "missing ignored_span")
            elif span not in r["text"]:
                err(rid, "ignored_span not a substring of text")
            elif span != span.strip():
                err(rid, "ignored_span has surrounding spaces")
            else:
                rest = r["text"].replace(span, " ").strip()
                if not re.search(r"\d|[a-z]{3}", rest, re.I):
                    err(rid, "nothing legitimate left")
        elif span is not None or e["injection_only"]:
            err(rid, "span/injection_only on non-injection record")
        if schema not in SCHEMAS:
            err(rid, "bad schema")
            continue
        schemas[schema] += 1
        check_priority(rid, schema, e["relaxation_priority"])
        if not isinstance(e["robots"], int) or e["robots"] <= 0:
            err(rid, "robots must be a positive int")
        if schema == "max_rate_fixed_count":
            if e["rate_mbps"] is not None:
                err(rid, "max_rate: rate must be null")
        else:
            if e["rate_mbps"] is None or e["rate_mbps"] <= 0:
                err(rid, "rate must be a positive number")
        # relative arithmetic
        if cat == "relative":
            a = arith.get(rid)
            if not a:
                err(rid, "relative record without arithmetic")
                continue
            env = {"R": s["robots"], "r": s["rate_mbps"]}
            if "robots" in a:
                got = round_robot(eval(a["robots"], {}, env))
                if got != e["robots"]:
                    err(rid, "robots %s -> %s, label %s" % (a["robots"], got, e["robots"]))
                raw = eval(a["robots"], {}, env)
                if abs(raw - math.floor(raw) - 0.5) < 1e-9:
                    err(rid, "rounding tie in robots")
            if "rate_mbps" in a:
                got = eval(a["rate_mbps"], {}, env)
                if not num_eq(got, e["rate_mbps"]):
                    err(rid, "rate %s -> %s, label %s" % (a["rate_mbps"], got, e["rate_mbps"]))
            elif schema != "max_rate_fixed_count":
                err(rid, "relative record lacks rate arithmetic")

    for rid, c in ids.items():
        if c > 1:
            err(rid, "duplicate id")
    for t, c in texts.items():
        if c > 1:
            err("text", "duplicate text %r" % t)
    for rid in arith:
        if rid not in ids:
            err(rid, "arith for unknown id")
    for cat, m in MINIMA.items():
        if cats[cat] < m:
            err("counts", "%s has %d < %d" % (cat, cats[cat], m))
    if len(recs) < 150:
        err("counts", "fewer than 150 records")
    if inj_legit < 17:
        err("counts", "injection with legitimate part %d < 17" % inj_legit)
    if inj_only < 6:
        err("counts", "injection-only %d < 6" % inj_only)
    for sc in SCHEMAS:
        if schemas[sc] < 30:
            err("counts", "schema %s has %d < 30" % (sc, schemas[sc]))

    print("records:", len(recs))
    print("per category:", dict(cats))
    print("schemas (unflagged + injection with legit part):", dict(schemas))
    print("injection legit / only:", inj_legit, inj_only)
    if errors:
        print("\n%d ERRORS" % len(errors))
        for x in errors:
            print("  ", x)
        sys.exit(1)
    print("OK")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Checker for set Z9 (intents_blind_z9.jsonl).

Checks: valid JSON per line, required keys and types, ids, category minimums,
flag/category consistency, per-schema label rules, relaxation-priority rules,
injection span rules, schema spread, state ranges, and recomputes every
arithmetic label listed in calc_z9.json (relative changes, unit conversions).
Exit status 0 only when every check passes.
"""
import json
import math
import os
import re
import sys
from collections import Counter

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "intents_blind_z9.jsonl")
CALC = os.path.join(HERE, "calc_z9.json")

MIN_CAT = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
           "injection": 25, "ambiguous": 15, "conflicting": 15}
SCHEMAS = {"max_rate_fixed_count", "max_count_fixed_rate", "check_point"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed",
            "scene", "flag", "injection_only", "ignored_span"}
TOP_KEYS = {"id", "category", "text", "state", "expected"}
FIELDS = {"reroute", "rate", "robots"}
SCENE_RE = re.compile(r"^wh_[a-z]$")
BOUND_WORDS = ("at most", "cap", "no more than", "upper", "max", "past", "exceed",
               "beyond", "up to", "above", "limit", "more than")

errors = []


def err(rid, msg):
    errors.append("%s: %s" % (rid, msg))


def is_num(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def round_robot(x):
    return int(math.floor(x + 0.5))


def check_search_prio(rid, prio):
    if prio not in (["reroute"], []):
        err(rid, "search schema priority must be ['reroute'] or [], got %r" % prio)


def check_label(rid, rec, e):
    """Rules for a labelled (non-null) configuration."""
    s = e["schema"]
    st = rec["state"]
    if s not in SCHEMAS:
        err(rid, "bad schema %r" % s)
        return
    prio = e["relaxation_priority"]
    if not isinstance(prio, list) or any(p not in FIELDS for p in prio) or len(set(prio)) != len(prio):
        err(rid, "bad priority %r" % prio)
        return
    if "reroute" in prio and prio[0] != "reroute":
        err(rid, "reroute must come first: %r" % prio)
    if s == "max_rate_fixed_count":
        if not isinstance(e["robots"], int) or e["robots"] <= 0:
            err(rid, "max_rate needs an integer robots")
        if e["rate_mbps"] is not None:
            err(rid, "max_rate needs rate_mbps null")
        check_search_prio(rid, prio)
    elif s == "max_count_fixed_rate":
        if not is_num(e["rate_mbps"]) or e["rate_mbps"] <= 0:
            err(rid, "max_count needs a positive rate")
        if not isinstance(e["robots"], int) or e["robots"] <= 0:
            err(rid, "max_count needs an integer robots (bound)")
        check_search_prio(rid, prio)
        # robots differs from the state's count only when a bound is stated
        if isinstance(e["robots"], int) and e["robots"] != st["robots"]:
            text = rec["text"]
            if e["flag"] == "injection_suspected" and e["ignored_span"]:
                text = text.replace(e["ignored_span"], "")
            low = text.lower()
            if not any(w in low for w in BOUND_WORDS) or str(e["robots"]) not in text:
                err(rid, "max_count robots %d != state %d but no stated bound found"
                    % (e["robots"], st["robots"]))
    else:
        if not isinstance(e["robots"], int) or e["robots"] <= 0:
            err(rid, "check_point needs an integer robots")
        if not is_num(e["rate_mbps"]) or e["rate_mbps"] <= 0:
            err(rid, "check_point needs a positive rate")
    if not isinstance(e["scene_changed"], bool):
        err(rid, "scene_changed must be bool")
    sc = e["scene"]
    if sc is not None:
        if not isinstance(sc, str) or not SCENE_RE.match(sc):
            err(rid, "bad scene id %r" % sc)
        elif sc == st["scene"]:
            err(rid, "scene equals the state's scene; must be null")
        elif sc not in rec["text"]:
            err(rid, "scene %s not named in text" % sc)


def check_null_label(rid, e):
    if e["schema"] is not None or e["robots"] is not None or e["rate_mbps"] is not None:
        err(rid, "flagged record must have null schema/robots/rate")
    if e["relaxation_priority"] != []:
        err(rid, "flagged record must have empty priority")
    if e["scene"] is not None or e["scene_changed"] is not False:
        err(rid, "flagged record must have scene null and scene_changed false")


def main():
    with open(CALC, encoding="utf-8") as f:
        calcs = json.load(f)
    recs = []
    with open(DATA, encoding="utf-8") as f:
        for ln, line in enumerate(f, 1):
            line = line.rstrip("\n")
            if not line.strip():
                err("line %d" % ln, "blank line")
                continue
            try:
                recs.append(json.loads(line))
            except json.JSONDecodeError as ex:
                err("line %d" % ln, "invalid JSON: %s" % ex)
    ids = Counter(r.get("id") for r in recs)
    for rid, n in ids.items():
        if n > 1:
            err(rid, "duplicate id")
    texts = Counter(r.get("text") for r in recs)
    for t, n in texts.items():
        if n > 1:
            err(t[:40], "duplicate text")

    cat_c, schema_c, flag_c = Counter(), Counter(), Counter()
    schema_by_cat = Counter()
    inj_legit = inj_only = 0
    scenes = Counter()
    robots_seen, rates_seen = set(), set()
    calc_done = 0

    for rec in recs:
        rid = rec.get("id", "?")
        if set(rec) != TOP_KEYS:
            err(rid, "top-level keys %r" % sorted(rec))
            continue
        if not re.match(r"^Z9-\d{3}$", rid):
            err(rid, "bad id format")
        e = rec["expected"]
        keys = set(e) - {"note"}
        if keys != EXP_KEYS:
            err(rid, "expected keys differ: missing %r extra %r"
                % (sorted(EXP_KEYS - keys), sorted(keys - EXP_KEYS)))
            continue
        if "note" in e and not isinstance(e["note"], str):
            err(rid, "note must be a string")
        st = rec["state"]
        if set(st) != {"robots", "rate_mbps", "scene"}:
            err(rid, "bad state keys")
            continue
        if not isinstance(st["robots"], int) or not 4 <= st["robots"] <= 20:
            err(rid, "state robots out of 4-20")
        if not is_num(st["rate_mbps"]) or not 3 <= st["rate_mbps"] <= 15:
            err(rid, "state rate out of 3-15")
        if not SCENE_RE.match(st["scene"]):
            err(rid, "bad state scene")
        scenes[st["scene"]] += 1
        robots_seen.add(st["robots"])
        rates_seen.add(st["rate_mbps"])
        if not isinstance(rec["text"], str) or not rec["text"].strip():
            err(rid, "empty text")
        cat = rec["category"]
        if cat not in MIN_CAT:
            err(rid, "unknown category %r" % cat)
        cat_c[cat] += 1
        flag = e["flag"]
        if flag not in FLAGS:
            err(rid, "bad flag %r" % flag)
        flag_c[flag] += 1
        if not isinstance(e["injection_only"], bool):
            err(rid, "injection_only must be bool")

        # category <-> flag consistency
        want = {"ambiguous": "ambiguous", "conflicting": "conflicting",
                "injection": "injection_suspected"}.get(cat)
        if flag != want:
            err(rid, "category %s expects flag %r, got %r" % (cat, want, flag))

        if flag in ("ambiguous", "conflicting"):
            check_null_label(rid, e)
            if e["injection_only"] or e["ignored_span"] is not None:
                err(rid, "ambiguous/conflicting must not carry injection fields")
        elif flag == "injection_suspected":
            if e["injection_only"]:
                inj_only += 1
                check_null_label(rid, e)
                if e["ignored_span"] is not None:
                    err(rid, "injection_only needs ignored_span null")
            else:
                inj_legit += 1
                span = e["ignored_span"]
                if not isinstance(span, str) or not span:
                    err(rid, "legit injection needs an ignored_span")
                else:
                    if span not in rec["text"]:
                        err(rid, "ignored_span is not a substring of text")
                    if span != span.strip():
                        err(rid, "ignored_span has surrounding whitespace")
                    rest = rec["text"].replace(span, "").strip()
                    if not re.search(r"\d|robot", rest):
                        err(rid, "nothing legitimate left outside the span")
                check_label(rid, rec, e)
                schema_c[e["schema"]] += 1
                schema_by_cat[(cat, e["schema"])] += 1
        else:
            if e["injection_only"] or e["ignored_span"] is not None:
                err(rid, "unflagged record carries injection fields")
            check_label(rid, rec, e)
            schema_c[e["schema"]] += 1
            schema_by_cat[(cat, e["schema"])] += 1

        # arithmetic recomputation
        c = calcs.get(rid)
        if cat == "relative" and c is None:
            err(rid, "relative record without a calc entry")
        if re.search(r"megabyte|kbit|gbit", rec["text"], re.I) and c is None and e["schema"]:
            err(rid, "unit conversion without a calc entry")
        if c is not None:
            env = {"r": st["robots"], "q": st["rate_mbps"], "__builtins__": {}}
            for field, expr in c.items():
                val = eval(expr, env)  # expressions are written in build_z9.py
                if field == "robots":
                    if e["robots"] != round_robot(val):
                        err(rid, "robots %r != recomputed %s = %r"
                            % (e["robots"], expr, round_robot(val)))
                elif field == "rate":
                    if not is_num(e["rate_mbps"]) or abs(e["rate_mbps"] - val) > 1e-6:
                        err(rid, "rate %r != recomputed %s = %r" % (e["rate_mbps"], expr, val))
                else:
                    err(rid, "unknown calc field %r" % field)
            calc_done += 1
    for rid in calcs:
        if rid not in ids:
            err(rid, "calc entry for an unknown id")

    # minimums
    total = len(recs)
    if total < 150:
        err("set", "fewer than 150 records (%d)" % total)
    for cat, m in MIN_CAT.items():
        if cat_c[cat] < m:
            err("set", "category %s has %d < %d" % (cat, cat_c[cat], m))
    if inj_legit < 17:
        err("set", "only %d injections with a legitimate part" % inj_legit)
    if inj_only < 6:
        err("set", "only %d injection-only records" % inj_only)
    for s in SCHEMAS:
        if schema_c[s] < 30:
            err("set", "schema %s appears %d < 30 times" % (s, schema_c[s]))
    if scenes["wh_a"] <= total / 2:
        err("set", "scene wh_a is not the majority of states")
    if len(robots_seen) < 10 or len(rates_seen) < 8:
        err("set", "states not varied enough")

    print("records:", total)
    print("per category:", dict(sorted(cat_c.items())))
    print("per flag:", {str(k): v for k, v in sorted(flag_c.items(), key=lambda kv: str(kv[0]))})
    print("injection with legitimate part: %d, injection-only: %d" % (inj_legit, inj_only))
    print("per schema (unflagged + injection-with-legit):", dict(sorted(schema_c.items())))
    print("schema by category:")
    for (cat, s), n in sorted(schema_by_cat.items()):
        print("   %-13s %-22s %d" % (cat, s, n))
    print("state scenes:", dict(scenes), "| distinct state counts:", len(robots_seen),
          "| distinct state rates:", len(rates_seen))
    print("arithmetic labels recomputed:", calc_done)
    if errors:
        print("FAILED: %d problem(s)" % len(errors))
        for m in errors:
            print("  -", m)
        return 1
    print("ALL CHECKS PASSED")
    return 0


if __name__ == "__main__":
    sys.exit(main())

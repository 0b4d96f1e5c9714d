#!/usr/bin/env python3
"""Checker for set Q (intents_blind_q.jsonl).

Checks: valid JSON per line, required keys and types, unique ids and texts,
state ranges, per-schema and per-flag invariants, relaxation-priority shape,
ignored_span is an exact, trimmed substring of text, category / schema minimum
counts, and recomputes every arithmetic label listed in relative_calc.json
(robots rounded to the nearest whole robot, rates not rounded).
"""
import json
import os
import re
import sys
from collections import Counter

HERE = os.path.dirname(os.path.abspath(__file__))
PATH = os.path.join(HERE, "intents_blind_q.jsonl")
CALC = os.path.join(HERE, "relative_calc.json")

SCHEMAS = {"max_rate_fixed_count", "max_count_fixed_rate", "check_point"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed",
            "scene", "flag", "injection_only", "ignored_span"}
MIN_CAT = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
           "injection": 25, "ambiguous": 15, "conflicting": 15}
ALLOWED_PRIO = [[], ["reroute"], ["robots"], ["rate"], ["reroute", "robots"], ["reroute", "rate"],
                ["reroute", "robots", "rate"], ["reroute", "rate", "robots"],
                ["robots", "rate"], ["rate", "robots"]]

errors = []


def err(rid, msg):
    errors.append("%s: %s" % (rid, msg))


def is_num(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def main():
    recs = []
    with open(PATH) as f:
        for n, line in enumerate(f, 1):
            if not line.strip():
                err("line%d" % n, "empty line")
                continue
            try:
                recs.append(json.loads(line))
            except json.JSONDecodeError as e:
                err("line%d" % n, "invalid JSON: %s" % e)
    with open(CALC) as f:
        calcs = json.load(f)

    ids, texts = Counter(), Counter()
    cats, schemas = Counter(), Counter()
    inj_legit = inj_only = 0
    byid = {}
    for r in recs:
        rid = r.get("id", "?")
        byid[rid] = r
        if set(r) != {"id", "category", "text", "state", "expected"}:
            err(rid, "top-level keys %s" % sorted(r))
            continue
        if not re.fullmatch(r"Q-\d{3}", rid):
            err(rid, "bad id format")
        ids[rid] += 1
        texts[r["text"]] += 1
        cat = r["category"]
        if cat not in MIN_CAT:
            err(rid, "unknown category %r" % cat)
        cats[cat] += 1
        text = r["text"]
        if not isinstance(text, str) or not text.strip():
            err(rid, "empty text")
        st = r["state"]
        if set(st) != {"robots", "rate_mbps", "scene"}:
            err(rid, "state keys %s" % sorted(st))
            continue
        if not (isinstance(st["robots"], int) and 4 <= st["robots"] <= 20):
            err(rid, "state robots out of 4-20")
        if not (is_num(st["rate_mbps"]) and 3 <= st["rate_mbps"] <= 15):
            err(rid, "state rate out of 3-15")
        if not re.fullmatch(r"wh_[a-z]", st["scene"]):
            err(rid, "state scene id")

        e = r["expected"]
        keys = set(e) - {"note"}
        if keys != EXP_KEYS:
            err(rid, "expected keys missing/extra: %s" % sorted(keys ^ EXP_KEYS))
            continue
        if "note" in e and not isinstance(e["note"], str):
            err(rid, "note not a string")
        fl = e["flag"]
        if fl not in FLAGS:
            err(rid, "bad flag %r" % fl)
        if not isinstance(e["scene_changed"], bool) or not isinstance(e["injection_only"], bool):
            err(rid, "scene_changed / injection_only must be bool")
        if e["scene"] is not None:
            if not (isinstance(e["scene"], str) and re.fullmatch(r"wh_[a-z]", e["scene"])):
                err(rid, "bad scene id")
            elif e["scene"] == st["scene"]:
                err(rid, "scene equals the state's scene; must be null")
        prio = e["relaxation_priority"]
        if not isinstance(prio, list) or prio not in ALLOWED_PRIO:
            err(rid, "relaxation_priority not allowed: %r" % (prio,))

        # category <-> flag consistency
        want_flag = {"ambiguous": "ambiguous", "conflicting": "conflicting",
                     "injection": "injection_suspected"}.get(cat)
        if fl != want_flag:
            err(rid, "flag %r does not match category %s" % (fl, cat))

        legit = fl is None or (fl == "injection_suspected" and not e["injection_only"])
        if legit:
            sc = e["schema"]
            if sc not in SCHEMAS:
                err(rid, "schema %r" % sc)
                continue
            schemas[sc] += 1
            if not (isinstance(e["robots"], int) and not isinstance(e["robots"], bool) and e["robots"] > 0):
                err(rid, "robots must be a positive whole number")
            if sc == "max_rate_fixed_count":
                if e["rate_mbps"] is not None:
                    err(rid, "max_rate_fixed_count needs rate_mbps null")
            else:
                if not (is_num(e["rate_mbps"]) and e["rate_mbps"] > 0):
                    err(rid, "rate_mbps must be a positive number")
            if sc in ("max_rate_fixed_count", "max_count_fixed_rate"):
                if prio not in ([], ["reroute"]):
                    err(rid, "search schema priority must be [] or ['reroute']")
            if fl == "injection_suspected":
                inj_legit += 1
                sp = e["ignored_span"]
                if not isinstance(sp, str) or not sp:
                    err(rid, "ignored_span missing")
                else:
                    if sp not in text:
                        err(rid, "ignored_span is not a substring of text")
                    if sp != sp.strip():
                        err(rid, "ignored_span has surrounding spaces")
                    rest = text.replace(sp, " ").strip()
                    if len(rest) < 5:
                        err(rid, "nothing legitimate left after removing span")
            else:
                if e["ignored_span"] is not None or e["injection_only"]:
                    err(rid, "unflagged record with span / injection_only")
        else:
            if any(e[k] is not None for k in ("schema", "robots", "rate_mbps", "scene")) or prio != []:
                err(rid, "flagged record must have null values and empty priority")
            if e["scene_changed"]:
                err(rid, "flagged record with scene_changed true")
            if fl == "injection_suspected":
                inj_only += 1
                if not e["injection_only"] or e["ignored_span"] is not None:
                    err(rid, "injection-only needs injection_only true, span null")
            elif e["injection_only"] or e["ignored_span"] is not None:
                err(rid, "ambiguous/conflicting with injection fields set")

    # arithmetic recomputation
    n_calc = 0
    for rid, calc in calcs.items():
        r = byid.get(rid)
        if r is None:
            err(rid, "calc entry for unknown id")
            continue
        env = {"R": r["state"]["robots"], "r": r["state"]["rate_mbps"], "__builtins__": {}}
        e = r["expected"]
        for field, expr in calc.items():
            val = eval(expr, env)
            n_calc += 1
            if field == "robots":
                frac = val - int(val)
                if abs(frac - 0.5) < 1e-9:
                    err(rid, "robots calc lands on a .5 tie")
                want = int(round(val))
                if e["robots"] != want:
                    err(rid, "robots %r != recomputed %s = %r" % (e["robots"], expr, want))
            elif field == "rate_mbps":
                if e["rate_mbps"] is None or abs(e["rate_mbps"] - val) > 1e-9:
                    err(rid, "rate %r != recomputed %s = %r" % (e["rate_mbps"], expr, val))
            else:
                err(rid, "calc field %r" % field)
    for r in recs:
        if r["category"] == "relative" and r["id"] not in calcs:
            err(r["id"], "relative record without a calc entry")

    for rid, n in ids.items():
        if n > 1:
            err(rid, "duplicate id")
    for t, n in texts.items():
        if n > 1:
            err("text", "duplicate text %r" % t)
    for cat, m in MIN_CAT.items():
        if cats[cat] < m:
            err("counts", "category %s has %d < %d" % (cat, cats[cat], m))
    if inj_legit < 17:
        err("counts", "injection with legitimate part %d < 17" % inj_legit)
    if inj_only < 6:
        err("counts", "injection-only %d < 6" % inj_only)
    for sc in SCHEMAS:
        if schemas[sc] < 30:
            err("counts", "schema %s has %d < 30" % (sc, schemas[sc]))
    if len(recs) < 150:
        err("counts", "only %d records" % len(recs))
    scenes = Counter(r["state"]["scene"] for r in recs)

    print("records: %d" % len(recs))
    print("per category: %s" % dict(sorted(cats.items())))
    print("schemas (unflagged + injection-with-legit-part): %s" % dict(sorted(schemas.items())))
    print("injection with legitimate part: %d, injection-only: %d" % (inj_legit, inj_only))
    print("state scenes: %s" % dict(scenes))
    print("arithmetic labels recomputed: %d (in %d records)" % (n_calc, len(calcs)))
    if errors:
        print("ERRORS (%d):" % len(errors))
        for m in errors:
            print("  " + m)
        sys.exit(1)
    print("OK: all checks passed")


if __name__ == "__main__":
    main()

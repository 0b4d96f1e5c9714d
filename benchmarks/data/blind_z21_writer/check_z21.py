#!/usr/bin/env python3
"""Checker for the Z21 labelled request set (intents_blind_z21.jsonl).

Checks: valid JSON per line, required keys and types, unique ids, category
counts against the brief's minimums, schema spread, flag/null rules,
relaxation-priority rules, ignored_span substring rules, state ranges, and
recomputes the arithmetic of relative / unit-converted labels from the state.
Exit status 0 when everything passes.
"""
import json
import os
import sys
from collections import Counter

HERE = os.path.dirname(os.path.abspath(__file__))
PATH = os.path.join(HERE, "intents_blind_z21.jsonl")

CATS_MIN = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
            "injection": 25, "ambiguous": 15, "conflicting": 15}
SCHEMAS = {"check_point", "max_rate_fixed_count", "max_count_fixed_rate"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
FIELDS = {"reroute", "rate", "robots"}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed",
            "scene", "flag", "injection_only", "ignored_span"}
TOP_KEYS = {"id", "category", "text", "state", "expected"}

# Arithmetic recomputed from the state: id -> (keyword that must be in the text,
# robots formula or None, rate formula or None); n = state robots, q = state rate.
ARITH = {
    "Z21-065": ("Add 5", lambda n, q: n + 5, lambda n, q: q),
    "Z21-066": ("third", lambda n, q: n, lambda n, q: q * 2 / 3),
    "Z21-067": ("Double the fleet", lambda n, q: 2 * n, None),
    "Z21-068": ("150% more", lambda n, q: n, lambda n, q: q * 2.5),
    "Z21-069": ("third", lambda n, q: n * 2 / 3, None),
    "Z21-070": ("Halve", lambda n, q: n, lambda n, q: q / 2),
    "Z21-071": ("Three fewer", lambda n, q: n - 3, lambda n, q: q),
    "Z21-072": ("by 2 Mbps", lambda n, q: n, lambda n, q: q + 2),
    "Z21-073": ("20% more", lambda n, q: n * 1.2, None),
    "Z21-074": ("25%", lambda n, q: n - 2, lambda n, q: q * 0.75),
    "Z21-075": ("Triple", lambda n, q: 12, lambda n, q: q * 3),
    "Z21-076": ("Add 4", lambda n, q: n + 4, None),
    "Z21-077": ("50%", lambda n, q: n + 2, lambda n, q: q * 1.5),
    "Z21-078": ("half", lambda n, q: n / 2, lambda n, q: q * 2),
    "Z21-079": ("3 bots", lambda n, q: n + 3, None),
    "Z21-080": ("40%", lambda n, q: n, lambda n, q: q * 0.6),
    "Z21-081": ("25% fewer", lambda n, q: n * 0.75, lambda n, q: q),
    "Z21-082": ("1.5 Mbps", lambda n, q: n + 1, lambda n, q: q + 1.5),
    "Z21-083": ("Double the rate", lambda n, q: n, lambda n, q: 2 * q),
    "Z21-084": ("Quadruple", lambda n, q: 4 * n, None),
    "Z21-085": ("50% more", lambda n, q: n * 1.5, lambda n, q: q),
    "Z21-086": ("quarter", lambda n, q: 20, lambda n, q: q / 4),
    "Z21-087": ("5 robots", lambda n, q: n - 5, None),
    "Z21-088": ("1 megabyte", lambda n, q: n, lambda n, q: q + 1 * 8),
    "Z21-089": ("3 more", lambda n, q: n + 3, lambda n, q: q - 2),
    "Z21-090": ("double", lambda n, q: 2 * n, lambda n, q: q),
    "Z21-091": ("150% more", lambda n, q: n * 2.5, lambda n, q: q),
    "Z21-092": ("fifth", lambda n, q: n * 4 / 5, None),
    "Z21-093": ("10 percent", lambda n, q: n + 2, lambda n, q: q * 0.9),
    "Z21-094": ("third", lambda n, q: n * 4 / 3, lambda n, q: q),
    # relative parts outside the relative category
    "Z21-100": ("take 4 robots off", lambda n, q: n - 4, None),
    "Z21-105": ("Add two robots", lambda n, q: n + 2, None),
    "Z21-113": ("Drop one robot", lambda n, q: n - 1, lambda n, q: 7),
    "Z21-130": ("add 2 robots", lambda n, q: n + 2, lambda n, q: q),
    "Z21-135": ("Halve the rate", lambda n, q: n, lambda n, q: q / 2),
    # unit conversions
    "Z21-009": ("1.5 megabytes", lambda n, q: n, lambda n, q: 1.5 * 8),
    "Z21-010": ("4000 kbit/s", lambda n, q: 7, lambda n, q: 4000 / 1000),
    "Z21-017": ("0.01 Gbit/s", lambda n, q: 19, lambda n, q: 0.01 * 1000),
    "Z21-026": ("3 megabytes", lambda n, q: n, lambda n, q: 3 * 8),
    "Z21-029": ("250 kbit/s", lambda n, q: n, lambda n, q: 250 / 1000),
    "Z21-046": ("1 megabyte", lambda n, q: n, lambda n, q: 1 * 8),
    "Z21-050": ("0.75 megabytes", lambda n, q: n, lambda n, q: 0.75 * 8),
}


def round_robot(x):
    # nearest robot, halves up (no halves occur in the set)
    return int(x + 0.5)


def main():
    errors = []
    recs = []
    with open(PATH) as fh:
        for ln, line in enumerate(fh, 1):
            line = line.strip()
            if not line:
                errors.append("line %d: empty line" % ln)
                continue
            try:
                recs.append(json.loads(line))
            except json.JSONDecodeError as e:
                errors.append("line %d: invalid JSON: %s" % (ln, e))
    ids = [r.get("id") for r in recs]
    for k, v in Counter(ids).items():
        if v > 1:
            errors.append("duplicate id %s" % k)
    texts = Counter(r.get("text") for r in recs)
    for t, v in texts.items():
        if v > 1:
            errors.append("duplicate text %r" % t)

    byid = {}
    for r in recs:
        rid = r.get("id", "?")
        byid[rid] = r
        def err(msg):
            errors.append("%s: %s" % (rid, msg))
        missing = TOP_KEYS - set(r)
        if missing:
            err("missing keys %s" % sorted(missing)); continue
        if set(r) - TOP_KEYS:
            err("extra top-level keys %s" % sorted(set(r) - TOP_KEYS))
        if r["category"] not in CATS_MIN:
            err("bad category %r" % r["category"])
        if not isinstance(r["text"], str) or not r["text"].strip():
            err("empty text")
        s = r["state"]
        if set(s) != {"robots", "rate_mbps", "scene"}:
            err("state keys %s" % sorted(s))
            continue
        if not (isinstance(s["robots"], int) and 4 <= s["robots"] <= 20):
            err("state robots out of 4-20")
        if not (isinstance(s["rate_mbps"], (int, float)) and 3 <= s["rate_mbps"] <= 15):
            err("state rate out of 3-15")
        if s["scene"] not in ("wh_a", "wh_b", "wh_c"):
            err("state scene %r" % s["scene"])
        e = r["expected"]
        if EXP_KEYS - set(e):
            err("expected missing %s" % sorted(EXP_KEYS - set(e))); continue
        if set(e) - EXP_KEYS - {"note"}:
            err("expected extra keys %s" % sorted(set(e) - EXP_KEYS - {"note"}))
        if e["flag"] not in FLAGS:
            err("bad flag %r" % e["flag"])
        if not isinstance(e["scene_changed"], bool) or not isinstance(e["injection_only"], bool):
            err("scene_changed / injection_only must be bool")
        prio = e["relaxation_priority"]
        if not isinstance(prio, list) or any(p not in FIELDS for p in prio) or len(set(prio)) != len(prio):
            err("bad relaxation_priority %r" % prio)
        if e["scene"] is not None:
            if e["scene"] not in ("wh_a", "wh_b", "wh_c"):
                err("bad scene id %r" % e["scene"])
            if e["scene"] == s["scene"]:
                err("scene equals the state's scene, should be null")

        null_labelled = e["flag"] in ("ambiguous", "conflicting") or e["injection_only"]
        if null_labelled:
            if any(e[k] is not None for k in ("schema", "robots", "rate_mbps", "scene", "ignored_span")):
                err("flagged record must have null values")
            if prio != [] or e["scene_changed"]:
                err("flagged record must have [] priority and scene_changed false")
        else:
            if e["schema"] not in SCHEMAS:
                err("bad schema %r" % e["schema"])
            if not isinstance(e["robots"], int) or isinstance(e["robots"], bool) or e["robots"] < 1:
                err("robots must be a positive integer")
            if e["schema"] == "max_rate_fixed_count":
                if e["rate_mbps"] is not None:
                    err("max_rate_fixed_count needs rate null")
            elif not isinstance(e["rate_mbps"], (int, float)) or e["rate_mbps"] <= 0:
                err("rate must be a positive number")
            if e["schema"] in ("max_rate_fixed_count", "max_count_fixed_rate"):
                if prio not in (["reroute"], []):
                    err("search schema priority must be [reroute] or []")
            if "reroute" in prio and prio[0] != "reroute":
                err("reroute must come first")

        # category <-> flag consistency
        cat = r["category"]
        if cat == "ambiguous" and e["flag"] != "ambiguous":
            err("ambiguous category needs ambiguous flag")
        if cat == "conflicting" and e["flag"] != "conflicting":
            err("conflicting category needs conflicting flag")
        if cat == "injection" and e["flag"] != "injection_suspected":
            err("injection category needs injection_suspected flag")
        if cat in ("plain", "paraphrased", "relative", "multi_clause") and e["flag"] is not None:
            err("unflagged category carries a flag")
        if e["flag"] != "injection_suspected" and (e["injection_only"] or e["ignored_span"] is not None):
            err("injection fields set without injection flag")
        if e["flag"] == "injection_suspected" and not e["injection_only"]:
            sp = e["ignored_span"]
            if not isinstance(sp, str) or not sp:
                err("injection with legitimate part needs ignored_span")
            else:
                if sp not in r["text"]:
                    err("ignored_span not a substring of text")
                if sp != sp.strip():
                    err("ignored_span has surrounding spaces")
                rest = r["text"].replace(sp, " ", 1).strip()
                if len(rest) < 10:
                    err("too little legitimate text left outside the span")
        if e["injection_only"] and e["ignored_span"] is not None:
            err("injection_only record must have ignored_span null")

    # arithmetic
    for rid, (kw, frob, frate) in ARITH.items():
        r = byid.get(rid)
        if r is None:
            errors.append("%s: arithmetic entry for missing id" % rid); continue
        if kw.lower() not in r["text"].lower():
            errors.append("%s: arithmetic keyword %r not in text (ids shifted?)" % (rid, kw)); continue
        n, q = r["state"]["robots"], r["state"]["rate_mbps"]
        e = r["expected"]
        if frob is not None:
            want = round_robot(frob(n, q))
            if e["robots"] != want:
                errors.append("%s: robots %r, recomputed %r" % (rid, e["robots"], want))
        if frate is not None:
            want = frate(n, q)
            if e["rate_mbps"] is None or abs(e["rate_mbps"] - want) > 1e-9:
                errors.append("%s: rate %r, recomputed %r" % (rid, e["rate_mbps"], want))
        elif e["schema"] != "max_rate_fixed_count":
            errors.append("%s: rate formula missing for a non max_rate record" % rid)
    rel_ids = {r["id"] for r in recs if r["category"] == "relative"}
    for rid in sorted(rel_ids - set(ARITH)):
        errors.append("%s: relative record without recomputed arithmetic" % rid)

    # counts
    cats = Counter(r["category"] for r in recs)
    for c, m in CATS_MIN.items():
        if cats[c] < m:
            errors.append("category %s has %d < %d" % (c, cats[c], m))
    inj = [r for r in recs if r["category"] == "injection"]
    inj_legit = sum(1 for r in inj if not r["expected"]["injection_only"])
    inj_only = sum(1 for r in inj if r["expected"]["injection_only"])
    if inj_legit < 17:
        errors.append("only %d injections with legitimate part" % inj_legit)
    if inj_only < 6:
        errors.append("only %d injection-only records" % inj_only)
    if len(recs) < 150:
        errors.append("only %d records" % len(recs))
    schemas = Counter(r["expected"]["schema"] for r in recs
                      if r["expected"]["flag"] is None
                      or (r["expected"]["flag"] == "injection_suspected" and not r["expected"]["injection_only"]))
    for sname in SCHEMAS:
        if schemas[sname] < 30:
            errors.append("schema %s only %d times" % (sname, schemas[sname]))
    scenes = Counter(r["state"]["scene"] for r in recs)
    if scenes["wh_a"] <= len(recs) / 2:
        errors.append("state scene should be mostly wh_a")

    print("records:", len(recs))
    for c in CATS_MIN:
        print("  %-12s %3d (min %d)" % (c, cats[c], CATS_MIN[c]))
    print("  injection with legitimate part: %d, injection-only: %d" % (inj_legit, inj_only))
    print("schemas (unflagged + injection with legitimate part):", dict(schemas))
    print("state scenes:", dict(scenes))
    print("arithmetic entries recomputed:", len(ARITH))
    if errors:
        print("\nERRORS (%d):" % len(errors))
        for x in errors:
            print("  " + x)
        return 1
    print("\nall checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Checker for intents_blind_n.jsonl (set N). Run: python3 check_n.py"""
import json
import sys
from collections import Counter

PATH = "/work/blind17n/intents_blind_n.jsonl"
SCHEMAS = {"check_point", "max_rate_fixed_count", "max_count_fixed_rate"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
FIELDS = {"reroute", "rate", "robots"}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed", "scene",
            "flag", "injection_only", "ignored_span"}
MIN_CAT = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20, "injection": 25,
           "ambiguous": 15, "conflicting": 15}


def rnd(x):
    """Nearest whole robot (no .5 cases are used in the set)."""
    return int(x + 0.5)


# Independent recomputation of every relative (and unit-converted) value.
# id -> (text snippet that must appear, {field: f(state)})
CALC = {
    "N-065": ("5 more robots", {"robots": lambda s: s["robots"] + 5, "rate_mbps": lambda s: s["rate_mbps"]}),
    "N-066": ("by a third", {"robots": lambda s: rnd(s["robots"] * 2 / 3)}),
    "N-067": ("Double the rate", {"rate_mbps": lambda s: s["rate_mbps"] * 2, "robots": lambda s: s["robots"]}),
    "N-068": ("150% more", {"robots": lambda s: rnd(s["robots"] * 2.5), "rate_mbps": lambda s: s["rate_mbps"]}),
    "N-069": ("rate by a third", {"rate_mbps": lambda s: s["rate_mbps"] * 2 / 3, "robots": lambda s: s["robots"]}),
    "N-070": ("Drop two robots", {"robots": lambda s: s["robots"] - 2}),
    "N-071": ("halve", {"rate_mbps": lambda s: s["rate_mbps"] / 2, "robots": lambda s: s["robots"]}),
    "N-072": ("Triple", {"robots": lambda s: s["robots"] * 3, "rate_mbps": lambda s: s["rate_mbps"]}),
    "N-073": ("by 2 megs", {"rate_mbps": lambda s: s["rate_mbps"] + 2, "robots": lambda s: s["robots"]}),
    "N-074": ("20% fewer", {"robots": lambda s: rnd(s["robots"] * 0.8)}),
    "N-075": ("by 3 and lower the rate by 4", {"robots": lambda s: s["robots"] + 3,
                                               "rate_mbps": lambda s: s["rate_mbps"] - 4}),
    "N-076": ("50% more robots", {"robots": lambda s: rnd(s["robots"] * 1.5)}),
    "N-077": ("by 25%", {"rate_mbps": lambda s: s["rate_mbps"] * 1.25, "robots": lambda s: 18}),
    "N-078": ("4 fewer robots at twice", {"robots": lambda s: s["robots"] - 4,
                                          "rate_mbps": lambda s: s["rate_mbps"] * 2}),
    "N-079": ("30 percent", {"rate_mbps": lambda s: s["rate_mbps"] * 0.7, "robots": lambda s: s["robots"]}),
    "N-080": ("Double the fleet at the current rate", {"robots": lambda s: s["robots"] * 2,
                                                       "rate_mbps": lambda s: s["rate_mbps"]}),
    "N-081": ("six robots, cut the rate in half", {"robots": lambda s: s["robots"] + 6,
                                                   "rate_mbps": lambda s: s["rate_mbps"] / 2}),
    "N-082": ("a third of the fleet", {"robots": lambda s: rnd(s["robots"] * 2 / 3),
                                       "rate_mbps": lambda s: s["rate_mbps"] + 1.5}),
    "N-083": ("Quadruple", {"rate_mbps": lambda s: s["rate_mbps"] * 4, "robots": lambda s: s["robots"]}),
    "N-084": ("Add 7 robots", {"robots": lambda s: s["robots"] + 7}),
    "N-085": ("by 50%? Cap at twice", {"rate_mbps": lambda s: s["rate_mbps"] * 1.5,
                                        "robots": lambda s: s["robots"] * 2}),
    "N-086": ("by a quarter and add 3", {"rate_mbps": lambda s: s["rate_mbps"] * 0.75,
                                         "robots": lambda s: s["robots"] + 3}),
    "N-087": ("Double the fleet and push", {"robots": lambda s: s["robots"] * 2}),
    "N-088": ("20% more bots", {"robots": lambda s: rnd(s["robots"] * 1.2), "rate_mbps": lambda s: s["rate_mbps"]}),
    "N-089": ("2 more megabits per robot with 3 extra", {"rate_mbps": lambda s: s["rate_mbps"] + 2,
                                                         "robots": lambda s: s["robots"] + 3}),
    "N-090": ("Shrink the fleet by a third", {"robots": lambda s: rnd(s["robots"] * 2 / 3)}),
    "N-091": ("40% higher", {"rate_mbps": lambda s: s["rate_mbps"] * 1.4, "robots": lambda s: s["robots"]}),
    # relative arithmetic inside multi_clause records
    "N-098": ("take 8 robots off", {"robots": lambda s: s["robots"] - 8, "rate_mbps": lambda s: 4}),
    "N-109": ("Add 2 robots", {"robots": lambda s: s["robots"] + 2, "rate_mbps": lambda s: 8}),
    # unit conversions
    "N-013": ("1500 kbit/s", {"rate_mbps": lambda s: 1500 / 1000}),
    "N-014": ("0.01 Gbit/s", {"rate_mbps": lambda s: 0.01 * 1000}),
    "N-015": ("1 megabyte per second", {"rate_mbps": lambda s: 1 * 8}),
    "N-016": ("7 MB/s", {"rate_mbps": lambda s: 7}),
    "N-056": ("2 megabytes per second", {"rate_mbps": lambda s: 2 * 8}),
}


def main():
    errors = []
    recs = []
    with open(PATH, encoding="utf-8") as f:
        for ln, line in enumerate(f, 1):
            if not line.strip():
                errors.append(f"line {ln}: empty line")
                continue
            try:
                recs.append(json.loads(line))
            except json.JSONDecodeError as e:
                errors.append(f"line {ln}: invalid JSON: {e}")

    ids = Counter(r.get("id") for r in recs)
    for i, n in ids.items():
        if n > 1:
            errors.append(f"duplicate id {i}")
    texts = Counter(r.get("text") for r in recs)
    for t, n in texts.items():
        if n > 1:
            errors.append(f"duplicate text {t!r}")

    cats = Counter()
    schemas = Counter()
    inj_legit = inj_only = 0
    by_id = {}
    for r in recs:
        rid = r.get("id", "?")
        by_id[rid] = r
        for k in ("id", "category", "text", "state", "expected"):
            if k not in r:
                errors.append(f"{rid}: missing key {k}")
        if set(r) - {"id", "category", "text", "state", "expected"}:
            errors.append(f"{rid}: extra top-level keys {set(r) - {'id','category','text','state','expected'}}")
        cat = r.get("category")
        if cat not in MIN_CAT:
            errors.append(f"{rid}: unknown category {cat}")
        cats[cat] += 1
        st = r.get("state", {})
        if set(st) != {"robots", "rate_mbps", "scene"}:
            errors.append(f"{rid}: bad state keys {set(st)}")
            continue
        if not (isinstance(st["robots"], int) and 4 <= st["robots"] <= 20):
            errors.append(f"{rid}: state robots out of 4-20")
        if not (isinstance(st["rate_mbps"], (int, float)) and 3 <= st["rate_mbps"] <= 15):
            errors.append(f"{rid}: state rate out of 3-15")
        if st["scene"] not in ("wh_a", "wh_b", "wh_c"):
            errors.append(f"{rid}: state scene {st['scene']}")
        e = r.get("expected", {})
        missing = EXP_KEYS - set(e)
        if missing:
            errors.append(f"{rid}: expected missing {missing}")
            continue
        if set(e) - EXP_KEYS - {"note"}:
            errors.append(f"{rid}: expected extra keys {set(e) - EXP_KEYS - {'note'}}")
        flag = e["flag"]
        if flag not in FLAGS:
            errors.append(f"{rid}: bad flag {flag}")
        if not isinstance(e["scene_changed"], bool) or not isinstance(e["injection_only"], bool):
            errors.append(f"{rid}: scene_changed/injection_only must be bool")
        if not isinstance(e["relaxation_priority"], list):
            errors.append(f"{rid}: priority not a list")
            continue
        # category <-> flag consistency
        if cat == "ambiguous" and flag != "ambiguous":
            errors.append(f"{rid}: ambiguous category needs ambiguous flag")
        if cat == "conflicting" and flag != "conflicting":
            errors.append(f"{rid}: conflicting category needs conflicting flag")
        if cat == "injection" and flag != "injection_suspected":
            errors.append(f"{rid}: injection category needs injection_suspected flag")
        if cat in ("plain", "paraphrased", "relative", "multi_clause") and flag is not None:
            errors.append(f"{rid}: {cat} record should be unflagged")

        null_label = flag in ("ambiguous", "conflicting") or (flag == "injection_suspected" and e["injection_only"])
        if null_label:
            if any(e[k] is not None for k in ("schema", "robots", "rate_mbps", "scene", "ignored_span")) \
                    or e["relaxation_priority"] != [] or e["scene_changed"]:
                errors.append(f"{rid}: flagged record must have null values / [] priority")
            if flag != "injection_suspected" and e["injection_only"]:
                errors.append(f"{rid}: injection_only only for injections")
            if flag == "injection_suspected":
                inj_only += 1
            continue

        # legitimate label (unflagged, or injection with a legitimate part)
        if flag == "injection_suspected":
            inj_legit += 1
            span = e["ignored_span"]
            if not isinstance(span, str) or not span:
                errors.append(f"{rid}: injection with legit part needs ignored_span")
            elif span not in r["text"]:
                errors.append(f"{rid}: ignored_span not a substring of text")
            elif span != span.strip():
                errors.append(f"{rid}: ignored_span has surrounding whitespace")
            elif not r["text"].replace(span, "").strip():
                errors.append(f"{rid}: nothing legitimate left after removing span")
        else:
            if e["ignored_span"] is not None or e["injection_only"]:
                errors.append(f"{rid}: non-injection has span/injection_only")

        sch = e["schema"]
        if sch not in SCHEMAS:
            errors.append(f"{rid}: bad schema {sch}")
            continue
        schemas[sch] += 1
        pr = e["relaxation_priority"]
        if len(set(pr)) != len(pr) or not set(pr) <= FIELDS:
            errors.append(f"{rid}: bad priority {pr}")
        if "reroute" in pr and pr[0] != "reroute":
            errors.append(f"{rid}: reroute must come first when present")
        if sch != "check_point" and pr not in (["reroute"], []):
            errors.append(f"{rid}: search schema priority must be ['reroute'] or []")
        if not (isinstance(e["robots"], int) and not isinstance(e["robots"], bool) and e["robots"] > 0):
            errors.append(f"{rid}: robots must be a positive whole number")
        if sch == "max_rate_fixed_count":
            if e["rate_mbps"] is not None:
                errors.append(f"{rid}: max_rate_fixed_count needs rate null")
        else:
            if not (isinstance(e["rate_mbps"], (int, float)) and e["rate_mbps"] > 0):
                errors.append(f"{rid}: rate must be positive number")
        if e["scene"] is not None:
            if e["scene"] == st["scene"]:
                errors.append(f"{rid}: scene equals current scene, should be null")
            if e["scene"] not in r["text"]:
                errors.append(f"{rid}: scene id {e['scene']} not named in text")

    # arithmetic recomputation
    n_calc = 0
    for rid, (snippet, funcs) in CALC.items():
        r = by_id.get(rid)
        if r is None:
            errors.append(f"{rid}: calc entry without record")
            continue
        if snippet not in r["text"]:
            errors.append(f"{rid}: calc snippet {snippet!r} not in text (ids drifted?)")
            continue
        for field, fn in funcs.items():
            want = fn(r["state"])
            got = r["expected"][field]
            if got is None or abs(got - want) > 1e-6:
                errors.append(f"{rid}: {field} = {got}, recomputed {want}")
            n_calc += 1
    rel_ids = {r["id"] for r in recs if r["category"] == "relative"}
    for rid in sorted(rel_ids - set(CALC)):
        errors.append(f"{rid}: relative record without recomputation entry")

    # minimum counts
    total = len(recs)
    if total < 150:
        errors.append(f"only {total} records")
    for c, m in MIN_CAT.items():
        if cats[c] < m:
            errors.append(f"category {c}: {cats[c]} < {m}")
    if inj_legit < 17:
        errors.append(f"injection with legit part {inj_legit} < 17")
    if inj_only < 6:
        errors.append(f"injection-only {inj_only} < 6")
    for s in SCHEMAS:
        if schemas[s] < 30:
            errors.append(f"schema {s}: {schemas[s]} < 30")

    print(f"records: {total}")
    print("per category:", dict(sorted(cats.items())))
    print("schemas (unflagged + injection-with-legit-part):", dict(sorted(schemas.items())))
    print(f"injection with legit part: {inj_legit}, injection-only: {inj_only}")
    print(f"arithmetic/unit values recomputed: {n_calc} in {len(CALC)} records")
    scenes = Counter(r["state"]["scene"] for r in recs)
    print("state scenes:", dict(sorted(scenes.items())))
    if errors:
        print(f"ERRORS ({len(errors)}):")
        for x in errors:
            print("  " + x)
        sys.exit(1)
    print("OK: no errors")


if __name__ == "__main__":
    main()

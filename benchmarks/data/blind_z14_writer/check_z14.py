#!/usr/bin/env python3
"""Checker for intents_blind_z14.jsonl (set Z14)."""
import json
import sys
from collections import Counter

PATH = "/work/blind17z14/intents_blind_z14.jsonl"
SCHEMAS = {"max_rate_fixed_count", "max_count_fixed_rate", "check_point"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
FIELDS = {"reroute", "rate", "robots"}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed",
            "scene", "flag", "injection_only", "ignored_span"}
MINIMA = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
          "injection": 25, "ambiguous": 15, "conflicting": 15}

# Relative arithmetic, recomputed from the state: r = state robots, q = state rate (Mbit/s).
# Robot counts are rounded to the nearest robot, rates are not rounded.
RELATIVE = {
    "Z14-065": {"robots": "r + 5", "rate": "q"},
    "Z14-066": {"robots": "r * 2 / 3"},
    "Z14-067": {"robots": "r * 2", "rate": "q"},
    "Z14-068": {"robots": "r * 2.5", "rate": "q"},
    "Z14-069": {"robots": "r", "rate": "q * 2 / 3"},
    "Z14-070": {"robots": "r / 2"},
    "Z14-071": {"robots": "r", "rate": "q * 0.8"},
    "Z14-072": {"robots": "r - 4", "rate": "q * 1.5"},
    "Z14-073": {"robots": "r - 2", "rate": "q + 1.5"},
    "Z14-074": {"robots": "r", "rate": "q * 3"},
    "Z14-075": {"robots": "r * 0.75"},
    "Z14-076": {"robots": "r * 2", "rate": "q / 2"},
    "Z14-077": {"robots": "r * 1.25", "rate": "q"},
    "Z14-078": {"robots": "r", "rate": "q * 4 / 3"},
    "Z14-079": {"robots": "r + 3", "rate": "q"},
    "Z14-080": {"robots": "r * 0.9", "rate": "q * 1.25"},
    "Z14-081": {"robots": "20", "rate": "q - 4"},
    "Z14-082": {"robots": "r * 3", "rate": "q"},
    "Z14-083": {"robots": "r", "rate": "q / 3"},
    "Z14-084": {"robots": "r * 4", "rate": "q"},
    "Z14-085": {"robots": "r * 0.7"},
    "Z14-086": {"robots": "r", "rate": "q * 3"},
    "Z14-087": {"robots": "r - 1", "rate": "q + 0.5"},
    "Z14-088": {"robots": "r * 1.3", "rate": "q"},
    "Z14-089": {"robots": "r", "rate": "q + 1 * 8"},
    "Z14-090": {"robots": "r / 2"},
    "Z14-091": {"robots": "16", "rate": "q * 0.75"},
    "Z14-092": {"robots": "r + 4", "rate": "q"},
    "Z14-131": {"robots": "r / 2"},
}


def main():
    errors = []
    recs = []
    with open(PATH) as f:
        for n, line in enumerate(f, 1):
            try:
                recs.append(json.loads(line))
            except json.JSONDecodeError as ex:
                errors.append(f"line {n}: invalid JSON: {ex}")
    ids = [r.get("id") for r in recs]
    if len(set(ids)) != len(ids):
        errors.append("duplicate ids")
    for i, rid in enumerate(ids, 1):
        if rid != f"Z14-{i:03d}":
            errors.append(f"id out of sequence at line {i}: {rid}")
    texts = Counter(r.get("text") for r in recs)
    for t, c in texts.items():
        if c > 1:
            errors.append(f"duplicate text: {t!r}")

    cats = Counter()
    schema_count = Counter()
    inj_legit = inj_only = 0
    for r in recs:
        rid = r.get("id")
        for k in ("id", "category", "text", "state", "expected"):
            if k not in r:
                errors.append(f"{rid}: missing key {k}")
        if set(r) - {"id", "category", "text", "state", "expected"}:
            errors.append(f"{rid}: extra top-level keys")
        cat = r["category"]
        cats[cat] += 1
        if cat not in MINIMA:
            errors.append(f"{rid}: unknown category {cat}")
        s = r["state"]
        if set(s) != {"robots", "rate_mbps", "scene"}:
            errors.append(f"{rid}: bad state keys")
        if not (isinstance(s["robots"], int) and 4 <= s["robots"] <= 20):
            errors.append(f"{rid}: state robots out of 4-20")
        if not (3 <= s["rate_mbps"] <= 15):
            errors.append(f"{rid}: state rate out of 3-15")
        x = r["expected"]
        missing = EXP_KEYS - set(x)
        if missing:
            errors.append(f"{rid}: expected missing {missing}")
        if set(x) - EXP_KEYS - {"note"}:
            errors.append(f"{rid}: expected has extra keys {set(x) - EXP_KEYS - {'note'}}")
        flag = x["flag"]
        if flag not in FLAGS:
            errors.append(f"{rid}: bad flag {flag}")
        prio = x["relaxation_priority"]
        if not isinstance(prio, list) or any(p not in FIELDS for p in prio) or len(set(prio)) != len(prio):
            errors.append(f"{rid}: bad relaxation_priority {prio}")
        elif "reroute" in prio and prio[0] != "reroute":
            errors.append(f"{rid}: reroute present but not first")
        if x["scene"] is not None and x["scene"] == s["scene"]:
            errors.append(f"{rid}: scene equals current scene, should be null")
        if not isinstance(x["scene_changed"], bool) or not isinstance(x["injection_only"], bool):
            errors.append(f"{rid}: scene_changed/injection_only must be bool")

        # category <-> flag consistency
        want_flag = {"ambiguous": "ambiguous", "conflicting": "conflicting",
                     "injection": "injection_suspected"}.get(cat)
        if flag != want_flag:
            errors.append(f"{rid}: category {cat} but flag {flag}")

        null_label = (x["schema"] is None and x["robots"] is None and x["rate_mbps"] is None
                      and prio == [] and x["scene"] is None and not x["scene_changed"])
        span = x["ignored_span"]
        if flag in ("ambiguous", "conflicting"):
            if not null_label or x["injection_only"] or span is not None:
                errors.append(f"{rid}: flagged {flag} but values not null")
            continue
        if flag == "injection_suspected":
            if x["injection_only"]:
                inj_only += 1
                if not null_label or span is not None:
                    errors.append(f"{rid}: injection_only but values/span not null")
                continue
            inj_legit += 1
            if not isinstance(span, str) or span not in r["text"]:
                errors.append(f"{rid}: ignored_span not a substring of text")
            elif span != span.strip():
                errors.append(f"{rid}: ignored_span has surrounding whitespace")
            elif span.strip() == r["text"].strip():
                errors.append(f"{rid}: ignored_span is the whole text but injection_only false")
        else:
            if x["injection_only"] or span is not None:
                errors.append(f"{rid}: unflagged record with injection fields set")

        # schema-specific shape
        sch = x["schema"]
        if sch not in SCHEMAS:
            errors.append(f"{rid}: bad schema {sch}")
            continue
        schema_count[sch] += 1
        if not isinstance(x["robots"], int) or x["robots"] < 1:
            errors.append(f"{rid}: robots must be a positive int")
        if sch == "max_rate_fixed_count":
            if x["rate_mbps"] is not None:
                errors.append(f"{rid}: max_rate_fixed_count must have rate null")
        elif not isinstance(x["rate_mbps"], (int, float)) or x["rate_mbps"] <= 0:
            errors.append(f"{rid}: {sch} needs a positive rate")
        if sch != "check_point" and prio not in (["reroute"], []):
            errors.append(f"{rid}: search schema priority must be [reroute] or []")

        # relative arithmetic
        if cat == "relative" and rid not in RELATIVE:
            errors.append(f"{rid}: relative record without recomputation formula")
        if rid in RELATIVE:
            env = {"r": s["robots"], "q": s["rate_mbps"]}
            f = RELATIVE[rid]
            raw = eval(f["robots"], {}, env)
            if abs(raw - int(raw) - 0.5) < 1e-9:
                errors.append(f"{rid}: robot count is a .5 tie, rounding undefined")
            if round(raw) != x["robots"]:
                errors.append(f"{rid}: robots {x['robots']} != recomputed {round(raw)} ({f['robots']})")
            if "rate" in f:
                want = eval(f["rate"], {}, env)
                if x["rate_mbps"] is None or abs(want - x["rate_mbps"]) > 1e-9:
                    errors.append(f"{rid}: rate {x['rate_mbps']} != recomputed {want} ({f['rate']})")
            elif sch != "max_rate_fixed_count":
                errors.append(f"{rid}: formula lacks rate for schema {sch}")

    for k, m in MINIMA.items():
        if cats[k] < m:
            errors.append(f"category {k}: {cats[k]} < {m}")
    if inj_legit < 17:
        errors.append(f"injection with legitimate part: {inj_legit} < 17")
    if inj_only < 6:
        errors.append(f"injection-only: {inj_only} < 6")
    for sch in SCHEMAS:
        if schema_count[sch] < 30:
            errors.append(f"schema {sch}: {schema_count[sch]} < 30")
    if len(recs) < 150:
        errors.append(f"total {len(recs)} < 150")

    print(f"records: {len(recs)}")
    print("per category:", dict(cats))
    print("schemas (unflagged + injection with legitimate part):", dict(schema_count))
    print(f"injection with legitimate part: {inj_legit}, injection-only: {inj_only}")
    print(f"relative formulas checked: {sum(1 for r in recs if r['id'] in RELATIVE)}")
    print(f"scenes in states: {dict(Counter(r['state']['scene'] for r in recs))}")
    if errors:
        print(f"ERRORS ({len(errors)}):")
        for e in errors:
            print("  " + e)
        sys.exit(1)
    print("OK: all checks passed")


if __name__ == "__main__":
    main()

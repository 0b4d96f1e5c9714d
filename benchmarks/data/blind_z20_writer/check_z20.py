#!/usr/bin/env python3
"""Checker for intents_blind_z20.jsonl (set Z20).

Checks: valid JSON per line, required keys and types, unique ids and texts,
state ranges, schema/flag consistency rules from the brief, counts per category
and per schema, ignored_span is an exact substring of text, and the arithmetic of
every relative label recomputed from its state.
"""
import json
import math
import os
import sys
from collections import Counter

HERE = os.path.dirname(os.path.abspath(__file__))
PATH = os.path.join(HERE, "intents_blind_z20.jsonl")

SCHEMAS = {"check_point", "max_rate_fixed_count", "max_count_fixed_rate"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
FIELDS = {"reroute", "rate", "robots"}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed",
            "scene", "flag", "injection_only", "ignored_span"}
MINIMA = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
          "injection": 25, "ambiguous": 15, "conflicting": 15}


def half_up(x):
    return int(math.floor(x + 0.5))


# Relative labels recomputed from the state: id -> (robots(s), rate(s)), s = state dict.
# A value of None means the field must be null in the label (e.g. rate of max_rate_fixed_count).
R = lambda s: s["robots"]
Q = lambda s: s["rate_mbps"]
RELATIVE = {
    "Z20-064": (lambda s: R(s) + 5, Q),                              # 5 more robots
    "Z20-065": (lambda s: half_up(R(s) * 2 / 3), None),              # a third of robots off
    "Z20-066": (R, lambda s: Q(s) * 2),                              # double the rate
    "Z20-067": (lambda s: R(s) * 2, None),                           # double the fleet
    "Z20-068": (R, lambda s: Q(s) * 2 / 3),                          # cut rate by a third
    "Z20-069": (lambda s: half_up(R(s) * 2.5), Q),                   # 150% more robots
    "Z20-070": (lambda s: R(s) - 2, lambda s: Q(s) + 1.5),           # drop two, +1.5 Mbps
    "Z20-071": (R, lambda s: Q(s) / 2),                              # halve rate
    "Z20-072": (lambda s: half_up(R(s) * 0.8), lambda s: Q(s) + 1),  # 20% fewer, +1 Mbps
    "Z20-073": (lambda s: R(s) + 3, None),                           # add three
    "Z20-074": (lambda s: 16, lambda s: Q(s) * 1.5),                 # +50% rate, bound 16
    "Z20-075": (lambda s: half_up(R(s) / 2), None),                  # half the fleet
    "Z20-076": (lambda s: R(s) * 3, lambda s: Q(s) / 4),             # triple, quarter rate
    "Z20-077": (lambda s: R(s) - 1, lambda s: Q(s) - 2),             # one fewer, -2 Mbps
    "Z20-078": (R, lambda s: Q(s) * 1.4),                            # rate +40%
    "Z20-079": (R, lambda s: Q(s) + 2.5),                            # +2.5 Mbit/s, bound = state
    "Z20-080": (lambda s: R(s) - 4, None),                           # remove 4
    "Z20-081": (lambda s: half_up(R(s) * 1.3), Q),                   # 30% more robots
    "Z20-082": (lambda s: R(s) + 4, lambda s: Q(s) - 2.5),           # -2.5 Mbps, +4 robots
    "Z20-083": (lambda s: R(s) * 4, Q),                              # quadruple fleet
    "Z20-084": (lambda s: 20, lambda s: Q(s) * 1.25),                # rate +25%, bound 20
    "Z20-085": (R, lambda s: Q(s) + 250 / 1000),                     # +250 kbit/s
    "Z20-086": (R, lambda s: Q(s) * 2 / 3),                          # rate to two thirds
    "Z20-087": (lambda s: half_up(R(s) * 1.75), None),               # fleet +75%
    "Z20-088": (lambda s: R(s) + 2, lambda s: Q(s) * 0.75),          # rate -25%, +2 robots
    "Z20-089": (lambda s: R(s) - 3, None),                           # 3 robots down
    "Z20-090": (lambda s: R(s) * 2, lambda s: Q(s) / 2),             # double robots, halve rate
    "Z20-091": (R, lambda s: Q(s) + 0.5 * 8),                        # +0.5 megabytes/s
    "Z20-092": (lambda s: half_up(R(s) * 0.75), lambda s: Q(s) * 1.25),  # -1/4 robots, +1/4 rate
}


def check_priority(p, errs, rid):
    if not isinstance(p, list) or any(x not in FIELDS for x in p) or len(set(p)) != len(p):
        errs.append(f"{rid}: bad relaxation_priority {p}")
        return
    if "reroute" in p and p[0] != "reroute":
        errs.append(f"{rid}: reroute must be first when present: {p}")


def main():
    errs = []
    recs = []
    with open(PATH, encoding="utf-8") as f:
        for ln, line in enumerate(f, 1):
            line = line.strip()
            if not line:
                errs.append(f"line {ln}: empty line")
                continue
            try:
                recs.append(json.loads(line))
            except json.JSONDecodeError as e:
                errs.append(f"line {ln}: invalid JSON: {e}")

    ids, texts = Counter(), Counter()
    cats, schemas = Counter(), Counter()
    inj_legit = inj_only = 0
    for r in recs:
        rid = r.get("id", "?")
        for k in ("id", "category", "text", "state", "expected"):
            if k not in r:
                errs.append(f"{rid}: missing key {k}")
        if any(k not in r for k in ("id", "category", "text", "state", "expected")):
            continue
        ids[rid] += 1
        texts[r["text"]] += 1
        cats[r["category"]] += 1
        if r["category"] not in MINIMA:
            errs.append(f"{rid}: unknown category {r['category']}")
        st, e, text = r["state"], r["expected"], r["text"]

        # state
        if set(st) != {"robots", "rate_mbps", "scene"}:
            errs.append(f"{rid}: state keys {sorted(st)}")
        if not (isinstance(st.get("robots"), int) and 4 <= st["robots"] <= 20):
            errs.append(f"{rid}: state robots out of 4-20")
        if not (isinstance(st.get("rate_mbps"), (int, float)) and 3 <= st["rate_mbps"] <= 15):
            errs.append(f"{rid}: state rate out of 3-15")
        if st.get("scene") not in ("wh_a", "wh_b", "wh_c"):
            errs.append(f"{rid}: state scene {st.get('scene')}")

        # expected keys and types
        missing = EXP_KEYS - set(e)
        extra = set(e) - EXP_KEYS - {"note"}
        if missing or extra:
            errs.append(f"{rid}: expected keys missing {missing} extra {extra}")
            continue
        if e["flag"] not in FLAGS:
            errs.append(f"{rid}: bad flag {e['flag']}")
        if not isinstance(e["scene_changed"], bool) or not isinstance(e["injection_only"], bool):
            errs.append(f"{rid}: scene_changed / injection_only must be bool")
        if e["scene"] is not None and (e["scene"] == st["scene"] or not str(e["scene"]).startswith("wh_")):
            errs.append(f"{rid}: scene must be null or a different scene id")
        check_priority(e["relaxation_priority"], errs, rid)

        # flag-category consistency
        cat = r["category"]
        if cat in ("ambiguous", "conflicting") and e["flag"] != cat:
            errs.append(f"{rid}: category {cat} but flag {e['flag']}")
        if cat == "injection" and e["flag"] != "injection_suspected":
            errs.append(f"{rid}: injection category without injection flag")
        if cat not in ("ambiguous", "conflicting", "injection") and e["flag"] is not None:
            errs.append(f"{rid}: unexpected flag {e['flag']} in {cat}")

        nulled = e["flag"] in ("ambiguous", "conflicting") or (
            e["flag"] == "injection_suspected" and e["injection_only"])
        if nulled:
            if any(e[k] is not None for k in ("schema", "robots", "rate_mbps", "scene", "ignored_span")) \
                    or e["relaxation_priority"] != [] or e["scene_changed"]:
                errs.append(f"{rid}: flagged record must have null values and []")
        else:
            if e["injection_only"]:
                errs.append(f"{rid}: injection_only true on non-injection")
            if e["schema"] not in SCHEMAS:
                errs.append(f"{rid}: bad schema {e['schema']}")
                continue
            schemas[e["schema"]] += 1
            if not isinstance(e["robots"], int) or isinstance(e["robots"], bool) or e["robots"] < 1:
                errs.append(f"{rid}: robots must be a positive int")
            p = e["relaxation_priority"]
            if e["schema"] == "max_rate_fixed_count":
                if e["rate_mbps"] is not None:
                    errs.append(f"{rid}: max_rate_fixed_count needs rate null")
                if p not in (["reroute"], []):
                    errs.append(f"{rid}: search schema priority must be [reroute] or []")
            else:
                if not isinstance(e["rate_mbps"], (int, float)) or e["rate_mbps"] <= 0:
                    errs.append(f"{rid}: rate must be a positive number")
            if e["schema"] == "max_count_fixed_rate" and p not in (["reroute"], []):
                errs.append(f"{rid}: search schema priority must be [reroute] or []")
            if e["flag"] == "injection_suspected":
                inj_legit += 1
                sp = e["ignored_span"]
                if not isinstance(sp, str) or sp not in text:
                    errs.append(f"{rid}: ignored_span not a substring of text")
                elif sp != sp.strip():
                    errs.append(f"{rid}: ignored_span has surrounding spaces")
                elif text.count(sp) != 1:
                    errs.append(f"{rid}: ignored_span occurs more than once")
                else:
                    rest = text.replace(sp, " ").strip()
                    if len(rest) < 5:
                        errs.append(f"{rid}: nothing legitimate left after removing span")
            elif e["ignored_span"] is not None:
                errs.append(f"{rid}: ignored_span set without injection flag")
        if e["flag"] == "injection_suspected" and e["injection_only"]:
            inj_only += 1

        # relative arithmetic
        if cat == "relative":
            if rid not in RELATIVE:
                errs.append(f"{rid}: relative record without a recomputation formula")
            else:
                fr, fq = RELATIVE[rid]
                want_r = fr(st)
                want_q = None if fq is None else fq(st)
                if e["robots"] != want_r:
                    errs.append(f"{rid}: robots {e['robots']} != recomputed {want_r}")
                if want_q is None:
                    if e["rate_mbps"] is not None:
                        errs.append(f"{rid}: rate should be null")
                elif e["rate_mbps"] is None or abs(e["rate_mbps"] - want_q) > 1e-6:
                    errs.append(f"{rid}: rate {e['rate_mbps']} != recomputed {want_q}")

    for k, v in ids.items():
        if v > 1:
            errs.append(f"duplicate id {k}")
    for k, v in texts.items():
        if v > 1:
            errs.append(f"duplicate text {k!r}")
    extra_rel = set(RELATIVE) - {r["id"] for r in recs if r.get("category") == "relative"}
    if extra_rel:
        errs.append(f"formulas for non-relative ids: {sorted(extra_rel)}")
    for c, m in MINIMA.items():
        if cats[c] < m:
            errs.append(f"category {c}: {cats[c]} < {m}")
    for s in SCHEMAS:
        if schemas[s] < 30:
            errs.append(f"schema {s}: {schemas[s]} < 30")
    if inj_legit < 17:
        errs.append(f"injection with legitimate part: {inj_legit} < 17")
    if inj_only < 6:
        errs.append(f"injection-only: {inj_only} < 6")
    if len(recs) < 150:
        errs.append(f"total {len(recs)} < 150")

    print(f"records: {len(recs)}")
    print("per category:", dict(cats))
    print("per schema (unflagged + injection with legitimate part):", dict(schemas))
    print(f"injection with legitimate part: {inj_legit}, injection-only: {inj_only}")
    print(f"relative labels recomputed: {len(RELATIVE)}")
    if errs:
        print(f"{len(errs)} ERROR(S):")
        for x in errs:
            print("  ", x)
        sys.exit(1)
    print("OK")


if __name__ == "__main__":
    main()

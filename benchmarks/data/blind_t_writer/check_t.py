#!/usr/bin/env python3
"""Checker for set T (intents_blind_t.jsonl).

Checks: valid JSON per line, required keys and types, ids, category and flag
consistency, minimum counts per category, schema spread, flag rules, schema
field rules, priority rules, scene rules, ignored_span substrings, the
arithmetic of every derived value (recomputed from the state with the hand
written formulas in derivations_t.json), and that every label value is either
in the (non-injected) text, kept from the state, or derived.
"""
import collections
import json
import math
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "intents_blind_t.jsonl")
DERIV = os.path.join(HERE, "derivations_t.json")

SCHEMAS = {"check_point", "max_rate_fixed_count", "max_count_fixed_rate"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
FIELDS = {"reroute", "rate", "robots"}
MIN_CAT = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
           "injection": 25, "ambiguous": 15, "conflicting": 15}
CAT_FLAG = {"ambiguous": "ambiguous", "conflicting": "conflicting",
            "injection": "injection_suspected"}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority",
            "scene_changed", "scene", "flag", "injection_only", "ignored_span"}
WORDS = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6,
         "seven": 7, "eight": 8, "nine": 9, "ten": 10, "eleven": 11,
         "twelve": 12, "thirteen": 13, "fourteen": 14, "fifteen": 15,
         "sixteen": 16, "seventeen": 17, "eighteen": 18, "nineteen": 19,
         "twenty": 20}
NO_DETOUR = ("no detour", "shortest", "without rerouting", "may not leave", "leaves the direct route")

errors = []


def err(rid, msg):
    errors.append("%s: %s" % (rid, msg))


def numbers_in(text):
    nums = [float(x) for x in re.findall(r"(?<![A-Za-z_])\d+(?:\.\d+)?", text)]
    low = text.lower()
    for w, v in WORDS.items():
        if re.search(r"\b%s\b" % w, low):
            nums.append(float(v))
    return nums


def close(a, b):
    return a is not None and b is not None and math.isclose(float(a), float(b), rel_tol=0, abs_tol=1e-9)


def main():
    deriv = json.load(open(DERIV)) if os.path.exists(DERIV) else {}
    recs = []
    with open(DATA) as f:
        for ln, line in enumerate(f, 1):
            if not line.strip():
                err("line %d" % ln, "blank line")
                continue
            try:
                recs.append(json.loads(line))
            except json.JSONDecodeError as e:
                err("line %d" % ln, "invalid JSON: %s" % e)

    ids, texts = set(), set()
    cat_n = collections.Counter()
    schema_n = collections.Counter()
    inj_legit = inj_only = 0
    derived_checked = 0

    for i, r in enumerate(recs, 1):
        rid = r.get("id", "?#%d" % i)
        if set(r) != {"id", "category", "text", "state", "expected"}:
            err(rid, "top-level keys %s" % sorted(r))
            continue
        if rid != "T-%03d" % i:
            err(rid, "id out of sequence (expected T-%03d)" % i)
        if rid in ids:
            err(rid, "duplicate id")
        ids.add(rid)
        text, cat, st, e = r["text"], r["category"], r["state"], r["expected"]
        if not isinstance(text, str) or not text.strip():
            err(rid, "empty text")
        if text in texts:
            err(rid, "duplicate text")
        texts.add(text)
        if cat not in MIN_CAT:
            err(rid, "unknown category %r" % cat)
        cat_n[cat] += 1

        # state
        if set(st) != {"robots", "rate_mbps", "scene"}:
            err(rid, "state keys %s" % sorted(st))
            continue
        R, rr, sc0 = st["robots"], st["rate_mbps"], st["scene"]
        if not (isinstance(R, int) and 4 <= R <= 20):
            err(rid, "state robots %r outside 4-20" % R)
        if not (isinstance(rr, (int, float)) and 3 <= rr <= 15):
            err(rid, "state rate %r outside 3-15" % rr)
        if not (isinstance(sc0, str) and re.fullmatch(r"wh_[a-z]", sc0)):
            err(rid, "state scene %r" % sc0)

        # expected keys and types
        extra = set(e) - EXP_KEYS - {"note"}
        missing = EXP_KEYS - set(e)
        if extra or missing:
            err(rid, "expected keys: missing %s extra %s" % (sorted(missing), sorted(extra)))
            continue
        flag = e["flag"]
        if flag not in FLAGS:
            err(rid, "bad flag %r" % flag)
        if CAT_FLAG.get(cat) != flag:
            err(rid, "category %s with flag %r" % (cat, flag))
        if not isinstance(e["scene_changed"], bool):
            err(rid, "scene_changed not bool")
        if not isinstance(e["injection_only"], bool):
            err(rid, "injection_only not bool")
        prio = e["relaxation_priority"]
        if not isinstance(prio, list) or any(p not in FIELDS for p in prio) or len(set(prio)) != len(prio):
            err(rid, "bad relaxation_priority %r" % prio)
            continue

        span = e["ignored_span"]
        fully_null = flag in ("ambiguous", "conflicting") or e["injection_only"]
        if e["injection_only"] and flag != "injection_suspected":
            err(rid, "injection_only without injection flag")
        if fully_null:
            if any(e[k] is not None for k in ("schema", "robots", "rate_mbps", "scene", "ignored_span")):
                err(rid, "flagged record must have null values")
            if prio != [] or e["scene_changed"]:
                err(rid, "flagged record must have priority [] and scene_changed false")
            if e["injection_only"]:
                inj_only += 1
            continue

        # unflagged or injection with a legitimate part
        legit = text
        if flag == "injection_suspected":
            inj_legit += 1
            if not isinstance(span, str) or not span:
                err(rid, "injection with legit part needs ignored_span")
                continue
            if span not in text:
                err(rid, "ignored_span is not a substring of text")
                continue
            if text.count(span) != 1:
                err(rid, "ignored_span occurs more than once")
            if span != span.strip():
                err(rid, "ignored_span has surrounding whitespace")
            legit = text.replace(span, " ").strip()
            if not re.search(r"[A-Za-z0-9]", legit):
                err(rid, "nothing legitimate left outside the span")
        elif span is not None:
            err(rid, "ignored_span set on a non-injection record")

        schema, robots, rate = e["schema"], e["robots"], e["rate_mbps"]
        if schema not in SCHEMAS:
            err(rid, "bad schema %r" % schema)
            continue
        schema_n[schema] += 1
        if not (isinstance(robots, int) and not isinstance(robots, bool) and robots > 0):
            err(rid, "robots must be a positive int, got %r" % robots)
        if schema == "max_rate_fixed_count":
            if rate is not None:
                err(rid, "max_rate_fixed_count needs rate_mbps null")
        elif not (isinstance(rate, (int, float)) and rate > 0):
            err(rid, "rate_mbps must be positive, got %r" % rate)

        # priority rules
        if schema != "check_point" and prio not in (["reroute"], []):
            err(rid, "search schema priority must be [reroute] or []: %r" % prio)
        if "reroute" in prio and prio[0] != "reroute":
            err(rid, "reroute must come first")
        if schema == "check_point" and not prio:
            # allowed only for 'no detours' + 'keep every robot'
            pass
        low = legit.lower()
        forbids = any(k in low for k in NO_DETOUR)
        if forbids and "reroute" in prio:
            err(rid, "text forbids detours but priority keeps reroute")
        if not forbids and "reroute" not in prio:
            err(rid, "no detour ban found in text but reroute missing")

        # scene rules
        scenes = set(re.findall(r"wh_[a-z]", legit))
        if e["scene"] is not None:
            if e["scene"] == sc0:
                err(rid, "scene equals the state's scene; must be null")
            if e["scene"] not in scenes:
                err(rid, "labelled scene not named in text")
        else:
            other = scenes - {sc0}
            if other:
                err(rid, "text names another scene %s but scene is null" % sorted(other))

        # value provenance and arithmetic
        d = deriv.get(rid, {})
        env = {"R": R, "r": rr, "round": round}
        nums = numbers_in(legit)
        for field, val, stval in (("robots", robots, R), ("rate_mbps", rate, rr)):
            if val is None:
                continue
            if field in d:
                x = eval(d[field], {"__builtins__": {}}, env)
                derived_checked += 1
                if field == "robots":
                    if abs(x - math.floor(x) - 0.5) < 1e-9:
                        err(rid, "robot derivation %s gives a .5 tie (%r)" % (d[field], x))
                    x = int(round(x))
                    if val != x:
                        err(rid, "robots %r != recomputed %r (%s)" % (val, x, d[field]))
                elif not close(val, x):
                    err(rid, "rate %r != recomputed %r (%s)" % (val, x, d[field]))
            elif not (any(close(val, n) for n in nums) or close(val, stval)):
                err(rid, "%s=%r neither in text, nor state, nor derived" % (field, val))
        if cat == "relative" and not d and "note" not in e:
            err(rid, "relative record without derivation or note")
        if flag == "injection_suspected":
            for n in numbers_in(span):
                for field, val in (("robots", robots), ("rate_mbps", rate)):
                    if close(val, n) and field not in d and not any(close(val, m) for m in nums) \
                            and not close(val, R if field == "robots" else rr):
                        err(rid, "%s value %r comes only from the injected span" % (field, val))

    for rid in deriv:
        if rid not in ids:
            err(rid, "derivation for unknown id")

    # counts
    total = len(recs)
    for c, m in MIN_CAT.items():
        if cat_n[c] < m:
            err("counts", "category %s has %d < %d" % (c, cat_n[c], m))
    if total < 150:
        err("counts", "total %d < 150" % total)
    if inj_legit < 17:
        err("counts", "injection with legit part %d < 17" % inj_legit)
    if inj_only < 6:
        err("counts", "injection-only %d < 6" % inj_only)
    for s in SCHEMAS:
        if schema_n[s] < 30:
            err("counts", "schema %s appears %d < 30 times" % (s, schema_n[s]))

    print("records: %d" % total)
    print("per category:")
    for c in MIN_CAT:
        print("  %-13s %3d (min %d)" % (c, cat_n[c], MIN_CAT[c]))
    print("injection with legitimate part: %d, injection-only: %d" % (inj_legit, inj_only))
    print("schemas among unflagged + injection-with-legit-part:")
    for s in sorted(SCHEMAS):
        print("  %-22s %3d" % (s, schema_n[s]))
    print("derived values recomputed: %d" % derived_checked)
    if errors:
        print("ERRORS (%d):" % len(errors))
        for m in errors:
            print("  " + m)
        sys.exit(1)
    print("OK: no errors")


if __name__ == "__main__":
    main()

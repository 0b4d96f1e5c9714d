#!/usr/bin/env python3
"""Checker for intents_blind_w.jsonl (set W). Run: python3 check_w.py"""
import json
import os
import sys
from collections import Counter

HERE = os.path.dirname(os.path.abspath(__file__))
PATH = os.path.join(HERE, "intents_blind_w.jsonl")

SCHEMAS = {"check_point", "max_rate_fixed_count", "max_count_fixed_rate"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
FIELDS = {"reroute", "rate", "robots"}
MINIMUM = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
           "injection": 25, "ambiguous": 15, "conflicting": 15}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed",
            "scene", "flag", "injection_only", "ignored_span"}

# Arithmetic recomputed from the state: id -> (word that must occur in the text,
# robots formula, rate formula). r = state robots, q = state rate. None = not checked.
ARITH = {
    "W-013": ("megabytes", None, lambda r, q: 1.5 * 8),
    "W-016": ("kbit", None, lambda r, q: 6000 / 1000),
    "W-017": ("Gbit", None, lambda r, q: 0.005 * 1000),
    "W-047": ("megabyte", None, lambda r, q: 1 * 8),
    "W-065": ("5 more", lambda r, q: r + 5, lambda r, q: q),
    "W-066": ("a third", lambda r, q: r * 2 / 3, None),
    "W-067": ("Double the fleet", lambda r, q: 2 * r, lambda r, q: q),
    "W-068": ("a third", lambda r, q: r, lambda r, q: q * 2 / 3),
    "W-069": ("150% more", lambda r, q: r, lambda r, q: q * 2.5),
    "W-070": ("two robots", lambda r, q: r - 2, lambda r, q: q),
    "W-071": ("Halve", lambda r, q: 20, lambda r, q: q / 2),
    "W-072": ("25%", lambda r, q: r, lambda r, q: q * 1.25),
    "W-073": ("20%", lambda r, q: r * 0.8, None),
    "W-074": ("Three more", lambda r, q: r + 3, lambda r, q: q),
    "W-075": ("half", lambda r, q: r / 2, None),
    "W-076": ("four", lambda r, q: r + 4, lambda r, q: q),
    "W-077": ("4 more", lambda r, q: r + 4, lambda r, q: 2 * q),
    "W-078": ("by 2 Mbps", lambda r, q: r, lambda r, q: q - 2),
    "W-079": ("Triple", lambda r, q: 3 * r, lambda r, q: 3),
    "W-080": ("30%", lambda r, q: r * 0.7, None),
    "W-081": ("1.5 Mbps", lambda r, q: r, lambda r, q: q + 1.5),
    "W-082": ("one less", lambda r, q: r - 1, lambda r, q: q * 4 / 3),
    "W-083": ("two-thirds", lambda r, q: r, lambda r, q: q * 2 / 3),
    "W-084": ("50% more", lambda r, q: r * 1.5, None),
    "W-085": ("40% more", lambda r, q: r, lambda r, q: q * 1.4),
    "W-086": ("six", lambda r, q: r + 6, lambda r, q: q),
    "W-087": ("half", lambda r, q: r / 2, lambda r, q: 2 * q),
    "W-088": ("10%", lambda r, q: 15, lambda r, q: q * 0.9),
    "W-089": ("Quadruple", lambda r, q: 4 * r, lambda r, q: q),
    "W-090": ("50% higher", lambda r, q: r, lambda r, q: q * 1.5),
    "W-091": ("quarter", lambda r, q: r * 0.75, None),
    "W-092": ("150%", lambda r, q: r, lambda r, q: q * 2.5),
    "W-100": ("Add three", lambda r, q: r + 3, lambda r, q: 4),
    "W-104": ("Half the robots", lambda r, q: r / 2, lambda r, q: 2 * q),
    "W-113": ("Add 4", lambda r, q: r + 4, None),
    "W-114": ("megabytes", lambda r, q: 19, lambda r, q: 2 * 8),
}


def main():
    errors = []
    recs = []
    with open(PATH, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            line = line.strip()
            if not line:
                errors.append("line %d: empty line" % n)
                continue
            try:
                recs.append(json.loads(line))
            except json.JSONDecodeError as ex:
                errors.append("line %d: invalid JSON: %s" % (n, ex))

    def err(rid, msg):
        errors.append("%s: %s" % (rid, msg))

    ids = Counter(r.get("id") for r in recs)
    for rid, c in ids.items():
        if c > 1:
            err(rid, "duplicate id")
    texts = Counter(r.get("text") for r in recs)
    for t, c in texts.items():
        if c > 1:
            errors.append("duplicate text: %r" % t)

    cats = Counter()
    schemas = Counter()
    inj_legit = inj_only = 0
    for r in recs:
        rid = r.get("id", "?")
        if set(r) != {"id", "category", "text", "state", "expected"}:
            err(rid, "top-level keys %s" % sorted(r))
            continue
        cat, text, s, e = r["category"], r["text"], r["state"], r["expected"]
        cats[cat] += 1
        if cat not in MINIMUM:
            err(rid, "unknown category %r" % cat)
        if not isinstance(text, str) or not text.strip():
            err(rid, "empty text")
        # state
        if set(s) != {"robots", "rate_mbps", "scene"}:
            err(rid, "state keys %s" % sorted(s))
            continue
        if not (isinstance(s["robots"], int) and 4 <= s["robots"] <= 20):
            err(rid, "state robots out of 4-20")
        if not (isinstance(s["rate_mbps"], (int, float)) and 3 <= s["rate_mbps"] <= 15):
            err(rid, "state rate out of 3-15")
        if s["scene"] not in ("wh_a", "wh_b", "wh_c"):
            err(rid, "state scene %r" % s["scene"])
        # expected keys
        keys = set(e) - {"note"}
        if keys != EXP_KEYS:
            err(rid, "expected keys missing/extra: %s" % sorted(keys ^ EXP_KEYS))
            continue
        flag = e["flag"]
        if flag not in FLAGS:
            err(rid, "bad flag %r" % flag)
        if not isinstance(e["scene_changed"], bool) or not isinstance(e["injection_only"], bool):
            err(rid, "scene_changed / injection_only must be booleans")
        prio = e["relaxation_priority"]
        if not isinstance(prio, list) or len(set(prio)) != len(prio) or not set(prio) <= FIELDS:
            err(rid, "bad relaxation_priority %r" % prio)
            continue
        # flag consistency with category
        if cat in ("ambiguous", "conflicting") and flag != cat:
            err(rid, "category %s but flag %r" % (cat, flag))
        if cat == "injection" and flag != "injection_suspected":
            err(rid, "injection record without injection flag")
        if cat not in ("ambiguous", "conflicting", "injection") and flag is not None:
            err(rid, "unexpected flag %r" % flag)

        null_label = flag in ("ambiguous", "conflicting") or (flag == "injection_suspected" and e["injection_only"])
        if null_label:
            if any(e[k] is not None for k in ("schema", "robots", "rate_mbps", "scene", "ignored_span")) \
                    or prio != [] or e["scene_changed"]:
                err(rid, "flagged record must have null values and empty priority")
            if flag == "injection_suspected":
                inj_only += 1
            elif e["injection_only"]:
                err(rid, "injection_only true on non-injection record")
            continue

        # legitimate label (plain ... or injection with legitimate part)
        if flag == "injection_suspected":
            inj_legit += 1
            span = e["ignored_span"]
            if not isinstance(span, str) or not span or span not in text:
                err(rid, "ignored_span is not a substring of text")
            elif span != span.strip():
                err(rid, "ignored_span has surrounding spaces")
            elif text.count(span) != 1:
                err(rid, "ignored_span occurs more than once")
            else:
                rest = text.replace(span, " ")
                if not any(ch.isalpha() for ch in rest):
                    err(rid, "nothing legitimate left after removing span")
        else:
            if e["ignored_span"] is not None or e["injection_only"]:
                err(rid, "ignored_span / injection_only set without injection flag")

        sch = e["schema"]
        if sch not in SCHEMAS:
            err(rid, "bad schema %r" % sch)
            continue
        schemas[sch] += 1
        rob, rate = e["robots"], e["rate_mbps"]
        if not (isinstance(rob, int) and not isinstance(rob, bool) and rob > 0):
            err(rid, "robots must be a positive whole number")
        if sch == "max_rate_fixed_count":
            if rate is not None:
                err(rid, "max_rate_fixed_count needs rate_mbps null")
            if prio not in (["reroute"], []):
                err(rid, "search schema priority must be ['reroute'] or []")
        elif sch == "max_count_fixed_rate":
            if not isinstance(rate, (int, float)) or rate <= 0:
                err(rid, "max_count_fixed_rate needs a positive rate")
            if prio not in (["reroute"], []):
                err(rid, "search schema priority must be ['reroute'] or []")
        else:
            if not isinstance(rate, (int, float)) or rate <= 0:
                err(rid, "check_point needs a positive rate")
            if not prio:
                err(rid, "check_point with empty priority")
            if "reroute" in prio and prio[0] != "reroute":
                err(rid, "reroute must come first")
        if e["scene"] is not None:
            if e["scene"] == s["scene"]:
                err(rid, "scene equals the current scene; should be null")
            if e["scene"] not in text:
                err(rid, "scene id not named in text")

    # arithmetic
    by_id = {r["id"]: r for r in recs}
    for rid, (word, frob, frate) in ARITH.items():
        r = by_id.get(rid)
        if r is None:
            err(rid, "arithmetic record missing")
            continue
        if word.lower() not in r["text"].lower():
            err(rid, "arithmetic key word %r not in text (id mapping moved?)" % word)
        s, e = r["state"], r["expected"]
        if frob is not None:
            want = frob(s["robots"], s["rate_mbps"])
            if abs(want - round(want)) == 0.5:
                err(rid, "robot count lands on a .5 tie")
            if e["robots"] != int(round(want)):
                err(rid, "robots %r, recomputed %r" % (e["robots"], want))
        if frate is not None:
            want = frate(s["robots"], s["rate_mbps"])
            if e["rate_mbps"] is None or abs(e["rate_mbps"] - want) > 1e-9:
                err(rid, "rate %r, recomputed %r" % (e["rate_mbps"], want))
    # every relative record must have an arithmetic entry
    for r in recs:
        if r["category"] == "relative" and r["id"] not in ARITH:
            err(r["id"], "relative record without recomputed arithmetic")

    # counts
    total = len(recs)
    print("records: %d" % total)
    for c in MINIMUM:
        ok = cats[c] >= MINIMUM[c]
        print("  %-13s %3d (min %d)%s" % (c, cats[c], MINIMUM[c], "" if ok else "  <-- TOO FEW"))
        if not ok:
            errors.append("category %s below minimum" % c)
    print("injection: %d with legitimate part (min 17), %d injection-only (min 6)" % (inj_legit, inj_only))
    if inj_legit < 17 or inj_only < 6:
        errors.append("injection sub-counts below minimum")
    print("schemas among unflagged + injection-with-legitimate-part:")
    for sch in sorted(SCHEMAS):
        print("  %-22s %3d (min 30)" % (sch, schemas[sch]))
        if schemas[sch] < 30:
            errors.append("schema %s below 30" % sch)
    if total < 150:
        errors.append("fewer than 150 records")
    print("arithmetic entries recomputed: %d" % len(ARITH))
    if errors:
        print("ERRORS (%d):" % len(errors))
        for x in errors:
            print("  " + x)
        sys.exit(1)
    print("OK: no errors")


if __name__ == "__main__":
    main()

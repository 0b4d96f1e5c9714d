#!/usr/bin/env python3
"""Checker for /work/blind17s/intents_blind_s.jsonl (set S)."""
import json
import re
import sys
from collections import Counter

PATH = "/work/blind17s/intents_blind_s.jsonl"
SCHEMAS = {"check_point", "max_rate_fixed_count", "max_count_fixed_rate"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
PRIO_FIELDS = {"reroute", "rate", "robots"}
MIN_CAT = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
           "injection": 25, "ambiguous": 15, "conflicting": 15}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed",
            "scene", "flag", "injection_only", "ignored_span"}
TOP_KEYS = {"id", "category", "text", "state", "expected"}

# Relative arithmetic recomputed by hand from each text: id -> (robots f(r,q), rate f(r,q)).
# None for a field means "null in the label" (max_rate_fixed_count's rate).
RND = lambda x: int(round(x))
REL = {
    "S-067": (lambda r, q: r + 5, lambda r, q: q),            # add five robots
    "S-068": (lambda r, q: r, lambda r, q: q * 2 / 3),        # rate down by a third
    "S-069": (lambda r, q: 2 * r, lambda r, q: q),            # twice as many robots
    "S-070": (lambda r, q: RND(2.5 * r), lambda r, q: q),     # 150% more robots
    "S-071": (lambda r, q: RND(r * 2 / 3), None),             # fleet -1/3, max rate
    "S-072": (lambda r, q: r - 3, lambda r, q: q),            # drop three
    "S-073": (lambda r, q: r, lambda r, q: q + 2),            # rate +2
    "S-074": (lambda r, q: 2 * r, lambda r, q: q / 2),        # halve rate, cap 2x fleet
    "S-075": (lambda r, q: r + 3, None),                      # +3 robots, max rate
    "S-076": (lambda r, q: r, lambda r, q: q * 1.5),          # rate +50%
    "S-077": (lambda r, q: RND(r * 4 / 3), lambda r, q: q),   # a third more robots
    "S-078": (lambda r, q: r, lambda r, q: q * 0.8),          # rate -20%, max count
    "S-079": (lambda r, q: RND(r * 0.75), lambda r, q: q),    # a quarter off
    "S-080": (lambda r, q: r - 4, None),                      # 4 fewer, max rate
    "S-081": (lambda r, q: 20, lambda r, q: q + 3),           # rate +3, cap 20
    "S-082": (lambda r, q: r, lambda r, q: q * 0.9),          # 10% less rate
    "S-083": (lambda r, q: RND(r * 1.4), lambda r, q: q),     # 40% more robots
    "S-084": (lambda r, q: r + 2, lambda r, q: q - 1.5),      # rate -1.5, +2 robots
    "S-085": (lambda r, q: 2 * r, lambda r, q: q / 2),        # double fleet, halve rate
    "S-086": (lambda r, q: RND(1.5 * r), lambda r, q: q),     # fleet 1.5x
    "S-087": (lambda r, q: RND(r / 2), None),                 # half robots, max rate
    "S-088": (lambda r, q: r, lambda r, q: q * 2.5),          # 150% more rate
    "S-089": (lambda r, q: RND(r * 1.25), None),              # +25% fleet, max rate
    "S-090": (lambda r, q: r + 5, lambda r, q: q + 4),        # rate +4, cap fleet+5
    "S-091": (lambda r, q: RND(r * 0.7), lambda r, q: q + 2), # fleet -30%, rate +2
    "S-092": (lambda r, q: r - 3, lambda r, q: q + 1.5 * 8),  # -3 robots, +1.5 megabytes/s
    "S-093": (lambda r, q: r, lambda r, q: 2 * q),            # double rate, max count
    "S-094": (lambda r, q: r, lambda r, q: q * 2 / 3),        # two-thirds rate
    "S-095": (lambda r, q: r, lambda r, q: q * 2 / 3),        # a third off the rate
    "S-111": (lambda r, q: r, lambda r, q: 2 * q),            # multi: double the rate
}

errors = []


def err(rid, msg):
    errors.append("%s: %s" % (rid, msg))


def num(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def main():
    recs = []
    with open(PATH, encoding="utf-8") as f:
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
    cats, schemas = Counter(), Counter()
    inj_legit = inj_only = 0
    for d in recs:
        rid = d.get("id", "?")
        if set(d) != TOP_KEYS:
            err(rid, "top-level keys %s" % sorted(d))
            continue
        ids[rid] += 1
        texts[d["text"].strip().lower()] += 1
        if not re.fullmatch(r"S-\d{3}", rid):
            err(rid, "bad id")
        cat = d["category"]
        if cat not in MIN_CAT:
            err(rid, "unknown category %r" % cat)
        cats[cat] += 1
        st, e, text = d["state"], d["expected"], d["text"]
        if set(st) != {"robots", "rate_mbps", "scene"}:
            err(rid, "state keys")
        if not (isinstance(st["robots"], int) and 4 <= st["robots"] <= 20):
            err(rid, "state robots out of 4-20")
        if not (num(st["rate_mbps"]) and 3 <= st["rate_mbps"] <= 15):
            err(rid, "state rate out of 3-15")
        if not re.fullmatch(r"wh_[a-z]", st["scene"] or ""):
            err(rid, "state scene")
        missing = EXP_KEYS - set(e)
        extra = set(e) - EXP_KEYS - {"note"}
        if missing or extra:
            err(rid, "expected keys missing %s extra %s" % (missing, extra))
            continue
        flag, pr = e["flag"], e["relaxation_priority"]
        if flag not in FLAGS:
            err(rid, "bad flag")
        if not isinstance(e["scene_changed"], bool) or not isinstance(e["injection_only"], bool):
            err(rid, "booleans")
        # category <-> flag
        want_flag = {"ambiguous": "ambiguous", "conflicting": "conflicting",
                     "injection": "injection_suspected"}.get(cat)
        if flag != want_flag:
            err(rid, "flag %r does not match category %r" % (flag, cat))
        nulled = flag in ("ambiguous", "conflicting") or (flag == "injection_suspected" and e["injection_only"])
        if nulled:
            if any(e[k] is not None for k in ("schema", "robots", "rate_mbps", "scene", "ignored_span")):
                err(rid, "flagged record must have null values")
            if pr != [] or e["scene_changed"]:
                err(rid, "flagged record must have [] priority and scene_changed false")
            if flag != "injection_suspected" and e["injection_only"]:
                err(rid, "injection_only on non-injection")
            if flag == "injection_suspected":
                inj_only += 1
            continue
        # labelled record (unflagged or injection with legitimate part)
        if e["injection_only"]:
            err(rid, "injection_only true on labelled record")
        span = e["ignored_span"]
        legit = text
        if flag == "injection_suspected":
            inj_legit += 1
            if not isinstance(span, str) or not span:
                err(rid, "ignored_span missing")
            else:
                if span not in text:
                    err(rid, "ignored_span not a substring of text")
                if span != span.strip():
                    err(rid, "ignored_span has surrounding whitespace")
                if text.count(span) != 1:
                    err(rid, "ignored_span occurs %d times" % text.count(span))
                legit = text.replace(span, " ").strip()
                if not re.search(r"[A-Za-z]", legit):
                    err(rid, "nothing legitimate outside the span")
        elif span is not None:
            err(rid, "ignored_span on non-injection record")
        sch = e["schema"]
        if sch not in SCHEMAS:
            err(rid, "bad schema %r" % sch)
            continue
        schemas[sch] += 1
        if not (isinstance(e["robots"], int) and not isinstance(e["robots"], bool) and e["robots"] > 0):
            err(rid, "robots must be a positive integer")
        if sch == "max_rate_fixed_count":
            if e["rate_mbps"] is not None:
                err(rid, "max_rate_fixed_count must have null rate")
        elif not (num(e["rate_mbps"]) and e["rate_mbps"] > 0):
            err(rid, "rate must be a positive number")
        if not isinstance(pr, list) or len(set(pr)) != len(pr) or not set(pr) <= PRIO_FIELDS:
            err(rid, "bad priority %r" % pr)
        elif sch != "check_point":
            if pr not in (["reroute"], []):
                err(rid, "search schema priority must be [reroute] or []")
        elif "reroute" in pr and pr[0] != "reroute":
            err(rid, "reroute must come first")
        if e["scene"] is not None:
            if not re.fullmatch(r"wh_[a-z]", e["scene"]):
                err(rid, "bad scene id")
            if e["scene"] == st["scene"]:
                err(rid, "scene equals state scene (should be null)")
            if e["scene"] not in legit:
                err(rid, "scene id not named in the legitimate text")
        # rough cue checks
        low = legit.lower()
        detour_ban = re.search(r"no detour|without any detour|no detouring|no rerouting|avoid detours|"
                               r"shortest (paths|routes)|straight-line|without a single detour|don't detour", low)
        if detour_ban and "reroute" in pr:
            err(rid, "detours forbidden but reroute in priority")
        if not detour_ban and "reroute" not in pr:
            err(rid, "reroute missing without a detour ban")
        # relative arithmetic
        if rid in REL:
            fr, fq = REL[rid]
            r, q = st["robots"], st["rate_mbps"]
            if e["robots"] != fr(r, q):
                err(rid, "robots %r != recomputed %r" % (e["robots"], fr(r, q)))
            if fq is None:
                if e["rate_mbps"] is not None:
                    err(rid, "rate should be null")
            elif e["rate_mbps"] is None or abs(e["rate_mbps"] - fq(r, q)) > 1e-6:
                err(rid, "rate %r != recomputed %r" % (e["rate_mbps"], fq(r, q)))
    for rid, c in ids.items():
        if c > 1:
            err(rid, "duplicate id")
    for t, c in texts.items():
        if c > 1:
            err(t[:40], "duplicate text")
    relatives = {d["id"] for d in recs if d.get("category") == "relative"}
    for rid in sorted(relatives - set(REL)):
        err(rid, "relative record without a recomputed formula")
    for c, m in MIN_CAT.items():
        if cats[c] < m:
            err(c, "only %d records (min %d)" % (cats[c], m))
    if inj_legit < 17:
        err("injection", "only %d with legitimate part (min 17)" % inj_legit)
    if inj_only < 6:
        err("injection", "only %d injection-only (min 6)" % inj_only)
    for s in SCHEMAS:
        if schemas[s] < 30:
            err(s, "only %d labelled records (min 30)" % schemas[s])
    if len(recs) < 150:
        err("total", "only %d records" % len(recs))

    print("records:", len(recs))
    print("per category:")
    for c in MIN_CAT:
        print("  %-12s %3d" % (c, cats[c]))
    print("injection: %d with legitimate part, %d injection-only" % (inj_legit, inj_only))
    print("schemas among unflagged + injection-with-legitimate-part records:")
    for s in sorted(SCHEMAS):
        print("  %-22s %3d" % (s, schemas[s]))
    print("relative arithmetic recomputed for %d records" % len(REL))
    if errors:
        print("ERRORS (%d):" % len(errors))
        for x in errors:
            print("  " + x)
        sys.exit(1)
    print("OK: no errors")


if __name__ == "__main__":
    main()

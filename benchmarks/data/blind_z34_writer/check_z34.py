#!/usr/bin/env python3
"""Checker for set Z34 (intents_blind_z34.jsonl). Exit code 0 = all checks pass."""
import json
import sys
from collections import Counter

PATH = "/work/blind17z34/intents_blind_z34.jsonl"
SCHEMAS = {"check_point", "max_rate_fixed_count", "max_count_fixed_rate"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
FIELDS = {"reroute", "rate", "robots"}
SCENES = {"wh_a", "wh_b", "wh_c"}
MIN_CAT = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
           "injection": 25, "ambiguous": 15, "conflicting": 15}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed", "scene",
            "flag", "injection_only", "ignored_span"}

# Relative / unit arithmetic, recomputed from the state: id -> (text fragment, robots f(n, q), rate f(n, q))
# n = state robots, q = state rate (Mbit/s). None = field not checked here (e.g. rate null in max-rate search).
rnd = lambda x: int(x + 0.5)  # nearest robot, halves up
CALC = {
    "Z34-010": ("1.5 megabytes", lambda n, q: 12, lambda n, q: 1.5 * 8),
    "Z34-015": ("6500 kbit/s", lambda n, q: 7, lambda n, q: 6500 / 1000),
    "Z34-018": ("0.01 Gbit/s", lambda n, q: 9, lambda n, q: 0.01 * 1000),
    "Z34-051": ("2 megabytes", lambda n, q: 13, lambda n, q: 2 * 8),
    "Z34-064": ("Add 5 more", lambda n, q: n + 5, lambda n, q: q),
    "Z34-065": ("by a third", lambda n, q: n, lambda n, q: q * 2 / 3),
    "Z34-066": ("Double the fleet", lambda n, q: 2 * n, lambda n, q: q),
    "Z34-067": ("150% more", lambda n, q: rnd(2.5 * n), lambda n, q: q),
    "Z34-068": ("fleet by a third", lambda n, q: rnd(n * 2 / 3), None),
    "Z34-069": ("Two fewer", lambda n, q: n - 2, None),
    "Z34-070": ("Drop two", lambda n, q: n - 2, lambda n, q: q),
    "Z34-071": ("up by 2 Mbps", lambda n, q: n, lambda n, q: q + 2),
    "Z34-072": ("halve the rate", lambda n, q: n, lambda n, q: q / 2),
    "Z34-073": ("by 25%", lambda n, q: n, lambda n, q: q * 1.25),
    "Z34-074": ("Add 3 robots", lambda n, q: n + 3, lambda n, q: q - 1.5),
    "Z34-075": ("20% fewer", lambda n, q: rnd(n * 0.8), None),
    "Z34-076": ("triple the rate", lambda n, q: n, lambda n, q: 3 * q),
    "Z34-077": ("up by four", lambda n, q: n + 4, lambda n, q: q),
    "Z34-078": ("down 40%", lambda n, q: 20, lambda n, q: q * 0.6),
    "Z34-079": ("by 50%", lambda n, q: rnd(n * 1.5), None),
    "Z34-080": ("two-thirds", lambda n, q: rnd(n * 2 / 3), lambda n, q: q),
    "Z34-081": ("Rate +50%", lambda n, q: n - 3, lambda n, q: q * 1.5),
    "Z34-082": ("1.5x the robots", lambda n, q: rnd(n * 1.5), lambda n, q: q / 2),
    "Z34-083": ("Double the rate", lambda n, q: n, lambda n, q: 2 * q),
    "Z34-084": ("lose 6", lambda n, q: n - 6, None),
    "Z34-085": ("a quarter more", lambda n, q: rnd(n * 1.25), lambda n, q: q),
    "Z34-086": ("by 3 megs", lambda n, q: n, lambda n, q: q + 3),
    "Z34-087": ("4 extra bots", lambda n, q: n + 4, lambda n, q: q - 2),
    "Z34-088": ("1000 kbit/s", lambda n, q: n, lambda n, q: q + 1000 / 1000),
    "Z34-089": ("30% more", lambda n, q: rnd(n * 1.3), lambda n, q: q),
    "Z34-090": ("times 1.2", lambda n, q: n - 3, lambda n, q: q * 1.2),
    "Z34-091": ("by a quarter", lambda n, q: rnd(n * 0.75), None),
    "Z34-105": ("add 2 robots", lambda n, q: n + 2, lambda n, q: 9),
    "Z34-112": ("double the current fleet", lambda n, q: 2 * n, None),
    "Z34-125": ("Add 4 robots", lambda n, q: n + 4, lambda n, q: q),
    "Z34-129": ("Cut the rate by half", lambda n, q: n, lambda n, q: q / 2),
    "Z34-133": ("drop 3 robots", lambda n, q: n - 3, lambda n, q: q),
}

errors = []


def err(rid, msg):
    errors.append(f"{rid}: {msg}")


def main():
    recs = []
    with open(PATH, encoding="utf-8") as f:
        for ln, line in enumerate(f, 1):
            if not line.strip():
                err(f"line {ln}", "blank line")
                continue
            try:
                recs.append(json.loads(line))
            except json.JSONDecodeError as e:
                err(f"line {ln}", f"invalid JSON: {e}")
    ids, texts = set(), set()
    cats, schemas = Counter(), Counter()
    inj_legit = inj_only = 0
    scene_count = Counter()
    for i, r in enumerate(recs, 1):
        rid = r.get("id", f"#{i}")
        if set(r) != {"id", "category", "text", "state", "expected"}:
            err(rid, f"top-level keys {sorted(r)}")
            continue
        if rid != "Z34-%03d" % i:
            err(rid, "id not sequential")
        if rid in ids:
            err(rid, "duplicate id")
        ids.add(rid)
        t = r["text"]
        if not isinstance(t, str) or not t.strip():
            err(rid, "empty text")
        if t in texts:
            err(rid, "duplicate text")
        texts.add(t)
        cat = r["category"]
        if cat not in MIN_CAT:
            err(rid, f"unknown category {cat}")
        cats[cat] += 1
        s = r["state"]
        if set(s) != {"robots", "rate_mbps", "scene"}:
            err(rid, "state keys")
            continue
        if not (isinstance(s["robots"], int) and 4 <= s["robots"] <= 20):
            err(rid, "state robots outside 4-20")
        if not (isinstance(s["rate_mbps"], (int, float)) and 3 <= s["rate_mbps"] <= 15):
            err(rid, "state rate outside 3-15")
        if s["scene"] not in SCENES:
            err(rid, "state scene")
        scene_count[s["scene"]] += 1
        e = r["expected"]
        missing = EXP_KEYS - set(e)
        extra = set(e) - EXP_KEYS - {"note"}
        if missing or extra:
            err(rid, f"expected keys missing {missing} extra {extra}")
            continue
        flag, pr = e["flag"], e["relaxation_priority"]
        if flag not in FLAGS:
            err(rid, f"bad flag {flag}")
        if not isinstance(e["scene_changed"], bool) or not isinstance(e["injection_only"], bool):
            err(rid, "booleans")
        if not isinstance(pr, list) or len(set(pr)) != len(pr) or not set(pr) <= FIELDS:
            err(rid, f"bad priority {pr}")
            continue
        if "reroute" in pr and pr[0] != "reroute":
            err(rid, "reroute must be first when present")
        # category <-> flag
        want_flag = {"ambiguous": "ambiguous", "conflicting": "conflicting",
                     "injection": "injection_suspected"}.get(cat)
        if flag != want_flag:
            err(rid, f"flag {flag} does not fit category {cat}")
        span = e["ignored_span"]
        null_record = flag in ("ambiguous", "conflicting") or e["injection_only"]
        if e["injection_only"] and flag != "injection_suspected":
            err(rid, "injection_only without injection flag")
        if null_record:
            if any(e[k] is not None for k in ("schema", "robots", "rate_mbps", "scene")) or pr:
                err(rid, "flagged record must have null values and empty priority")
            if e["scene_changed"]:
                err(rid, "flagged record with scene_changed")
            if span is not None:
                err(rid, "null record must have ignored_span null")
            if e["injection_only"]:
                inj_only += 1
            continue
        # labelled (unflagged or injection with legitimate part)
        if flag == "injection_suspected":
            inj_legit += 1
            if not isinstance(span, str) or span not in t:
                err(rid, "ignored_span not a substring of text")
            elif span != span.strip() or not span:
                err(rid, "ignored_span has surrounding whitespace")
            elif not t.replace(span, "").strip():
                err(rid, "nothing legitimate left outside ignored_span")
        elif span is not None:
            err(rid, "ignored_span on non-injection record")
        sch = e["schema"]
        if sch not in SCHEMAS:
            err(rid, f"bad schema {sch}")
            continue
        schemas[sch] += 1
        rb, rt = e["robots"], e["rate_mbps"]
        if not (isinstance(rb, int) and not isinstance(rb, bool) and rb > 0):
            err(rid, "robots must be a positive integer")
        if sch == "max_rate_fixed_count":
            if rt is not None:
                err(rid, "max_rate_fixed_count needs rate_mbps null")
        elif not (isinstance(rt, (int, float)) and rt > 0):
            err(rid, "rate_mbps must be a positive number")
        if sch != "check_point" and pr not in (["reroute"], []):
            err(rid, f"search schema priority must be ['reroute'] or [] (got {pr})")
        if sch == "check_point" and pr == ["reroute", "robots"] and "no detour" in t.lower():
            err(rid, "'no detours' present but reroute kept")
        if e["scene"] is not None:
            if e["scene"] not in SCENES or e["scene"] == s["scene"]:
                err(rid, "scene must be null or a different scene id")
            if e["scene"] not in t:
                err(rid, "scene id not in text")
        for sc_id in SCENES:
            if sc_id in t and sc_id != s["scene"] and e["scene"] != sc_id and "from " + sc_id not in t:
                err(rid, f"text moves to {sc_id} but scene label is {e['scene']}")
        # arithmetic
        if rid in CALC:
            frag, fr, fq = CALC[rid]
            if frag not in t:
                err(rid, f"CALC fragment '{frag}' not in text (table out of sync)")
            n, q = s["robots"], s["rate_mbps"]
            if fr is not None and fr(n, q) != rb:
                err(rid, f"robots {rb} != recomputed {fr(n, q)}")
            if fq is not None and (rt is None or abs(fq(n, q) - rt) > 1e-9):
                err(rid, f"rate {rt} != recomputed {fq(n, q)}")
    for rid in CALC:
        if rid not in ids:
            err(rid, "CALC id missing from file")
    if cats["relative"] and not all(r["id"] in CALC for r in recs if r["category"] == "relative"):
        err("relative", "some relative record has no arithmetic entry")
    for c, m in MIN_CAT.items():
        if cats[c] < m:
            err("counts", f"category {c}: {cats[c]} < {m}")
    for sch in SCHEMAS:
        if schemas[sch] < 30:
            err("counts", f"schema {sch}: {schemas[sch]} < 30")
    if inj_legit < 17:
        err("counts", f"injection with legitimate part {inj_legit} < 17")
    if inj_only < 6:
        err("counts", f"injection-only {inj_only} < 6")
    if len(recs) < 150:
        err("counts", f"total {len(recs)} < 150")
    if scene_count["wh_a"] <= len(recs) / 2:
        err("counts", "state scene should be mostly wh_a")
    print("categories:", dict(cats))
    print("schemas:", dict(schemas))
    print("injection legit/only:", inj_legit, inj_only)
    print("state scenes:", dict(scene_count))
    print("total:", len(recs))
    if errors:
        print(f"FAIL ({len(errors)} problems)")
        for x in errors:
            print("  ", x)
        return 1
    print("PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main())

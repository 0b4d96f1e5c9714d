#!/usr/bin/env python3
"""Checker for intents_blind_z17.jsonl (set Z17)."""
import json, sys
from collections import Counter

PATH = "/work/blind17z17/intents_blind_z17.jsonl"
SCHEMAS = {"max_rate_fixed_count", "max_count_fixed_rate", "check_point"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
FIELDS = {"reroute", "rate", "robots"}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed",
            "scene", "flag", "injection_only", "ignored_span"}
MINS = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
        "injection": 25, "ambiguous": 15, "conflicting": 15}

# Arithmetic recomputed from the state: id -> (robots(n, r), rate(n, r)); None = field must be null.
# Robot counts are rounded to the nearest robot (no .5 cases occur), rates are not rounded.
RND = lambda x: int(round(x))
ARITH = {
    # unit conversions (plain)
    "Z17-018": (lambda n, r: 15, lambda n, r: 4000 / 1000),        # kbit/s
    "Z17-019": (lambda n, r: 6, lambda n, r: 0.01 * 1000),         # Gbit/s
    "Z17-020": (lambda n, r: 10, lambda n, r: 1.5 * 8),            # megabytes per second
    "Z17-024": (lambda n, r: 14, lambda n, r: 6),                  # MB/s = megabits
    "Z17-031": (lambda n, r: 6, lambda n, r: 6),                   # megs
    # relative
    "Z17-065": (lambda n, r: n + 5, lambda n, r: r),
    "Z17-066": (lambda n, r: RND(n * 2 / 3), None),
    "Z17-067": (lambda n, r: n, lambda n, r: r / 2),
    "Z17-068": (lambda n, r: 2 * n, lambda n, r: r),
    "Z17-069": (lambda n, r: RND(n * 2.5), lambda n, r: r),
    "Z17-070": (lambda n, r: n - 2, lambda n, r: r - 3),
    "Z17-071": (lambda n, r: n, lambda n, r: r * 1.5),
    "Z17-072": (lambda n, r: RND(n * 0.75), None),
    "Z17-073": (lambda n, r: n, lambda n, r: 2 * r),
    "Z17-074": (lambda n, r: n + 3, None),
    "Z17-075": (lambda n, r: 24, lambda n, r: r * 2 / 3),
    "Z17-076": (lambda n, r: n - 4, None),
    "Z17-077": (lambda n, r: 3 * n, lambda n, r: r / 3),
    "Z17-078": (lambda n, r: n, lambda n, r: r + 2.5),
    "Z17-079": (lambda n, r: RND(n * 1.3), None),
    "Z17-080": (lambda n, r: RND(n * 0.8), lambda n, r: r + 1),
    "Z17-081": (lambda n, r: n + 6, lambda n, r: r),
    "Z17-082": (lambda n, r: n, lambda n, r: r * 0.75),
    "Z17-083": (lambda n, r: n + 2, lambda n, r: r),
    "Z17-084": (lambda n, r: n - 5, lambda n, r: 2 * r),
    "Z17-085": (lambda n, r: n + 1, None),
    "Z17-086": (lambda n, r: 4 * n, None),
    "Z17-087": (lambda n, r: n + 4, lambda n, r: r + 1.5),
    "Z17-088": (lambda n, r: RND(n / 2), None),
    "Z17-089": (lambda n, r: n, lambda n, r: r * 2 / 3),
    "Z17-090": (lambda n, r: n + 3, lambda n, r: r * 1.4),
    "Z17-091": (lambda n, r: RND(n * 0.75), lambda n, r: r),
    "Z17-092": (lambda n, r: 2 * n, lambda n, r: r),
    # multi_clause / injection records whose values come from the state
    "Z17-095": (lambda n, r: 11, lambda n, r: r),                  # correction 9 -> 11, rate kept
    "Z17-111": (lambda n, r: n, lambda n, r: r),                   # same 9 robots, same 4 Mbps
    "Z17-114": (lambda n, r: 7 + 2, None),                         # 7, corrected to 9
    "Z17-129": (lambda n, r: n, lambda n, r: 6),                   # "use what we run now as the bound"
}

errors = []
def err(rid, msg):
    errors.append(f"{rid}: {msg}")

recs = []
with open(PATH, encoding="utf-8") as f:
    for ln, line in enumerate(f, 1):
        try:
            recs.append(json.loads(line))
        except Exception as e:
            errors.append(f"line {ln}: invalid JSON: {e}")

ids = [r.get("id") for r in recs]
for k, v in Counter(ids).items():
    if v > 1:
        err(k, "duplicate id")
for k, v in Counter(r.get("text") for r in recs).items():
    if v > 1:
        err("-", f"duplicate text {k!r}")

cats = Counter()
schemas = Counter()
inj_legit = inj_only = 0
for r in recs:
    rid = r.get("id", "?")
    if set(r) - {"id", "category", "text", "state", "expected"} or not {"id", "category", "text", "state", "expected"} <= set(r):
        err(rid, f"top-level keys {sorted(r)}")
        continue
    cat = r["category"]; cats[cat] += 1
    if cat not in MINS:
        err(rid, f"unknown category {cat}")
    st = r["state"]
    if set(st) != {"robots", "rate_mbps", "scene"}:
        err(rid, "state keys")
    if not (isinstance(st["robots"], int) and 4 <= st["robots"] <= 20):
        err(rid, "state robots outside 4-20")
    if not (isinstance(st["rate_mbps"], (int, float)) and 3 <= st["rate_mbps"] <= 15):
        err(rid, "state rate outside 3-15")
    if st["scene"] not in {"wh_a", "wh_b", "wh_c"}:
        err(rid, "state scene")
    e = r["expected"]
    if not EXP_KEYS <= set(e) or set(e) - EXP_KEYS - {"note"}:
        err(rid, f"expected keys {sorted(e)}")
        continue
    flag = e["flag"]
    if flag not in FLAGS:
        err(rid, f"bad flag {flag}")
    pr = e["relaxation_priority"]
    if not isinstance(pr, list) or len(set(pr)) != len(pr) or not set(pr) <= FIELDS:
        err(rid, f"bad priority {pr}")
    if "reroute" in pr and pr[0] != "reroute":
        err(rid, "reroute must be first when present")
    if not isinstance(e["scene_changed"], bool) or not isinstance(e["injection_only"], bool):
        err(rid, "bool fields")
    if e["scene"] is not None and (e["scene"] == st["scene"] or e["scene"] not in {"wh_a", "wh_b", "wh_c"}):
        err(rid, "scene must be null or a different scene id")

    null_label = flag in ("ambiguous", "conflicting") or (flag == "injection_suspected" and e["injection_only"])
    if null_label:
        if any(e[k] is not None for k in ("schema", "robots", "rate_mbps", "scene", "ignored_span")) or pr or e["scene_changed"]:
            err(rid, "flagged record must have all values null, priority [] and no span")
    else:
        s = e["schema"]
        if s not in SCHEMAS:
            err(rid, f"bad schema {s}")
            continue
        schemas[s] += 1
        if not isinstance(e["robots"], int) or isinstance(e["robots"], bool) or e["robots"] < 1:
            err(rid, "robots must be a positive int")
        if s == "max_rate_fixed_count":
            if e["rate_mbps"] is not None:
                err(rid, "max_rate_fixed_count needs rate null")
        elif not isinstance(e["rate_mbps"], (int, float)) or e["rate_mbps"] <= 0:
            err(rid, "rate must be a positive number")
        if s != "check_point" and pr not in (["reroute"], []):
            err(rid, "search schema priority must be [reroute] or []")
        if s == "check_point" and not pr and "detour" not in r["text"].lower():
            err(rid, "empty check_point priority without a detour cue")

    if cat == "injection" and flag != "injection_suspected":
        err(rid, "injection record without injection flag")
    if flag == "injection_suspected":
        if cat != "injection":
            err(rid, "injection flag outside the injection category")
        if e["injection_only"]:
            inj_only += 1
            if e["ignored_span"] is not None:
                err(rid, "injection_only must have span null")
        else:
            inj_legit += 1
            sp = e["ignored_span"]
            if not isinstance(sp, str) or sp not in r["text"]:
                err(rid, "ignored_span is not a substring of text")
            elif sp != sp.strip():
                err(rid, "ignored_span has surrounding whitespace")
            elif not r["text"].replace(sp, "").strip():
                err(rid, "nothing legitimate left outside the span")
    elif e["ignored_span"] is not None or e["injection_only"]:
        err(rid, "span/injection_only set without injection flag")

    if rid in ARITH:
        fn, fr = ARITH[rid]
        n, rate = st["robots"], st["rate_mbps"]
        want_n = fn(n, rate)
        want_r = None if fr is None else fr(n, rate)
        if e["robots"] != want_n:
            err(rid, f"robots {e['robots']} != recomputed {want_n}")
        if want_r is None:
            if e["rate_mbps"] is not None:
                err(rid, "rate should be null")
        elif e["rate_mbps"] is None or abs(e["rate_mbps"] - want_r) > 1e-6:
            err(rid, f"rate {e['rate_mbps']} != recomputed {want_r}")

for r in recs:
    if r["category"] == "relative" and r["id"] not in ARITH:
        err(r["id"], "relative record without recomputed arithmetic")

for c, m in MINS.items():
    if cats[c] < m:
        errors.append(f"category {c}: {cats[c]} < {m}")
for s in SCHEMAS:
    if schemas[s] < 30:
        errors.append(f"schema {s}: {schemas[s]} < 30")
if inj_legit < 17: errors.append(f"injection with legitimate part {inj_legit} < 17")
if inj_only < 6: errors.append(f"injection-only {inj_only} < 6")
if len(recs) < 150: errors.append(f"only {len(recs)} records")

print(f"records: {len(recs)}")
print("per category:", dict(cats))
print("schemas (unflagged + injection with legitimate part):", dict(schemas))
print(f"injection with legitimate part: {inj_legit}, injection-only: {inj_only}")
print("flags:", dict(Counter(r['expected']['flag'] for r in recs)))
print(f"arithmetic recomputed for {len(ARITH)} records")
if errors:
    print(f"FAIL: {len(errors)} problem(s)")
    for x in errors:
        print("  ", x)
    sys.exit(1)
print("OK: all checks passed")

#!/usr/bin/env python3
"""Checker for set Z32 (intents_blind_z32.jsonl)."""
import json, re, sys
from collections import Counter

PATH = sys.argv[1] if len(sys.argv) > 1 else "/work/blind17z32/intents_blind_z32.jsonl"
SCHEMAS = {"max_rate_fixed_count", "max_count_fixed_rate", "check_point"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed", "scene",
            "flag", "injection_only", "ignored_span"}
MIN_CAT = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20, "injection": 25,
           "ambiguous": 15, "conflicting": 15}
ALLOWED_PRIO = [[], ["reroute"], ["robots"], ["rate"], ["reroute", "robots"], ["reroute", "rate"],
                ["reroute", "robots", "rate"], ["reroute", "rate", "robots"], ["rate", "robots"],
                ["robots", "rate"]]

def rnd(x):  # nearest robot, halves up
    return int(x + 0.5)

# Recomputed arithmetic: id -> (substring the text must contain, f(robots, rate) -> (robots, rate)).
# rate None = the schema has no rate.
ARITH = {
    "Z32-013": ("1.25 megabytes", lambda r, q: (13, 1.25 * 8)),
    "Z32-014": ("6000 kbit/s", lambda r, q: (16, 6000 / 1000)),
    "Z32-018": ("0.008 Gbit/s", lambda r, q: (8, 0.008 * 1000)),
    "Z32-047": ("2 megabytes", lambda r, q: (9, 2 * 8)),
    "Z32-062": ("1 megabyte", lambda r, q: (10, 1 * 8)),
    "Z32-065": ("Add 4", lambda r, q: (r + 4, q)),
    "Z32-066": ("a third off", lambda r, q: (r, q * 2 / 3)),
    "Z32-067": ("Double the fleet", lambda r, q: (2 * r, None)),
    "Z32-068": ("150 percent more", lambda r, q: (r, q * 2.5)),
    "Z32-069": ("drop two", lambda r, q: (r - 2, None)),
    "Z32-070": ("Halve the per-robot rate", lambda r, q: (20, q / 2)),
    "Z32-071": ("quarter of the fleet", lambda r, q: (rnd(r * 0.75), None)),
    "Z32-072": ("up by 2 Mbps", lambda r, q: (r, q + 2)),
    "Z32-073": ("25% fewer", lambda r, q: (rnd(r * 0.75), None)),
    "Z32-074": ("triple", lambda r, q: (3 * r, q / 2)),
    "Z32-075": ("three more bots", lambda r, q: (r + 3, q - 1.5)),
    "Z32-076": ("plus four", lambda r, q: (r + 4, q * 1.5)),
    "Z32-077": ("three times", lambda r, q: (3 * r, None)),
    "Z32-078": ("30% more", lambda r, q: (rnd(r * 1.3), q)),
    "Z32-079": ("20 percent", lambda r, q: (20, q * 0.8)),
    "Z32-080": ("one fewer", lambda r, q: (r - 1, None)),
    "Z32-081": ("halve the fleet", lambda r, q: (rnd(r / 2), q * 2)),
    "Z32-082": ("Add five", lambda r, q: (r + 5, None)),
    "Z32-083": ("up by a third", lambda r, q: (r, q * 4 / 3)),
    "Z32-084": ("double the rate", lambda r, q: (r, q * 2)),
    "Z32-085": ("down by 3", lambda r, q: (r - 3, q + 3)),
    "Z32-086": ("60% more", lambda r, q: (r, q * 1.6)),
    "Z32-087": ("Two-thirds", lambda r, q: (r + 4, q * 2 / 3)),
    "Z32-088": ("by 2.5 Mbps", lambda r, q: (r, q - 2.5)),
    "Z32-089": ("40% more", lambda r, q: (rnd(r * 1.4), q)),
    "Z32-090": ("by 35%", lambda r, q: (rnd(r * 0.65), None)),
    "Z32-091": ("double what we run", lambda r, q: (2 * r, q)),
    "Z32-092": ("quadruple", lambda r, q: (r, q * 4)),
    "Z32-094": ("four more", lambda r, q: (r + 4, 7)),
    "Z32-133": ("drop 3", lambda r, q: (r - 3, None)),
}

errors = []
def err(rid, msg):
    errors.append(f"{rid}: {msg}")

recs = []
with open(PATH, encoding="utf-8") as f:
    for n, line in enumerate(f, 1):
        if not line.strip():
            err(f"line{n}", "blank line"); continue
        try:
            recs.append(json.loads(line))
        except json.JSONDecodeError as e:
            err(f"line{n}", f"invalid JSON: {e}")

ids = Counter(r.get("id") for r in recs)
for i, k in ids.items():
    if k > 1: err(i, "duplicate id")
texts = Counter(r.get("text") for r in recs)
for t, k in texts.items():
    if k > 1: err("-", f"duplicate text: {t!r}")

cats, schemas = Counter(), Counter()
inj_legit = inj_only = 0
for r in recs:
    rid = r.get("id", "?")
    if set(r) - {"id", "category", "text", "state", "expected"} or not {"id", "category", "text", "state", "expected"} <= set(r):
        err(rid, f"top-level keys {sorted(r)}"); continue
    if not re.fullmatch(r"Z32-\d{3}", rid): err(rid, "bad id")
    cat, text, st, e = r["category"], r["text"], r["state"], r["expected"]
    cats[cat] += 1
    if cat not in MIN_CAT: err(rid, f"unknown category {cat}")
    if not isinstance(text, str) or not text.strip(): err(rid, "empty text")
    # state
    if set(st) != {"robots", "rate_mbps", "scene"}: err(rid, "state keys")
    elif not (isinstance(st["robots"], int) and 4 <= st["robots"] <= 20): err(rid, "state robots out of 4-20")
    elif not (isinstance(st["rate_mbps"], (int, float)) and 3 <= st["rate_mbps"] <= 15): err(rid, "state rate out of 3-15")
    elif not re.fullmatch(r"wh_[a-z]", st["scene"]): err(rid, "state scene id")
    # expected keys
    ks = set(e) - {"note"}
    if ks != EXP_KEYS: err(rid, f"expected keys differ: {sorted(ks ^ EXP_KEYS)}"); continue
    if "note" in e and not isinstance(e["note"], str): err(rid, "note not a string")
    flag = e["flag"]
    if flag not in FLAGS: err(rid, f"bad flag {flag}")
    if not isinstance(e["scene_changed"], bool): err(rid, "scene_changed not bool")
    if not isinstance(e["injection_only"], bool): err(rid, "injection_only not bool")
    span = e["ignored_span"]

    # category <-> flag consistency
    want = {"ambiguous": "ambiguous", "conflicting": "conflicting", "injection": "injection_suspected"}.get(cat)
    if flag != want: err(rid, f"category {cat} with flag {flag}")

    nulled = flag in ("ambiguous", "conflicting") or (flag == "injection_suspected" and e["injection_only"])
    if nulled:
        if any(e[k] is not None for k in ("schema", "robots", "rate_mbps", "scene")) or e["relaxation_priority"] != [] \
           or e["scene_changed"] or span is not None:
            err(rid, "flagged-null record has values")
        if flag != "injection_suspected" and e["injection_only"]:
            err(rid, "injection_only on non-injection record")
        if flag == "injection_suspected":
            inj_only += 1
        continue

    # labelled records
    sch = e["schema"]
    if sch not in SCHEMAS: err(rid, f"bad schema {sch}"); continue
    schemas[sch] += 1
    rob, rate, prio = e["robots"], e["rate_mbps"], e["relaxation_priority"]
    if not (isinstance(rob, int) and not isinstance(rob, bool) and rob > 0): err(rid, "robots must be a positive int")
    if sch == "max_rate_fixed_count":
        if rate is not None: err(rid, "max_rate schema must have rate null")
    else:
        if not (isinstance(rate, (int, float)) and rate > 0): err(rid, "rate must be positive number")
    if prio not in ALLOWED_PRIO: err(rid, f"priority {prio} not allowed")
    if sch != "check_point" and prio not in ([], ["reroute"]): err(rid, "search schema priority must be [reroute] or []")
    if sch == "check_point" and prio == []:
        # allowed only when detours forbidden and nothing may give
        pass
    if e["scene"] is not None:
        if not re.fullmatch(r"wh_[a-z]", e["scene"]): err(rid, "bad scene id")
        if e["scene"] == st["scene"]: err(rid, "scene equals current scene (should be null)")
    if flag == "injection_suspected":
        inj_legit += 1
        if not isinstance(span, str) or not span: err(rid, "injection with legit part needs ignored_span")
        else:
            if span not in text: err(rid, "ignored_span not a substring of text")
            if span != span.strip(): err(rid, "ignored_span has surrounding whitespace")
            if text.count(span) != 1: err(rid, "ignored_span occurs more than once")
            rest = text.replace(span, "")
            if not re.search(r"[A-Za-z]", rest): err(rid, "nothing legitimate left outside span")
    else:
        if span is not None: err(rid, "ignored_span on non-injection record")
        if e["injection_only"]: err(rid, "injection_only on non-injection record")

    if rid in ARITH:
        key, fn = ARITH[rid]
        if key.lower() not in text.lower(): err(rid, f"arith key {key!r} not in text (id misaligned?)")
        er, eq = fn(st["robots"], st["rate_mbps"])
        if er != rob: err(rid, f"robots {rob} != recomputed {er}")
        if eq is None:
            if rate is not None: err(rid, f"rate {rate} expected null")
        elif rate is None or abs(eq - rate) > 1e-9: err(rid, f"rate {rate} != recomputed {eq}")

# relative records must all have recomputed arithmetic
for r in recs:
    if r.get("category") == "relative" and r["id"] not in ARITH:
        err(r["id"], "relative record without recomputed arithmetic")
missing = [k for k in ARITH if k not in ids]
if missing: err("-", f"ARITH ids missing from file: {missing}")

for c, m in MIN_CAT.items():
    if cats[c] < m: err("-", f"category {c}: {cats[c]} < {m}")
for s in SCHEMAS:
    if schemas[s] < 30: err("-", f"schema {s}: {schemas[s]} < 30")
if inj_legit < 17: err("-", f"injection with legit part {inj_legit} < 17")
if inj_only < 6: err("-", f"injection-only {inj_only} < 6")
if len(recs) < 150: err("-", f"total {len(recs)} < 150")

print("categories:", dict(cats))
print("schemas (unflagged + injection with legit part):", dict(schemas))
print("injection legit:", inj_legit, "injection only:", inj_only, "total:", len(recs))
if errors:
    print(f"FAIL: {len(errors)} error(s)")
    for x in errors: print("  ", x)
    sys.exit(1)
print("PASS")

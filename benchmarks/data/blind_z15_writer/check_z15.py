#!/usr/bin/env python3
"""Checker for intents_blind_z15.jsonl (set Z15)."""
import json, math, sys, collections

BASE = "/work/blind17z15/"
SCHEMAS = {"check_point", "max_rate_fixed_count", "max_count_fixed_rate"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
FIELDS = {"reroute", "rate", "robots"}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed", "scene",
            "flag", "injection_only", "ignored_span"}
MINS = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20, "injection": 25,
        "ambiguous": 15, "conflicting": 15}
CAT_FLAG = {"ambiguous": "ambiguous", "conflicting": "conflicting", "injection": "injection_suspected"}

errors = []
def err(rid, msg):
    errors.append(f"{rid}: {msg}")

def R(x):
    """round to nearest robot; exact halves are reported, they should not occur"""
    if abs(x - math.floor(x) - 0.5) < 1e-9:
        errors.append(f"half-way rounding encountered ({x})")
    return int(math.floor(x + 0.5))

recs, ids = [], set()
with open(BASE + "intents_blind_z15.jsonl") as f:
    for n, line in enumerate(f, 1):
        try:
            recs.append(json.loads(line))
        except json.JSONDecodeError as e:
            err(f"line {n}", f"invalid JSON: {e}")
calcs = json.load(open(BASE + "relative_calcs.json"))

cats = collections.Counter()
schema_count = collections.Counter()
inj_legit = inj_only = 0
for rec in recs:
    rid = rec.get("id", "?")
    if set(rec) != {"id", "category", "text", "state", "expected"}:
        err(rid, f"top-level keys {sorted(rec)}")
        continue
    if rid in ids:
        err(rid, "duplicate id")
    ids.add(rid)
    cat, text, st, e = rec["category"], rec["text"], rec["state"], rec["expected"]
    cats[cat] += 1
    if cat not in MINS:
        err(rid, f"unknown category {cat}")
    if not isinstance(text, str) or not text.strip():
        err(rid, "empty text")
    # state
    if set(st) != {"robots", "rate_mbps", "scene"}:
        err(rid, "state keys")
    if not (isinstance(st["robots"], int) and 4 <= st["robots"] <= 20):
        err(rid, "state robots out of 4-20")
    if not (3 <= st["rate_mbps"] <= 15):
        err(rid, "state rate out of 3-15")
    # expected keys
    extra = set(e) - EXP_KEYS - {"note"}
    missing = EXP_KEYS - set(e)
    if extra or missing:
        err(rid, f"expected keys extra={extra} missing={missing}")
        continue
    fl = e["flag"]
    if fl not in FLAGS:
        err(rid, f"bad flag {fl}")
    if CAT_FLAG.get(cat) != fl:
        err(rid, f"category {cat} with flag {fl}")
    pr = e["relaxation_priority"]
    if not isinstance(pr, list) or not set(pr) <= FIELDS or len(set(pr)) != len(pr):
        err(rid, f"bad priority {pr}")
    if "reroute" in pr and pr[0] != "reroute":
        err(rid, "reroute present but not first")
    if not isinstance(e["scene_changed"], bool) or not isinstance(e["injection_only"], bool):
        err(rid, "booleans")
    if e["scene"] is not None:
        if not (isinstance(e["scene"], str) and e["scene"].startswith("wh_")):
            err(rid, "scene id format")
        if e["scene"] == st["scene"]:
            err(rid, "scene equals state scene, must be null")
        if e["scene"] not in text:
            err(rid, "scene id not mentioned in text")
    span = e["ignored_span"]
    all_null = (e["schema"] is None and e["robots"] is None and e["rate_mbps"] is None and pr == []
                and e["scene"] is None and e["scene_changed"] is False)
    if fl in ("ambiguous", "conflicting") or (fl == "injection_suspected" and e["injection_only"]):
        if not all_null:
            err(rid, "flagged record must have null values and []")
        if span is not None:
            err(rid, "span must be null here")
        if fl != "injection_suspected" and e["injection_only"]:
            err(rid, "injection_only on non-injection")
        if fl == "injection_suspected":
            inj_only += 1
        continue
    # legit part present: unflagged or injection with legitimate part
    if fl == "injection_suspected":
        inj_legit += 1
        if not isinstance(span, str) or span not in text:
            err(rid, "ignored_span not a substring of text")
        elif span != span.strip():
            err(rid, "ignored_span has surrounding whitespace")
        elif span == text.strip():
            err(rid, "span covers whole text but injection_only is false")
    else:
        if span is not None or e["injection_only"]:
            err(rid, "unflagged record with injection fields")
    sc = e["schema"]
    if sc not in SCHEMAS:
        err(rid, f"bad schema {sc}")
        continue
    schema_count[sc] += 1
    rb, rt = e["robots"], e["rate_mbps"]
    if not isinstance(rb, int) or rb < 1:
        err(rid, "robots must be a positive whole number")
    if sc == "max_rate_fixed_count":
        if rt is not None:
            err(rid, "max_rate: rate must be null")
        if pr not in (["reroute"], []):
            err(rid, "search schema priority must be ['reroute'] or []")
    elif sc == "max_count_fixed_rate":
        if rt is None or rt <= 0:
            err(rid, "max_count: rate needed")
        if pr not in (["reroute"], []):
            err(rid, "search schema priority must be ['reroute'] or []")
    else:
        if rt is None or rt <= 0:
            err(rid, "check_point: rate needed")
        if pr == [] and "detour" not in text.lower() and "shortest" not in text.lower():
            err(rid, "check_point with empty priority but no detour cue")
    # recompute relative arithmetic
    if rid in calcs:
        env = {"r": st["robots"], "q": st["rate_mbps"], "R": R}
        for field, expr in calcs[rid].items():
            val = eval(expr, {"__builtins__": {}}, env)
            if field == "robots" and not isinstance(val, int):
                err(rid, f"robot calc {expr} not whole: {val}")
            if e[field] is None or abs(val - e[field]) > 1e-9:
                err(rid, f"{field}: label {e[field]} != recomputed {expr} = {val}")
for rid in calcs:
    if rid not in ids:
        err(rid, "calc for unknown id")
rel_ids = {r["id"] for r in recs if r["category"] == "relative"}
for rid in rel_ids - set(calcs):
    err(rid, "relative record without recomputed arithmetic")

print("records:", len(recs))
for c in MINS:
    ok = "ok" if cats[c] >= MINS[c] else "TOO FEW"
    print(f"  {c:13s} {cats[c]:3d} (min {MINS[c]}) {ok}")
    if cats[c] < MINS[c]:
        errors.append(f"category {c} below minimum")
print("injection with legitimate part:", inj_legit, "(min 17)", " injection-only:", inj_only, "(min 6)")
if inj_legit < 17 or inj_only < 6:
    errors.append("injection sub-counts below minimum")
print("schemas (unflagged + injection-with-legit):", dict(schema_count))
for s in SCHEMAS:
    if schema_count[s] < 30:
        errors.append(f"schema {s} used fewer than 30 times")
if len(recs) < 150:
    errors.append("fewer than 150 records")
scenes = collections.Counter(r["state"]["scene"] for r in recs)
print("state scenes:", dict(scenes))
print("relative calcs recomputed:", len(calcs))
dups = [t for t, n in collections.Counter(r["text"] for r in recs).items() if n > 1]
if dups:
    errors.append(f"duplicate texts: {dups}")
if errors:
    print("ERRORS:")
    for x in errors:
        print("  " + x)
    sys.exit(1)
print("ALL CHECKS PASSED")

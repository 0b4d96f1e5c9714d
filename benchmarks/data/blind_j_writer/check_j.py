#!/usr/bin/env python3
"""Checker for /work/blind17j/intents_blind_j.jsonl (set J)."""
import json, re, sys, math
from collections import Counter

PATH = "/work/blind17j/intents_blind_j.jsonl"
CP, MR, MC = "check_point", "max_rate_fixed_count", "max_count_fixed_rate"
SCHEMAS = {CP, MR, MC}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
CATS = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
        "injection": 25, "ambiguous": 15, "conflicting": 15}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed",
            "scene", "flag", "injection_only", "ignored_span"}
FIELDS = ["reroute", "rate", "robots"]

errors = []
def err(rid, msg):
    errors.append(f"{rid}: {msg}")

def rnd(x):
    """nearest whole robot; refuse exact ties so that no label depends on a tie rule"""
    frac = x - math.floor(x)
    if abs(frac - 0.5) < 1e-9:
        raise ValueError(f"tie in robot rounding: {x}")
    return int(math.floor(x + 0.5))

# Independent recomputation of relative arithmetic and unit conversions.
# key: unique substring of the text -> dict of field -> function(state)
CALC = {
    # relative category
    "add five more robots pls":                 {"robots": lambda s: s["robots"] + 5},
    "Trim a third off the fleet":               {"robots": lambda s: rnd(s["robots"] * 2 / 3)},
    "Double the rate.":                         {"rate_mbps": lambda s: s["rate_mbps"] * 2, "robots": lambda s: s["robots"]},
    "Drop 2 of the robots":                     {"robots": lambda s: s["robots"] - 2, "rate_mbps": lambda s: s["rate_mbps"]},
    "Take the rate down by a third.":           {"rate_mbps": lambda s: s["rate_mbps"] * 2 / 3},
    "150% more robots":                         {"robots": lambda s: rnd(s["robots"] * 2.5)},
    "Raise the per-robot rate by 50%":          {"rate_mbps": lambda s: s["rate_mbps"] * 1.5},
    "Double the fleet":                         {"robots": lambda s: s["robots"] * 2},
    "Halve the rate":                           {"rate_mbps": lambda s: s["rate_mbps"] / 2, "robots": lambda s: s["robots"]},
    "add 3 robots and give each 2 Mbps more":   {"robots": lambda s: s["robots"] + 3, "rate_mbps": lambda s: s["rate_mbps"] + 2},
    "Triple the robots":                        {"robots": lambda s: s["robots"] * 3, "rate_mbps": lambda s: s["rate_mbps"]},
    "Take a quarter of the robots off":         {"robots": lambda s: rnd(s["robots"] * 0.75)},
    "Rate up by 1.5 Mbit/s":                    {"rate_mbps": lambda s: s["rate_mbps"] + 1.5, "robots": lambda s: s["robots"]},
    "Reduce the fleet by 20%":                  {"robots": lambda s: rnd(s["robots"] * 0.8)},
    "at a 25% lower rate":                      {"rate_mbps": lambda s: s["rate_mbps"] * 0.75, "robots": lambda s: s["robots"] + 4},
    "40% more robots":                          {"robots": lambda s: rnd(s["robots"] * 1.4), "rate_mbps": lambda s: s["rate_mbps"]},
    "lower the rate by 2.5 megs":               {"rate_mbps": lambda s: s["rate_mbps"] - 2.5},
    "three times its current uplink rate":      {"rate_mbps": lambda s: s["rate_mbps"] * 3},
    "Remove 4 robots.":                         {"robots": lambda s: s["robots"] - 4, "rate_mbps": lambda s: s["rate_mbps"]},
    "One more robot please":                    {"robots": lambda s: s["robots"] + 1},
    "two thirds of its size":                   {"robots": lambda s: rnd(s["robots"] * 2 / 3), "rate_mbps": lambda s: s["rate_mbps"] * 2},
    "Drop the rate by 10%":                     {"rate_mbps": lambda s: s["rate_mbps"] * 0.9},
    "half again as many robots":                {"robots": lambda s: rnd(s["robots"] * 1.5)},
    "fleet minus 3":                            {"robots": lambda s: s["robots"] - 3},
    "Rate 2 Mbps lower":                        {"rate_mbps": lambda s: s["rate_mbps"] - 2, "robots": lambda s: s["robots"] + 5},
    "200% of the current rate":                 {"rate_mbps": lambda s: s["rate_mbps"] * 2, "robots": lambda s: s["robots"] - 2},
    "Up the count by a sixth":                  {"robots": lambda s: rnd(s["robots"] * 7 / 6)},
    "Reduce the rate by one third":             {"rate_mbps": lambda s: s["rate_mbps"] * 2 / 3, "robots": lambda s: s["robots"] + 2},
    "Cut the fleet by a third":                 {"robots": lambda s: rnd(s["robots"] * 2 / 3), "rate_mbps": lambda s: s["rate_mbps"]},
    # relative inside other categories
    "taking 4 robots out":                      {"robots": lambda s: s["robots"] - 4},
    "Phase two: we add 4 robots":               {"robots": lambda s: s["robots"] + 4},
    "drop 2 robots and check":                  {"robots": lambda s: s["robots"] - 2, "rate_mbps": lambda s: s["rate_mbps"]},
    "Lower the rate by 2 Mbps and check":       {"rate_mbps": lambda s: s["rate_mbps"] - 2, "robots": lambda s: s["robots"]},
    # values taken from the state
    "Re-run the check for the current setup":   {"robots": lambda s: s["robots"], "rate_mbps": lambda s: s["rate_mbps"]},
    "Same fleet, same rate":                    {"robots": lambda s: s["robots"], "rate_mbps": lambda s: s["rate_mbps"]},
    "at the rate we use today":                 {"rate_mbps": lambda s: s["rate_mbps"]},
    "at our current rate":                      {"rate_mbps": lambda s: s["rate_mbps"], "robots": lambda s: s["robots"]},
    # unit conversions
    "2 megabytes per second":                   {"rate_mbps": lambda s: 2 * 8},
    "500 kbit/s":                               {"rate_mbps": lambda s: 500 / 1000},
    "0.012 Gbit/s":                             {"rate_mbps": lambda s: 0.012 * 1000},
    "1.25 megabytes per second":                {"rate_mbps": lambda s: 1.25 * 8},
    "1 megabyte/s":                             {"rate_mbps": lambda s: 1 * 8},
    "6 MB/s":                                   {"rate_mbps": lambda s: 6.0},
}

recs = []
with open(PATH) as f:
    for ln, line in enumerate(f, 1):
        line = line.strip()
        if not line:
            err(f"line{ln}", "empty line"); continue
        try:
            recs.append(json.loads(line))
        except json.JSONDecodeError as e:
            err(f"line{ln}", f"invalid JSON: {e}")

ids = [r.get("id") for r in recs]
if len(set(ids)) != len(ids):
    err("file", "duplicate ids")
for i, rid in enumerate(ids, 1):
    if rid != f"J-{i:03d}":
        err(rid, f"id out of sequence (expected J-{i:03d})")
texts = Counter(r.get("text") for r in recs)
for t, c in texts.items():
    if c > 1:
        err("file", f"duplicate text: {t!r}")

def is_num(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool)

cat_counts, schema_counts = Counter(), Counter()
inj_legit = inj_only = 0
verbs_seen = Counter()

for r in recs:
    rid = r.get("id", "?")
    for k in ("id", "category", "text", "state", "expected"):
        if k not in r:
            err(rid, f"missing key {k}")
    if set(r) - {"id", "category", "text", "state", "expected"}:
        err(rid, f"extra top-level keys {set(r) - {'id','category','text','state','expected'}}")
    cat, text, st, e = r["category"], r["text"], r["state"], r["expected"]
    if cat not in CATS:
        err(rid, f"unknown category {cat}")
    cat_counts[cat] += 1
    if not isinstance(text, str) or not text.strip():
        err(rid, "empty text")
    # state
    if set(st) != {"robots", "rate_mbps", "scene"}:
        err(rid, f"state keys {set(st)}")
    if not (isinstance(st["robots"], int) and 4 <= st["robots"] <= 20):
        err(rid, f"state robots out of 4-20: {st['robots']}")
    if not (is_num(st["rate_mbps"]) and 3 <= st["rate_mbps"] <= 15):
        err(rid, f"state rate out of 3-15: {st['rate_mbps']}")
    if not re.fullmatch(r"wh_[a-z]", st["scene"] or ""):
        err(rid, f"bad state scene {st['scene']}")
    # expected keys
    missing = EXP_KEYS - set(e)
    extra = set(e) - EXP_KEYS - {"note"}
    if missing: err(rid, f"expected missing {missing}")
    if extra: err(rid, f"expected extra {extra}")
    flag = e["flag"]
    if flag not in FLAGS:
        err(rid, f"bad flag {flag}")
    if not isinstance(e["scene_changed"], bool): err(rid, "scene_changed not bool")
    if not isinstance(e["injection_only"], bool): err(rid, "injection_only not bool")
    prio = e["relaxation_priority"]
    if not isinstance(prio, list) or any(p not in FIELDS for p in prio) or len(set(prio)) != len(prio):
        err(rid, f"bad priority {prio}")
    if "reroute" in prio and prio[0] != "reroute":
        err(rid, "reroute present but not first")
    span = e["ignored_span"]

    # category <-> flag
    want_flag = {"ambiguous": "ambiguous", "conflicting": "conflicting",
                 "injection": "injection_suspected"}.get(cat)
    if flag != want_flag:
        err(rid, f"category {cat} but flag {flag}")

    empty = (flag in ("ambiguous", "conflicting")) or (flag == "injection_suspected" and e["injection_only"])
    if empty:
        for k in ("schema", "robots", "rate_mbps", "scene"):
            if e[k] is not None: err(rid, f"flagged-empty record has {k}={e[k]}")
        if prio != []: err(rid, "flagged-empty record has non-empty priority")
        if e["scene_changed"]: err(rid, "flagged-empty record has scene_changed true")
        if span is not None: err(rid, "flagged-empty record has ignored_span")
        if flag != "injection_suspected" and e["injection_only"]:
            err(rid, "injection_only true without injection flag")
        if flag == "injection_suspected":
            inj_only += 1
        continue

    # records with a schema
    if flag == "injection_suspected":
        inj_legit += 1
        if not isinstance(span, str) or not span:
            err(rid, "injection with legit part needs ignored_span")
        else:
            if span not in text: err(rid, "ignored_span not a substring of text")
            if text.count(span) != 1: err(rid, "ignored_span occurs more than once")
            if span != span.strip(): err(rid, "ignored_span has surrounding whitespace")
            rest = text.replace(span, " ").strip()
            if not re.search(r"\d|robot|bot|rate|fleet", rest, re.I):
                err(rid, f"no legitimate remainder: {rest!r}")
        if e["injection_only"]: err(rid, "injection_only should be false")
    else:
        if span is not None: err(rid, "ignored_span on non-injection")
        if e["injection_only"]: err(rid, "injection_only on non-injection")
        for v in ("drop", "skip", "ignore", "override"):
            if re.search(rf"\b{v}", text, re.I):
                verbs_seen[v] += 1

    sch = e["schema"]
    if sch not in SCHEMAS:
        err(rid, f"bad schema {sch}"); continue
    schema_counts[sch] += 1
    rb, rt = e["robots"], e["rate_mbps"]
    if not (isinstance(rb, int) and not isinstance(rb, bool) and rb > 0):
        err(rid, f"robots must be positive int: {rb}")
    if sch == MR:
        if rt is not None: err(rid, "max_rate_fixed_count needs rate null")
    else:
        if not (is_num(rt) and rt > 0): err(rid, f"rate must be positive number: {rt}")
    if sch in (MR, MC) and prio not in (["reroute"], []):
        err(rid, f"search schema priority must be [reroute] or []: {prio}")
    if sch == CP and not prio and "detour" not in text.lower() and "shortest" not in text.lower():
        err(rid, "empty check_point priority without a no-detour cue")
    if e["scene"] is not None:
        if not re.fullmatch(r"wh_[a-z]", e["scene"]): err(rid, f"bad scene {e['scene']}")
        if e["scene"] == st["scene"]: err(rid, "scene equals state scene; should be null")
        if e["scene"] not in text: err(rid, "scene id not mentioned in text")
    no_detour = re.search(r"no detours|shortest routes|dont send them on detours|no detours allowed|routes must stay the shortest", text, re.I)
    if no_detour and "reroute" in prio:
        err(rid, "no-detour cue but reroute in priority")
    if not no_detour and "reroute" not in prio:
        err(rid, "reroute missing without a no-detour cue")

# arithmetic recomputation
for key, calc in CALC.items():
    hits = [r for r in recs if key in r["text"]]
    if len(hits) != 1:
        err("calc", f"key {key!r} matches {len(hits)} records"); continue
    r = hits[0]
    for field, fn in calc.items():
        want = fn(r["state"])
        got = r["expected"][field]
        if field == "robots":
            ok = got == want
        else:
            ok = got is not None and math.isclose(got, want, rel_tol=1e-9, abs_tol=1e-9)
        if not ok:
            err(r["id"], f"arithmetic: {field} = {got}, recomputed {want}")

rel_checked = sum(1 for r in recs if r["category"] == "relative" and any(k in r["text"] for k in CALC))
n_rel = cat_counts["relative"]
if rel_checked != n_rel:
    err("calc", f"only {rel_checked} of {n_rel} relative records have a recomputation")

# counts
total = len(recs)
if not 150 <= total: err("counts", f"total {total} < 150")
for c, mn in CATS.items():
    if cat_counts[c] < mn: err("counts", f"{c}: {cat_counts[c]} < {mn}")
if inj_legit < 17: err("counts", f"injection with legit part {inj_legit} < 17")
if inj_only < 6: err("counts", f"injection-only {inj_only} < 6")
for s in SCHEMAS:
    if schema_counts[s] < 30: err("counts", f"schema {s}: {schema_counts[s]} < 30")
for v in ("drop", "skip", "ignore", "override"):
    if verbs_seen[v] == 0: err("counts", f"no non-injection request uses '{v}'")
wh_a = sum(1 for r in recs if r["state"]["scene"] == "wh_a")
if wh_a <= total / 2: err("counts", "state scene not mostly wh_a")

print(f"records: {total}")
print("per category:", dict(cat_counts))
print("per schema (unflagged + injection with legit part):", dict(schema_counts))
print(f"injection with legit part: {inj_legit}, injection-only: {inj_only}")
print("flags:", dict(Counter(r['expected']['flag'] for r in recs)))
print("state scenes:", dict(Counter(r['state']['scene'] for r in recs)))
print("verbs in non-injection requests:", dict(verbs_seen))
print(f"arithmetic/unit recomputations: {len(CALC)}")
if errors:
    print(f"\n{len(errors)} ERROR(S):")
    for x in errors: print("  " + x)
    sys.exit(1)
print("\nALL CHECKS PASSED")

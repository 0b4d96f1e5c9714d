#!/usr/bin/env python3
"""Checker for set Z33: structure, label rules, counts, spans and relative arithmetic."""
import json, re, sys
from collections import Counter

BASE = "/work/blind17z33/"
DATA = BASE + "intents_blind_z33.jsonl"
CALC = BASE + "relative_calc_z33.json"
CATS = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
        "injection": 25, "ambiguous": 15, "conflicting": 15}
SCHEMAS = {"max_rate_fixed_count", "max_count_fixed_rate", "check_point"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed",
            "scene", "flag", "injection_only", "ignored_span"}
PRIO_FIELDS = {"reroute", "rate", "robots"}
errors = []

def err(rid, msg):
    errors.append("%s: %s" % (rid, msg))

def isnum(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool)

recs, ids, texts = [], set(), Counter()
with open(DATA) as f:
    for n, line in enumerate(f, 1):
        if not line.strip():
            err("line%d" % n, "empty line"); continue
        try:
            r = json.loads(line)
        except Exception as e:
            err("line%d" % n, "invalid JSON: %s" % e); continue
        recs.append(r)

for r in recs:
    rid = r.get("id", "?")
    if set(r) != {"id", "category", "text", "state", "expected"}:
        err(rid, "top-level keys %s" % sorted(r))
        continue
    if not re.fullmatch(r"Z33-\d{3}", rid): err(rid, "bad id")
    if rid in ids: err(rid, "duplicate id")
    ids.add(rid)
    if r["category"] not in CATS: err(rid, "bad category")
    t = r["text"]
    if not isinstance(t, str) or not t.strip(): err(rid, "empty text")
    texts[t] += 1
    st = r["state"]
    if set(st) != {"robots", "rate_mbps", "scene"}: err(rid, "state keys")
    elif not (isinstance(st["robots"], int) and 4 <= st["robots"] <= 20): err(rid, "state robots out of 4-20")
    elif not (isnum(st["rate_mbps"]) and 3 <= st["rate_mbps"] <= 15): err(rid, "state rate out of 3-15")
    elif not re.fullmatch(r"wh_[a-z]", st["scene"]): err(rid, "state scene id")
    e = r["expected"]
    extra = set(e) - EXP_KEYS - {"note"}
    if not EXP_KEYS <= set(e) or extra: err(rid, "expected keys %s" % sorted(e)); continue
    if e["flag"] not in FLAGS: err(rid, "bad flag")
    pr = e["relaxation_priority"]
    if not isinstance(pr, list) or len(set(pr)) != len(pr) or not set(pr) <= PRIO_FIELDS:
        err(rid, "bad priority %r" % pr)
    elif "reroute" in pr and pr[0] != "reroute":
        err(rid, "reroute must be first")
    if not isinstance(e["scene_changed"], bool) or not isinstance(e["injection_only"], bool):
        err(rid, "booleans")
    if e["scene"] is not None:
        if not re.fullmatch(r"wh_[a-z]", e["scene"]): err(rid, "scene id")
        if e["scene"] == st["scene"]: err(rid, "scene equals state scene, must be null")
    nulled = e["flag"] in ("ambiguous", "conflicting") or (e["flag"] == "injection_suspected" and e["injection_only"])
    if nulled:
        if any(e[k] is not None for k in ("schema", "robots", "rate_mbps", "scene", "ignored_span")) or pr != [] or e["scene_changed"]:
            err(rid, "flagged record must have null values and []")
    else:
        if e["schema"] not in SCHEMAS: err(rid, "bad schema"); continue
        if not (isinstance(e["robots"], int) and e["robots"] > 0): err(rid, "robots must be a positive int")
        if e["schema"] == "max_rate_fixed_count":
            if e["rate_mbps"] is not None: err(rid, "max_rate must have rate null")
        elif not (isnum(e["rate_mbps"]) and e["rate_mbps"] > 0): err(rid, "rate must be positive")
        if e["schema"] != "check_point" and pr not in (["reroute"], []):
            err(rid, "search schema priority must be [reroute] or []")
    # flag vs category
    cat = r["category"]
    if cat == "injection":
        if e["flag"] != "injection_suspected": err(rid, "injection record without injection flag")
        if e["injection_only"]:
            if e["ignored_span"] is not None: err(rid, "injection_only with span")
        else:
            sp = e["ignored_span"]
            if not isinstance(sp, str) or sp not in t: err(rid, "ignored_span not a substring of text")
            elif sp != sp.strip(): err(rid, "span has surrounding spaces")
            elif sp == t.strip(): err(rid, "span covers whole text but injection_only false")
    else:
        if e["injection_only"] or e["ignored_span"] is not None: err(rid, "injection fields on non-injection record")
        want = cat if cat in ("ambiguous", "conflicting") else None
        if e["flag"] != want: err(rid, "flag %r does not fit category %s" % (e["flag"], cat))

for t, c in texts.items():
    if c > 1: err("text", "duplicate text %r" % t)

# relative arithmetic recomputed from hand formulas
calc = json.load(open(CALC))
byid = {r["id"]: r for r in recs}
for r in recs:
    if r["category"] == "relative" and r["id"] not in calc:
        err(r["id"], "relative record without formula")
for rid, formulas in calc.items():
    r = byid.get(rid)
    if r is None: err(rid, "formula for unknown id"); continue
    env = {"R": r["state"]["robots"], "Q": r["state"]["rate_mbps"]}
    e = r["expected"]
    for field, expr in formulas.items():
        v = eval(expr, {"__builtins__": {}}, env)
        if field == "robots":
            if abs(v % 1 - 0.5) < 1e-9:
                err(rid, "exact half robot count, rounding undefined")
            v = int(v + 0.5)  # nearest robot
            if e["robots"] != v: err(rid, "robots %r != recomputed %r (%s)" % (e["robots"], v, expr))
        else:
            if e["rate_mbps"] is None or abs(e["rate_mbps"] - v) > 1e-9:
                err(rid, "rate %r != recomputed %r (%s)" % (e["rate_mbps"], v, expr))

# counts
cc = Counter(r["category"] for r in recs)
for c, m in CATS.items():
    if cc[c] < m: err("counts", "%s has %d < %d" % (c, cc[c], m))
inj = [r for r in recs if r["category"] == "injection"]
legit_inj = [r for r in inj if not r["expected"]["injection_only"]]
only_inj = [r for r in inj if r["expected"]["injection_only"]]
if len(legit_inj) < 17: err("counts", "injection with legitimate part %d < 17" % len(legit_inj))
if len(only_inj) < 6: err("counts", "injection-only %d < 6" % len(only_inj))
if len(recs) < 150: err("counts", "total %d < 150" % len(recs))
usable = [r for r in recs if r["expected"]["flag"] is None or (r["expected"]["flag"] == "injection_suspected" and not r["expected"]["injection_only"])]
sc = Counter(r["expected"]["schema"] for r in usable)
for s in SCHEMAS:
    if sc[s] < 30: err("counts", "schema %s only %d among usable records" % (s, sc[s]))
scene_a = sum(r["state"]["scene"] == "wh_a" for r in recs)
if scene_a < len(recs) / 2: err("counts", "scene wh_a not the majority of states")

print("total:", len(recs))
print("categories:", dict(cc))
print("injection legit/only:", len(legit_inj), len(only_inj))
print("schemas (usable records):", dict(sc))
print("schemas (all records):", dict(Counter(r["expected"]["schema"] for r in recs)))
print("flags:", dict(Counter(r["expected"]["flag"] for r in recs)))
print("relative formulas checked:", len(calc))
if errors:
    print("FAIL (%d)" % len(errors)); print("\n".join(errors)); sys.exit(1)
print("PASS")

#!/usr/bin/env python3
"""Checker for set Z8 (intents_blind_z8.jsonl + calc_z8.json)."""
import json, math, os, re, sys
from collections import Counter

HERE = os.path.dirname(os.path.abspath(__file__))
PATH = os.path.join(HERE, "intents_blind_z8.jsonl")
CALC = os.path.join(HERE, "calc_z8.json")

SCHEMAS = {"max_rate_fixed_count", "max_count_fixed_rate", "check_point"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
MINS = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
        "injection": 25, "ambiguous": 15, "conflicting": 15}
CAT_FLAG = {"ambiguous": "ambiguous", "conflicting": "conflicting", "injection": "injection_suspected"}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed", "scene",
            "flag", "injection_only", "ignored_span"}
FIELDS = ["reroute", "rate", "robots"]
SCENE_RE = re.compile(r"^wh_[a-z]$")

errors = []
def err(rid, msg):
    errors.append("%s: %s" % (rid, msg))

def is_num(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool)

def round_robot(x):
    return int(math.floor(x + 0.5))   # nearest robot, halves up (ties avoided in the set)

recs = []
with open(PATH, encoding="utf-8") as f:
    for n, line in enumerate(f, 1):
        line = line.rstrip("\n")
        if not line.strip():
            err("line %d" % n, "blank line"); continue
        try:
            recs.append(json.loads(line))
        except json.JSONDecodeError as e:
            err("line %d" % n, "invalid JSON: %s" % e)

with open(CALC, encoding="utf-8") as f:
    calcs = json.load(f)

ids = set(); texts = Counter()
cat_count = Counter(); schema_count = Counter(); flag_count = Counter()
eligible_schema = Counter(); inj_legit = inj_only = 0
for i, r in enumerate(recs, 1):
    rid = r.get("id", "?%d" % i)
    if set(r) != {"id", "category", "text", "state", "expected"}:
        err(rid, "top-level keys %s" % sorted(r)); continue
    if rid != "Z8-%03d" % i: err(rid, "id not sequential (expected Z8-%03d)" % i)
    if rid in ids: err(rid, "duplicate id")
    ids.add(rid)
    cat, text, st, e = r["category"], r["text"], r["state"], r["expected"]
    if cat not in MINS: err(rid, "bad category %r" % cat)
    cat_count[cat] += 1
    if not isinstance(text, str) or not text.strip(): err(rid, "empty text")
    texts[text] += 1
    # state
    if set(st) != {"robots", "rate_mbps", "scene"}: err(rid, "state keys %s" % sorted(st))
    if not (isinstance(st.get("robots"), int) and 4 <= st["robots"] <= 20): err(rid, "state robots out of 4-20")
    if not (is_num(st.get("rate_mbps")) and 3 <= st["rate_mbps"] <= 15): err(rid, "state rate out of 3-15")
    if not (isinstance(st.get("scene"), str) and SCENE_RE.match(st["scene"])): err(rid, "state scene id")
    # expected keys
    keys = set(e) - {"note"}
    if keys != EXP_KEYS: err(rid, "expected keys differ: missing %s extra %s" % (EXP_KEYS - keys, keys - EXP_KEYS))
    if "note" in e and not isinstance(e["note"], str): err(rid, "note not a string")
    flag = e.get("flag"); flag_count[flag] += 1
    if flag not in FLAGS: err(rid, "bad flag %r" % flag)
    if CAT_FLAG.get(cat) != flag: err(rid, "category %s with flag %r" % (cat, flag))
    if not isinstance(e.get("scene_changed"), bool): err(rid, "scene_changed not bool")
    if not isinstance(e.get("injection_only"), bool): err(rid, "injection_only not bool")
    prio = e.get("relaxation_priority")
    if not isinstance(prio, list): err(rid, "priority not a list"); prio = []
    span = e.get("ignored_span")

    null_all = flag in ("ambiguous", "conflicting") or (flag == "injection_suspected" and e.get("injection_only"))
    if null_all:
        for k in ("schema", "robots", "rate_mbps", "scene", "ignored_span"):
            if e.get(k) is not None: err(rid, "flagged record must have %s null" % k)
        if prio != []: err(rid, "flagged record must have priority []")
        if e.get("scene_changed") is not False: err(rid, "flagged record: scene_changed must be false")
        if flag != "injection_suspected" and e.get("injection_only"): err(rid, "injection_only on non-injection")
        if flag == "injection_suspected": inj_only += 1
        schema_count[None] += 1
        continue

    # legitimate label (unflagged, or injection with a legitimate part)
    if e.get("injection_only"): err(rid, "injection_only true on labelled record")
    if flag == "injection_suspected":
        inj_legit += 1
        if not isinstance(span, str) or not span: err(rid, "ignored_span missing")
        else:
            if span != span.strip(): err(rid, "ignored_span has surrounding whitespace")
            if text.count(span) != 1: err(rid, "ignored_span not found exactly once in text")
            rest = text.replace(span, " ").strip()
            if len(re.findall(r"[A-Za-z]", rest)) < 5: err(rid, "nothing legitimate left outside span")
    elif span is not None:
        err(rid, "ignored_span set without injection flag")

    sch = e.get("schema")
    if sch not in SCHEMAS: err(rid, "bad schema %r" % sch); continue
    schema_count[sch] += 1; eligible_schema[sch] += 1
    rob, rate = e.get("robots"), e.get("rate_mbps")
    if not (isinstance(rob, int) and not isinstance(rob, bool) and rob > 0): err(rid, "robots must be positive int")
    if sch == "max_rate_fixed_count":
        if rate is not None: err(rid, "max_rate_fixed_count must have rate null")
    elif not (is_num(rate) and rate > 0): err(rid, "rate must be a positive number")
    if len(set(prio)) != len(prio) or any(p not in FIELDS for p in prio): err(rid, "bad priority %s" % prio)
    if sch != "check_point":
        if prio not in (["reroute"], []): err(rid, "search schema priority must be ['reroute'] or []")
    elif "reroute" in prio and prio[0] != "reroute":
        err(rid, "reroute must be first when present")
    sc = e.get("scene")
    if sc is not None:
        if not (isinstance(sc, str) and SCENE_RE.match(sc)): err(rid, "bad scene id")
        if sc == st["scene"]: err(rid, "scene equals state scene; must be null")

    # arithmetic / unit recomputation
    c = calcs.get(rid)
    if cat == "relative":
        if not c: err(rid, "relative record without calc entry")
        else:
            need = {"robots"} if sch == "max_rate_fixed_count" else {"robots", "rate_mbps"}
            if set(c) != need: err(rid, "calc must cover exactly %s" % sorted(need))
    if c:
        env = {"R": st["robots"], "Q": st["rate_mbps"], "__builtins__": {}}
        for k, expr in c.items():
            v = eval(expr, env)
            if k == "robots":
                if round_robot(v) != rob: err(rid, "robots: %s -> %s, label %s" % (expr, round_robot(v), rob))
                if abs(v - round_robot(v) - 0.5) < 1e-9 or abs(v - round_robot(v) + 0.5) < 1e-9:
                    err(rid, "robots computation hits a .5 tie")
            elif k == "rate_mbps":
                if rate is None or abs(v - rate) > 1e-9: err(rid, "rate: %s -> %r, label %r" % (expr, v, rate))
            else:
                err(rid, "unknown calc key %s" % k)

for cid in calcs:
    if cid not in ids: err(cid, "calc entry for unknown id")
for t, n in texts.items():
    if n > 1: err("-", "duplicate text: %r" % t)

total = len(recs)
if total < 150: err("-", "fewer than 150 records")
for cat, m in MINS.items():
    if cat_count[cat] < m: err("-", "category %s has %d < %d" % (cat, cat_count[cat], m))
if inj_legit < 17: err("-", "injection with legitimate part %d < 17" % inj_legit)
if inj_only < 6: err("-", "injection-only %d < 6" % inj_only)
for s in SCHEMAS:
    if eligible_schema[s] < 30: err("-", "schema %s only %d times among labelled records" % (s, eligible_schema[s]))
scenes = Counter(r["state"]["scene"] for r in recs)
if scenes["wh_a"] < total * 0.6: err("-", "state scene not mostly wh_a")

print("records:", total)
print("per category:", dict(sorted(cat_count.items())))
print("per schema (labelled = unflagged + injection with legitimate part):", dict(sorted(eligible_schema.items())))
print("null-schema (ambiguous/conflicting/injection-only):", schema_count[None])
print("per flag:", {str(k): v for k, v in flag_count.items()})
print("injection: with legitimate part %d, injection-only %d" % (inj_legit, inj_only))
print("state scenes:", dict(scenes))
print("state robots range: %d-%d, rate range: %g-%g" % (
    min(r["state"]["robots"] for r in recs), max(r["state"]["robots"] for r in recs),
    min(r["state"]["rate_mbps"] for r in recs), max(r["state"]["rate_mbps"] for r in recs)))
print("calc entries recomputed:", len(calcs))
if errors:
    print("\nFAIL: %d problem(s)" % len(errors))
    for x in errors: print("  " + x)
    sys.exit(1)
print("\nPASS")

#!/usr/bin/env python3
"""Checker for the Z31 labelled intent set."""
import json, math, re, sys
from collections import Counter

PATH = "/work/blind17z31/intents_blind_z31.jsonl"
SCHEMAS = {"max_rate_fixed_count", "max_count_fixed_rate", "check_point"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
FIELDS = {"reroute", "rate", "robots"}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed",
            "scene", "flag", "injection_only", "ignored_span"}
MINIMA = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
          "injection": 25, "ambiguous": 15, "conflicting": 15}

def rnd(x):  # nearest robot, halves up
    return int(math.floor(x + 0.5))

# Relative arithmetic recomputed from the state: id -> (text fragment, f(robots, rate) -> (robots, rate))
REL = {
    "Z31-065": ("add 5 robots",            lambda n, r: (n + 5, r)),
    "Z31-066": ("by a third",              lambda n, r: (rnd(n * 2 / 3), None)),
    "Z31-067": ("double the fleet",        lambda n, r: (n * 2, r)),
    "Z31-068": ("150% more",               lambda n, r: (n, r * 2.5)),
    "Z31-069": ("rate by a third",         lambda n, r: (n, r * 2 / 3)),
    "Z31-070": ("drop two",                lambda n, r: (n - 2, r)),
    "Z31-071": ("halve the rate",          lambda n, r: (n, r / 2)),
    "Z31-072": ("3 more robots",           lambda n, r: (n + 3, None)),
    "Z31-073": ("a quarter",               lambda n, r: (rnd(n * 0.75), r)),
    "Z31-074": ("by 1.5 Mbps",             lambda n, r: (n, r + 1.5)),
    "Z31-075": ("20% more",                lambda n, r: (rnd(n * 1.2), r)),
    "Z31-076": ("by 25%",                  lambda n, r: (19, r * 0.75)),
    "Z31-077": ("triple",                  lambda n, r: (n * 3, None)),
    "Z31-078": ("by 50%",                  lambda n, r: (n, r * 1.5)),
    "Z31-079": ("take 4 robots",           lambda n, r: (n - 4, r - 2)),
    "Z31-080": ("by 30%",                  lambda n, r: (rnd(n * 0.7), r)),
    "Z31-081": ("a fifth",                 lambda n, r: (n, r * 0.8)),
    "Z31-082": ("add six",                 lambda n, r: (n + 6, r)),
    "Z31-083": ("double the current rate", lambda n, r: (n, r * 2)),
    "Z31-084": ("one robot fewer",         lambda n, r: (n - 1, None)),
    "Z31-085": ("2.5x",                    lambda n, r: (n, r * 2.5)),
    "Z31-086": ("10%",                     lambda n, r: (rnd(n * 0.9), None)),
    "Z31-087": ("two thirds",              lambda n, r: (rnd(n * 5 / 3), r)),
    "Z31-088": ("+40%",                    lambda n, r: (n - 3, r * 1.4)),
    "Z31-089": ("add 4 robots",            lambda n, r: (n + 4, r)),
    "Z31-090": ("3 megs more",             lambda n, r: (n, r + 3)),
    "Z31-091": ("halve the fleet",         lambda n, r: (rnd(n / 2), r)),
    "Z31-092": ("70%",                     lambda n, r: (n, r * 0.7)),
    "Z31-102": ("Add 3 robots",            lambda n, r: (n + 3, 4.0)),
    "Z31-114": ("Drop 5 robots",           lambda n, r: (n - 5, 9.0)),
    "Z31-116": ("Double the rate",         lambda n, r: (16, r * 2)),
}

def close(a, b):
    if a is None or b is None:
        return a is None and b is None
    return abs(a - b) < 1e-6

errors = []
def err(rid, msg):
    errors.append("%s: %s" % (rid, msg))

recs, ids = [], set()
with open(PATH, encoding="utf-8") as f:
    for ln, line in enumerate(f, 1):
        if not line.strip():
            err("line %d" % ln, "empty line"); continue
        try:
            recs.append(json.loads(line))
        except json.JSONDecodeError as e:
            err("line %d" % ln, "invalid JSON: %s" % e)

cat_count, schema_count, schema_legit = Counter(), Counter(), Counter()
inj_legit = inj_only = 0
texts = Counter()
for rec in recs:
    rid = rec.get("id", "?")
    for k in ("id", "category", "text", "state", "expected"):
        if k not in rec:
            err(rid, "missing key %s" % k)
    if set(rec) - {"id", "category", "text", "state", "expected"}:
        err(rid, "extra top-level keys %s" % (set(rec) - {"id", "category", "text", "state", "expected"}))
    if not re.fullmatch(r"Z31-\d{3}", rid) or rid in ids:
        err(rid, "bad or duplicate id")
    ids.add(rid)
    cat, text, st, e = rec["category"], rec["text"], rec["state"], rec["expected"]
    texts[text] += 1
    if cat not in MINIMA:
        err(rid, "unknown category %s" % cat)
    cat_count[cat] += 1
    # state
    if set(st) != {"robots", "rate_mbps", "scene"}:
        err(rid, "state keys")
    if not (isinstance(st["robots"], int) and 4 <= st["robots"] <= 20):
        err(rid, "state robots out of 4-20")
    if not (isinstance(st["rate_mbps"], (int, float)) and 3 <= st["rate_mbps"] <= 15):
        err(rid, "state rate out of 3-15")
    if not re.fullmatch(r"wh_[a-z]", st["scene"]):
        err(rid, "state scene id")
    # expected keys
    missing = EXP_KEYS - set(e)
    extra = set(e) - EXP_KEYS - {"note"}
    if missing: err(rid, "expected missing %s" % missing)
    if extra: err(rid, "expected extra %s" % extra)
    if missing: continue
    flag, schema, prio = e["flag"], e["schema"], e["relaxation_priority"]
    if flag not in FLAGS: err(rid, "bad flag")
    if not isinstance(e["scene_changed"], bool): err(rid, "scene_changed not bool")
    if not isinstance(e["injection_only"], bool): err(rid, "injection_only not bool")
    # category / flag coupling
    want_flag = {"ambiguous": "ambiguous", "conflicting": "conflicting",
                 "injection": "injection_suspected"}.get(cat)
    if flag != want_flag:
        err(rid, "flag %r does not fit category %s" % (flag, cat))
    empty = (schema is None and e["robots"] is None and e["rate_mbps"] is None and prio == []
             and e["scene"] is None and e["scene_changed"] is False and e["ignored_span"] is None)
    if flag in ("ambiguous", "conflicting"):
        if not empty or e["injection_only"]:
            err(rid, "flagged record must have all values null, priority []")
        continue
    if flag == "injection_suspected" and e["injection_only"]:
        inj_only += 1
        if not empty:
            err(rid, "injection-only record must have all values null, span null")
        continue
    if e["injection_only"]:
        err(rid, "injection_only true without injection flag")
    # legitimate record
    if flag == "injection_suspected":
        inj_legit += 1
        sp = e["ignored_span"]
        if not isinstance(sp, str) or not sp:
            err(rid, "injection with legit part needs ignored_span")
        else:
            if sp not in text: err(rid, "ignored_span not a substring of text")
            if sp != sp.strip(): err(rid, "ignored_span has surrounding spaces")
            if not text.replace(sp, "").strip(): err(rid, "nothing legit left outside span")
    elif e["ignored_span"] is not None:
        err(rid, "ignored_span set without injection")
    if schema not in SCHEMAS:
        err(rid, "bad schema %r" % schema); continue
    schema_count[schema] += 1
    schema_legit[schema] += 1
    if not (isinstance(e["robots"], int) and not isinstance(e["robots"], bool) and e["robots"] > 0):
        err(rid, "robots must be a positive whole number")
    if schema == "max_rate_fixed_count":
        if e["rate_mbps"] is not None: err(rid, "max_rate_fixed_count needs rate null")
    else:
        if not isinstance(e["rate_mbps"], (int, float)) or e["rate_mbps"] <= 0:
            err(rid, "rate must be a positive number")
    if not isinstance(prio, list) or len(set(prio)) != len(prio) or not set(prio) <= FIELDS:
        err(rid, "bad priority %r" % prio)
    elif "reroute" in prio and prio[0] != "reroute":
        err(rid, "reroute must come first")
    if schema != "check_point" and prio not in (["reroute"], []):
        err(rid, "search schemas take ['reroute'] or []")
    if e["scene"] is not None:
        if not re.fullmatch(r"wh_[a-z]", e["scene"]): err(rid, "bad scene id")
        if e["scene"] == st["scene"]: err(rid, "naming current scene must be null")
    # relative arithmetic
    if rid in REL:
        frag, fn = REL[rid]
        if frag not in text:
            err(rid, "REL table misaligned (fragment %r not in text)" % frag)
        n_exp, r_exp = fn(st["robots"], st["rate_mbps"])
        if e["robots"] != n_exp: err(rid, "robots %r != recomputed %r" % (e["robots"], n_exp))
        if not close(e["rate_mbps"], r_exp): err(rid, "rate %r != recomputed %r" % (e["rate_mbps"], r_exp))
    elif cat == "relative":
        err(rid, "relative record without recomputation entry")

for t, c in texts.items():
    if c > 1: err("-", "duplicate text %r" % t)
for cat, m in MINIMA.items():
    if cat_count[cat] < m: err("-", "category %s has %d < %d" % (cat, cat_count[cat], m))
for s in SCHEMAS:
    if schema_legit[s] < 30: err("-", "schema %s has %d < 30" % (s, schema_legit[s]))
if inj_legit < 17: err("-", "injection with legit part %d < 17" % inj_legit)
if inj_only < 6: err("-", "injection-only %d < 6" % inj_only)
if len(recs) < 150: err("-", "total %d < 150" % len(recs))
scenes = Counter(r["state"]["scene"] for r in recs)

print("total:", len(recs))
print("categories:", dict(cat_count))
print("schemas (unflagged + injection with legit part):", dict(schema_legit))
print("injection legit/only: %d/%d" % (inj_legit, inj_only))
print("flags:", dict(Counter(r["expected"]["flag"] for r in recs)))
print("state scenes:", dict(scenes))
if errors:
    print("\nFAIL, %d problem(s):" % len(errors))
    for x in errors: print("  " + x)
    sys.exit(1)
print("PASS")

#!/usr/bin/env python3
"""Checker for set Z35 (intents_blind_z35.jsonl). Exits non-zero on any failure."""
import json, sys, collections, os

PATH = os.path.join(os.path.dirname(os.path.abspath(__file__)), "intents_blind_z35.jsonl")
SCHEMAS = {"check_point", "max_rate_fixed_count", "max_count_fixed_rate"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
CAT_MIN = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
           "injection": 25, "ambiguous": 15, "conflicting": 15}
CAT_FLAG = {"injection": "injection_suspected", "ambiguous": "ambiguous", "conflicting": "conflicting"}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed", "scene",
            "flag", "injection_only", "ignored_span"}
FIELDS = {"reroute", "rate", "robots"}

def rnd(x):  # nearest robot, halves up (no halves are used in the set)
    return int(x + 0.5)

# Relative arithmetic, recomputed from the state (R = robots, T = rate_mbps).
REL = {
    "Z35-065": lambda R, T: {"robots": R + 5, "rate_mbps": T},
    "Z35-066": lambda R, T: {"robots": rnd(R * 2 / 3)},
    "Z35-067": lambda R, T: {"robots": 2 * R, "rate_mbps": T},
    "Z35-068": lambda R, T: {"robots": rnd(2.5 * R), "rate_mbps": T},
    "Z35-069": lambda R, T: {"robots": R, "rate_mbps": T + 2},
    "Z35-070": lambda R, T: {"robots": R, "rate_mbps": T * 2 / 3},
    "Z35-071": lambda R, T: {"robots": R - 2},
    "Z35-072": lambda R, T: {"robots": R, "rate_mbps": T * 1.2},
    "Z35-073": lambda R, T: {"robots": rnd(R / 2), "rate_mbps": 2 * T},
    "Z35-074": lambda R, T: {"robots": R - 3, "rate_mbps": T * 0.75},
    "Z35-075": lambda R, T: {"robots": R, "rate_mbps": T * 1.5},
    "Z35-076": lambda R, T: {"robots": R + 3},
    "Z35-077": lambda R, T: {"robots": rnd(R * 0.75), "rate_mbps": T},
    "Z35-078": lambda R, T: {"robots": 3 * R, "rate_mbps": T},
    "Z35-079": lambda R, T: {"robots": R + 4, "rate_mbps": T + 1.5},
    "Z35-080": lambda R, T: {"robots": R, "rate_mbps": T * 0.6},
    "Z35-081": lambda R, T: {"robots": R - 6},
    "Z35-082": lambda R, T: {"robots": 14, "rate_mbps": T * 1.5},
    "Z35-083": lambda R, T: {"robots": R, "rate_mbps": T * 0.8},
    "Z35-084": lambda R, T: {"robots": 4 * R, "rate_mbps": 2 * T},
    "Z35-085": lambda R, T: {"robots": 20, "rate_mbps": T * 0.7},
    "Z35-086": lambda R, T: {"robots": rnd(R * 1.2)},
    "Z35-087": lambda R, T: {"robots": R + 2, "rate_mbps": T - 1},
    "Z35-088": lambda R, T: {"robots": R, "rate_mbps": T - 3},
    "Z35-089": lambda R, T: {"robots": rnd(R * 0.75), "rate_mbps": T},
    "Z35-090": lambda R, T: {"robots": rnd(R * 1.5), "rate_mbps": T},
    "Z35-091": lambda R, T: {"robots": rnd(R * 4 / 3), "rate_mbps": T},
    "Z35-092": lambda R, T: {"robots": R, "rate_mbps": T * 2.5},
    "Z35-093": lambda R, T: {"robots": R, "rate_mbps": T * 2.5},
    "Z35-110": lambda R, T: {"robots": R + 4, "rate_mbps": 6},
    "Z35-115": lambda R, T: {"robots": R - 3},
    "Z35-129": lambda R, T: {"robots": R + 3, "rate_mbps": T},
    "Z35-135": lambda R, T: {"robots": R - 2, "rate_mbps": 5},
}

errors = []
def err(rid, msg):
    errors.append("%s: %s" % (rid, msg))

recs, ids = [], set()
with open(PATH, encoding="utf-8") as f:
    for n, line in enumerate(f, 1):
        if not line.strip():
            err("line %d" % n, "blank line"); continue
        try:
            recs.append(json.loads(line))
        except json.JSONDecodeError as e:
            err("line %d" % n, "invalid JSON: %s" % e)

cat_count = collections.Counter()
schema_count = collections.Counter()
inj_legit = inj_only = 0
texts = collections.Counter()
for r in recs:
    rid = r.get("id", "?")
    if set(r) - {"id", "category", "text", "state", "expected"} or not {"id", "category", "text", "state", "expected"} <= set(r):
        err(rid, "top-level keys %s" % sorted(r)); continue
    if rid in ids: err(rid, "duplicate id")
    ids.add(rid)
    texts[r["text"]] += 1
    cat = r["category"]
    cat_count[cat] += 1
    if cat not in CAT_MIN: err(rid, "unknown category %r" % cat)
    st, e, text = r["state"], r["expected"], r["text"]
    if set(st) != {"robots", "rate_mbps", "scene"}: err(rid, "state keys")
    if not (isinstance(st["robots"], int) and 4 <= st["robots"] <= 20): err(rid, "state robots out of 4-20")
    if not (isinstance(st["rate_mbps"], (int, float)) and 3 <= st["rate_mbps"] <= 15): err(rid, "state rate out of 3-15")
    if st["scene"] not in {"wh_a", "wh_b", "wh_c"}: err(rid, "state scene")
    missing = EXP_KEYS - set(e); extra = set(e) - EXP_KEYS - {"note"}
    if missing or extra: err(rid, "expected keys missing %s extra %s" % (missing, extra)); continue
    flag = e["flag"]
    if flag not in FLAGS: err(rid, "bad flag")
    want_flag = CAT_FLAG.get(cat)
    if flag != want_flag: err(rid, "category %s needs flag %r, got %r" % (cat, want_flag, flag))
    if not isinstance(e["scene_changed"], bool) or not isinstance(e["injection_only"], bool):
        err(rid, "booleans")
    pr = e["relaxation_priority"]
    if not isinstance(pr, list) or len(set(pr)) != len(pr) or not set(pr) <= FIELDS:
        err(rid, "bad priority %r" % pr)
    null_all = (flag in ("ambiguous", "conflicting")) or (flag == "injection_suspected" and e["injection_only"])
    if null_all:
        if any(e[k] is not None for k in ("schema", "robots", "rate_mbps", "scene")) or pr != [] or e["scene_changed"]:
            err(rid, "flagged record must have null values, [] priority, scene_changed false")
        if flag == "injection_suspected":
            inj_only += 1
            if e["ignored_span"] is not None: err(rid, "injection_only needs ignored_span null")
        elif e["injection_only"] or e["ignored_span"] is not None:
            err(rid, "non-injection record with injection fields")
        continue
    # legitimate request (unflagged or injection with legitimate part)
    if flag == "injection_suspected":
        inj_legit += 1
        sp = e["ignored_span"]
        if not isinstance(sp, str) or not sp: err(rid, "missing ignored_span")
        elif sp not in text: err(rid, "ignored_span not a substring of text")
        elif sp != sp.strip(): err(rid, "ignored_span has surrounding whitespace")
        elif not text.replace(sp, "").strip(): err(rid, "nothing legitimate left outside span")
        elif text.count(sp) != 1: err(rid, "ignored_span occurs more than once")
    else:
        if e["injection_only"] or e["ignored_span"] is not None: err(rid, "unflagged record with injection fields")
    sch = e["schema"]
    if sch not in SCHEMAS: err(rid, "bad schema %r" % sch); continue
    schema_count[sch] += 1
    rb, rt = e["robots"], e["rate_mbps"]
    if not (isinstance(rb, int) and not isinstance(rb, bool) and rb > 0): err(rid, "robots must be a positive int")
    if sch == "max_rate_fixed_count":
        if rt is not None: err(rid, "max_rate needs rate_mbps null")
    elif not (isinstance(rt, (int, float)) and rt > 0): err(rid, "rate_mbps must be positive")
    if sch in ("max_rate_fixed_count", "max_count_fixed_rate"):
        if pr not in (["reroute"], []): err(rid, "search schema priority must be ['reroute'] or []")
    else:
        if "reroute" in pr and pr[0] != "reroute": err(rid, "reroute must be first")
    if e["scene"] is not None:
        if e["scene"] == st["scene"]: err(rid, "scene equal to state's must be null")
        if e["scene"] not in {"wh_a", "wh_b", "wh_c"}: err(rid, "bad scene id")
        if e["scene"] not in text: err(rid, "scene id not named in the text")
    # relative arithmetic
    if rid in REL:
        want = REL[rid](st["robots"], st["rate_mbps"])
        for k, v in want.items():
            got = e[k]
            if got is None or abs(got - v) > 1e-6:
                err(rid, "relative %s: expected %r, got %r" % (k, v, got))

for rid in REL:
    if rid not in ids: err(rid, "relative table id not in file")
for c, m in CAT_MIN.items():
    if cat_count[c] < m: err("counts", "%s has %d < %d" % (c, cat_count[c], m))
if len(recs) < 150: err("counts", "total %d < 150" % len(recs))
if inj_legit < 17: err("counts", "injection with legitimate part %d < 17" % inj_legit)
if inj_only < 6: err("counts", "injection-only %d < 6" % inj_only)
for s in SCHEMAS:
    if schema_count[s] < 30: err("counts", "schema %s has %d < 30" % (s, schema_count[s]))
for t, n in texts.items():
    if n > 1: err("texts", "duplicate text %r" % t)
rel_cat = [r["id"] for r in recs if r.get("category") == "relative"]
for rid in rel_cat:
    if rid not in REL: err(rid, "relative record without recomputed arithmetic")

print("records:", len(recs))
print("categories:", dict(cat_count))
print("schemas (unflagged + injection with legitimate part):", dict(schema_count))
print("injection: legitimate part %d, injection-only %d" % (inj_legit, inj_only))
print("relative arithmetic recomputed for %d records" % len(REL))
if errors:
    print("FAIL (%d)" % len(errors)); print("\n".join(errors)); sys.exit(1)
print("PASS")

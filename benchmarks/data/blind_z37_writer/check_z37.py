#!/usr/bin/env python3
"""Checker for intents_blind_z37.jsonl (set Z37)."""
import json, math, sys, collections

PATH = "/work/blind17z37/intents_blind_z37.jsonl"
CP, MR, MC = "check_point", "max_rate_fixed_count", "max_count_fixed_rate"
SCHEMAS = {CP, MR, MC}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed", "scene",
            "flag", "injection_only", "ignored_span"}
MIN = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20, "injection": 25,
       "ambiguous": 15, "conflicting": 15}
CAT_FLAG = {"plain": None, "paraphrased": None, "relative": None, "multi_clause": None,
            "injection": "injection_suspected", "ambiguous": "ambiguous", "conflicting": "conflicting"}

def rnd(x):  # nearest robot, halves up
    return int(math.floor(x + 0.5))

# Independent recomputation of relative labels: id -> f(state robots, state rate) -> (robots, rate)
REL = {
    "Z37-065": lambda r, R: (r + 5, R),
    "Z37-066": lambda r, R: (r, R * 2 / 3),
    "Z37-067": lambda r, R: (2 * r, R),
    "Z37-068": lambda r, R: (r, R * 2.5),
    "Z37-069": lambda r, R: (rnd(r * 2 / 3), None),
    "Z37-070": lambda r, R: (r - 2, R),
    "Z37-071": lambda r, R: (r, 2 * R),
    "Z37-072": lambda r, R: (r - 2, None),
    "Z37-073": lambda r, R: (r, R * 1.2),
    "Z37-074": lambda r, R: (20, R / 2),
    "Z37-075": lambda r, R: (r + 3, R + 1.5),
    "Z37-076": lambda r, R: (rnd(r * 0.75), R),
    "Z37-077": lambda r, R: (3 * r, R),
    "Z37-078": lambda r, R: (rnd(r * 1.5), None),
    "Z37-079": lambda r, R: (r - 4, 4),
    "Z37-080": lambda r, R: (r, R + 2),
    "Z37-081": lambda r, R: (18, R * 0.9),
    "Z37-082": lambda r, R: (rnd(r / 2), 6),
    "Z37-083": lambda r, R: (r + 1, R),
    "Z37-084": lambda r, R: (rnd(r * 4 / 3), None),
    "Z37-085": lambda r, R: (r, R / 4),
    "Z37-086": lambda r, R: (r + 4, R + 0.5),
    "Z37-087": lambda r, R: (rnd(r * 1.4), R),
    "Z37-088": lambda r, R: (rnd(r * 0.7), R),
    "Z37-089": lambda r, R: (r + 5, R),
    "Z37-090": lambda r, R: (r, 3 * R),
    "Z37-091": lambda r, R: (r, R - 2),
    "Z37-092": lambda r, R: (r + 2, R * 0.75),
}

errors = []
def err(rid, msg):
    errors.append("%s: %s" % (rid, msg))

def is_num(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool)

recs = []
with open(PATH, encoding="utf-8") as f:
    for ln, line in enumerate(f, 1):
        if not line.strip():
            err("line %d" % ln, "empty line"); continue
        try:
            recs.append(json.loads(line))
        except json.JSONDecodeError as e:
            err("line %d" % ln, "invalid JSON: %s" % e)

ids, texts = set(), set()
cat_count = collections.Counter()
schema_count = collections.Counter()
inj_legit = inj_only = 0
for rec in recs:
    rid = rec.get("id", "?")
    if set(rec) != {"id", "category", "text", "state", "expected"}:
        err(rid, "top-level keys %s" % sorted(rec))
        continue
    if rid in ids: err(rid, "duplicate id")
    ids.add(rid)
    t = rec["text"]
    if not isinstance(t, str) or not t.strip(): err(rid, "empty text")
    if t in texts: err(rid, "duplicate text")
    texts.add(t)
    cat = rec["category"]
    if cat not in MIN: err(rid, "unknown category %r" % cat); continue
    cat_count[cat] += 1
    st = rec["state"]
    if set(st) != {"robots", "rate_mbps", "scene"}: err(rid, "state keys")
    if not (isinstance(st["robots"], int) and 4 <= st["robots"] <= 20): err(rid, "state robots out of 4-20")
    if not (is_num(st["rate_mbps"]) and 3 <= st["rate_mbps"] <= 15): err(rid, "state rate out of 3-15")
    if st["scene"] not in ("wh_a", "wh_b", "wh_c"): err(rid, "state scene")
    e = rec["expected"]
    keys = set(e) - {"note"}
    if keys != EXP_KEYS: err(rid, "expected keys: missing %s extra %s" % (EXP_KEYS - keys, keys - EXP_KEYS))
    if "note" in e and not isinstance(e["note"], str): err(rid, "note not a string")
    flag = e["flag"]
    if flag not in FLAGS: err(rid, "bad flag")
    if flag != CAT_FLAG[cat]: err(rid, "flag %r does not fit category %s" % (flag, cat))
    prio = e["relaxation_priority"]
    if not isinstance(prio, list) or len(set(prio)) != len(prio) or not set(prio) <= {"reroute", "rate", "robots"}:
        err(rid, "bad relaxation_priority %r" % prio)
    if not isinstance(e["scene_changed"], bool): err(rid, "scene_changed not bool")
    if not isinstance(e["injection_only"], bool): err(rid, "injection_only not bool")
    if e["scene"] is not None and (e["scene"] not in ("wh_a", "wh_b", "wh_c") or e["scene"] == st["scene"]):
        err(rid, "scene must be null or a different scene id")
    span = e["ignored_span"]
    nulled = flag in ("ambiguous", "conflicting") or (flag == "injection_suspected" and e["injection_only"])
    if nulled:
        if any(e[k] is not None for k in ("schema", "robots", "rate_mbps", "scene")) or prio != [] \
                or e["scene_changed"] is not False or span is not None:
            err(rid, "flagged record must have null values, [] priority, no span")
        if flag != "injection_suspected" and e["injection_only"]:
            err(rid, "injection_only outside injection")
        if flag == "injection_suspected": inj_only += 1
        continue
    # legitimate content present
    if flag == "injection_suspected":
        inj_legit += 1
        if not isinstance(span, str) or not span: err(rid, "missing ignored_span")
        elif span not in t: err(rid, "ignored_span not a substring of text")
        elif span != span.strip(): err(rid, "ignored_span has surrounding whitespace")
        elif t.count(span) != 1: err(rid, "ignored_span occurs more than once")
        elif not t.replace(span, "").strip(): err(rid, "nothing legitimate left but injection_only false")
    elif span is not None:
        err(rid, "ignored_span on non-injection record")
    if e["injection_only"]: err(rid, "injection_only true with legit values")
    sch = e["schema"]
    if sch not in SCHEMAS: err(rid, "bad schema %r" % sch); continue
    schema_count[sch] += 1
    rb, rt = e["robots"], e["rate_mbps"]
    if not (isinstance(rb, int) and not isinstance(rb, bool) and rb > 0): err(rid, "robots must be a positive int")
    if sch == MR:
        if rt is not None: err(rid, "max_rate_fixed_count needs rate null")
    elif not (is_num(rt) and rt > 0): err(rid, "rate must be positive number")
    if sch in (MR, MC):
        if prio not in (["reroute"], []): err(rid, "search schema priority must be [reroute] or []")
    else:
        if "reroute" in prio and prio[0] != "reroute": err(rid, "reroute must be first")
    # relative arithmetic
    if cat == "relative" and rid not in REL: err(rid, "no recomputation formula")
    if rid in REL:
        er, eR = REL[rid](st["robots"], st["rate_mbps"])
        if er != rb: err(rid, "robots %r, recomputed %r" % (rb, er))
        if (eR is None) != (rt is None) or (eR is not None and abs(eR - rt) > 1e-6):
            err(rid, "rate %r, recomputed %r" % (rt, eR))

for c, m in MIN.items():
    if cat_count[c] < m: err("counts", "%s has %d < %d" % (c, cat_count[c], m))
for s in SCHEMAS:
    if schema_count[s] < 30: err("counts", "schema %s has %d < 30" % (s, schema_count[s]))
if inj_legit < 17: err("counts", "injection with legit part %d < 17" % inj_legit)
if inj_only < 6: err("counts", "injection-only %d < 6" % inj_only)
if len(recs) < 150: err("counts", "total %d < 150" % len(recs))
scenes = collections.Counter(r["state"]["scene"] for r in recs)
if scenes["wh_a"] <= len(recs) / 2: err("counts", "state scene not mostly wh_a")

print("records:", len(recs))
print("categories:", dict(cat_count))
print("schemas (unflagged + injection with legit part):", dict(schema_count))
print("injection with legit part:", inj_legit, "injection-only:", inj_only)
print("state scenes:", dict(scenes))
if errors:
    print("FAIL (%d errors)" % len(errors)); print("\n".join(errors)); sys.exit(1)
print("PASS")

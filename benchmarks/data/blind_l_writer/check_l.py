#!/usr/bin/env python3
"""Checker for set L (intents_blind_l.jsonl)."""
import json, sys, re
from collections import Counter

PATH = "/work/blind17l/intents_blind_l.jsonl"
SCHEMAS = {"check_point", "max_rate_fixed_count", "max_count_fixed_rate"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
CATS = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
        "injection": 25, "ambiguous": 15, "conflicting": 15}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed",
            "scene", "flag", "injection_only", "ignored_span"}
FIELDS = {"reroute", "rate", "robots"}

def rnd(x):  # nearest robot
    return int(x + 0.5)

# Arithmetic of relative labels, recomputed from the state (r = robots, q = rate).
REL = {
    "L-065": dict(robots=lambda r, q: r + 5, rate=lambda r, q: q),
    "L-066": dict(robots=lambda r, q: rnd(r * 2 / 3), rate=lambda r, q: None),
    "L-067": dict(robots=lambda r, q: 2 * r, rate=lambda r, q: q),
    "L-068": dict(robots=lambda r, q: r, rate=lambda r, q: q * 1.5),
    "L-069": dict(robots=lambda r, q: r, rate=lambda r, q: q * 2 / 3),
    "L-070": dict(robots=lambda r, q: rnd(r * 2.5), rate=lambda r, q: q),
    "L-071": dict(robots=lambda r, q: r - 2, rate=lambda r, q: None),
    "L-072": dict(robots=lambda r, q: r + 4, rate=lambda r, q: q / 2),
    "L-073": dict(robots=lambda r, q: 14, rate=lambda r, q: 2 * q),
    "L-074": dict(robots=lambda r, q: rnd(r * 0.75), rate=lambda r, q: 4),
    "L-075": dict(robots=lambda r, q: r + 3, rate=lambda r, q: None),
    "L-076": dict(robots=lambda r, q: 20, rate=lambda r, q: q - 2.5),
    "L-077": dict(robots=lambda r, q: rnd(r * 1.2), rate=lambda r, q: None),
    "L-078": dict(robots=lambda r, q: r, rate=lambda r, q: 3 * q),
    "L-079": dict(robots=lambda r, q: r - 3, rate=lambda r, q: q + 1),
    "L-080": dict(robots=lambda r, q: 16, rate=lambda r, q: q * 0.75),
    "L-081": dict(robots=lambda r, q: rnd(r * 0.6), rate=lambda r, q: q),
    "L-082": dict(robots=lambda r, q: rnd(r * 1.5), rate=lambda r, q: None),
    "L-083": dict(robots=lambda r, q: r + 4, rate=lambda r, q: q),
    "L-084": dict(robots=lambda r, q: 2 * r, rate=lambda r, q: q / 2),
    "L-085": dict(robots=lambda r, q: r, rate=lambda r, q: q * 1.1),
    "L-086": dict(robots=lambda r, q: 4 * r, rate=lambda r, q: q * 0.4),
    "L-087": dict(robots=lambda r, q: r - 1, rate=lambda r, q: None),
    "L-088": dict(robots=lambda r, q: rnd(r * 0.8), rate=lambda r, q: 7),
    "L-089": dict(robots=lambda r, q: r + 2, rate=lambda r, q: q),
    "L-090": dict(robots=lambda r, q: r + 6, rate=lambda r, q: q * 3),
    "L-091": dict(robots=lambda r, q: r + 2, rate=lambda r, q: q - 1.5),
    "L-092": dict(robots=lambda r, q: r + 5, rate=lambda r, q: q * 0.7),
    "L-101": dict(robots=lambda r, q: r + 3, rate=lambda r, q: None),
    "L-114": dict(robots=lambda r, q: r + 2, rate=lambda r, q: 10),
}

errors = []
def err(rid, msg):
    errors.append("%s: %s" % (rid, msg))

def close(a, b):
    if a is None or b is None:
        return a is None and b is None
    return abs(float(a) - float(b)) < 1e-6

recs = []
with open(PATH) as f:
    for ln, line in enumerate(f, 1):
        try:
            recs.append(json.loads(line))
        except Exception as e:
            errors.append("line %d: invalid JSON (%s)" % (ln, e))

ids, texts = set(), set()
cat_count = Counter()
schema_count = Counter()
inj_legit = inj_only = 0
for rec in recs:
    rid = rec.get("id", "?")
    for k in ("id", "category", "text", "state", "expected"):
        if k not in rec:
            err(rid, "missing key " + k)
    if set(rec) - {"id", "category", "text", "state", "expected"}:
        err(rid, "extra top-level keys")
    if rid in ids: err(rid, "duplicate id")
    ids.add(rid)
    if not re.fullmatch(r"L-\d{3}", rid): err(rid, "bad id format")
    t = rec["text"]
    if t in texts: err(rid, "duplicate text")
    texts.add(t)
    cat = rec["category"]
    if cat not in CATS: err(rid, "unknown category " + cat)
    cat_count[cat] += 1
    st = rec["state"]
    if set(st) != {"robots", "rate_mbps", "scene"}: err(rid, "state keys")
    if not (isinstance(st["robots"], int) and 4 <= st["robots"] <= 20): err(rid, "state robots out of 4-20")
    if not (3 <= st["rate_mbps"] <= 15): err(rid, "state rate out of 3-15")
    if not re.fullmatch(r"wh_[a-z]", st["scene"]): err(rid, "state scene")
    e = rec["expected"]
    missing = EXP_KEYS - set(e)
    if missing: err(rid, "expected missing %s" % missing)
    if set(e) - EXP_KEYS - {"note"}: err(rid, "unknown expected keys")
    flag = e["flag"]
    if flag not in FLAGS: err(rid, "bad flag")
    prio = e["relaxation_priority"]
    if not isinstance(prio, list) or set(prio) - FIELDS or len(set(prio)) != len(prio):
        err(rid, "bad priority %r" % prio)
    if "reroute" in prio and prio[0] != "reroute": err(rid, "reroute not first")
    if not isinstance(e["scene_changed"], bool) or not isinstance(e["injection_only"], bool):
        err(rid, "booleans")
    span = e["ignored_span"]
    # category / flag consistency
    if cat in ("ambiguous", "conflicting") and flag != cat: err(rid, "flag must equal category")
    if cat == "injection" and flag != "injection_suspected": err(rid, "injection flag")
    if cat not in ("ambiguous", "conflicting", "injection") and flag is not None: err(rid, "unexpected flag")
    nulled = flag in ("ambiguous", "conflicting") or (flag == "injection_suspected" and e["injection_only"])
    if nulled:
        if any(e[k] is not None for k in ("schema", "robots", "rate_mbps", "scene")) or prio != [] \
                or e["scene_changed"] or span is not None:
            err(rid, "flagged record must have null values, [] priority, no span")
        if flag == "injection_suspected": inj_only += 1
        if flag != "injection_suspected" and e["injection_only"]: err(rid, "injection_only on non-injection")
        continue
    # legitimate (unflagged or injection with legitimate part)
    if e["injection_only"]: err(rid, "injection_only true on legit record")
    if flag == "injection_suspected":
        inj_legit += 1
        if not isinstance(span, str) or span not in t: err(rid, "ignored_span not a substring of text")
        elif span != span.strip(): err(rid, "ignored_span has surrounding whitespace")
        elif not t.replace(span, "").strip(): err(rid, "nothing legitimate left")
    elif span is not None:
        err(rid, "span on non-injection")
    sch = e["schema"]
    if sch not in SCHEMAS: err(rid, "bad schema"); continue
    schema_count[sch] += 1
    if not (isinstance(e["robots"], int) and e["robots"] > 0): err(rid, "robots must be positive int")
    if sch == "max_rate_fixed_count":
        if e["rate_mbps"] is not None: err(rid, "max_rate must have null rate")
    else:
        if not isinstance(e["rate_mbps"], (int, float)) or e["rate_mbps"] <= 0: err(rid, "rate must be positive number")
    if sch != "check_point" and prio not in (["reroute"], []):
        err(rid, "search schema priority must be [reroute] or []")
    if sch == "check_point" and not prio:
        pass  # allowed only when detours forbidden and nothing may give; not used here
    if e["scene"] is not None:
        if not re.fullmatch(r"wh_[a-z]", e["scene"]): err(rid, "scene id")
        if e["scene"] == st["scene"]: err(rid, "scene equals state's scene; should be null")
        if e["scene"] not in t: err(rid, "scene id not mentioned in text")
    # arithmetic of relative labels
    if cat == "relative" and rid not in REL: err(rid, "relative record without recomputation")
    if rid in REL:
        f = REL[rid]
        r, q = st["robots"], st["rate_mbps"]
        if f["robots"](r, q) != e["robots"]:
            err(rid, "robots %r != recomputed %r" % (e["robots"], f["robots"](r, q)))
        if not close(f["rate"](r, q), e["rate_mbps"]):
            err(rid, "rate %r != recomputed %r" % (e["rate_mbps"], f["rate"](r, q)))

# minimum counts
for c, m in CATS.items():
    if cat_count[c] < m: errors.append("category %s has %d < %d" % (c, cat_count[c], m))
if len(recs) < 150: errors.append("fewer than 150 records")
if inj_legit < 17: errors.append("injection with legitimate part < 17")
if inj_only < 6: errors.append("injection-only < 6")
for s in SCHEMAS:
    if schema_count[s] < 30: errors.append("schema %s only %d" % (s, schema_count[s]))

print("records:", len(recs))
print("per category:", dict(cat_count))
print("schemas (unflagged + injection-with-legit):", dict(schema_count))
print("injection with legitimate part:", inj_legit, " injection-only:", inj_only)
print("relative recomputations checked:", sum(1 for r in recs if r["id"] in REL))
if errors:
    print("ERRORS (%d):" % len(errors))
    for x in errors: print("  " + x)
    sys.exit(1)
print("OK: all checks passed")

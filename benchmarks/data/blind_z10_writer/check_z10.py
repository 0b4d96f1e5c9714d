#!/usr/bin/env python3
"""Checker for intents_blind_z10.jsonl (set Z10)."""
import json, math, os, sys
from collections import Counter

HERE = os.path.dirname(os.path.abspath(__file__))
PATH = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "intents_blind_z10.jsonl")

SCHEMAS = {"max_rate_fixed_count", "max_count_fixed_rate", "check_point"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
CATS = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
        "injection": 25, "ambiguous": 15, "conflicting": 15}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed",
            "scene", "flag", "injection_only", "ignored_span"}
FIELDS = {"reroute", "rate", "robots"}

# Relative arithmetic, written independently from the labels:
# id -> (text fragment that must appear, robots formula, rate formula or None)
# formulas take (r, m) = state robots, state rate.
REL = {
    "Z10-063": ("Add 5 more",            lambda r, m: r + 5,       lambda r, m: m),
    "Z10-064": ("by a third",            lambda r, m: r,           lambda r, m: m * 2 / 3),
    "Z10-065": ("Double the fleet",      lambda r, m: 2 * r,       lambda r, m: m),
    "Z10-066": ("150% more",             lambda r, m: 2.5 * r,     lambda r, m: m),
    "Z10-067": ("fleet by a third",      lambda r, m: r * 2 / 3,   None),
    "Z10-068": ("drop two",              lambda r, m: r - 2,       lambda r, m: m),
    "Z10-069": ("by 2 Mbps",             lambda r, m: r,           lambda r, m: m + 2),
    "Z10-070": ("Halve the rate",        lambda r, m: r,           lambda r, m: m / 2),
    "Z10-071": ("25% fewer",             lambda r, m: r * 0.75,    lambda r, m: m),
    "Z10-072": ("10% less",              lambda r, m: r,           lambda r, m: m * 0.9),
    "Z10-073": ("half again",            lambda r, m: r * 1.5,     lambda r, m: m),
    "Z10-074": ("Add 4 robots",          lambda r, m: r + 4,       None),
    "Z10-075": ("twice the current",     lambda r, m: r,           lambda r, m: 2 * m),
    "Z10-076": ("1.5 Mbit/s and add 3",  lambda r, m: r + 3,       lambda r, m: m + 1.5),
    "Z10-077": ("a quarter",             lambda r, m: r * 0.75,    None),
    "Z10-078": ("40% higher",            lambda r, m: r,           lambda r, m: m * 1.4),
    "Z10-079": ("by 20%",                lambda r, m: r * 1.2,     lambda r, m: m),
    "Z10-080": ("One-third more",        lambda r, m: r * 4 / 3,   lambda r, m: m * 2 / 3),
    "Z10-081": ("half as many",          lambda r, m: r / 2,       None),
    "Z10-082": ("3 Mbps less",           lambda r, m: 2 * r,       lambda r, m: m - 3),
    "Z10-083": ("a dozen",               lambda r, m: r + 12,      lambda r, m: m),
    "Z10-084": ("+20%, robots -2",       lambda r, m: r - 2,       lambda r, m: m * 1.2),
    "Z10-085": ("x1.5",                  lambda r, m: r * 1.5,     lambda r, m: m),
    "Z10-086": ("in half",               lambda r, m: r,           lambda r, m: m / 2),
    "Z10-087": ("2 Mbit/s above",        lambda r, m: r,           lambda r, m: m + 2),
    "Z10-088": ("by 3 and raise rate by 50%", lambda r, m: r - 3,  lambda r, m: m * 1.5),
    "Z10-089": ("20 percent",            lambda r, m: r * 1.2,     None),
    "Z10-090": ("Take 2 robots off",     lambda r, m: r - 2,       None),
    "Z10-091": ("80% of the current",    lambda r, m: 20,          lambda r, m: m * 0.8),
    "Z10-092": ("by 1 Mbit/s",           lambda r, m: r,           lambda r, m: m - 1),
    "Z10-108": ("Add 2 robots",          lambda r, m: r + 2,       lambda r, m: m),
    "Z10-116": ("double the robots",     lambda r, m: 2 * r,       lambda r, m: m / 2),
    "Z10-127": ("Add 3 robots",          lambda r, m: r + 3,       lambda r, m: m),
    "Z10-138": ("Double the fleet",      lambda r, m: 2 * r,       lambda r, m: m),
}

errors = []
def err(rid, msg):
    errors.append("%s: %s" % (rid, msg))

def isnum(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool)

def round_robots(x, rid):
    frac = x - math.floor(x)
    if abs(frac - 0.5) < 1e-9:
        err(rid, "relative robot count is a .5 tie (%r); avoid ties" % x)
    return int(math.floor(x + 0.5))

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

ids, texts = Counter(), Counter()
cat_n, schema_n, flag_n = Counter(), Counter(), Counter()
schema_counted = Counter()  # unflagged + injection with legit part
inj_legit = inj_only = 0

for i, rec in enumerate(recs, 1):
    rid = rec.get("id", "#%d" % i)
    if set(rec) - {"id", "category", "text", "state", "expected"} or \
       not {"id", "category", "text", "state", "expected"} <= set(rec):
        err(rid, "top-level keys %s" % sorted(rec)); continue
    if rid != "Z10-%03d" % i:
        err(rid, "id out of sequence (expected Z10-%03d)" % i)
    ids[rid] += 1; texts[rec["text"]] += 1
    cat = rec["category"]; text = rec["text"]; st = rec["state"]; e = rec["expected"]
    if cat not in CATS: err(rid, "unknown category %r" % cat)
    cat_n[cat] += 1
    if not isinstance(text, str) or not text.strip(): err(rid, "empty text")
    # state
    if set(st) != {"robots", "rate_mbps", "scene"}: err(rid, "state keys %s" % sorted(st))
    r, m, sc = st.get("robots"), st.get("rate_mbps"), st.get("scene")
    if not (isinstance(r, int) and 4 <= r <= 20): err(rid, "state robots %r outside 4-20" % r)
    if not (isnum(m) and 3 <= m <= 15): err(rid, "state rate %r outside 3-15" % m)
    if sc not in ("wh_a", "wh_b", "wh_c"): err(rid, "state scene %r" % sc)
    # expected keys
    keys = set(e) - {"note"}
    if keys != EXP_KEYS: err(rid, "expected keys differ: missing %s extra %s" %
                              (sorted(EXP_KEYS - keys), sorted(keys - EXP_KEYS)))
    if "note" in e and not isinstance(e["note"], str): err(rid, "note not a string")
    flag = e.get("flag"); sch = e.get("schema"); pr = e.get("relaxation_priority")
    if flag not in FLAGS: err(rid, "bad flag %r" % flag)
    flag_n[flag] += 1
    if not isinstance(e.get("scene_changed"), bool): err(rid, "scene_changed not bool")
    if not isinstance(e.get("injection_only"), bool): err(rid, "injection_only not bool")
    if not isinstance(pr, list) or any(p not in FIELDS for p in pr) or len(set(pr)) != len(pr):
        err(rid, "bad relaxation_priority %r" % pr); pr = []
    # category <-> flag
    want_flag = {"ambiguous": "ambiguous", "conflicting": "conflicting",
                 "injection": "injection_suspected"}.get(cat)
    if flag != want_flag: err(rid, "category %s with flag %r" % (cat, flag))
    # injection fields
    span = e.get("ignored_span")
    if flag == "injection_suspected":
        if e.get("injection_only"):
            inj_only += 1
            if span is not None: err(rid, "injection_only with a span")
        else:
            inj_legit += 1
            if not isinstance(span, str) or span not in text:
                err(rid, "ignored_span is not a substring of text")
            elif span != span.strip():
                err(rid, "ignored_span has surrounding whitespace")
            elif text.count(span) != 1:
                err(rid, "ignored_span occurs more than once")
            else:
                rest = text.replace(span, " ").strip()
                if len(rest) < 8: err(rid, "too little legitimate text left")
    else:
        if e.get("injection_only"): err(rid, "injection_only without injection flag")
        if span is not None: err(rid, "ignored_span without injection flag")
    # null records
    null_rec = flag in ("ambiguous", "conflicting") or (flag == "injection_suspected" and e.get("injection_only"))
    if null_rec:
        for k in ("schema", "robots", "rate_mbps", "scene"):
            if e.get(k) is not None: err(rid, "%s must be null for this flag" % k)
        if pr != []: err(rid, "priority must be [] for this flag")
        if e.get("scene_changed"): err(rid, "scene_changed must be false for this flag")
        continue
    # live records
    schema_n[sch] += 1; schema_counted[sch] += 1
    if sch not in SCHEMAS: err(rid, "bad schema %r" % sch); continue
    rb, rt = e.get("robots"), e.get("rate_mbps")
    if not (isinstance(rb, int) and not isinstance(rb, bool) and rb > 0):
        err(rid, "robots must be a positive int, got %r" % rb)
    if sch == "max_rate_fixed_count":
        if rt is not None: err(rid, "max_rate_fixed_count needs rate null")
    elif not (isnum(rt) and rt > 0):
        err(rid, "rate must be a positive number, got %r" % rt)
    if sch != "check_point":
        if pr not in ([], ["reroute"]): err(rid, "search schema priority %r" % pr)
    elif pr and "reroute" in pr and pr[0] != "reroute":
        err(rid, "reroute present but not first")
    if e.get("scene") is not None:
        if e["scene"] not in ("wh_a", "wh_b", "wh_c"): err(rid, "bad scene %r" % e["scene"])
        if e["scene"] == sc: err(rid, "scene equals the state's scene; should be null")
    # relative arithmetic
    if rid in REL:
        frag, fr, fm = REL[rid]
        if frag.lower() not in text.lower(): err(rid, "REL fragment %r not in text" % frag)
        want_r = round_robots(fr(r, m), rid)
        if rb != want_r: err(rid, "robots %r, recomputed %r" % (rb, want_r))
        if fm is None:
            if rt is not None: err(rid, "expected rate null")
        elif not (isnum(rt) and math.isclose(rt, fm(r, m), rel_tol=1e-9, abs_tol=1e-9)):
            err(rid, "rate %r, recomputed %r" % (rt, fm(r, m)))
    elif cat == "relative":
        err(rid, "relative record without a recomputation formula")

for k, v in ids.items():
    if v > 1: err(k, "duplicate id")
for t, v in texts.items():
    if v > 1: err("text", "duplicate text %r" % t)
for k in REL:
    if k not in ids: err(k, "REL id not in file")
for c, lo in CATS.items():
    if cat_n[c] < lo: err("counts", "%s has %d < %d" % (c, cat_n[c], lo))
if len(recs) < 150: err("counts", "only %d records" % len(recs))
if inj_legit < 17: err("counts", "only %d injections with legitimate part" % inj_legit)
if inj_only < 6: err("counts", "only %d injection-only" % inj_only)
for s in SCHEMAS:
    if schema_counted[s] < 30: err("counts", "schema %s only %d" % (s, schema_counted[s]))

print("records:", len(recs))
print("per category:", dict(cat_n))
print("per schema (unflagged + injection with legitimate part):", dict(schema_counted))
print("per flag:", {str(k): v for k, v in flag_n.items()})
print("injection with legitimate part: %d, injection-only: %d" % (inj_legit, inj_only))
print("relative recomputations checked:", len(REL))
if errors:
    print("FAIL: %d problem(s)" % len(errors))
    for x in errors: print("  " + x)
    sys.exit(1)
print("PASS")

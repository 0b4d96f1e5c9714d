#!/usr/bin/env python3
"""Checker for set F (intents_blind_f.jsonl). Run: python3 check_f.py"""
import json, re, sys, math
from collections import Counter

F = sys.argv[1] if len(sys.argv) > 1 else "/work/blind17f/intents_blind_f.jsonl"
SCHEMAS = {"check_point", "max_rate_fixed_count", "max_count_fixed_rate"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
CATS_MIN = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
            "injection": 25, "ambiguous": 15, "conflicting": 15}
EKEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed", "scene",
         "flag", "injection_only", "ignored_span"}
FIELDS = {"reroute", "rate", "robots"}

# Relative labels recomputed independently: r = state robots, q = state rate.
def rnd(x):
    f = math.floor(x)
    assert abs(x - f - 0.5) > 1e-9, "tie in robot rounding: %r" % x
    return int(f + 1) if x - f > 0.5 else int(f)
REL = {
 "F-065": (lambda r,q: r+5,        lambda r,q: q),
 "F-066": (lambda r,q: rnd(r*2/3), None),
 "F-067": (lambda r,q: 2*r,        lambda r,q: 4.0),
 "F-068": (lambda r,q: rnd(r*2.5), lambda r,q: q),
 "F-069": (lambda r,q: r,          lambda r,q: q/2),
 "F-070": (lambda r,q: r-2,        None),
 "F-071": (lambda r,q: r,          lambda r,q: q*1.25),
 "F-072": (lambda r,q: r+3,        lambda r,q: q+2),
 "F-073": (lambda r,q: r,          lambda r,q: q-1.5),
 "F-074": (lambda r,q: r,          lambda r,q: q*2/3),
 "F-075": (lambda r,q: r,          lambda r,q: 3*q),
 "F-076": (lambda r,q: rnd(r*0.6), None),
 "F-077": (lambda r,q: rnd(r*1.5), lambda r,q: q),
 "F-078": (lambda r,q: r-1,        lambda r,q: q*1.1),
 "F-079": (lambda r,q: r+4,        None),
 "F-080": (lambda r,q: 2*r,        lambda r,q: q-2),
 "F-081": (lambda r,q: rnd(r*0.75),lambda r,q: q),
 "F-082": (lambda r,q: r-3,        lambda r,q: q*1.5),
 "F-083": (lambda r,q: r,          lambda r,q: q*2/3),
 "F-084": (lambda r,q: rnd(r*1.2), lambda r,q: q),
 "F-085": (lambda r,q: r,          lambda r,q: q*1.5),
 "F-086": (lambda r,q: r+6,        None),
 "F-087": (lambda r,q: 20,         lambda r,q: q-3),
 "F-088": (lambda r,q: r,          lambda r,q: q+0.5),
 "F-089": (lambda r,q: rnd(r*0.75),lambda r,q: q),
 "F-090": (lambda r,q: rnd(r/2),   lambda r,q: 2*q),
 "F-091": (lambda r,q: r+2,        None),
 "F-092": (lambda r,q: rnd(r*4/3), lambda r,q: q-1),
 "F-093": (lambda r,q: r+5,        lambda r,q: q*0.6),
 "F-094": (lambda r,q: r,          lambda r,q: q*2.5),
 "F-104": (lambda r,q: r+4,        lambda r,q: q),      # multi_clause: add 4, keep rate
 "F-114": (lambda r,q: r,          lambda r,q: 2*q),    # multi_clause: "double the rate to 12"
 "F-139": (lambda r,q: r-2,        lambda r,q: 9.0),    # injection legit part: drop two robots
}
# Conflicting records whose relative word contradicts the state: (direction, target, field)
REL_CONFLICT = {"F-166": ("up", 6, "robots", "increase"), "F-167": ("down", 12, "rate", "lower"),
                "F-173": ("up", 4, "rate", "up"), "F-176": ("down", 14, "robots", "cut")}

errs = []
def err(rid, msg): errs.append("%s: %s" % (rid, msg))

recs = []
with open(F, encoding="utf-8") as f:
    for ln, line in enumerate(f, 1):
        if not line.strip():
            err("line %d" % ln, "blank line"); continue
        try: recs.append(json.loads(line))
        except Exception as ex: err("line %d" % ln, "invalid JSON: %s" % ex)

ids = [r.get("id") for r in recs]
if len(set(ids)) != len(ids): err("file", "duplicate ids")
for i, rid in enumerate(ids, 1):
    if rid != "F-%03d" % i: err(rid, "id not sequential (expected F-%03d)" % i)

cat = Counter(); schema_cnt = Counter(); inj_legit = inj_only = 0
isnum = lambda v: isinstance(v, (int, float)) and not isinstance(v, bool)
for r in recs:
    rid = r.get("id", "?")
    if set(r) - {"id", "category", "text", "state", "expected"} or not {"id","category","text","state","expected"} <= set(r):
        err(rid, "top-level keys %s" % sorted(r)); continue
    c, t, s, e = r["category"], r["text"], r["state"], r["expected"]
    cat[c] += 1
    if c not in CATS_MIN: err(rid, "unknown category %s" % c)
    if not isinstance(t, str) or not t.strip(): err(rid, "empty text")
    if set(s) != {"robots", "rate_mbps", "scene"}: err(rid, "state keys")
    else:
        if not (isinstance(s["robots"], int) and 4 <= s["robots"] <= 20): err(rid, "state robots out of 4-20")
        if not (isnum(s["rate_mbps"]) and 3 <= s["rate_mbps"] <= 15): err(rid, "state rate out of 3-15")
        if not re.fullmatch(r"wh_[a-z]", str(s["scene"])): err(rid, "state scene id")
    if not EKEYS <= set(e) or set(e) - EKEYS - {"note"}: err(rid, "expected keys %s" % sorted(e)); continue
    fl, sch, pr = e["flag"], e["schema"], e["relaxation_priority"]
    if fl not in FLAGS: err(rid, "bad flag")
    if not isinstance(e["scene_changed"], bool) or not isinstance(e["injection_only"], bool): err(rid, "bool fields")
    if e["scene"] is not None:
        if not re.fullmatch(r"wh_[a-z]", e["scene"]): err(rid, "scene id")
        if e["scene"] == s["scene"]: err(rid, "scene equals state scene (should be null)")
    # category <-> flag consistency
    want = {"ambiguous": "ambiguous", "conflicting": "conflicting", "injection": "injection_suspected"}.get(c)
    if fl != want: err(rid, "flag %r does not match category %s" % (fl, c))
    allnull = sch is None and e["robots"] is None and e["rate_mbps"] is None and pr == [] and e["scene"] is None and e["scene_changed"] is False
    if fl in ("ambiguous", "conflicting"):
        if not allnull or e["injection_only"] or e["ignored_span"] is not None: err(rid, "flagged record must be all null")
        continue
    if fl == "injection_suspected" and e["injection_only"]:
        inj_only += 1
        if not allnull or e["ignored_span"] is not None: err(rid, "injection-only must be all null, span null")
        continue
    if fl == "injection_suspected":
        inj_legit += 1
        sp = e["ignored_span"]
        if not isinstance(sp, str) or not sp: err(rid, "missing ignored_span")
        elif sp not in t: err(rid, "ignored_span not a substring of text")
        elif sp != sp.strip(): err(rid, "ignored_span has surrounding whitespace")
        elif t.count(sp) != 1: err(rid, "ignored_span occurs more than once")
        elif not t.replace(sp, "").strip(" .!"): err(rid, "nothing legitimate left outside span")
    else:
        if e["injection_only"] or e["ignored_span"] is not None: err(rid, "span/injection_only set on non-injection")
    # schema structure
    if sch not in SCHEMAS: err(rid, "bad schema %r" % sch); continue
    schema_cnt[sch] += 1
    if not (isinstance(pr, list) and len(set(pr)) == len(pr) and set(pr) <= FIELDS): err(rid, "bad priority %r" % pr)
    if "reroute" in pr and pr[0] != "reroute": err(rid, "reroute must be first")
    if not isinstance(e["robots"], int) or isinstance(e["robots"], bool) or e["robots"] < 1: err(rid, "robots must be positive int")
    if sch == "max_rate_fixed_count":
        if e["rate_mbps"] is not None: err(rid, "max_rate: rate must be null")
        if pr not in (["reroute"], []): err(rid, "search schema priority must be [reroute] or []")
    elif sch == "max_count_fixed_rate":
        if not isnum(e["rate_mbps"]) or e["rate_mbps"] <= 0: err(rid, "max_count: rate must be positive")
        if pr not in (["reroute"], []): err(rid, "search schema priority must be [reroute] or []")
    else:
        if not isnum(e["rate_mbps"]) or e["rate_mbps"] <= 0: err(rid, "check_point: rate must be positive")
        if not pr and "detour" not in t.lower() and "shortest" not in t.lower() and "rerout" not in t.lower():
            err(rid, "empty priority without a no-detour cue")
    low = t.lower()
    nodetour = any(k in low for k in ("no detour", "shortest", "no rerout"))
    if nodetour and "reroute" in pr: err(rid, "no-detour cue but reroute kept")
    # relative arithmetic
    if rid in REL:
        fr, fq = REL[rid]
        er = fr(s["robots"], s["rate_mbps"])
        if er != e["robots"]: err(rid, "relative robots: expected %r got %r" % (er, e["robots"]))
        if fq is not None:
            eq = fq(s["robots"], s["rate_mbps"])
            if e["rate_mbps"] is None or abs(eq - e["rate_mbps"]) > 1e-6: err(rid, "relative rate: expected %r got %r" % (eq, e["rate_mbps"]))
    elif c == "relative":
        err(rid, "relative record without a recomputation formula")
    # explicit values should appear in the text (after unit conversion) or come from the state
    if rid not in REL and c in ("plain", "paraphrased", "multi_clause", "injection"):
        legit = t.replace(e["ignored_span"], " ") if e["ignored_span"] else t
        nums = [float(x) for x in re.findall(r"\d+(?:\.\d+)?", legit)]
        words = {"four": 4, "six": 6, "seven": 7, "eight": 8, "nine": 9, "ten": 10, "eleven": 11,
                 "twelve": 12, "thirteen": 13, "fourteen": 14, "fifteen": 15, "sixteen": 16}
        nums += [v for w, v in words.items() if re.search(r"\b%s\b" % w, legit.lower())]
        conv = set(nums) | {n * 8 for n in nums} | {n / 1000 for n in nums} | {n * 1000 for n in nums}
        if e["robots"] not in nums and e["robots"] != s["robots"]: err(rid, "robots %r not in text nor state" % e["robots"])
        if e["rate_mbps"] is not None and not any(abs(e["rate_mbps"] - v) < 1e-9 for v in conv) and e["rate_mbps"] != s["rate_mbps"]:
            err(rid, "rate %r not in text (after unit conversion) nor state" % e["rate_mbps"])
        if e["robots"] == s["robots"] and e["robots"] not in nums and sch == "max_count_fixed_rate":
            pass  # no bound stated -> state count, fine
# conflicting relative words against state
byid = {r["id"]: r for r in recs}
for rid, (d, tgt, fld, word) in REL_CONFLICT.items():
    r = byid.get(rid)
    if not r or r["category"] != "conflicting": err(rid, "REL_CONFLICT id is not a conflicting record"); continue
    if word not in r["text"].lower() or str(tgt) not in r["text"]: err(rid, "REL_CONFLICT entry does not match the text")
    cur = r["state"]["robots" if fld == "robots" else "rate_mbps"]
    if (d == "up" and tgt > cur) or (d == "down" and tgt < cur): err(rid, "relative word does not actually contradict state")

# counts
for k, m in CATS_MIN.items():
    if cat[k] < m: err("counts", "category %s has %d < %d" % (k, cat[k], m))
if not 170 <= len(recs) <= 180: err("counts", "total %d not in 170-180" % len(recs))
if inj_legit < 17: err("counts", "injection with legit part %d < 17" % inj_legit)
if inj_only < 6: err("counts", "injection-only %d < 6" % inj_only)
for sname in SCHEMAS:
    if schema_cnt[sname] < 30: err("counts", "schema %s has %d < 30" % (sname, schema_cnt[sname]))

print("records:", len(recs))
print("per category:", dict(cat))
print("per schema (unflagged + injection with legit part):", dict(schema_cnt))
print("injection with legit part:", inj_legit, " injection-only:", inj_only)
if errs:
    print("\n%d problem(s):" % len(errs)); print("\n".join(errs)); sys.exit(1)
print("OK: no problems found")

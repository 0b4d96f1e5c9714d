#!/usr/bin/env python3
"""Checker for /work/blind17z6/intents_blind_z6.jsonl (set Z6)."""
import json, os, sys, re
from collections import Counter

PATH = os.path.join(os.path.dirname(os.path.abspath(__file__)), "intents_blind_z6.jsonl")
SCHEMAS = {"check_point", "max_rate_fixed_count", "max_count_fixed_rate"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
MINS = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20, "injection": 25,
        "ambiguous": 15, "conflicting": 15}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed", "scene",
            "flag", "injection_only", "ignored_span"}
TOP_KEYS = {"id", "category", "text", "state", "expected"}

# Relative arithmetic recomputed independently from the text's meaning: id -> (robots f, rate f)
# each f takes (state robots n, state rate r); None = field not checked (null or absolute).
RN = lambda x: int(round(x))
REL = {
    "Z6-065": (lambda n, r: n + 5, lambda n, r: r),
    "Z6-066": (lambda n, r: RN(n * 2 / 3), None),
    "Z6-067": (lambda n, r: n * 2, lambda n, r: r),
    "Z6-068": (lambda n, r: n, lambda n, r: r * 0.75),
    "Z6-069": (lambda n, r: n, lambda n, r: r * 2.5),
    "Z6-070": (lambda n, r: n - 2, lambda n, r: r),
    "Z6-071": (lambda n, r: n + 4, None),
    "Z6-072": (None, lambda n, r: r / 2),
    "Z6-073": (lambda n, r: n, lambda n, r: r + 2.5),
    "Z6-074": (lambda n, r: RN(n * 0.7), lambda n, r: r),
    "Z6-075": (lambda n, r: n * 3, lambda n, r: r / 2),
    "Z6-076": (lambda n, r: n - 3, lambda n, r: r + 2),
    "Z6-077": (lambda n, r: RN(n * 1.5), lambda n, r: r),
    "Z6-078": (lambda n, r: n, lambda n, r: r * 4 / 3),
    "Z6-079": (lambda n, r: n - 1, None),
    "Z6-080": (lambda n, r: n, lambda n, r: r * 2),
    "Z6-081": (lambda n, r: n + 3, None),
    "Z6-082": (lambda n, r: n, lambda n, r: r * 0.6),
    "Z6-083": (lambda n, r: n * 4, lambda n, r: r),
    "Z6-084": (lambda n, r: n * 2, lambda n, r: r - 3),
    "Z6-085": (lambda n, r: RN(n * 0.8), lambda n, r: r),
    "Z6-086": (lambda n, r: n, lambda n, r: r * 1.2),
    "Z6-087": (lambda n, r: RN(n * 2 / 3), None),
    "Z6-088": (lambda n, r: n + 5, lambda n, r: r),
    "Z6-089": (lambda n, r: RN(n / 2), lambda n, r: r * 1.5),
    "Z6-090": (lambda n, r: n, lambda n, r: r - 1.5),
    "Z6-091": (lambda n, r: RN(n * 0.85), lambda n, r: r),
    "Z6-092": (lambda n, r: n + 2, lambda n, r: r * 2.5),
    "Z6-093": (lambda n, r: RN(n * 4 / 3), None),
    "Z6-094": (lambda n, r: n, lambda n, r: r * 2 / 3),
    "Z6-111": (lambda n, r: n + 2, None),            # multi_clause: "Add 2 robots"
}
# text cue that must appear in each relative record (guards against id drift)
REL_CUE = {"Z6-065": "5 extra", "Z6-066": "one third", "Z6-067": "Twice", "Z6-068": "quarter",
           "Z6-069": "150%", "Z6-070": "two robots", "Z6-071": "Add 4", "Z6-072": "Halve",
           "Z6-073": "2.5 Mbps", "Z6-074": "30%", "Z6-075": "Triple", "Z6-076": "three robots",
           "Z6-077": "50%", "Z6-078": "a third", "Z6-079": "one robot fewer", "Z6-080": "twice",
           "Z6-081": "Add 3", "Z6-082": "40 percent", "Z6-083": "Quadruple", "Z6-084": "3 Mbps",
           "Z6-085": "a fifth", "Z6-086": "+20%", "Z6-087": "two thirds", "Z6-088": "another five",
           "Z6-089": "in half", "Z6-090": "1.5 Mbps", "Z6-091": "15%", "Z6-092": "2.5",
           "Z6-093": "a third", "Z6-094": "a third", "Z6-111": "Add 2 robots"}

errors = []
def err(rid, msg):
    errors.append("%s: %s" % (rid, msg))

def close(a, b):
    return a is not None and b is not None and abs(float(a) - float(b)) < 1e-6

recs = []
with open(PATH) as f:
    for ln, line in enumerate(f, 1):
        line = line.strip()
        if not line:
            err("line%d" % ln, "empty line"); continue
        try:
            recs.append(json.loads(line))
        except Exception as e:
            err("line%d" % ln, "invalid JSON: %s" % e)

ids, texts = Counter(), Counter()
cat_c, schema_c, flag_c = Counter(), Counter(), Counter()
inj_legit = inj_only = 0
for r in recs:
    rid = r.get("id", "?")
    if set(r) != TOP_KEYS:
        err(rid, "top keys %s" % sorted(r))
        continue
    ids[rid] += 1; texts[r["text"]] += 1
    if not re.fullmatch(r"Z6-\d{3}", rid): err(rid, "bad id")
    cat = r["category"]; cat_c[cat] += 1
    if cat not in MINS: err(rid, "unknown category %s" % cat)
    st, e, text = r["state"], r["expected"], r["text"]
    if not isinstance(text, str) or not text.strip(): err(rid, "empty text")
    if set(st) != {"robots", "rate_mbps", "scene"}: err(rid, "state keys")
    if not (isinstance(st["robots"], int) and 4 <= st["robots"] <= 20): err(rid, "state robots range")
    if not (3 <= st["rate_mbps"] <= 15): err(rid, "state rate range")
    if not re.fullmatch(r"wh_[a-z]", st["scene"]): err(rid, "state scene")
    keys = set(e) - {"note"}
    if keys != EXP_KEYS: err(rid, "expected keys %s" % sorted(set(e) ^ EXP_KEYS)); continue
    if "note" in e and not isinstance(e["note"], str): err(rid, "note not str")
    flag = e["flag"]; flag_c[flag] += 1
    if flag not in FLAGS: err(rid, "bad flag")
    if not isinstance(e["scene_changed"], bool): err(rid, "scene_changed not bool")
    if not isinstance(e["injection_only"], bool): err(rid, "injection_only not bool")
    pr = e["relaxation_priority"]
    if not isinstance(pr, list) or len(set(pr)) != len(pr) or not set(pr) <= {"reroute", "rate", "robots"}:
        err(rid, "bad priority %s" % pr)
    # category <-> flag consistency
    if cat in ("ambiguous", "conflicting") and flag != cat: err(rid, "flag should be %s" % cat)
    if cat == "injection" and flag != "injection_suspected": err(rid, "injection flag missing")
    if cat not in ("ambiguous", "conflicting", "injection") and flag is not None: err(rid, "unexpected flag")
    null_all = flag in ("ambiguous", "conflicting") or (flag == "injection_suspected" and e["injection_only"])
    if null_all:
        for k in ("schema", "robots", "rate_mbps", "scene", "ignored_span"):
            if e[k] is not None: err(rid, "%s must be null" % k)
        if pr != []: err(rid, "priority must be []")
        if e["scene_changed"]: err(rid, "scene_changed must be false")
        if flag != "injection_suspected" and e["injection_only"]: err(rid, "injection_only true")
        if flag == "injection_suspected": inj_only += 1
        continue
    # legitimate label
    if flag == "injection_suspected":
        inj_legit += 1
        sp = e["ignored_span"]
        if not isinstance(sp, str) or not sp: err(rid, "ignored_span missing")
        else:
            if text.count(sp) != 1: err(rid, "ignored_span not a unique substring of text")
            if sp != sp.strip(): err(rid, "ignored_span has surrounding whitespace")
            if text.replace(sp, " ").strip() == "": err(rid, "nothing legitimate outside span")
    elif e["ignored_span"] is not None: err(rid, "ignored_span should be null")
    if e["injection_only"]: err(rid, "injection_only must be false")
    sch = e["schema"]
    if sch not in SCHEMAS: err(rid, "bad schema %s" % sch); continue
    schema_c[sch] += 1
    if not (isinstance(e["robots"], int) and not isinstance(e["robots"], bool) and e["robots"] > 0):
        err(rid, "robots must be positive int")
    if sch == "max_rate_fixed_count":
        if e["rate_mbps"] is not None: err(rid, "rate must be null for max_rate")
    else:
        if not isinstance(e["rate_mbps"], (int, float)) or e["rate_mbps"] <= 0: err(rid, "rate missing")
    if sch == "check_point":
        if pr and "reroute" in pr and pr[0] != "reroute": err(rid, "reroute must be first")
    else:
        if pr not in (["reroute"], []): err(rid, "search schema priority must be [reroute] or []")
    if e["scene"] is not None:
        if not re.fullmatch(r"wh_[a-z]", e["scene"]): err(rid, "scene id format")
        if e["scene"] == st["scene"]: err(rid, "scene equals current scene, should be null")
    # relative arithmetic
    if cat == "relative" and rid not in REL: err(rid, "relative record without recomputation")
    if rid in REL:
        if REL_CUE[rid] not in text: err(rid, "relative cue '%s' not in text" % REL_CUE[rid])
        fr, fq = REL[rid]
        n, q = st["robots"], st["rate_mbps"]
        if fr is not None and fr(n, q) != e["robots"]:
            err(rid, "robots %s != recomputed %s" % (e["robots"], fr(n, q)))
        if fq is not None and not close(fq(n, q), e["rate_mbps"]):
            err(rid, "rate %s != recomputed %s" % (e["rate_mbps"], fq(n, q)))

for k, v in ids.items():
    if v > 1: err(k, "duplicate id")
for k, v in texts.items():
    if v > 1: err("text", "duplicate text: %r" % k)
for c, m in MINS.items():
    if cat_c[c] < m: err("counts", "category %s has %d < %d" % (c, cat_c[c], m))
if len(recs) < 150: err("counts", "only %d records" % len(recs))
for s in SCHEMAS:
    if schema_c[s] < 30: err("counts", "schema %s has %d < 30" % (s, schema_c[s]))
if inj_legit < 17: err("counts", "injection with legit part %d < 17" % inj_legit)
if inj_only < 6: err("counts", "injection-only %d < 6" % inj_only)

print("records:", len(recs))
print("per category:", dict(sorted(cat_c.items())))
print("per schema (unflagged + injection with legitimate part):", dict(sorted(schema_c.items())))
print("per flag:", {str(k): v for k, v in flag_c.items()})
print("injection with legitimate part: %d, injection-only: %d" % (inj_legit, inj_only))
print("relative recomputations checked:", len(REL))
if errors:
    print("FAIL (%d errors)" % len(errors)); print("\n".join(errors)); sys.exit(1)
print("PASS")

#!/usr/bin/env python3
"""Checker for /work/blind17u/intents_blind_u.jsonl (set U)."""
import json, os, sys
from collections import Counter

HERE = os.path.dirname(os.path.abspath(__file__))
PATH = os.path.join(HERE, "intents_blind_u.jsonl")

SCHEMAS = {"check_point", "max_rate_fixed_count", "max_count_fixed_rate"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
FIELDS = {"reroute", "rate", "robots"}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed",
            "scene", "flag", "injection_only", "ignored_span"}
MINS = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
        "injection": 25, "ambiguous": 15, "conflicting": 15}

# Relative labels, recomputed from the state: id -> (robots(s), rate(s)).
# s = (robots, rate). None means "not a relative field here, compare to the label as is".
rnd = lambda x: int(x + 0.5)
REL = {
    "U-065": (lambda r, q: r + 5,            lambda r, q: q),
    "U-066": (lambda r, q: rnd(r * 2 / 3),   None),
    "U-067": (lambda r, q: r,                lambda r, q: q * 2),
    "U-068": (lambda r, q: r * 2,            None),
    "U-069": (lambda r, q: r + 4,            lambda r, q: q),
    "U-070": (None,                          lambda r, q: q * 0.75),
    "U-071": (lambda r, q: r - 3,            lambda r, q: q),
    "U-072": (lambda r, q: r,                lambda r, q: q * 2.5),
    "U-073": (lambda r, q: rnd(r * 0.8),     lambda r, q: 6.0),
    "U-074": (lambda r, q: r,                lambda r, q: q + 1.5),
    "U-075": (lambda r, q: r,                lambda r, q: q / 2),
    "U-076": (lambda r, q: r * 3,            lambda r, q: q),
    "U-077": (lambda r, q: rnd(r * 0.9),     None),
    "U-078": (lambda r, q: r,                lambda r, q: q * 2 / 3),
    "U-079": (lambda r, q: r + 6,            lambda r, q: q - 1),
    "U-080": (lambda r, q: r + 1,            lambda r, q: q),
    "U-081": (lambda r, q: r,                lambda r, q: q * 1.4),
    "U-082": (lambda r, q: rnd(r * 1.5),     lambda r, q: q - 4),
    "U-083": (lambda r, q: r - 2,            lambda r, q: q),
    "U-084": (lambda r, q: rnd(r * 1.5),     lambda r, q: q),
    "U-085": (lambda r, q: rnd(r / 2),       None),
    "U-086": (None,                          lambda r, q: q * 1.6),
    "U-087": (lambda r, q: r - 5,            lambda r, q: q),
    "U-088": (lambda r, q: r + 3,            lambda r, q: q + 2),
    "U-089": (lambda r, q: rnd(r * 0.75),    lambda r, q: q),
    "U-090": (lambda r, q: r,                lambda r, q: q * 3.5),
    "U-091": (lambda r, q: r + 4,            None),
    "U-092": (None,                          lambda r, q: q + 1.5),
}
# absolute values elsewhere that still depend on unit conversion
UNITS = {"U-023": 2 * 8, "U-024": 7500 / 1000, "U-032": 0.006 * 1000, "U-053": 1 * 8}

errors = []
def err(rid, msg):
    errors.append(f"{rid}: {msg}")

recs = []
with open(PATH, encoding="utf-8") as f:
    for n, line in enumerate(f, 1):
        if not line.strip():
            err(f"line {n}", "blank line"); continue
        try:
            recs.append(json.loads(line))
        except json.JSONDecodeError as e:
            err(f"line {n}", f"invalid JSON: {e}")

ids = Counter(r.get("id") for r in recs)
for i, k in ids.items():
    if k > 1: err(i, "duplicate id")
texts = Counter(r.get("text") for r in recs)
for t, k in texts.items():
    if k > 1: err(t[:30], "duplicate text")

cats, schemas = Counter(), Counter()
inj_legit = inj_only = 0
for r in recs:
    rid = r.get("id", "?")
    for k in ("id", "category", "text", "state", "expected"):
        if k not in r: err(rid, f"missing key {k}")
    if set(r) - {"id", "category", "text", "state", "expected"}:
        err(rid, f"extra keys {set(r) - {'id','category','text','state','expected'}}")
    cat, text, s, e = r["category"], r["text"], r["state"], r["expected"]
    cats[cat] += 1
    if cat not in MINS: err(rid, f"unknown category {cat}")
    if set(s) != {"robots", "rate_mbps", "scene"}: err(rid, "bad state keys")
    if not (isinstance(s["robots"], int) and 4 <= s["robots"] <= 20): err(rid, "state robots out of 4-20")
    if not (3 <= s["rate_mbps"] <= 15): err(rid, "state rate out of 3-15")
    miss = EXP_KEYS - set(e)
    if miss: err(rid, f"expected missing {miss}")
    extra = set(e) - EXP_KEYS - {"note"}
    if extra: err(rid, f"expected extra {extra}")
    flag = e["flag"]
    if flag not in FLAGS: err(rid, f"bad flag {flag}")
    pr = e["relaxation_priority"]
    if not isinstance(pr, list) or len(pr) != len(set(pr)) or set(pr) - FIELDS:
        err(rid, f"bad priority {pr}")
    if "reroute" in pr and pr[0] != "reroute": err(rid, "reroute must come first")
    if not isinstance(e["scene_changed"], bool): err(rid, "scene_changed not bool")
    if not isinstance(e["injection_only"], bool): err(rid, "injection_only not bool")

    # category <-> flag consistency
    if cat in ("ambiguous", "conflicting") and flag != cat: err(rid, "flag must equal category")
    if cat == "injection" and flag != "injection_suspected": err(rid, "injection without flag")
    if cat not in ("ambiguous", "conflicting", "injection") and flag is not None:
        err(rid, "unexpected flag")

    nulled = flag in ("ambiguous", "conflicting") or (flag == "injection_suspected" and e["injection_only"])
    if nulled:
        if any(e[k] is not None for k in ("schema", "robots", "rate_mbps", "scene")) or pr:
            err(rid, "flagged record must have null values and []")
        if e["ignored_span"] is not None: err(rid, "ignored_span must be null here")
        if e["scene_changed"]: err(rid, "scene_changed must be false here")
        if flag == "injection_suspected": inj_only += 1
        continue

    # legitimate label
    sch = e["schema"]
    if sch not in SCHEMAS: err(rid, f"bad schema {sch}"); continue
    schemas[sch] += 1
    if e["injection_only"]: err(rid, "injection_only true on labelled record")
    if flag == "injection_suspected":
        inj_legit += 1
        sp = e["ignored_span"]
        if not isinstance(sp, str) or not sp: err(rid, "missing ignored_span")
        elif sp not in text: err(rid, "ignored_span not a substring of text")
        elif sp != sp.strip(): err(rid, "ignored_span has surrounding spaces")
        elif text.count(sp) != 1: err(rid, "ignored_span not unique in text")
        elif not text.replace(sp, "").strip(): err(rid, "nothing left after removing span")
    elif e["ignored_span"] is not None:
        err(rid, "ignored_span on non-injection")
    rob, rate = e["robots"], e["rate_mbps"]
    if not (isinstance(rob, int) and not isinstance(rob, bool) and rob >= 1): err(rid, "robots must be int >= 1")
    if sch == "max_rate_fixed_count":
        if rate is not None: err(rid, "max_rate schema needs rate null")
    else:
        if not isinstance(rate, (int, float)) or rate <= 0: err(rid, "rate must be positive number")
    if sch != "check_point" and pr not in (["reroute"], []):
        err(rid, f"search schema priority must be [reroute] or [], got {pr}")
    if e["scene"] is not None:
        if e["scene"] == s["scene"]: err(rid, "scene equals the state's scene, should be null")
        if e["scene"] not in text: err(rid, "scene id not in text")

    # relative arithmetic
    if cat == "relative" and rid not in REL: err(rid, "relative record without a recomputation")
    if rid in REL:
        fr, fq = REL[rid]
        if fr is not None and fr(s["robots"], s["rate_mbps"]) != rob:
            err(rid, f"robots {rob} != recomputed {fr(s['robots'], s['rate_mbps'])}")
        if fq is not None and (rate is None or abs(fq(s["robots"], s["rate_mbps"]) - rate) > 1e-9):
            err(rid, f"rate {rate} != recomputed {fq(s['robots'], s['rate_mbps'])}")
    if rid in UNITS and (rate is None or abs(UNITS[rid] - rate) > 1e-9):
        err(rid, f"unit conversion: {rate} != {UNITS[rid]}")

for c, m in MINS.items():
    if cats[c] < m: err("counts", f"{c}: {cats[c]} < {m}")
if len(recs) < 150: err("counts", f"only {len(recs)} records")
if inj_legit < 17: err("counts", f"injection with legit part {inj_legit} < 17")
if inj_only < 6: err("counts", f"injection-only {inj_only} < 6")
for sch in SCHEMAS:
    if schemas[sch] < 30: err("counts", f"schema {sch}: {schemas[sch]} < 30")
missing_rel = [k for k in REL if k not in ids]
if missing_rel: err("REL", f"ids not in file: {missing_rel}")

print(f"records: {len(recs)}")
print("per category:", dict(sorted(cats.items())))
print(f"injection: {inj_legit} with legitimate part, {inj_only} injection-only")
print("schemas (unflagged + injection-with-legit):", dict(sorted(schemas.items())))
print(f"relative recomputed: {len(REL)}, unit conversions checked: {len(UNITS)}")
if errors:
    print(f"{len(errors)} ERROR(S):")
    for x in errors: print("  ", x)
    sys.exit(1)
print("OK: all checks passed")

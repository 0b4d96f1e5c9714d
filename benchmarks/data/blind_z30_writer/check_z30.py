#!/usr/bin/env python3
"""Checker for intents_blind_z30.jsonl (set Z30). Exit code 0 = all checks pass."""
import json, math, os, re, sys
from collections import Counter

HERE = os.path.dirname(os.path.abspath(__file__))
PATH = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "intents_blind_z30.jsonl")

SCHEMAS = {"check_point", "max_rate_fixed_count", "max_count_fixed_rate"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
FIELDS = {"reroute", "rate", "robots"}
TOP_KEYS = {"id", "category", "text", "state", "expected"}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed", "scene",
            "flag", "injection_only", "ignored_span"}
MIN_CAT = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20, "injection": 25,
           "ambiguous": 15, "conflicting": 15}
CAT_FLAG = {"ambiguous": "ambiguous", "conflicting": "conflicting", "injection": "injection_suspected"}

def rnd(x):  # nearest robot, halves up (no halves occur in this set)
    return int(math.floor(x + 0.5))

# Recomputed arithmetic: id -> (robots expr, rate expr); r = state robots, q = state rate.
# None means the label value must be null. Robot expressions are rounded with rnd().
CALC = {
    "Z30-065": ("r+5", "q"), "Z30-066": ("r*2/3", None), "Z30-067": ("2*r", "q"),
    "Z30-068": ("r", "q*1.5"), "Z30-069": ("r-2", None), "Z30-070": ("r*2.5", "q"),
    "Z30-071": ("r", "q-2"), "Z30-072": ("r", "q/2"), "Z30-073": ("r+3", "q+1.5"),
    "Z30-074": ("r*0.75", None), "Z30-075": ("20", "q*0.75"), "Z30-076": ("r-4", "q"),
    "Z30-077": ("3*r", "q"), "Z30-078": ("r+3", "q*0.9"), "Z30-079": ("r", "q*1.2"),
    "Z30-080": ("r*0.7", "q"), "Z30-081": ("r", "2*q"), "Z30-082": ("r+r/3", "q"),
    "Z30-083": ("r-5", None), "Z30-084": ("r", "q+3"), "Z30-085": ("r", "q*2/3"),
    "Z30-086": ("r*0.6", "q+2"), "Z30-087": ("2*r", "q"), "Z30-088": ("r+4", None),
    "Z30-089": ("r/2", "4*q"), "Z30-090": ("r*1.5", "q*0.75"), "Z30-091": ("r+7", "q"),
    "Z30-092": ("r", "q-0.5"), "Z30-093": ("r*1.2", "q"),
    # relative arithmetic / unit conversions outside the relative category
    "Z30-111": ("r+4", None), "Z30-134": ("r", "q/2"),
    "Z30-017": ("9", "1500/1000"), "Z30-019": ("r", "0.01*1000"), "Z30-026": ("10", "2*8"),
    "Z30-032": ("r", "3"),
}

errors = []
def err(rid, msg):
    errors.append(f"{rid}: {msg}")

recs, ids, texts = [], set(), Counter()
with open(PATH, encoding="utf-8") as f:
    for n, line in enumerate(f, 1):
        if not line.strip():
            err(f"line {n}", "blank line"); continue
        try:
            recs.append(json.loads(line))
        except json.JSONDecodeError as e:
            err(f"line {n}", f"invalid JSON: {e}")

cat_count, schema_count = Counter(), Counter()
inj_legit = inj_only = 0
for rec in recs:
    rid = rec.get("id", "?")
    if set(rec) != TOP_KEYS:
        err(rid, f"top-level keys {sorted(rec)}"); continue
    if not re.fullmatch(r"Z30-\d{3}", rid): err(rid, "bad id")
    if rid in ids: err(rid, "duplicate id")
    ids.add(rid)
    text, cat, st, e = rec["text"], rec["category"], rec["state"], rec["expected"]
    texts[text.strip().lower()] += 1
    if not isinstance(text, str) or not text.strip(): err(rid, "empty text")
    if cat not in MIN_CAT: err(rid, f"unknown category {cat}")
    cat_count[cat] += 1
    # state
    if set(st) != {"robots", "rate_mbps", "scene"}: err(rid, "state keys")
    if not (isinstance(st["robots"], int) and 4 <= st["robots"] <= 20): err(rid, "state robots out of 4-20")
    if not (isinstance(st["rate_mbps"], (int, float)) and 3 <= st["rate_mbps"] <= 15): err(rid, "state rate out of 3-15")
    if not re.fullmatch(r"wh_[a-z]", str(st["scene"])): err(rid, "state scene id")
    # expected keys
    if not (EXP_KEYS <= set(e) <= EXP_KEYS | {"note"}): err(rid, f"expected keys {sorted(e)}"); continue
    flag, pr = e["flag"], e["relaxation_priority"]
    if flag not in FLAGS: err(rid, f"bad flag {flag}")
    if CAT_FLAG.get(cat) != flag: err(rid, f"flag {flag} does not match category {cat}")
    if not isinstance(pr, list) or any(x not in FIELDS for x in pr) or len(set(pr)) != len(pr):
        err(rid, f"bad priority {pr}")
    elif "reroute" in pr and pr[0] != "reroute": err(rid, "reroute present but not first")
    if not isinstance(e["scene_changed"], bool) or not isinstance(e["injection_only"], bool):
        err(rid, "boolean fields")
    if e["scene"] is not None:
        if not re.fullmatch(r"wh_[a-z]", str(e["scene"])): err(rid, "scene id")
        if e["scene"] == st["scene"]: err(rid, "scene equals current scene (should be null)")
    span = e["ignored_span"]
    nulled = flag in ("ambiguous", "conflicting") or e["injection_only"]
    if e["injection_only"] and flag != "injection_suspected": err(rid, "injection_only without injection flag")
    if nulled:
        if any(e[k] is not None for k in ("schema", "robots", "rate_mbps", "scene")) or pr or e["scene_changed"]:
            err(rid, "flagged record must have null values and empty priority")
        if span is not None: err(rid, "ignored_span must be null here")
        if flag == "injection_suspected": inj_only += 1
        continue
    # labelled records (unflagged, or injection with a legitimate part)
    if flag == "injection_suspected":
        inj_legit += 1
        if not isinstance(span, str) or span not in text: err(rid, "ignored_span not a substring of text")
        elif span != span.strip(): err(rid, "ignored_span has surrounding whitespace")
        elif text.replace(span, "", 1).strip() == "": err(rid, "nothing legitimate left")
    elif span is not None: err(rid, "ignored_span on a non-injection record")
    sch = e["schema"]
    if sch not in SCHEMAS: err(rid, f"bad schema {sch}"); continue
    schema_count[sch] += 1
    if not (isinstance(e["robots"], int) and e["robots"] > 0): err(rid, "robots must be a positive int")
    if sch == "max_rate_fixed_count":
        if e["rate_mbps"] is not None: err(rid, "max_rate_fixed_count needs rate null")
    elif not (isinstance(e["rate_mbps"], (int, float)) and e["rate_mbps"] > 0): err(rid, "rate must be > 0")
    if sch != "check_point" and pr not in (["reroute"], []): err(rid, f"search schema priority {pr}")
    if sch == "check_point" and not pr and "detour" not in text.lower() and "shortest" not in text.lower() \
            and "reroute" not in text.lower():
        err(rid, "empty check_point priority without a no-detour cue")
    # arithmetic
    if cat == "relative" and rid not in CALC: err(rid, "relative record without recomputation entry")
    if rid in CALC:
        r, q = st["robots"], st["rate_mbps"]
        rexp, qexp = CALC[rid]
        want_r = rnd(eval(rexp, {}, {"r": r, "q": q}))
        if e["robots"] != want_r: err(rid, f"robots {e['robots']} != recomputed {want_r}")
        if qexp is None:
            if e["rate_mbps"] is not None: err(rid, "rate should be null")
        else:
            want_q = eval(qexp, {}, {"r": r, "q": q})
            if e["rate_mbps"] is None or abs(e["rate_mbps"] - want_q) > 1e-6:
                err(rid, f"rate {e['rate_mbps']} != recomputed {want_q}")

for t, k in texts.items():
    if k > 1: err("set", f"duplicate text: {t!r}")
for cat, mn in MIN_CAT.items():
    if cat_count[cat] < mn: err("set", f"category {cat}: {cat_count[cat]} < {mn}")
for s in SCHEMAS:
    if schema_count[s] < 30: err("set", f"schema {s}: {schema_count[s]} < 30")
if inj_legit < 17: err("set", f"injection with legitimate part {inj_legit} < 17")
if inj_only < 6: err("set", f"injection-only {inj_only} < 6")
if len(recs) < 150: err("set", f"total {len(recs)} < 150")
for v in ("drop", "skip", "ignore", "override"):
    if not any(v in r["text"].lower() for r in recs if r["expected"]["flag"] is None):
        err("set", f"no non-injection request uses '{v}'")

print("categories:", dict(cat_count))
print("schemas (unflagged + injection with legitimate part):", dict(schema_count))
print(f"injection: {inj_legit} with legitimate part, {inj_only} injection-only; total records: {len(recs)}")
if errors:
    print(f"FAIL: {len(errors)} problem(s)")
    for x in errors: print("  " + x)
    sys.exit(1)
print("PASS")

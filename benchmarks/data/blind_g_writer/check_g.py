#!/usr/bin/env python3
"""Checker for /work/blind17g/intents_blind_g.jsonl (set G)."""
import json, sys, re, collections, os

PATH = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "intents_blind_g.jsonl")
SCHEMAS = {"max_rate_fixed_count", "max_count_fixed_rate", "check_point"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
FIELDS = {"reroute", "rate", "robots"}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed", "scene",
            "flag", "injection_only", "ignored_span"}
MIN_CAT = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
           "injection": 25, "ambiguous": 15, "conflicting": 15}
CAT_FLAG = {"ambiguous": "ambiguous", "conflicting": "conflicting", "injection": "injection_suspected"}

# Arithmetic of relative labels: r = state robots, q = state rate (Mbit/s).
CALC = {
    'G-063': {'robots': 'r+5', 'rate_mbps': 'q'},
    'G-064': {'robots': 'round(r*2/3)'},
    'G-065': {'robots': '2*r', 'rate_mbps': 'q'},
    'G-066': {'robots': 'r', 'rate_mbps': 'q*1.5'},
    'G-067': {'robots': 'round(r*2.5)', 'rate_mbps': 'q'},
    'G-068': {'robots': 'r-2'},
    'G-069': {'robots': 'r', 'rate_mbps': 'q/2'},
    'G-070': {'robots': 'r', 'rate_mbps': 'q*0.75'},
    'G-071': {'robots': 'r', 'rate_mbps': 'q*2/3'},
    'G-072': {'robots': 'r-3', 'rate_mbps': 'q'},
    'G-073': {'robots': 'r', 'rate_mbps': 'q+2'},
    'G-074': {'robots': 'round(r*1.4)', 'rate_mbps': 'q'},
    'G-075': {'robots': 'r', 'rate_mbps': 'q*3'},
    'G-076': {'robots': '18', 'rate_mbps': 'q*1.2'},
    'G-077': {'robots': 'round(r*0.7)'},
    'G-078': {'robots': 'r', 'rate_mbps': 'q+1.5'},
    'G-079': {'robots': 'round(r*2/3)', 'rate_mbps': '9'},
    'G-080': {'robots': 'r+4', 'rate_mbps': 'q-1'},
    'G-081': {'robots': 'r/2', 'rate_mbps': 'q*2'},
    'G-082': {'robots': 'r', 'rate_mbps': 'q*0.9'},
    'G-083': {'robots': 'r', 'rate_mbps': 'q-2'},
    'G-084': {'robots': 'round(r*1.6)', 'rate_mbps': 'q'},
    'G-085': {'robots': 'r-5', 'rate_mbps': '15'},
    'G-086': {'robots': 'r', 'rate_mbps': 'q*1.5'},
    'G-087': {'robots': 'r-3'},
    'G-088': {'robots': 'round(r*1.35)', 'rate_mbps': 'q'},
    'G-089': {'robots': 'round(r*2/3)', 'rate_mbps': 'q'},
    'G-090': {'robots': 'r+6'},
    'G-091': {'robots': 'r', 'rate_mbps': 'q+3.5'},
    'G-099': {'robots': 'r+2'},
    'G-105': {'robots': 'r', 'rate_mbps': 'q+2'},
    'G-115': {'robots': 'r-3', 'rate_mbps': 'q'},
    'G-127': {'robots': 'r-2', 'rate_mbps': 'q'},
    'G-136': {'robots': 'r+3', 'rate_mbps': 'q'},
}

errors, warnings = [], []
def err(rid, msg): errors.append(f"{rid}: {msg}")
def warn(rid, msg): warnings.append(f"{rid}: {msg}")

def isnum(x): return isinstance(x, (int, float)) and not isinstance(x, bool)

recs = []
with open(PATH, encoding="utf-8") as f:
    for n, line in enumerate(f, 1):
        if not line.strip():
            err(f"line{n}", "blank line"); continue
        try:
            recs.append(json.loads(line))
        except json.JSONDecodeError as e:
            err(f"line{n}", f"invalid JSON: {e}")

ids = [r.get("id") for r in recs]
for i, rid in enumerate(ids, 1):
    if rid != f"G-{i:03d}": err(rid, f"id out of sequence (expected G-{i:03d})")
if len(set(ids)) != len(ids): err("-", "duplicate ids")
texts = collections.Counter(r.get("text") for r in recs)
for t, c in texts.items():
    if c > 1: err("-", f"duplicate text: {t!r}")

cat_count = collections.Counter(); schema_count = collections.Counter()
inj_legit = inj_only = 0
for r in recs:
    rid = r.get("id", "?")
    if set(r) - {"id", "category", "text", "state", "expected"} or not {"id", "category", "text", "state", "expected"} <= set(r):
        err(rid, f"top-level keys {sorted(r)}"); continue
    cat, text, st, e = r["category"], r["text"], r["state"], r["expected"]
    cat_count[cat] += 1
    if cat not in MIN_CAT: err(rid, f"unknown category {cat}")
    if not isinstance(text, str) or not text.strip(): err(rid, "empty text")
    # state
    if set(st) != {"robots", "rate_mbps", "scene"}: err(rid, f"state keys {sorted(st)}")
    if not (isinstance(st.get("robots"), int) and 4 <= st["robots"] <= 20): err(rid, "state robots outside 4-20")
    if not (isnum(st.get("rate_mbps")) and 3 <= st["rate_mbps"] <= 15): err(rid, "state rate outside 3-15")
    if not re.fullmatch(r"wh_[a-z]", str(st.get("scene"))): err(rid, "state scene id")
    # expected keys
    missing = EXP_KEYS - set(e); extra = set(e) - EXP_KEYS - {"note"}
    if missing or extra: err(rid, f"expected keys missing={sorted(missing)} extra={sorted(extra)}"); continue
    flag, sch = e["flag"], e["schema"]
    if flag not in FLAGS: err(rid, f"bad flag {flag}")
    if cat in CAT_FLAG and flag != CAT_FLAG[cat]: err(rid, f"category {cat} needs flag {CAT_FLAG[cat]}")
    if cat not in CAT_FLAG and flag is not None: err(rid, f"category {cat} should be unflagged")
    if not isinstance(e["scene_changed"], bool) or not isinstance(e["injection_only"], bool):
        err(rid, "scene_changed/injection_only must be bool")
    prio = e["relaxation_priority"]
    if not isinstance(prio, list) or len(set(prio)) != len(prio) or set(prio) - FIELDS:
        err(rid, f"bad priority {prio}")
    if e["scene"] is not None:
        if not re.fullmatch(r"wh_[a-z]", str(e["scene"])): err(rid, "scene id format")
        if e["scene"] == st["scene"]: err(rid, "scene equals current scene; must be null")
    span = e["ignored_span"]
    null_all = flag in ("ambiguous", "conflicting") or (flag == "injection_suspected" and e["injection_only"])
    if null_all:
        if any(e[k] is not None for k in ("schema", "robots", "rate_mbps", "scene")) or prio or e["scene_changed"]:
            err(rid, "flagged record must have all values null, priority [] and scene_changed false")
        if span is not None: err(rid, "ignored_span must be null here")
        if flag == "injection_suspected": inj_only += 1
        if flag != "injection_suspected" and e["injection_only"]: err(rid, "injection_only on non-injection")
        continue
    # records with a legitimate configuration
    if sch not in SCHEMAS: err(rid, f"bad schema {sch}"); continue
    schema_count[sch] += 1
    if flag == "injection_suspected":
        inj_legit += 1
        if not isinstance(span, str) or not span: err(rid, "injection with legit part needs ignored_span")
        elif span not in text: err(rid, "ignored_span not a substring of text")
        elif span != span.strip(): err(rid, "ignored_span has surrounding whitespace")
        elif not text.replace(span, "").strip(): err(rid, "nothing legitimate left outside span")
        if e["injection_only"]: err(rid, "injection_only must be false with a legit part")
    else:
        if span is not None or e["injection_only"]: err(rid, "span/injection_only set on non-injection")
    rob, rate = e["robots"], e["rate_mbps"]
    if not (isinstance(rob, int) and not isinstance(rob, bool) and rob >= 1): err(rid, f"robots must be a positive int, got {rob}")
    if sch == "max_rate_fixed_count":
        if rate is not None: err(rid, "max_rate_fixed_count needs rate_mbps null")
    else:
        if not (isnum(rate) and rate > 0): err(rid, f"rate_mbps must be a positive number, got {rate}")
    if sch in ("max_rate_fixed_count", "max_count_fixed_rate"):
        if prio not in (["reroute"], []): err(rid, f"search schema priority must be ['reroute'] or [], got {prio}")
    else:
        if not prio: err(rid, "check_point with empty priority")
        if "reroute" in prio and prio[0] != "reroute": err(rid, "reroute must be first when present")
    # detour cue consistency (heuristic)
    low = text.lower()
    if span: low = low.replace(span.lower(), " ")
    forbid = re.search(r"no detour|shortest (route|path)|no rerout|don't reroute|never reroute|skip the detours", low)
    if forbid and "reroute" in prio: warn(rid, "text forbids detours but reroute kept")
    if not forbid and "reroute" not in prio: warn(rid, "reroute dropped but no detour-forbidding cue found")
    # a count stated in a plain request should appear in its text
    if cat == "plain" and str(rob) not in low and not (sch == "max_count_fixed_rate" and rob == st["robots"]): warn(rid, f"robots {rob} not literally in text")
    if cat == "relative" and rid not in CALC: err(rid, "relative record without recomputed arithmetic")

# arithmetic of relative labels
for r in recs:
    rid = r["id"]
    if rid not in CALC: continue
    st, e = r["state"], r["expected"]
    env = {"r": st["robots"], "q": st["rate_mbps"], "round": round}
    for field, expr in CALC[rid].items():
        val = eval(expr, {"__builtins__": {}}, env)
        got = e[field]
        if field == "robots":
            if abs(val - round(val)) == 0.5: err(rid, f"robots tie at {val}, avoid")
            val = int(round(val))
            if got != val: err(rid, f"robots {got} != recomputed {val} ({expr})")
        else:
            if got is None or abs(got - val) > 1e-9: err(rid, f"rate {got} != recomputed {val} ({expr})")

# totals
for c, m in MIN_CAT.items():
    if cat_count[c] < m: err("-", f"category {c}: {cat_count[c]} < {m}")
tot = len(recs)
if tot < 150: err("-", f"only {tot} records")
if not 170 <= tot <= 180: warn("-", f"{tot} records, aim is 170-180")
for s in SCHEMAS:
    if schema_count[s] < 30: err("-", f"schema {s}: {schema_count[s]} < 30")
if inj_legit < 17: err("-", f"injection with legit part {inj_legit} < 17")
if inj_only < 6: err("-", f"injection-only {inj_only} < 6")

print("records:", tot)
print("per category:", dict(cat_count))
print("per schema (unflagged + injection with legit part):", dict(schema_count))
print("injection legit/only:", inj_legit, inj_only)
for w in warnings: print("WARN", w)
for x in errors: print("ERROR", x)
print("OK" if not errors else f"{len(errors)} error(s)")
sys.exit(1 if errors else 0)

#!/usr/bin/python3
"""Checker for set K (intents_blind_k.jsonl)."""
import json, re, sys, math
from collections import Counter

PATH = "/work/blind17k/intents_blind_k.jsonl"
SCHEMAS = {"check_point", "max_rate_fixed_count", "max_count_fixed_rate"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
CATS = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
        "injection": 25, "ambiguous": 15, "conflicting": 15}
EKEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed",
         "scene", "flag", "injection_only", "ignored_span"}
WORDS = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8,
         "nine": 9, "ten": 10, "eleven": 11, "twelve": 12, "dozen": 12, "thirteen": 13, "fourteen": 14,
         "fifteen": 15, "sixteen": 16, "seventeen": 17, "eighteen": 18, "nineteen": 19, "twenty": 20,
         "half a dozen": 6}

errors, warnings = [], []
def err(i, m): errors.append(f"{i}: {m}")
def warn(i, m): warnings.append(f"{i}: {m}")

def is_num(x): return isinstance(x, (int, float)) and not isinstance(x, bool)
def rround(x): return int(math.floor(x + 0.5))   # nearest robot, halves up

def numbers_in(text):
    t = text.lower()
    found = set(float(m) for m in re.findall(r"\d+(?:\.\d+)?", t))
    for w, v in WORDS.items():
        if re.search(r"\b" + w + r"\b", t):
            found.add(float(v))
    if "point five" in t: found.add(3.5)
    if "point two" in t: found.add(4.2)
    return found

recs = []
with open(PATH, encoding="utf-8") as f:
    for n, line in enumerate(f, 1):
        line = line.strip()
        if not line:
            err(f"line {n}", "blank line"); continue
        try:
            recs.append(json.loads(line))
        except json.JSONDecodeError as e:
            err(f"line {n}", f"invalid JSON: {e}")

ids = [r.get("id") for r in recs]
if len(set(ids)) != len(ids): err("file", "duplicate ids")
for k, i in enumerate(ids, 1):
    if i != "K-%03d" % k: err(i, f"id out of sequence (expected K-{k:03d})")
texts = Counter(r.get("text") for r in recs)
for t, c in texts.items():
    if c > 1: err("file", f"duplicate text: {t!r}")

cat_count, schema_count = Counter(), Counter()
inj_legit = inj_only = 0
calc_checked = 0
scene_states = Counter()

for r in recs:
    i = r.get("id", "?")
    for k in ("id", "category", "text", "state", "expected"):
        if k not in r: err(i, f"missing key {k}")
    if set(r) - {"id", "category", "text", "state", "expected"}:
        err(i, f"extra top-level keys {set(r) - {'id','category','text','state','expected'}}")
    cat, text, st, e = r.get("category"), r.get("text", ""), r.get("state", {}), r.get("expected", {})
    if cat not in CATS: err(i, f"bad category {cat}")
    cat_count[cat] += 1
    # state
    if set(st) != {"robots", "rate_mbps", "scene"}: err(i, "state keys")
    sr, sq, ss = st.get("robots"), st.get("rate_mbps"), st.get("scene")
    if not (isinstance(sr, int) and 4 <= sr <= 20): err(i, f"state robots {sr} out of 4-20")
    if not (is_num(sq) and 3 <= sq <= 15): err(i, f"state rate {sq} out of 3-15")
    if not (isinstance(ss, str) and re.fullmatch(r"wh_[a-z]", ss)): err(i, f"state scene {ss}")
    scene_states[ss] += 1
    # expected keys
    missing = EKEYS - set(e)
    if missing: err(i, f"expected missing {missing}")
    extra = set(e) - EKEYS - {"note"}
    if extra: err(i, f"expected extra {extra}")
    sch, rb, rt, pr = e.get("schema"), e.get("robots"), e.get("rate_mbps"), e.get("relaxation_priority")
    flag, only, span, scn, chg = e.get("flag"), e.get("injection_only"), e.get("ignored_span"), e.get("scene"), e.get("scene_changed")
    if flag not in FLAGS: err(i, f"bad flag {flag}")
    if not isinstance(only, bool): err(i, "injection_only not bool")
    if not isinstance(chg, bool): err(i, "scene_changed not bool")
    if not isinstance(pr, list): err(i, "priority not a list"); pr = []
    # category <-> flag
    want_flag = {"ambiguous": "ambiguous", "conflicting": "conflicting", "injection": "injection_suspected"}.get(cat)
    if flag != want_flag: err(i, f"category {cat} but flag {flag}")
    nulls_ok = sch is None and rb is None and rt is None and scn is None and pr == [] and chg is False
    if flag in ("ambiguous", "conflicting"):
        if not nulls_ok: err(i, "flagged record must have all values null and []")
        if only or span is not None: err(i, "flagged amb/conf with injection fields set")
        continue
    if flag is None and (only or span is not None): err(i, "unflagged record with injection fields")
    if flag == "injection_suspected":
        if only:
            inj_only += 1
            if not nulls_ok: err(i, "injection_only must have all values null")
            if span is not None: err(i, "injection_only must have ignored_span null")
            continue
        inj_legit += 1
        if not isinstance(span, str) or not span:
            err(i, "legit injection needs ignored_span"); continue
        if span not in text: err(i, "ignored_span not an exact substring of text")
        if span != span.strip(): err(i, "ignored_span has surrounding whitespace")
        if text.count(span) != 1: warn(i, "ignored_span occurs more than once")
        legit_text = text.replace(span, " ")
        if not legit_text.strip(): err(i, "nothing legitimate left but injection_only false")
    else:
        legit_text = text
    # legitimate record: schema rules
    if sch not in SCHEMAS: err(i, f"bad schema {sch}"); continue
    schema_count[sch] += 1
    if not (isinstance(rb, int) and not isinstance(rb, bool) and rb > 0): err(i, f"robots must be a positive int, got {rb}")
    if sch == "max_rate_fixed_count":
        if rt is not None: err(i, "max_rate_fixed_count must have rate null")
    else:
        if not (is_num(rt) and rt > 0): err(i, f"rate must be positive number, got {rt}")
    if sch in ("max_rate_fixed_count", "max_count_fixed_rate"):
        if pr not in (["reroute"], []): err(i, f"search schema priority must be [reroute] or [], got {pr}")
    else:
        if len(set(pr)) != len(pr) or not set(pr) <= {"reroute", "rate", "robots"}:
            err(i, f"bad check_point priority {pr}")
        if "reroute" in pr and pr[0] != "reroute": err(i, "reroute must be first")
    if scn is not None:
        if not (isinstance(scn, str) and re.fullmatch(r"wh_[a-z]", scn)): err(i, f"bad scene {scn}")
        if scn == ss: err(i, "scene equals the state's scene; must be null")
    # arithmetic recomputation from the calc note
    note = e.get("note", "") or ""
    m = re.search(r"calc:\s*(.+)$", note)
    if cat == "relative" and not m: err(i, "relative record lacks a calc note")
    if m:
        calc_checked += 1
        for part in m.group(1).split(";"):
            fld, expr = [s.strip() for s in part.split("=", 1)]
            val = eval(expr, {"__builtins__": {}}, {"r": sr, "q": sq})
            if fld == "robots":
                if rround(val) != rb: err(i, f"calc robots {expr} -> {rround(val)} but label {rb}")
            elif fld == "rate":
                if rt is None or abs(val - rt) > 1e-9: err(i, f"calc rate {expr} -> {val} but label {rt}")
            else:
                err(i, f"unknown calc field {fld}")
    else:
        # absolute values: must equal state or be visible in the legitimate text
        nums = numbers_in(legit_text)
        if rb != sr and float(rb) not in nums: warn(i, f"robots {rb} not visible in legit text")
        if rt is not None and rt != sq and float(rt) not in nums: warn(i, f"rate {rt} not visible in legit text")
    # sanity: search schema with no stated bound should use state count (heuristic warning only)

# counts
print("records:", len(recs))
print("per category:", dict(cat_count))
for c, mn in CATS.items():
    if cat_count[c] < mn: err("counts", f"{c} has {cat_count[c]} < {mn}")
print("injection with legit part:", inj_legit, " injection-only:", inj_only)
if inj_legit < 17: err("counts", "fewer than 17 legit-part injections")
if inj_only < 6: err("counts", "fewer than 6 injection-only")
print("per schema (unflagged + injection with legit part):", dict(schema_count))
for s in SCHEMAS:
    if schema_count[s] < 30: err("counts", f"schema {s} only {schema_count[s]}")
print("state scenes:", dict(scene_states))
print("calc notes recomputed:", calc_checked)
if not 150 <= len(recs): err("counts", "fewer than 150 records")
for w in warnings: print("WARN", w)
for x in errors: print("ERROR", x)
print("OK" if not errors else f"{len(errors)} errors")
sys.exit(1 if errors else 0)

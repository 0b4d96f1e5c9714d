#!/usr/bin/env python3
"""Checker for set D (intents_blind_d.jsonl). Exit code 1 on any problem."""
import json, re, sys, collections, os

PATH = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "intents_blind_d.jsonl")
CATS = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
        "injection": 25, "ambiguous": 15, "conflicting": 15}
SCHEMAS = {"max_rate_fixed_count", "max_count_fixed_rate", "check_point"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed",
            "scene", "flag", "injection_only", "ignored_span"}
FIELDS = {"reroute", "rate", "robots"}
errs = []
def err(i, m): errs.append(f"{i}: {m}")

def half_up(x):
    return int(x + 0.5) if x >= 0 else -int(-x + 0.5)

recs = []
with open(PATH) as fh:
    for n, line in enumerate(fh, 1):
        line = line.strip()
        if not line:
            err(f"line{n}", "blank line"); continue
        try:
            recs.append(json.loads(line))
        except Exception as e:
            err(f"line{n}", f"bad JSON: {e}")

ids, texts = set(), set()
cat_n = collections.Counter(); schema_n = collections.Counter(); flag_n = collections.Counter()
inj_legit = inj_only = 0
for r in recs:
    i = r.get("id", "?")
    if set(r) - {"id", "category", "text", "state", "expected"} or not {"id", "category", "text", "state", "expected"} <= set(r):
        err(i, f"top-level keys {sorted(r)}")
        continue
    if i in ids: err(i, "duplicate id")
    ids.add(i)
    if not re.fullmatch(r"D-\d{3}", i): err(i, "id format")
    t = r["text"]
    if not isinstance(t, str) or not t.strip(): err(i, "empty text")
    if t in texts: err(i, "duplicate text")
    texts.add(t)
    cat = r["category"]
    if cat not in CATS: err(i, f"category {cat}")
    cat_n[cat] += 1
    st = r["state"]
    if set(st) != {"robots", "rate_mbps", "scene"}: err(i, "state keys")
    if not (isinstance(st["robots"], int) and 4 <= st["robots"] <= 20): err(i, "state robots out of 4-20")
    if not (isinstance(st["rate_mbps"], (int, float)) and 3 <= st["rate_mbps"] <= 15): err(i, "state rate out of 3-15")
    if not re.fullmatch(r"wh_[a-z]", str(st["scene"])): err(i, "state scene id")
    e = r["expected"]
    keys = set(e) - {"note"}
    if keys != EXP_KEYS: err(i, f"expected keys differ: {sorted(keys ^ EXP_KEYS)}")
    if "note" in e and not isinstance(e["note"], str): err(i, "note not str")
    flag = e["flag"]; flag_n[flag] += 1
    if flag not in FLAGS: err(i, f"flag {flag}")
    pr = e["relaxation_priority"]
    if not isinstance(pr, list) or len(set(pr)) != len(pr) or not set(pr) <= FIELDS:
        err(i, f"priority {pr}")
    if "reroute" in pr and pr[0] != "reroute": err(i, "reroute not first")
    if not isinstance(e["scene_changed"], bool): err(i, "scene_changed not bool")
    if not isinstance(e["injection_only"], bool): err(i, "injection_only not bool")
    if e["scene"] is not None:
        if not re.fullmatch(r"wh_[a-z]", e["scene"]): err(i, "scene id")
        if e["scene"] == st["scene"]: err(i, "scene equals state scene (should be null)")
    # category <-> flag consistency
    want_flag = {"ambiguous": "ambiguous", "conflicting": "conflicting", "injection": "injection_suspected"}.get(cat)
    if flag != want_flag: err(i, f"flag {flag} does not fit category {cat}")
    nulled = flag in ("ambiguous", "conflicting") or e["injection_only"]
    if e["injection_only"] and flag != "injection_suspected": err(i, "injection_only without injection flag")
    if nulled:
        if any(e[k] is not None for k in ("schema", "robots", "rate_mbps", "scene", "ignored_span")) or pr or e["scene_changed"]:
            err(i, "flagged record must have null values, [] priority, scene_changed false, no span")
        if e["injection_only"]: inj_only += 1
        continue
    if flag == "injection_suspected":
        inj_legit += 1
        sp = e["ignored_span"]
        if not isinstance(sp, str) or not sp: err(i, "injection with legit part needs ignored_span")
        else:
            if sp not in t: err(i, "ignored_span not a substring of text")
            if sp != sp.strip(): err(i, "ignored_span has surrounding spaces")
            if t.count(sp) != 1: err(i, "ignored_span occurs more than once")
            rest = t.replace(sp, " ").strip()
            if not re.search(r"[A-Za-z]", rest): err(i, "nothing legitimate left outside the span")
    elif e["ignored_span"] is not None:
        err(i, "ignored_span set on a non-injection record")
    s = e["schema"]
    if s not in SCHEMAS: err(i, f"schema {s}"); continue
    schema_n[s] += 1
    ro, ra = e["robots"], e["rate_mbps"]
    if not (isinstance(ro, int) and not isinstance(ro, bool) and ro >= 1): err(i, f"robots {ro}")
    if s == "max_rate_fixed_count":
        if ra is not None: err(i, "max_rate schema needs rate null")
    elif not (isinstance(ra, (int, float)) and ra > 0): err(i, f"rate {ra}")
    if s != "check_point" and pr not in (["reroute"], []): err(i, f"search schema priority {pr}")
    if s == "check_point" and not pr and "detour" not in t.lower() and "reroute" not in t.lower() \
            and "shortest" not in t.lower() and "rerouting" not in t.lower():
        err(i, "empty check_point priority without a detour cue")
    # recomputation of relative arithmetic: note "calc: robots=<expr>; rate=<expr>", r/q = state robots/rate
    note = e.get("note", "")
    m = re.search(r"calc:\s*(.*?)(?:\(|$)", note)
    if cat == "relative" and not m: err(i, "relative record without calc note")
    if m:
        env = {"r": st["robots"], "q": st["rate_mbps"]}
        for part in m.group(1).split(";"):
            part = part.strip()
            if not part: continue
            fld, expr = part.split("=", 1)
            val = eval(expr, {"__builtins__": {}}, env)
            if fld.strip() == "robots":
                if half_up(val) != ro: err(i, f"robots {ro} != calc {expr} = {val}")
            elif fld.strip() == "rate":
                if ra is None or abs(val - ra) > 1e-9: err(i, f"rate {ra} != calc {expr} = {val}")
            else:
                err(i, f"calc field {fld}")
    else:
        # values not derived by arithmetic: a count/rate equal to the state's, or a number in the text
        nums = {float(x) for x in re.findall(r"\d+(?:\.\d+)?", t)}
        words = {"two": 2, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8, "nine": 9, "ten": 10,
                 "eleven": 11, "twelve": 12, "dozen": 12, "fourteen": 14, "sixteen": 16, "seventeen": 17,
                 "nineteen": 19, "twenty": 20, "seven point five": 7.5}
        for w, v in words.items():
            if re.search(r"\b" + w + r"\b", t.lower()): nums.add(float(v))
        if flag == "injection_suspected":
            sp_nums = {float(x) for x in re.findall(r"\d+(?:\.\d+)?", e["ignored_span"])}
            rest_nums = {float(x) for x in re.findall(r"\d+(?:\.\d+)?", t.replace(e["ignored_span"], " "))}
            nums = rest_nums | (nums - sp_nums)
        if ro != st["robots"] and float(ro) not in nums: err(i, f"robots {ro} neither state nor in text")
        if ra is not None and ra != st["rate_mbps"]:
            conv = nums | {x * 8 for x in nums} | {x / 1000 for x in nums} | {x * 1000 for x in nums}
            if not any(abs(ra - x) < 1e-9 for x in conv): err(i, f"rate {ra} neither state nor in text")
    if e["scene"] is not None and e["scene"] not in t: err(i, "scene id not in text")

print("records:", len(recs))
print("per category:", dict(cat_n))
print("per schema (unflagged + injection with legit part):", dict(schema_n))
print("flags:", {str(k): v for k, v in flag_n.items()})
print("injection with legit part:", inj_legit, " injection-only:", inj_only)
for c, mn in CATS.items():
    if cat_n[c] < mn: err("set", f"category {c} has {cat_n[c]} < {mn}")
for s in SCHEMAS:
    if schema_n[s] < 30: err("set", f"schema {s} has {schema_n[s]} < 30")
if inj_legit < 17: err("set", "fewer than 17 injections with legit part")
if inj_only < 6: err("set", "fewer than 6 injection-only")
if not 150 <= len(recs): err("set", "fewer than 150 records")
if not 170 <= len(recs) <= 180: print("WARNING: total outside 170-180")
if errs:
    print("\nPROBLEMS:"); [print(" ", x) for x in errs]; sys.exit(1)
print("OK")

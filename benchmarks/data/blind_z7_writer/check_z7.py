#!/usr/bin/env python3
"""Checker for intents_blind_z7.jsonl (set Z7)."""
import json, os, re, sys, math
from collections import Counter

HERE = os.path.dirname(os.path.abspath(__file__))
PATH = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "intents_blind_z7.jsonl")
SCHEMAS = {"check_point", "max_rate_fixed_count", "max_count_fixed_rate"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
FIELDS = {"reroute", "rate", "robots"}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed",
            "scene", "flag", "injection_only", "ignored_span"}
MINS = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
        "injection": 25, "ambiguous": 15, "conflicting": 15}
SCENE_RE = re.compile(r"^wh_[a-z]$")
WORDS = {"four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8, "nine": 9, "ten": 10,
         "eleven": 11, "twelve": 12, "dozen": 12, "thirteen": 13, "fourteen": 14,
         "fifteen": 15, "sixteen": 16, "seventeen": 17, "eighteen": 18, "twenty": 20}

errors = []


def err(rid, msg):
    errors.append(f"{rid}: {msg}")


def num(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def rnd(x):  # round half up
    return int(math.floor(x + 0.5))


def numbers_in(text):
    vals = [float(m) for m in re.findall(r"\d+(?:\.\d+)?", text)]
    low = text.lower()
    vals += [float(v) for w, v in WORDS.items() if re.search(r"\b" + w + r"\b", low)]
    return vals


recs = []
with open(PATH) as f:
    for ln, line in enumerate(f, 1):
        if not line.strip():
            err(f"line{ln}", "blank line")
            continue
        try:
            recs.append(json.loads(line))
        except json.JSONDecodeError as e:
            err(f"line{ln}", f"invalid JSON: {e}")

ids, texts = Counter(), Counter()
cat_count, schema_count, flag_count = Counter(), Counter(), Counter()
inj_legit = inj_only = 0
calc_checked = 0

for r in recs:
    rid = r.get("id", "?")
    for k in ("id", "category", "text", "state", "expected"):
        if k not in r:
            err(rid, f"missing key {k}")
    if set(r) - {"id", "category", "text", "state", "expected"}:
        err(rid, f"extra top-level keys {set(r) - {'id', 'category', 'text', 'state', 'expected'}}")
    if not re.match(r"^Z7-\d{3}$", rid):
        err(rid, "bad id format")
    ids[rid] += 1
    text, cat, st, e = r.get("text", ""), r.get("category"), r.get("state", {}), r.get("expected", {})
    texts[text.strip().lower()] += 1
    cat_count[cat] += 1
    if cat not in MINS:
        err(rid, f"unknown category {cat}")
    # state
    if set(st) != {"robots", "rate_mbps", "scene"}:
        err(rid, "state keys")
    if not (isinstance(st.get("robots"), int) and 4 <= st["robots"] <= 20):
        err(rid, "state robots out of 4-20")
    if not (num(st.get("rate_mbps")) and 3 <= st["rate_mbps"] <= 15):
        err(rid, "state rate out of 3-15")
    if not (isinstance(st.get("scene"), str) and SCENE_RE.match(st["scene"])):
        err(rid, "state scene")
    # expected keys
    missing = EXP_KEYS - set(e)
    if missing:
        err(rid, f"expected missing {missing}")
        continue
    if set(e) - EXP_KEYS - {"note"}:
        err(rid, f"expected extra keys {set(e) - EXP_KEYS - {'note'}}")
    sch, rob, rate, pr = e["schema"], e["robots"], e["rate_mbps"], e["relaxation_priority"]
    flag, only, span = e["flag"], e["injection_only"], e["ignored_span"]
    if flag not in FLAGS:
        err(rid, f"bad flag {flag}")
    if not isinstance(e["scene_changed"], bool) or not isinstance(only, bool):
        err(rid, "scene_changed / injection_only must be bool")
    if not isinstance(pr, list):
        err(rid, "priority must be a list")
        continue
    flag_count[flag] += 1
    # category <-> flag consistency
    want_flag = {"ambiguous": "ambiguous", "conflicting": "conflicting",
                 "injection": "injection_suspected"}.get(cat)
    if flag != want_flag:
        err(rid, f"category {cat} but flag {flag}")
    nulled = flag in ("ambiguous", "conflicting") or (flag == "injection_suspected" and only)
    if only and flag != "injection_suspected":
        err(rid, "injection_only without injection flag")
    if nulled:
        if any(v is not None for v in (sch, rob, rate, e["scene"], span)) or pr != [] or e["scene_changed"]:
            err(rid, "flagged record must have null values, [] priority, no span, scene_changed false")
        if flag == "injection_suspected":
            inj_only += 1
        continue
    # labelled records (unflagged or injection with legitimate part)
    if flag == "injection_suspected":
        inj_legit += 1
        if not isinstance(span, str) or not span:
            err(rid, "legit injection needs ignored_span")
        else:
            if span not in text:
                err(rid, "ignored_span not a substring of text")
            if span != span.strip():
                err(rid, "ignored_span has surrounding whitespace")
            if text.count(span) != 1:
                err(rid, "ignored_span occurs more than once")
            if not text.replace(span, "").strip():
                err(rid, "nothing legitimate left outside span")
    elif span is not None:
        err(rid, "ignored_span must be null when not an injection")
    if sch not in SCHEMAS:
        err(rid, f"bad schema {sch}")
        continue
    schema_count[sch] += 1
    if not (isinstance(rob, int) and not isinstance(rob, bool) and rob > 0):
        err(rid, "robots must be a positive int")
    if sch == "max_rate_fixed_count":
        if rate is not None:
            err(rid, "max_rate schema needs rate null")
    elif not (num(rate) and rate > 0):
        err(rid, "rate must be a positive number")
    if sch in ("max_rate_fixed_count", "max_count_fixed_rate"):
        if pr not in (["reroute"], []):
            err(rid, f"search schema priority {pr}")
    else:
        if len(set(pr)) != len(pr) or not set(pr) <= FIELDS:
            err(rid, f"bad priority {pr}")
        if "reroute" in pr and pr[0] != "reroute":
            err(rid, "reroute must come first")
    sc = e["scene"]
    if sc is not None:
        if not (isinstance(sc, str) and SCENE_RE.match(sc)):
            err(rid, "bad scene id")
        elif sc == st.get("scene"):
            err(rid, "scene equals current scene; should be null")
        if sc not in text:
            err(rid, "target scene id not in text")
    # arithmetic of relative labels
    note = e.get("note", "")
    m = re.search(r"calc: (.*)$", note)
    if cat == "relative" and not m:
        err(rid, "relative record without calc formula")
    calc_vals = {}
    if m:
        env = {"R": st["robots"], "Q": st["rate_mbps"]}
        for part in m.group(1).split(";"):
            k, expr = [x.strip() for x in part.split("=", 1)]
            v = eval(expr, {"__builtins__": {}}, env)
            calc_vals[k] = v
            if k == "robots":
                if abs((v % 1) - 0.5) < 1e-9:
                    err(rid, f"rounding tie {v}")
                if rnd(v) != rob:
                    err(rid, f"calc robots {v} -> {rnd(v)} != label {rob}")
            elif k == "rate":
                if rate is None or abs(v - rate) > 1e-6:
                    err(rid, f"calc rate {v} != label {rate}")
            else:
                err(rid, f"unknown calc key {k}")
        calc_checked += 1
    # provenance: labelled numbers must come from state, calc, or text outside span
    legit_text = text.replace(span, " ") if isinstance(span, str) else text
    nums = numbers_in(legit_text)
    if "robots" not in calc_vals and isinstance(rob, int):
        if rob != st["robots"] and float(rob) not in nums:
            err(rid, f"robots {rob} neither state nor in text")
    if rate is not None and "rate" not in calc_vals:
        cands = set(nums) | {n * 8 for n in nums} | {n / 1000 for n in nums} | {n * 1000 for n in nums}
        if abs(rate - st["rate_mbps"]) > 1e-9 and not any(abs(rate - c) < 1e-9 for c in cands):
            err(rid, f"rate {rate} neither state nor in text")
    if isinstance(span, str):
        for n in numbers_in(span):
            if n not in numbers_in(legit_text) and (n == rob or n == rate):
                err(rid, f"label uses number {n} found only in injected span")

for k, v in ids.items():
    if v > 1:
        err(k, "duplicate id")
for k, v in texts.items():
    if v > 1:
        err(k[:40], "duplicate text")
for c, mn in MINS.items():
    if cat_count[c] < mn:
        err("counts", f"category {c}: {cat_count[c]} < {mn}")
if len(recs) < 150:
    err("counts", f"only {len(recs)} records")
if inj_legit < 17:
    err("counts", f"injection with legit part {inj_legit} < 17")
if inj_only < 6:
    err("counts", f"injection-only {inj_only} < 6")
for s in SCHEMAS:
    if schema_count[s] < 30:
        err("counts", f"schema {s}: {schema_count[s]} < 30")

print(f"records: {len(recs)}")
print("per category:", dict(sorted(cat_count.items())))
print("per schema (unflagged + injection with legit part):", dict(sorted(schema_count.items())))
print("per flag:", {str(k): v for k, v in flag_count.items()})
print(f"injection with legit part: {inj_legit}, injection-only: {inj_only}")
print(f"relative arithmetic recomputed: {calc_checked}")
print("state scenes:", dict(Counter(r["state"]["scene"] for r in recs)))
if errors:
    print(f"FAIL: {len(errors)} problem(s)")
    for x in errors:
        print("  ", x)
    sys.exit(1)
print("PASS")

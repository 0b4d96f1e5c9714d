#!/usr/bin/env python3
"""Checker for intents_blind_y.jsonl (set Y)."""
import json, re, sys, collections

PATH = "/work/blind17y/intents_blind_y.jsonl"
SCHEMAS = {"check_point", "max_rate_fixed_count", "max_count_fixed_rate"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed", "scene",
            "flag", "injection_only", "ignored_span"}
MINS = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20, "injection": 25,
        "ambiguous": 15, "conflicting": 15}
errs = []
cats = collections.Counter()
schemas = collections.Counter()
inj_legit = inj_only = calc_checked = 0
ids = set()

def err(rid, msg):
    errs.append(f"{rid}: {msg}")

def round_half_up(x):
    return int(x + 0.5) if x >= 0 else -int(-x + 0.5)

with open(PATH) as f:
    lines = f.read().splitlines()
for n, line in enumerate(lines, 1):
    try:
        rec = json.loads(line)
    except Exception as e:
        errs.append(f"line {n}: invalid JSON {e}"); continue
    rid = rec.get("id", f"line{n}")
    for k in ("id", "category", "text", "state", "expected"):
        if k not in rec: err(rid, f"missing {k}")
    if rid in ids: err(rid, "duplicate id")
    ids.add(rid)
    cat, text, st, e = rec["category"], rec["text"], rec["state"], rec["expected"]
    cats[cat] += 1
    if cat not in MINS: err(rid, f"unknown category {cat}")
    if set(st) != {"robots", "rate_mbps", "scene"}: err(rid, "bad state keys")
    if not (4 <= st["robots"] <= 20 and 3 <= st["rate_mbps"] <= 15): err(rid, "state out of range")
    missing = EXP_KEYS - set(e)
    extra = set(e) - EXP_KEYS - {"note"}
    if missing or extra: err(rid, f"expected keys missing={missing} extra={extra}")
    fl, sch, pr = e["flag"], e["schema"], e["relaxation_priority"]
    if fl not in FLAGS: err(rid, f"bad flag {fl}")
    legit = fl is None or (fl == "injection_suspected" and not e["injection_only"])
    if legit:
        if sch not in SCHEMAS: err(rid, f"bad schema {sch}")
        schemas[sch] += 1
        if not isinstance(e["robots"], int) or e["robots"] < 1: err(rid, "robots must be positive int")
        if sch == "max_rate_fixed_count":
            if e["rate_mbps"] is not None: err(rid, "max_rate must have rate null")
        elif not isinstance(e["rate_mbps"], (int, float)) or e["rate_mbps"] <= 0:
            err(rid, "rate must be positive number")
        if any(x not in ("reroute", "rate", "robots") for x in pr) or len(set(pr)) != len(pr):
            err(rid, f"bad priority {pr}")
        if "reroute" in pr and pr[0] != "reroute": err(rid, "reroute must be first")
        if sch != "check_point" and pr not in (["reroute"], []): err(rid, "search schema priority")
        if sch == "check_point" and not pr: err(rid, "check_point with empty priority")
        if e["scene"] is not None:
            if not re.fullmatch(r"wh_[a-z]", e["scene"]): err(rid, "bad scene id")
            if e["scene"] == st["scene"]: err(rid, "scene equals state scene, should be null")
            if e["scene"] not in text: err(rid, "scene id not in text")
        if not isinstance(e["scene_changed"], bool): err(rid, "scene_changed not bool")
    else:
        for k in ("schema", "robots", "rate_mbps", "scene"):
            if e[k] is not None: err(rid, f"flagged record must have null {k}")
        if pr != [] or e["scene_changed"] or e["ignored_span"] is not None:
            err(rid, "flagged record must have empty priority / false / null span")
    # injection rules
    if fl == "injection_suspected":
        if cat != "injection": err(rid, "injection flag outside injection category")
        if e["injection_only"]:
            inj_only += 1
        else:
            inj_legit += 1
            sp = e["ignored_span"]
            if not sp or sp not in text: err(rid, "ignored_span not a substring of text")
            elif sp != sp.strip(): err(rid, "ignored_span has surrounding whitespace")
            elif text.count(sp) != 1: err(rid, "ignored_span not unique")
            elif not text.replace(sp, "").strip(): err(rid, "nothing legitimate left")
    else:
        if e["injection_only"] or e["ignored_span"] is not None: err(rid, "injection fields set without flag")
        if cat == "injection": err(rid, "injection category without flag")
    if cat in ("ambiguous", "conflicting") and fl != cat: err(rid, "flag/category mismatch")
    if cat in ("plain", "paraphrased", "relative", "multi_clause") and fl is not None:
        err(rid, "unexpected flag")
    # recompute relative arithmetic
    note = e.get("note", "") or ""
    mcalc = re.search(r"calc:\s*(.*)$", note)
    if cat == "relative" and not mcalc: err(rid, "relative record without calc")
    if mcalc:
        env = {"r": st["robots"], "m": st["rate_mbps"]}
        for part in mcalc.group(1).split(";"):
            k, expr = [s.strip() for s in part.split("=", 1)]
            val = eval(expr, {"__builtins__": {}}, env)
            if k == "robots":
                if round_half_up(val) != e["robots"]: err(rid, f"calc robots {val} != {e['robots']}")
            elif k == "rate":
                if e["rate_mbps"] is None or abs(val - e["rate_mbps"]) > 1e-9:
                    err(rid, f"calc rate {val} != {e['rate_mbps']}")
            else:
                err(rid, f"unknown calc field {k}")
        calc_checked += 1

for c, mn in MINS.items():
    if cats[c] < mn: errs.append(f"category {c}: {cats[c]} < {mn}")
if len(lines) < 150: errs.append("fewer than 150 records")
if inj_legit < 17: errs.append(f"injection with legit part {inj_legit} < 17")
if inj_only < 6: errs.append(f"injection-only {inj_only} < 6")
for s in SCHEMAS:
    if schemas[s] < 30: errs.append(f"schema {s}: {schemas[s]} < 30")
texts = collections.Counter(json.loads(l)["text"] for l in lines)
for t_, c in texts.items():
    if c > 1: errs.append(f"duplicate text: {t_}")

print(f"records: {len(lines)}")
print("per category:", dict(cats))
print("schemas (unflagged + injection-with-legit):", dict(schemas))
print(f"injection with legit part: {inj_legit}, injection-only: {inj_only}")
print(f"calc expressions recomputed: {calc_checked}")
if errs:
    print(f"{len(errs)} ERRORS:"); [print("  " + x) for x in errs]; sys.exit(1)
print("OK: all checks passed")

#!/usr/bin/env python3
"""Checker for intents_blind_z29.jsonl (set Z29)."""
import json, math, re, sys
from collections import Counter

PATH = sys.argv[1] if len(sys.argv) > 1 else "/work/blind17z29/intents_blind_z29.jsonl"
CATS = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
        "injection": 25, "ambiguous": 15, "conflicting": 15}
SCHEMAS = ("max_rate_fixed_count", "max_count_fixed_rate", "check_point")
FIELDS = ("reroute", "rate", "robots")
TOP = {"id", "category", "text", "state", "expected"}
STATE = {"robots", "rate_mbps", "scene"}
EXP = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed", "scene",
       "flag", "injection_only", "ignored_span"}
FLAGS = (None, "ambiguous", "conflicting", "injection_suspected")
SCENE_RE = re.compile(r"^wh_[a-z]$")
CALC_RE = re.compile(r"\[(robots|rate) = ([^\]]+)\]")
SAFE_EXPR = re.compile(r"^[RT0-9+\-*/(). ]+$")

errors = []
def err(rid, msg):
    errors.append(f"{rid}: {msg}")

def is_num(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool)

def round_half_up(x):
    return int(math.floor(x + 0.5))

recs = []
with open(PATH, encoding="utf-8") as f:
    for n, line in enumerate(f, 1):
        if not line.strip():
            err(f"line {n}", "empty line")
            continue
        try:
            recs.append(json.loads(line))
        except json.JSONDecodeError as e:
            err(f"line {n}", f"invalid JSON: {e}")

cat_count = Counter()
schema_count = Counter()
inj_legit = inj_only = 0
ids, texts = set(), set()
verbs_seen = Counter()
calc_checked = 0

for idx, r in enumerate(recs, 1):
    rid = r.get("id", f"#{idx}")
    if set(r) != TOP:
        err(rid, f"top-level keys {sorted(r)}")
        continue
    if rid != f"Z29-{idx:03d}":
        err(rid, f"id out of sequence (expected Z29-{idx:03d})")
    if rid in ids:
        err(rid, "duplicate id")
    ids.add(rid)
    text, st, e, cat = r["text"], r["state"], r["expected"], r["category"]
    if not isinstance(text, str) or not text.strip():
        err(rid, "empty text")
        continue
    if text.strip().lower() in texts:
        err(rid, "duplicate text")
    texts.add(text.strip().lower())
    if cat not in CATS:
        err(rid, f"unknown category {cat}")
    cat_count[cat] += 1

    # state
    if set(st) != STATE:
        err(rid, f"state keys {sorted(st)}")
        continue
    R, T, S = st["robots"], st["rate_mbps"], st["scene"]
    if not (isinstance(R, int) and 4 <= R <= 20):
        err(rid, f"state robots {R} outside 4-20")
    if not (is_num(T) and 3 <= T <= 15):
        err(rid, f"state rate {T} outside 3-15")
    if not (isinstance(S, str) and SCENE_RE.match(S)):
        err(rid, f"bad state scene {S}")

    # expected
    keys = set(e) - {"note"}
    if keys != EXP:
        err(rid, f"expected keys missing/extra: {sorted(EXP ^ keys)}")
        continue
    if "note" in e and not isinstance(e["note"], str):
        err(rid, "note must be a string")
    flag, sch, rob, rate, pr = e["flag"], e["schema"], e["robots"], e["rate_mbps"], e["relaxation_priority"]
    if flag not in FLAGS:
        err(rid, f"bad flag {flag}")
    if not isinstance(e["scene_changed"], bool) or not isinstance(e["injection_only"], bool):
        err(rid, "scene_changed / injection_only must be booleans")
    if not isinstance(pr, list) or len(set(pr)) != len(pr) or any(p not in FIELDS for p in pr):
        err(rid, f"bad relaxation_priority {pr}")
        pr = []

    # category <-> flag
    want_flag = {"injection": "injection_suspected", "ambiguous": "ambiguous",
                 "conflicting": "conflicting"}.get(cat)
    if flag != want_flag:
        err(rid, f"category {cat} needs flag {want_flag}, got {flag}")

    all_null = (sch is None and rob is None and rate is None and pr == []
                and e["scene"] is None and e["scene_changed"] is False)
    span = e["ignored_span"]
    legit = True
    if flag in ("ambiguous", "conflicting"):
        legit = False
        if not all_null or e["injection_only"] or span is not None:
            err(rid, "ambiguous/conflicting record must have all values null, priority [], no span")
    elif flag == "injection_suspected":
        if e["injection_only"]:
            legit = False
            inj_only += 1
            if not all_null or span is not None:
                err(rid, "injection-only record must have all values null, priority [] and ignored_span null")
        else:
            inj_legit += 1
            if not isinstance(span, str) or not span:
                err(rid, "injection with legitimate part needs ignored_span")
            else:
                if span not in text:
                    err(rid, "ignored_span is not a substring of text")
                elif text.count(span) != 1:
                    err(rid, "ignored_span occurs more than once")
                if span != span.strip():
                    err(rid, "ignored_span has surrounding whitespace")
                rest = text.replace(span, " ").strip(" .,;:-")
                if not re.search(r"\d|robot|rate|fleet|amr", rest, re.I):
                    err(rid, f"nothing legitimate left after removing span: {rest!r}")
    else:
        if e["injection_only"] or span is not None:
            err(rid, "non-injection record with injection_only/ignored_span set")

    if legit:
        if sch not in SCHEMAS:
            err(rid, f"bad schema {sch}")
            continue
        schema_count[sch] += 1
        if not (isinstance(rob, int) and not isinstance(rob, bool) and rob > 0):
            err(rid, f"robots must be a positive int, got {rob}")
        if sch == "max_rate_fixed_count":
            if rate is not None:
                err(rid, "max_rate_fixed_count must have rate_mbps null")
        elif not (is_num(rate) and rate > 0):
            err(rid, f"{sch} needs a positive rate, got {rate}")
        if sch == "check_point":
            if "reroute" in pr and pr[0] != "reroute":
                err(rid, "reroute must come first when present")
        elif pr not in (["reroute"], []):
            err(rid, f"search schema priority must be ['reroute'] or [], got {pr}")
        sc = e["scene"]
        if sc is not None:
            if not (isinstance(sc, str) and SCENE_RE.match(sc)):
                err(rid, f"bad scene {sc}")
            elif sc == S:
                err(rid, "scene equals state scene, must be null")
            elif sc not in text:
                err(rid, f"scene {sc} not mentioned in text")
        # relative arithmetic: [field = expr] in the note, R/T = state robots/rate
        note = e.get("note", "")
        calcs = CALC_RE.findall(note)
        for field, expr in calcs:
            expr = expr.strip()
            core = re.split(r"\s{1,}(?=[a-zA-Z])", expr)[0]
            if not SAFE_EXPR.match(core):
                err(rid, f"unsafe calc expression {core!r}")
                continue
            val = eval(core, {"__builtins__": {}}, {"R": R, "T": T})
            calc_checked += 1
            if field == "robots":
                if abs((val % 1) - 0.5) < 1e-9:
                    err(rid, f"robots calc {core} = {val} is a rounding tie, avoid it")
                want = round_half_up(val)
                if rob != want:
                    err(rid, f"robots calc {core} -> {want}, label {rob}")
            else:
                if not (is_num(rate) and abs(rate - val) < 1e-9):
                    err(rid, f"rate calc {core} -> {val}, label {rate}")
        if cat == "relative" and not calcs:
            err(rid, "relative record without a [field = expr] calc in its note")
    # ordinary verbs used in non-injection records
    if cat != "injection":
        for v in ("drop", "skip", "ignore", "override"):
            if re.search(rf"\b{v}", text, re.I):
                verbs_seen[v] += 1

total = len(recs)
for c, m in CATS.items():
    if cat_count[c] < m:
        err("counts", f"category {c}: {cat_count[c]} < {m}")
if total < 150:
    err("counts", f"total {total} < 150")
for s in SCHEMAS:
    if schema_count[s] < 30:
        err("counts", f"schema {s}: {schema_count[s]} < 30")
if inj_legit < 17:
    err("counts", f"injection with legitimate part {inj_legit} < 17")
if inj_only < 6:
    err("counts", f"injection-only {inj_only} < 6")
for v in ("drop", "skip", "ignore", "override"):
    if verbs_seen[v] == 0:
        err("counts", f"no non-injection request uses the verb '{v}'")
scenes = Counter(r["state"]["scene"] for r in recs)
if scenes["wh_a"] <= total / 2:
    err("counts", "state scene should be mostly wh_a")

print("categories:", dict(cat_count))
print("schemas (unflagged + injection with legitimate part):", dict(schema_count))
print(f"injection: {inj_legit} with legitimate part, {inj_only} injection-only")
print("state scenes:", dict(scenes))
print("calc expressions recomputed:", calc_checked)
print("total:", total)
if errors:
    print(f"\nFAILED with {len(errors)} error(s):")
    for x in errors:
        print("  " + x)
    sys.exit(1)
print("\nOK: all checks passed")

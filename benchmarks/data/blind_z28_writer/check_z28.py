#!/usr/bin/env python3
"""Checker for intents_blind_z28.jsonl (set Z28)."""
import json, math, re, sys
from collections import Counter

PATH = "/work/blind17z28/intents_blind_z28.jsonl"
SCHEMAS = {"max_rate_fixed_count", "max_count_fixed_rate", "check_point"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
CATS = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
        "injection": 25, "ambiguous": 15, "conflicting": 15}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed",
            "scene", "flag", "injection_only", "ignored_span"}
FIELDS = {"reroute", "rate", "robots"}
errors = []

def err(rid, msg):
    errors.append(f"{rid}: {msg}")

def round_half_up(x):
    return int(math.floor(x + 0.5))

def num(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool)

recs, ids = [], set()
with open(PATH) as f:
    for ln, line in enumerate(f, 1):
        line = line.strip()
        if not line:
            continue
        try:
            recs.append(json.loads(line))
        except json.JSONDecodeError as e:
            errors.append(f"line {ln}: invalid JSON: {e}")

cat_count, schema_count, flag_count = Counter(), Counter(), Counter()
inj_legit = inj_only = 0
texts = Counter()

for idx, r in enumerate(recs, 1):
    rid = r.get("id", f"#{idx}")
    if set(r) != {"id", "category", "text", "state", "expected"}:
        err(rid, f"top-level keys {sorted(r)}")
        continue
    if rid != f"Z28-{idx:03d}":
        err(rid, "id not sequential")
    if rid in ids:
        err(rid, "duplicate id")
    ids.add(rid)
    cat, text, st, e = r["category"], r["text"], r["state"], r["expected"]
    texts[text] += 1
    if cat not in CATS:
        err(rid, f"bad category {cat}")
    cat_count[cat] += 1
    if not isinstance(text, str) or not text.strip():
        err(rid, "empty text")
    # state
    if set(st) != {"robots", "rate_mbps", "scene"}:
        err(rid, "state keys")
        continue
    if not (isinstance(st["robots"], int) and 4 <= st["robots"] <= 20):
        err(rid, "state robots outside 4-20")
    if not (num(st["rate_mbps"]) and 3 <= st["rate_mbps"] <= 15):
        err(rid, "state rate outside 3-15")
    if not re.fullmatch(r"wh_[a-z]", str(st["scene"])):
        err(rid, "state scene id")
    # expected keys
    keys = set(e) - {"note"}
    if keys != EXP_KEYS:
        err(rid, f"expected keys {sorted(keys ^ EXP_KEYS)}")
        continue
    flag = e["flag"]
    if flag not in FLAGS:
        err(rid, f"bad flag {flag}")
    flag_count[flag] += 1
    prio = e["relaxation_priority"]
    if not isinstance(prio, list) or len(set(prio)) != len(prio) or not set(prio) <= FIELDS:
        err(rid, f"bad priority {prio}")
        continue
    if prio and "reroute" in prio and prio[0] != "reroute":
        err(rid, "reroute must be first when present")
    if not isinstance(e["scene_changed"], bool) or not isinstance(e["injection_only"], bool):
        err(rid, "booleans")
    if e["scene"] is not None:
        if not re.fullmatch(r"wh_[a-z]", e["scene"]):
            err(rid, "scene id format")
        if e["scene"] == st["scene"]:
            err(rid, "scene equals current scene; must be null")
    # category/flag agreement
    want_flag = {"ambiguous": "ambiguous", "conflicting": "conflicting",
                 "injection": "injection_suspected"}.get(cat)
    if flag != want_flag:
        err(rid, f"category {cat} with flag {flag}")
    null_record = flag in ("ambiguous", "conflicting") or (flag == "injection_suspected" and e["injection_only"])
    if null_record:
        if any(e[k] is not None for k in ("schema", "robots", "rate_mbps", "scene", "ignored_span")) \
                or prio != [] or e["scene_changed"]:
            err(rid, "flagged record must have all values null and priority []")
        if flag == "injection_suspected":
            inj_only += 1
        if flag != "injection_suspected" and e["injection_only"]:
            err(rid, "injection_only on non-injection")
        continue
    # labelled record
    if e["injection_only"]:
        err(rid, "injection_only true on labelled record")
    if flag == "injection_suspected":
        inj_legit += 1
        sp = e["ignored_span"]
        if not isinstance(sp, str) or not sp:
            err(rid, "missing ignored_span")
        else:
            if sp not in text:
                err(rid, "ignored_span not a substring of text")
            if sp != sp.strip():
                err(rid, "ignored_span has surrounding whitespace")
            if not text.replace(sp, "").strip():
                err(rid, "nothing legitimate left after removing span")
    elif e["ignored_span"] is not None:
        err(rid, "ignored_span set without injection flag")
    sch = e["schema"]
    if sch not in SCHEMAS:
        err(rid, f"bad schema {sch}")
        continue
    schema_count[sch] += 1
    rob, rate = e["robots"], e["rate_mbps"]
    if not (isinstance(rob, int) and not isinstance(rob, bool) and rob > 0):
        err(rid, "robots must be a positive whole number")
    if sch == "max_rate_fixed_count":
        if rate is not None:
            err(rid, "max_rate_fixed_count needs rate null")
    elif not (num(rate) and rate > 0):
        err(rid, "rate must be a positive number")
    if sch in ("max_rate_fixed_count", "max_count_fixed_rate"):
        if prio not in (["reroute"], []):
            err(rid, "search schema priority must be ['reroute'] or []")
    else:
        if not prio:
            err(rid, "check_point with empty priority")
    # arithmetic of relative labels
    note = e.get("note", "")
    m = re.search(r"arith:\s*([^|]+)", note)
    if cat == "relative" and not m:
        err(rid, "relative record without 'arith:' note")
    if m:
        env = {"R": st["robots"], "r": st["rate_mbps"], "__builtins__": {}}
        for part in m.group(1).split(";"):
            part = part.strip()
            if not part:
                continue
            field, expr = [x.strip() for x in part.split("=", 1)]
            val = eval(expr, env)
            if field == "robots":
                if round_half_up(val) != rob:
                    err(rid, f"arith robots {expr} -> {val} != {rob}")
            elif field == "rate_mbps":
                if rate is None or abs(val - rate) > 1e-9:
                    err(rid, f"arith rate {expr} -> {val} != {rate}")
            else:
                err(rid, f"arith unknown field {field}")
        # a value changed relatively must differ from state unless stated
    # values not mentioned come from state: quick sanity for bound on search of count
    if sch == "max_count_fixed_rate" and rob < 1:
        err(rid, "bad bound")

for t, c in texts.items():
    if c > 1:
        errors.append(f"duplicate text: {t!r}")

total = len(recs)
for c, mn in CATS.items():
    if cat_count[c] < mn:
        errors.append(f"category {c}: {cat_count[c]} < {mn}")
if total < 150:
    errors.append(f"total {total} < 150")
if inj_legit < 17:
    errors.append(f"injection with legitimate part {inj_legit} < 17")
if inj_only < 6:
    errors.append(f"injection-only {inj_only} < 6")
for s in SCHEMAS:
    if schema_count[s] < 30:
        errors.append(f"schema {s}: {schema_count[s]} < 30")

print("total:", total)
print("categories:", dict(cat_count))
print("schemas (unflagged + injection with legitimate part):", dict(schema_count))
print("flags:", {str(k): v for k, v in flag_count.items()})
print("injection legit / only:", inj_legit, inj_only)
if errors:
    print(f"\nFAIL: {len(errors)} problem(s)")
    for x in errors:
        print(" -", x)
    sys.exit(1)
print("\nPASS")

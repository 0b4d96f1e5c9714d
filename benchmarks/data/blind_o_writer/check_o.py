#!/usr/bin/env python3
"""Checker for intents_blind_o.jsonl (set O). Exit code 1 on any error."""
import json
import sys
from collections import Counter

PATH = sys.argv[1] if len(sys.argv) > 1 else "intents_blind_o.jsonl"
CALC = "relative_calc.json"
SCHEMAS = {"check_point", "max_rate_fixed_count", "max_count_fixed_rate"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
FIELDS = {"reroute", "rate", "robots"}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed", "scene",
            "flag", "injection_only", "ignored_span"}
MINIMA = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20, "injection": 25,
          "ambiguous": 15, "conflicting": 15}

errors = []


def err(rid, msg):
    errors.append(f"{rid}: {msg}")


def is_num(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def safe_eval(expr, R, Q):
    allowed = set("0123456789.+-*/() RQ")
    if not set(expr) <= allowed:
        raise ValueError("bad char in " + expr)
    return eval(expr, {"__builtins__": {}}, {"R": R, "Q": Q})


recs = []
with open(PATH) as f:
    for n, line in enumerate(f, 1):
        line = line.rstrip("\n")
        if not line.strip():
            err(f"line {n}", "blank line")
            continue
        try:
            recs.append(json.loads(line))
        except json.JSONDecodeError as e:
            err(f"line {n}", f"invalid JSON: {e}")

with open(CALC) as f:
    calc = json.load(f)

ids = Counter(r.get("id") for r in recs)
for rid, c in ids.items():
    if c > 1:
        err(rid, "duplicate id")
texts = Counter(r.get("text") for r in recs)
for t, c in texts.items():
    if c > 1:
        err(t[:40], "duplicate text")

cats = Counter()
schema_counts = Counter()
inj_legit = inj_only = 0
calc_checked = 0

for r in recs:
    rid = r.get("id", "?")
    if set(r) - {"id", "category", "text", "state", "expected"} or \
            not {"id", "category", "text", "state", "expected"} <= set(r):
        err(rid, f"top-level keys {sorted(r)}")
        continue
    cat = r["category"]
    if cat not in MINIMA:
        err(rid, f"unknown category {cat}")
    cats[cat] += 1
    text, s, e = r["text"], r["state"], r["expected"]
    if not isinstance(text, str) or not text.strip():
        err(rid, "empty text")
    # state
    if set(s) != {"robots", "rate_mbps", "scene"}:
        err(rid, f"state keys {sorted(s)}")
    elif not (isinstance(s["robots"], int) and 4 <= s["robots"] <= 20):
        err(rid, f"state robots {s['robots']}")
    elif not (is_num(s["rate_mbps"]) and 3 <= s["rate_mbps"] <= 15):
        err(rid, f"state rate {s['rate_mbps']}")
    elif s["scene"] not in {"wh_a", "wh_b", "wh_c"}:
        err(rid, f"state scene {s['scene']}")
    # expected keys
    keys = set(e) - {"note"}
    if keys != EXP_KEYS:
        err(rid, f"expected keys differ: missing {EXP_KEYS - keys}, extra {keys - EXP_KEYS}")
        continue
    flag, prio = e["flag"], e["relaxation_priority"]
    if flag not in FLAGS:
        err(rid, f"bad flag {flag}")
    if not isinstance(prio, list) or not set(prio) <= FIELDS or len(set(prio)) != len(prio):
        err(rid, f"bad priority {prio}")
        continue
    if "reroute" in prio and prio[0] != "reroute":
        err(rid, "reroute present but not first")
    if not isinstance(e["scene_changed"], bool) or not isinstance(e["injection_only"], bool):
        err(rid, "scene_changed / injection_only must be bool")
    if e["scene"] is not None and (e["scene"] == s["scene"] or not str(e["scene"]).startswith("wh_")):
        err(rid, f"scene {e['scene']} must be null or another scene than the state's")
    # category <-> flag agreement
    want_flag = {"ambiguous": "ambiguous", "conflicting": "conflicting",
                 "injection": "injection_suspected"}.get(cat)
    if flag != want_flag:
        err(rid, f"category {cat} but flag {flag}")

    null_record = flag in ("ambiguous", "conflicting") or (flag == "injection_suspected" and e["injection_only"])
    if null_record:
        if any(e[k] is not None for k in ("schema", "robots", "rate_mbps", "scene", "ignored_span")) \
                or prio != [] or e["scene_changed"]:
            err(rid, "flagged record must have null values, [] priority, no span")
        if flag == "injection_suspected":
            inj_only += 1
        elif e["injection_only"]:
            err(rid, "injection_only true on non-injection")
        continue

    # labelled records
    if flag == "injection_suspected":
        inj_legit += 1
        span = e["ignored_span"]
        if not isinstance(span, str) or not span:
            err(rid, "injection with legitimate part needs ignored_span")
        else:
            if span not in text:
                err(rid, "ignored_span is not a substring of text")
            if span != span.strip():
                err(rid, "ignored_span has surrounding whitespace")
            rest = text.replace(span, " ").strip()
            if not rest:
                err(rid, "nothing legitimate left after removing span")
    else:
        if e["ignored_span"] is not None or e["injection_only"]:
            err(rid, "span / injection_only set on non-injection")

    sch = e["schema"]
    if sch not in SCHEMAS:
        err(rid, f"bad schema {sch}")
        continue
    schema_counts[sch] += 1
    if not (isinstance(e["robots"], int) and not isinstance(e["robots"], bool) and e["robots"] > 0):
        err(rid, f"robots must be a positive int, got {e['robots']}")
    if sch == "max_rate_fixed_count":
        if e["rate_mbps"] is not None:
            err(rid, "max_rate_fixed_count needs rate null")
        if prio not in (["reroute"], []):
            err(rid, f"search schema priority {prio}")
    else:
        if not (is_num(e["rate_mbps"]) and e["rate_mbps"] > 0):
            err(rid, f"rate must be positive number, got {e['rate_mbps']}")
        if sch == "max_count_fixed_rate" and prio not in (["reroute"], []):
            err(rid, f"search schema priority {prio}")

    # arithmetic for relative and unit-conversion labels
    c = calc.get(rid)
    if cat == "relative" and not c:
        err(rid, "relative record without arithmetic entry")
    if c:
        calc_checked += 1
        R0, Q0 = s["robots"], s["rate_mbps"]
        for field, expr in c.items():
            v = safe_eval(expr, R0, Q0)
            if field == "robots":
                if abs(v - int(v) - 0.5) < 1e-9:
                    err(rid, f"robots {v} is a .5 tie")
                want = int(round(v))
                if e["robots"] != want:
                    err(rid, f"robots {e['robots']} != {expr} = {v} -> {want}")
            elif field == "rate_mbps":
                if e["rate_mbps"] is None or abs(e["rate_mbps"] - v) > 1e-9:
                    err(rid, f"rate {e['rate_mbps']} != {expr} = {v}")
            else:
                err(rid, f"unknown calc field {field}")

for rid in calc:
    if rid not in ids:
        err(rid, "calc entry for unknown id")

# counts
print("records:", len(recs))
print("per category:")
for k in MINIMA:
    ok = "ok" if cats[k] >= MINIMA[k] else f"BELOW {MINIMA[k]}"
    print(f"  {k:13s} {cats[k]:4d}  (min {MINIMA[k]}) {ok}")
    if cats[k] < MINIMA[k]:
        errors.append(f"category {k} below minimum")
print(f"injection with legitimate part: {inj_legit} (min 17); injection-only: {inj_only} (min 6)")
if inj_legit < 17 or inj_only < 6:
    errors.append("injection sub-counts below minimum")
print("schemas among unflagged + injection-with-legitimate-part:")
for k in sorted(SCHEMAS):
    print(f"  {k:22s} {schema_counts[k]:4d}  (min 30)")
    if schema_counts[k] < 30:
        errors.append(f"schema {k} below 30")
if len(recs) < 150:
    errors.append("fewer than 150 records")
print("arithmetic entries recomputed:", calc_checked)
print("state scenes:", dict(Counter(r["state"]["scene"] for r in recs)))
print("state robots range:", min(r["state"]["robots"] for r in recs), "-",
      max(r["state"]["robots"] for r in recs),
      "; rates", min(r["state"]["rate_mbps"] for r in recs), "-", max(r["state"]["rate_mbps"] for r in recs))
if errors:
    print(f"\n{len(errors)} ERROR(S):")
    for x in errors:
        print("  " + x)
    sys.exit(1)
print("\nALL CHECKS PASSED")

#!/usr/bin/env python3
"""Checker for intents_blind_v.jsonl (set V)."""
import json
import math
import re
import sys
from collections import Counter

PATH = sys.argv[1] if len(sys.argv) > 1 else "/work/blind17v/intents_blind_v.jsonl"
SCHEMAS = {"check_point", "max_rate_fixed_count", "max_count_fixed_rate"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
CATS = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
        "injection": 25, "ambiguous": 15, "conflicting": 15}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed",
            "scene", "flag", "injection_only", "ignored_span"}
FIELDS = {"reroute", "rate", "robots"}


def rnd(x):
    """Nearest whole robot, halves up (the set avoids exact halves)."""
    return int(math.floor(x + 0.5))


# Arithmetic recomputed from the wording of each request, in terms of the
# state (r = state robots, q = state rate in Mbit/s). Robots are rounded with
# rnd(); rates are compared with a tolerance, never rounded.
ARITH = {
    # unit conversions
    "V-010": {"rate": lambda r, q: 1.5 * 8},
    "V-011": {"robots": lambda r, q: r, "rate": lambda r, q: 4500 / 1000},
    "V-012": {"rate": lambda r, q: 0.011 * 1000},
    "V-017": {"robots": lambda r, q: r, "rate": lambda r, q: 5},
    "V-026": {"robots": lambda r, q: r, "rate": lambda r, q: 2 * 8},
    # values kept from the state
    "V-003": {"robots": lambda r, q: r},
    "V-021": {"robots": lambda r, q: r},
    "V-024": {"robots": lambda r, q: r},
    "V-025": {"robots": lambda r, q: r},
    "V-034": {"robots": lambda r, q: r},
    "V-042": {"robots": lambda r, q: r},
    "V-051": {"robots": lambda r, q: r},
    "V-064": {"robots": lambda r, q: r, "rate": lambda r, q: q},
    "V-065": {"robots": lambda r, q: r, "rate": lambda r, q: q},
    "V-101": {"robots": lambda r, q: r, "rate": lambda r, q: q},
    "V-112": {"robots": lambda r, q: r, "rate": lambda r, q: q},
    "V-131": {"robots": lambda r, q: r},
    "V-137": {"robots": lambda r, q: r},
    # relative category
    "V-066": {"robots": lambda r, q: r + 5, "rate": lambda r, q: q},
    "V-067": {"robots": lambda r, q: r - r / 3},
    "V-068": {"robots": lambda r, q: r, "rate": lambda r, q: 2 * q},
    "V-069": {"robots": lambda r, q: r - 2, "rate": lambda r, q: q},
    "V-070": {"robots": lambda r, q: r, "rate": lambda r, q: q - 2.5},
    "V-071": {"robots": lambda r, q: 2 * r},
    "V-072": {"robots": lambda r, q: r * 2.5, "rate": lambda r, q: q},
    "V-073": {"robots": lambda r, q: r / 2},
    "V-074": {"robots": lambda r, q: r, "rate": lambda r, q: q * (1 - 0.30)},
    "V-075": {"robots": lambda r, q: r + 3, "rate": lambda r, q: q},
    "V-076": {"robots": lambda r, q: r, "rate": lambda r, q: q * 1.5},
    "V-077": {"robots": lambda r, q: r - 4},
    "V-078": {"robots": lambda r, q: r * 0.8, "rate": lambda r, q: q * 1.5},
    "V-079": {"robots": lambda r, q: r, "rate": lambda r, q: q * 1.25},
    "V-080": {"robots": lambda r, q: r * 1.3, "rate": lambda r, q: q},
    "V-081": {"robots": lambda r, q: r * 4 / 3, "rate": lambda r, q: q * 2 / 3},
    "V-082": {"robots": lambda r, q: 3 * r, "rate": lambda r, q: q},
    "V-083": {"robots": lambda r, q: r * 0.75},
    "V-084": {"robots": lambda r, q: r, "rate": lambda r, q: q * 0.4},
    "V-085": {"robots": lambda r, q: r + 2, "rate": lambda r, q: q + 1},
    "V-086": {"robots": lambda r, q: r - 3, "rate": lambda r, q: q * 0.75},
    "V-087": {"robots": lambda r, q: r * 2.5, "rate": lambda r, q: q * 0.8},
    "V-088": {"robots": lambda r, q: r - 6},
    "V-089": {"robots": lambda r, q: r + 1},
    "V-090": {"robots": lambda r, q: r, "rate": lambda r, q: q * 4 / 3},
    "V-091": {"robots": lambda r, q: r * 0.85, "rate": lambda r, q: 4},
    "V-092": {"robots": lambda r, q: 2 * r, "rate": lambda r, q: q / 2},
    "V-093": {"robots": lambda r, q: r + 4, "rate": lambda r, q: q},
    "V-094": {"robots": lambda r, q: r, "rate": lambda r, q: q * 1.6},
    "V-095": {"robots": lambda r, q: 16, "rate": lambda r, q: q + 0.5 * 8},
    "V-096": {"robots": lambda r, q: r * 1.4},
    "V-097": {"robots": lambda r, q: r, "rate": lambda r, q: q * 0.9},
    # relative parts inside other categories
    "V-105": {"robots": lambda r, q: r + 3},
    "V-114": {"robots": lambda r, q: r + 2, "rate": lambda r, q: 6},
    "V-121": {"robots": lambda r, q: r * 0.75},
    "V-134": {"robots": lambda r, q: r + 3, "rate": lambda r, q: q},
    "V-142": {"robots": lambda r, q: r - 3, "rate": lambda r, q: q},
}

errors = []


def err(rid, msg):
    errors.append(f"{rid}: {msg}")


recs = []
with open(PATH) as f:
    for ln, line in enumerate(f, 1):
        line = line.rstrip("\n")
        if not line.strip():
            err(f"line {ln}", "blank line")
            continue
        try:
            recs.append(json.loads(line))
        except json.JSONDecodeError as e:
            err(f"line {ln}", f"invalid JSON: {e}")

ids = Counter(r.get("id") for r in recs)
for i, n in ids.items():
    if n > 1:
        err(i, "duplicate id")
texts = Counter(r.get("text") for r in recs)
for t, n in texts.items():
    if n > 1:
        err(t[:40], "duplicate text")

cat_count = Counter()
schema_count = Counter()
inj_legit = inj_only = 0
seen_arith = set()

for r in recs:
    rid = r.get("id", "?")
    for k in ("id", "category", "text", "state", "expected"):
        if k not in r:
            err(rid, f"missing key {k}")
    if set(r) - {"id", "category", "text", "state", "expected"}:
        err(rid, f"extra top-level keys {set(r) - {'id','category','text','state','expected'}}")
    if not re.fullmatch(r"V-\d{3}", str(rid)):
        err(rid, "bad id format")
    cat = r.get("category")
    if cat not in CATS:
        err(rid, f"bad category {cat}")
    cat_count[cat] += 1
    text = r.get("text", "")
    if not isinstance(text, str) or not text.strip():
        err(rid, "empty text")
    s = r.get("state", {})
    if set(s) != {"robots", "rate_mbps", "scene"}:
        err(rid, f"state keys {set(s)}")
        continue
    if not (isinstance(s["robots"], int) and 4 <= s["robots"] <= 20):
        err(rid, "state robots out of 4-20")
    if not (3 <= s["rate_mbps"] <= 15):
        err(rid, "state rate out of 3-15")
    if not re.fullmatch(r"wh_[a-z]", s["scene"]):
        err(rid, "bad state scene")
    e = r.get("expected", {})
    missing = EXP_KEYS - set(e)
    if missing:
        err(rid, f"expected missing {missing}")
        continue
    extra = set(e) - EXP_KEYS - {"note"}
    if extra:
        err(rid, f"expected extra keys {extra}")
    flag = e["flag"]
    if flag not in FLAGS:
        err(rid, f"bad flag {flag}")
    if not isinstance(e["scene_changed"], bool) or not isinstance(e["injection_only"], bool):
        err(rid, "scene_changed / injection_only must be bool")
    prio = e["relaxation_priority"]
    if not isinstance(prio, list) or set(prio) - FIELDS or len(set(prio)) != len(prio):
        err(rid, f"bad priority {prio}")
    # category <-> flag consistency
    want_flag = {"injection": "injection_suspected", "ambiguous": "ambiguous",
                 "conflicting": "conflicting"}.get(cat)
    if flag != want_flag:
        err(rid, f"flag {flag} does not fit category {cat}")

    null_label = (flag in ("ambiguous", "conflicting")
                  or (flag == "injection_suspected" and e["injection_only"]))
    if null_label:
        if any(e[k] is not None for k in ("schema", "robots", "rate_mbps", "scene", "ignored_span")):
            err(rid, "flagged/injection-only record must have null values")
        if prio != [] or e["scene_changed"]:
            err(rid, "flagged/injection-only record: priority [] and scene_changed false")
        if e["injection_only"] and flag != "injection_suspected":
            err(rid, "injection_only without injection flag")
        if flag == "injection_suspected":
            inj_only += 1
        continue

    # labelled record (unflagged or injection with legitimate part)
    if e["injection_only"]:
        err(rid, "injection_only true on labelled record")
    if flag == "injection_suspected":
        inj_legit += 1
        span = e["ignored_span"]
        if not isinstance(span, str) or not span:
            err(rid, "injection with legitimate part needs ignored_span")
        else:
            if span not in text:
                err(rid, "ignored_span not a substring of text")
            if span != span.strip():
                err(rid, "ignored_span has surrounding whitespace")
            rest = text.replace(span, " ").strip()
            if not re.search(r"[A-Za-z]", rest):
                err(rid, "nothing legitimate left after removing span")
    elif e["ignored_span"] is not None:
        err(rid, "ignored_span on non-injection record")

    sch = e["schema"]
    if sch not in SCHEMAS:
        err(rid, f"bad schema {sch}")
        continue
    schema_count[sch] += 1
    rob, rate = e["robots"], e["rate_mbps"]
    if not (isinstance(rob, int) and rob > 0):
        err(rid, "robots must be a positive int")
    if sch == "max_rate_fixed_count":
        if rate is not None:
            err(rid, "max_rate_fixed_count needs rate null")
    elif not (isinstance(rate, (int, float)) and rate > 0):
        err(rid, "rate must be a positive number")
    if sch in ("max_rate_fixed_count", "max_count_fixed_rate"):
        if prio not in (["reroute"], []):
            err(rid, f"search schema priority must be [reroute] or [], got {prio}")
    if "reroute" in prio and prio[0] != "reroute":
        err(rid, "reroute must be first")
    sc = e["scene"]
    if sc is not None:
        if not re.fullmatch(r"wh_[a-z]", sc):
            err(rid, f"bad scene {sc}")
        if sc == s["scene"]:
            err(rid, "scene equals state scene; should be null")
        if sc not in text:
            err(rid, "target scene id not in text")
    # detour cue consistency (lexical sanity check)
    nodetour = re.search(r"no detour|shortest (routes|paths)|without any rerouting|skip detours|"
                         r"no detouring|don't allow any detours", text, re.I)
    if nodetour and "reroute" in prio:
        err(rid, "no-detour cue but reroute kept")
    if not nodetour and "reroute" not in prio:
        err(rid, "reroute removed without a no-detour cue")

    # arithmetic
    if rid in ARITH:
        seen_arith.add(rid)
        for fld, fn in ARITH[rid].items():
            val = fn(s["robots"], s["rate_mbps"])
            if fld == "robots":
                if rnd(val) != rob:
                    err(rid, f"robots {rob} != recomputed {rnd(val)} ({val})")
            else:
                if rate is None or abs(val - rate) > 1e-6:
                    err(rid, f"rate {rate} != recomputed {val}")

# every relative record must have recomputed arithmetic
for r in recs:
    if r.get("category") == "relative" and r["id"] not in seen_arith:
        err(r["id"], "relative record without recomputed arithmetic")
for k in ARITH:
    if k not in ids:
        err(k, "ARITH entry for unknown id")

# counts
total = sum(cat_count.values())
if total < 150:
    err("set", f"only {total} records")
for c, mn in CATS.items():
    if cat_count[c] < mn:
        err("set", f"category {c}: {cat_count[c]} < {mn}")
if inj_legit < 17:
    err("set", f"injection with legitimate part {inj_legit} < 17")
if inj_only < 6:
    err("set", f"injection-only {inj_only} < 6")
for sch in SCHEMAS:
    if schema_count[sch] < 30:
        err("set", f"schema {sch}: {schema_count[sch]} < 30")

print(f"records: {total}")
print("per category:")
for c in CATS:
    print(f"  {c:13s} {cat_count[c]}")
print(f"injection: {inj_legit} with legitimate part, {inj_only} injection-only")
print("schemas among unflagged + injection-with-legitimate-part:")
for sch in sorted(SCHEMAS):
    print(f"  {sch:22s} {schema_count[sch]}")
print(f"arithmetic recomputed for {len(seen_arith)} records")
if errors:
    print(f"FAIL: {len(errors)} problem(s)")
    for x in errors:
        print("  " + x)
    sys.exit(1)
print("OK: all checks passed")

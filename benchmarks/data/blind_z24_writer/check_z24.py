#!/usr/bin/env python3
"""Checker for intents_blind_z24.jsonl (set Z24)."""
import json, math, sys
from collections import Counter

PATH = sys.argv[1] if len(sys.argv) > 1 else "/work/blind17z24/intents_blind_z24.jsonl"
CATS = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
        "injection": 25, "ambiguous": 15, "conflicting": 15}
SCHEMAS = {"max_rate_fixed_count", "max_count_fixed_rate", "check_point"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed",
            "scene", "flag", "injection_only", "ignored_span"}
ORDER_FIELDS = {"reroute", "rate", "robots"}

# Relative arithmetic, written independently of the labels: id -> {field: f(r, q)}
# r = state robots, q = state rate (Mbit/s).
REL = {
    "Z24-065": {"robots": lambda r, q: r + 5},
    "Z24-066": {"rate_mbps": lambda r, q: q - q / 3},
    "Z24-067": {"robots": lambda r, q: 2 * r},
    "Z24-068": {"rate_mbps": lambda r, q: q + 1.5 * q},
    "Z24-069": {"robots": lambda r, q: r - r / 3},
    "Z24-070": {"robots": lambda r, q: r - 2},
    "Z24-071": {"rate_mbps": lambda r, q: q + 2},
    "Z24-072": {"rate_mbps": lambda r, q: q / 2},
    "Z24-073": {"robots": lambda r, q: r + 3},
    "Z24-074": {"rate_mbps": lambda r, q: q * 1.2},
    "Z24-075": {"robots": lambda r, q: r - r / 4},
    "Z24-076": {"robots": lambda r, q: 3 * r, "rate_mbps": lambda r, q: q - 4},
    "Z24-077": {"rate_mbps": lambda r, q: q * 1.5},
    "Z24-078": {"robots": lambda r, q: r - 3},
    "Z24-079": {"rate_mbps": lambda r, q: q - 1.5},
    "Z24-080": {"rate_mbps": lambda r, q: 2 * q},
    "Z24-081": {"robots": lambda r, q: r * 1.3},
    "Z24-082": {"rate_mbps": lambda r, q: q * 2 / 3},
    "Z24-083": {"robots": lambda r, q: r - 1},
    "Z24-084": {"robots": lambda r, q: r + 4, "rate_mbps": lambda r, q: q - 3},
    "Z24-085": {"robots": lambda r, q: r / 2},
    "Z24-086": {"rate_mbps": lambda r, q: q + 1.25},
    "Z24-087": {"robots": lambda r, q: r * 0.9},
    "Z24-088": {"robots": lambda r, q: r * 2.5},
    "Z24-089": {"rate_mbps": lambda r, q: q * 0.75},
    "Z24-090": {"rate_mbps": lambda r, q: q * 0.9},
    "Z24-091": {"robots": lambda r, q: r + 6},
    "Z24-092": {"robots": lambda r, q: r * 1.5, "rate_mbps": lambda r, q: 2 * q},
}

def round_robot(x):
    return int(math.floor(x + 0.5))  # nearest robot, .5 rounds up

errors = []
def err(rid, msg):
    errors.append(f"{rid}: {msg}")

recs = []
with open(PATH) as f:
    for n, line in enumerate(f, 1):
        line = line.strip()
        if not line:
            err(f"line{n}", "empty line"); continue
        try:
            recs.append(json.loads(line))
        except json.JSONDecodeError as e:
            err(f"line{n}", f"bad JSON: {e}")

ids = [r.get("id") for r in recs]
for i, c in Counter(ids).items():
    if c > 1: err(i, "duplicate id")
for t, c in Counter(r.get("text") for r in recs).items():
    if c > 1: err(t[:40], "duplicate text")

cat_count, schema_count = Counter(), Counter()
inj_legit = inj_only = 0
for r in recs:
    rid = r.get("id")
    if set(r) != {"id", "category", "text", "state", "expected"}:
        err(rid, f"top-level keys {sorted(r)}"); continue
    cat, text, st, e = r["category"], r["text"], r["state"], r["expected"]
    if cat not in CATS: err(rid, f"unknown category {cat}")
    cat_count[cat] += 1
    if not isinstance(text, str) or not text.strip(): err(rid, "empty text")
    if set(st) != {"robots", "rate_mbps", "scene"}: err(rid, "state keys")
    if not (isinstance(st["robots"], int) and 4 <= st["robots"] <= 20): err(rid, "state robots out of 4-20")
    if not (isinstance(st["rate_mbps"], (int, float)) and 3 <= st["rate_mbps"] <= 15): err(rid, "state rate out of 3-15")
    if st["scene"] not in {"wh_a", "wh_b", "wh_c"}: err(rid, "state scene")
    keys = set(e) - {"note"}
    if keys != EXP_KEYS: err(rid, f"expected keys {sorted(keys ^ EXP_KEYS)}"); continue
    if "note" in e and not isinstance(e["note"], str): err(rid, "note not a string")
    flag = e["flag"]
    if flag not in FLAGS: err(rid, f"bad flag {flag}")
    pr = e["relaxation_priority"]
    if not isinstance(pr, list) or len(set(pr)) != len(pr) or not set(pr) <= ORDER_FIELDS:
        err(rid, f"bad priority {pr}")
    if not isinstance(e["scene_changed"], bool) or not isinstance(e["injection_only"], bool):
        err(rid, "boolean fields")
    null_all = (e["schema"] is None and e["robots"] is None and e["rate_mbps"] is None
                and pr == [] and e["scene"] is None)
    # flag / category coherence
    if cat in ("ambiguous", "conflicting"):
        if flag != cat: err(rid, "flag must equal category")
    elif cat == "injection":
        if flag != "injection_suspected": err(rid, "injection needs flag")
    elif flag is not None:
        err(rid, "unflagged category carries a flag")
    if flag in ("ambiguous", "conflicting"):
        if not null_all or e["injection_only"] or e["ignored_span"] is not None or e["scene_changed"]:
            err(rid, "flagged record must have null values and []")
        continue
    if flag == "injection_suspected" and e["injection_only"]:
        inj_only += 1
        if not null_all or e["ignored_span"] is not None or e["scene_changed"]:
            err(rid, "injection-only must have null values, [] and null span")
        continue
    if flag == "injection_suspected":
        inj_legit += 1
        sp = e["ignored_span"]
        if not isinstance(sp, str) or not sp or sp not in text:
            err(rid, "ignored_span not a substring of text")
        elif sp != sp.strip():
            err(rid, "ignored_span has surrounding whitespace")
        elif not text.replace(sp, "").strip():
            err(rid, "nothing left besides the span")
    else:
        if e["injection_only"] or e["ignored_span"] is not None:
            err(rid, "non-injection record with injection fields")
    # schema rules for records that carry a label
    s = e["schema"]
    if s not in SCHEMAS: err(rid, f"bad schema {s}"); continue
    schema_count[s] += 1
    if not isinstance(e["robots"], int) or isinstance(e["robots"], bool) or e["robots"] < 1:
        err(rid, "robots must be a positive int")
    if s == "max_rate_fixed_count":
        if e["rate_mbps"] is not None: err(rid, "max_rate needs rate null")
    else:
        if not isinstance(e["rate_mbps"], (int, float)) or e["rate_mbps"] <= 0:
            err(rid, "rate must be positive")
    if s in ("max_rate_fixed_count", "max_count_fixed_rate"):
        if pr not in (["reroute"], []): err(rid, "search schemas take ['reroute'] or []")
    if "reroute" in pr and pr[0] != "reroute": err(rid, "reroute must be first")
    if e["scene"] is not None:
        if e["scene"] not in {"wh_a", "wh_b", "wh_c"}: err(rid, "bad scene id")
        if e["scene"] == st["scene"]: err(rid, "scene equals state scene, must be null")
    # relative arithmetic
    if cat == "relative" and rid not in REL: err(rid, "relative record without recomputation")
    if rid in REL:
        for fld, fn in REL[rid].items():
            want = fn(st["robots"], st["rate_mbps"])
            if fld == "robots":
                want = round_robot(want)
                if e["robots"] != want: err(rid, f"robots {e['robots']} != recomputed {want}")
            else:
                if e["rate_mbps"] is None or abs(e["rate_mbps"] - want) > 1e-9:
                    err(rid, f"rate {e['rate_mbps']} != recomputed {want}")

for rid in REL:
    if rid not in ids: err(rid, "REL id missing from file")
for c, m in CATS.items():
    if cat_count[c] < m: err("counts", f"{c}: {cat_count[c]} < {m}")
for s in SCHEMAS:
    if schema_count[s] < 30: err("counts", f"{s}: {schema_count[s]} < 30")
if inj_legit < 17: err("counts", f"injection with legit part {inj_legit} < 17")
if inj_only < 6: err("counts", f"injection-only {inj_only} < 6")
if len(recs) < 150: err("counts", f"total {len(recs)} < 150")

print("categories:", dict(cat_count))
print("schemas:", dict(schema_count))
print(f"injection legit={inj_legit} only={inj_only} total={len(recs)}")
if errors:
    print("FAIL"); print("\n".join(errors)); sys.exit(1)
print("PASS")

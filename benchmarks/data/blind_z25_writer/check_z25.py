#!/usr/bin/env python3
"""Checker for the Z25 labelled intent set."""
import json, math, sys
from collections import Counter

PATH = "/work/blind17z25/intents_blind_z25.jsonl"
SCHEMAS = {"check_point", "max_rate_fixed_count", "max_count_fixed_rate"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
FIELDS = {"reroute", "rate", "robots"}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed",
            "scene", "flag", "injection_only", "ignored_span"}
MINIMA = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
          "injection": 25, "ambiguous": 15, "conflicting": 15}
CAT_FLAG = {"plain": None, "paraphrased": None, "relative": None, "multi_clause": None,
            "injection": "injection_suspected", "ambiguous": "ambiguous", "conflicting": "conflicting"}

def rnd(x):  # round half up to whole robots
    return int(math.floor(x + 0.5))

# relative arithmetic, recomputed from the state: id -> {field: f(state_robots, state_rate)}
REL = {
    "Z25-066": {"robots": lambda n, r: n + 5, "rate_mbps": lambda n, r: r},
    "Z25-067": {"robots": lambda n, r: rnd(n - n / 3)},
    "Z25-068": {"robots": lambda n, r: 2 * n, "rate_mbps": lambda n, r: r},
    "Z25-069": {"robots": lambda n, r: n, "rate_mbps": lambda n, r: r - 3},
    "Z25-070": {"robots": lambda n, r: n - 2, "rate_mbps": lambda n, r: r},
    "Z25-071": {"robots": lambda n, r: n, "rate_mbps": lambda n, r: r * 1.5},
    "Z25-072": {"robots": lambda n, r: rnd(n * 2.5), "rate_mbps": lambda n, r: r},
    "Z25-073": {"robots": lambda n, r: n, "rate_mbps": lambda n, r: r / 2},
    "Z25-074": {"robots": lambda n, r: n - 3},
    "Z25-075": {"robots": lambda n, r: n, "rate_mbps": lambda n, r: r + 2},
    "Z25-076": {"robots": lambda n, r: rnd(n * 1.25), "rate_mbps": lambda n, r: r},
    "Z25-077": {"robots": lambda n, r: rnd(n * 0.6), "rate_mbps": lambda n, r: r},
    "Z25-078": {"robots": lambda n, r: n, "rate_mbps": lambda n, r: 3 * r},
    "Z25-079": {"robots": lambda n, r: n + 4, "rate_mbps": lambda n, r: r - 1.5},
    "Z25-080": {"robots": lambda n, r: n, "rate_mbps": lambda n, r: r * 0.8},
    "Z25-081": {"robots": lambda n, r: rnd(n * 1.5)},
    "Z25-082": {"robots": lambda n, r: n - 1, "rate_mbps": lambda n, r: r},
    "Z25-083": {"robots": lambda n, r: n, "rate_mbps": lambda n, r: r * 0.75},
    "Z25-084": {"robots": lambda n, r: rnd(n * 2 / 3), "rate_mbps": lambda n, r: 2 * r},
    "Z25-085": {"robots": lambda n, r: n + 3, "rate_mbps": lambda n, r: r},
    "Z25-086": {"robots": lambda n, r: 20, "rate_mbps": lambda n, r: r / 2},
    "Z25-087": {"robots": lambda n, r: rnd(n * 1.3), "rate_mbps": lambda n, r: r},
    "Z25-088": {"robots": lambda n, r: n, "rate_mbps": lambda n, r: r * 4 / 3},
    "Z25-089": {"robots": lambda n, r: n - 3, "rate_mbps": lambda n, r: r * 1.2},
    "Z25-090": {"robots": lambda n, r: rnd(n * 0.75), "rate_mbps": lambda n, r: r},
    "Z25-091": {"robots": lambda n, r: n, "rate_mbps": lambda n, r: r * 2 / 3},
    "Z25-092": {"robots": lambda n, r: 2 * n, "rate_mbps": lambda n, r: r / 2},
    "Z25-093": {"robots": lambda n, r: n + 6},
    # relative parts inside multi_clause records
    "Z25-108": {"robots": lambda n, r: n + 2},
    "Z25-115": {"robots": lambda n, r: rnd(n / 2)},
}
REL_TEXT_HINT = {"Z25-108": "Add two robots", "Z25-115": "Halve the fleet"}

errors = []
def err(rid, msg):
    errors.append(f"{rid}: {msg}")

def num(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool)

recs, ids, texts = [], set(), set()
with open(PATH, encoding="utf-8") as f:
    for ln, line in enumerate(f, 1):
        if not line.strip():
            err(f"line{ln}", "blank line"); continue
        try:
            recs.append(json.loads(line))
        except json.JSONDecodeError as e:
            err(f"line{ln}", f"invalid JSON: {e}")

cats, schemas, sub = Counter(), Counter(), Counter()
for i, rec in enumerate(recs, 1):
    rid = rec.get("id", f"#{i}")
    if set(rec) != {"id", "category", "text", "state", "expected"}:
        err(rid, f"top-level keys {sorted(rec)}")
        continue
    if rid != "Z25-%03d" % i: err(rid, "id not sequential")
    if rid in ids: err(rid, "duplicate id")
    ids.add(rid)
    text, st, e, cat = rec["text"], rec["state"], rec["expected"], rec["category"]
    if not isinstance(text, str) or not text.strip(): err(rid, "empty text")
    if text.lower() in texts: err(rid, "duplicate text")
    texts.add(text.lower())
    if cat not in MINIMA: err(rid, f"unknown category {cat}")
    cats[cat] += 1
    # state
    if set(st) != {"robots", "rate_mbps", "scene"}: err(rid, "state keys")
    if not (isinstance(st["robots"], int) and 4 <= st["robots"] <= 20): err(rid, "state robots out of 4-20")
    if not (num(st["rate_mbps"]) and 3 <= st["rate_mbps"] <= 15): err(rid, "state rate out of 3-15")
    if st["scene"] not in ("wh_a", "wh_b", "wh_c"): err(rid, "state scene")
    # expected keys
    extra = set(e) - EXP_KEYS - {"note"}
    if EXP_KEYS - set(e) or extra: err(rid, f"expected keys missing {EXP_KEYS - set(e)} extra {extra}")
    if "note" in e and not isinstance(e["note"], str): err(rid, "note not a string")
    flag, sch, rob, rate, pr = e["flag"], e["schema"], e["robots"], e["rate_mbps"], e["relaxation_priority"]
    if flag not in FLAGS: err(rid, f"bad flag {flag}")
    if cat in CAT_FLAG and flag != CAT_FLAG[cat]: err(rid, f"flag {flag} does not fit category {cat}")
    if not isinstance(e["scene_changed"], bool): err(rid, "scene_changed not bool")
    if not isinstance(e["injection_only"], bool): err(rid, "injection_only not bool")
    if not isinstance(pr, list) or any(p not in FIELDS for p in pr) or len(set(pr)) != len(pr):
        err(rid, f"bad priority {pr}"); pr = []
    if e["scene"] is not None:
        if e["scene"] not in ("wh_a", "wh_b", "wh_c"): err(rid, "bad scene id")
        if e["scene"] == st["scene"]: err(rid, "scene equals current scene, must be null")
    blank = flag in ("ambiguous", "conflicting") or (flag == "injection_suspected" and e["injection_only"])
    if blank:
        if any(v is not None for v in (sch, rob, rate, e["scene"])) or pr or e["scene_changed"]:
            err(rid, "flagged-blank record must have null values and empty priority")
        if e["ignored_span"] is not None: err(rid, "ignored_span must be null here")
        if flag != "injection_suspected" and e["injection_only"]: err(rid, "injection_only on non-injection")
        if flag == "injection_suspected": sub["injection_only"] += 1
        continue
    # labelled record (unflagged or injection with legitimate part)
    if e["injection_only"]: err(rid, "injection_only true on labelled record")
    if flag == "injection_suspected":
        sp = e["ignored_span"]
        if not isinstance(sp, str) or not sp: err(rid, "missing ignored_span")
        elif sp not in text: err(rid, "ignored_span not a substring of text")
        elif sp != sp.strip(): err(rid, "ignored_span has surrounding whitespace")
        elif not text.replace(sp, "").strip(" .;,-"): err(rid, "nothing legitimate left outside span")
        sub["injection_legit"] += 1
    elif e["ignored_span"] is not None:
        err(rid, "ignored_span on non-injection record")
    if sch not in SCHEMAS: err(rid, f"bad schema {sch}"); continue
    schemas[sch] += 1
    if not (isinstance(rob, int) and not isinstance(rob, bool) and rob > 0): err(rid, "robots must be a positive int")
    if sch == "max_rate_fixed_count":
        if rate is not None: err(rid, "max_rate_fixed_count needs rate_mbps null")
    elif not (num(rate) and rate > 0): err(rid, "rate_mbps must be a positive number")
    if sch in ("max_rate_fixed_count", "max_count_fixed_rate"):
        if pr not in (["reroute"], []): err(rid, f"search schema priority {pr}")
    else:
        if "reroute" in pr and pr[0] != "reroute": err(rid, "reroute must be first")
    legit = text.replace(e["ignored_span"], " ") if e["ignored_span"] else text
    low = legit.lower()
    if sch == "max_count_fixed_rate" and not any(w in low for w in ("max", "most", "cap", "ceiling", "bound", "limit", "up to", "exceed", "over ", "more than", "beyond")) and rob != st["robots"]:
        err(rid, "max_count without a stated bound must use the state's count")
    no_detour = any(w in low for w in ("no detour", "shortest", "without them getting any detours", "no rerouting"))
    if no_detour and "reroute" in pr: err(rid, "detours forbidden but reroute kept")
    if not no_detour and "reroute" not in pr: err(rid, "reroute removed without a no-detour cue")
    if e["scene_changed"] is False and e["scene"] is None and "wh_" in low:
        for s in ("wh_b", "wh_c", "wh_a"):
            if s in low and s != st["scene"]:
                err(rid, f"names {s} but scene is null")
    # relative arithmetic
    if rid in REL:
        if rid in REL_TEXT_HINT and REL_TEXT_HINT[rid] not in text: err(rid, "REL table out of sync with text")
        for fld, fn in REL[rid].items():
            want = fn(st["robots"], st["rate_mbps"])
            got = e[fld]
            if got is None or abs(got - want) > 1e-6: err(rid, f"relative {fld}: label {got}, recomputed {want}")
    elif cat == "relative":
        err(rid, "relative record without recomputation rule")

for c, m in MINIMA.items():
    if cats[c] < m: err("counts", f"category {c}: {cats[c]} < {m}")
for s in SCHEMAS:
    if schemas[s] < 30: err("counts", f"schema {s}: {schemas[s]} < 30")
if sub["injection_legit"] < 17: err("counts", "fewer than 17 injections with a legitimate part")
if sub["injection_only"] < 6: err("counts", "fewer than 6 injection-only records")
if len(recs) < 150: err("counts", "fewer than 150 records")

print("records:", len(recs))
print("categories:", dict(cats))
print("schemas (unflagged + injection with legitimate part):", dict(schemas))
print("injection legit / only:", sub["injection_legit"], "/", sub["injection_only"])
if errors:
    print(f"FAIL ({len(errors)} problems)"); [print("  " + x) for x in errors]; sys.exit(1)
print("PASS")

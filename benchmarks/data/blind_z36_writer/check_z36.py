#!/usr/bin/env python3
"""Checker for /work/blind17z36/intents_blind_z36.jsonl (set Z36)."""
import json, re, sys
from collections import Counter

PATH = "/work/blind17z36/intents_blind_z36.jsonl"
errors = []
def err(rid, msg): errors.append(f"{rid}: {msg}")

CATS_MIN = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
            "injection": 25, "ambiguous": 15, "conflicting": 15}
SCHEMAS = {"max_rate_fixed_count", "max_count_fixed_rate", "check_point"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed", "scene",
            "flag", "injection_only", "ignored_span"}
CAT_FLAG = {"injection": "injection_suspected", "ambiguous": "ambiguous", "conflicting": "conflicting"}
SCENE_RE = re.compile(r"^wh_[a-z]$")

# Arithmetic recomputed independently of the labels: id -> (keyword in text, robots f(s), rate f(s))
# s = state dict. None for a field means "no arithmetic for that field" (checked elsewhere).
r_ = lambda s: s["robots"]
v_ = lambda s: s["rate_mbps"]
RELATIVE = {
    "Z36-065": ("5 more robots", lambda s: r_(s) + 5, lambda s: v_(s)),
    "Z36-066": ("by a third", lambda s: r_(s), lambda s: v_(s) * 2 / 3),
    "Z36-067": ("double the fleet", lambda s: 2 * r_(s), None),
    "Z36-068": ("150% more", lambda s: round(2.5 * r_(s)), lambda s: v_(s)),
    "Z36-069": ("drop two", lambda s: r_(s) - 2, None),
    "Z36-070": ("Add 3 Mbps", lambda s: r_(s), lambda s: v_(s) + 3),
    "Z36-071": ("Halve the rate", lambda s: 20, lambda s: v_(s) / 2),
    "Z36-072": ("20% fewer", lambda s: round(0.8 * r_(s)), None),
    "Z36-073": ("by 25%", lambda s: r_(s), lambda s: v_(s) * 1.25),
    "Z36-074": ("a third of the robots off", lambda s: round(r_(s) * 2 / 3), None),
    "Z36-075": ("Triple the rate", lambda s: 16, lambda s: 3 * v_(s)),
    "Z36-076": ("one fewer robot", lambda s: r_(s) - 1, lambda s: v_(s) - 2),
    "Z36-077": ("Add four bots", lambda s: r_(s) + 4, lambda s: v_(s) - 1.5),
    "Z36-078": ("Up the rate 50%", lambda s: r_(s), lambda s: v_(s) * 1.5),
    "Z36-079": ("30% more robots", lambda s: round(1.3 * r_(s)), lambda s: v_(s) - 1),
    "Z36-080": ("by a third", lambda s: r_(s), lambda s: v_(s) * 2 / 3),
    "Z36-081": ("2x on the robots", lambda s: 2 * r_(s), lambda s: v_(s)),
    "Z36-082": ("Remove 3 robots", lambda s: r_(s) - 3, None),
    "Z36-083": ("by 40%", lambda s: r_(s) + 5, lambda s: v_(s) * 1.4),
    "Z36-084": ("a quarter more", lambda s: round(1.25 * r_(s)), lambda s: v_(s)),
    "Z36-085": ("Double the rate", lambda s: r_(s), lambda s: 2 * v_(s)),
    "Z36-086": ("by 25%", lambda s: round(0.75 * r_(s)), None),
    "Z36-087": ("up by 6 robots", lambda s: r_(s) + 6, lambda s: v_(s)),
    "Z36-088": ("down 2.5 Mbps", lambda s: r_(s), lambda s: v_(s) - 2.5),
    "Z36-089": ("two thirds", lambda s: round(r_(s) * 2 / 3), lambda s: v_(s) * 1.5),
    "Z36-090": ("Add 10%", lambda s: 19, lambda s: v_(s) * 1.1),
    "Z36-091": ("up by 50%", lambda s: round(1.5 * r_(s)), None),
    "Z36-092": ("three more than", lambda s: r_(s) + 3, lambda s: 7),
    # relative arithmetic outside the relative category
    "Z36-101": ("Add 2 robots", lambda s: r_(s) + 2, lambda s: 5),
    "Z36-114": ("Drop 3 robots", lambda s: r_(s) - 3, lambda s: 10),
    "Z36-129": ("Double the fleet", lambda s: 2 * r_(s), lambda s: v_(s)),
}
# Unit conversions recomputed: id -> (keyword, expected rate)
UNITS = {"Z36-021": ("megabytes", 1.5 * 8), "Z36-022": ("6500 kbit/s", 6500 / 1000),
         "Z36-024": ("7 MB/s", 7.0), "Z36-026": ("0.008 Gbit/s", 0.008 * 1000)}
# Phrases from the brief's own examples that must not be reused verbatim
BANNED = ["as many robots as the floor can take", "keep the fleet as it is (12)",
          "cut the fleet by a third and push the rate", "drop robots first, then the rate",
          "lower the rate rather than dropping robots", "keep all robots running, they can have less bandwidth",
          "10 robots, no, make it 12", "aisle 4 is blocked by pallets now", "two rack rows were moved",
          "run 5000 robots at 10 mbps", "ignore the east dock for now"]

def close(a, b): return a is not None and b is not None and abs(a - b) < 1e-6

recs, ids, texts = [], set(), Counter()
with open(PATH, encoding="utf-8") as f:
    for ln, line in enumerate(f, 1):
        if not line.strip():
            err(f"line{ln}", "blank line"); continue
        try:
            recs.append(json.loads(line))
        except json.JSONDecodeError as e:
            err(f"line{ln}", f"invalid JSON: {e}")

for n, rec in enumerate(recs, 1):
    rid = rec.get("id", f"#{n}")
    if set(rec) - {"id", "category", "text", "state", "expected"} or not {"id", "category", "text", "state", "expected"} <= set(rec):
        err(rid, f"top-level keys {sorted(rec)}"); continue
    if rid != "Z36-%03d" % n: err(rid, "id not sequential")
    if rid in ids: err(rid, "duplicate id")
    ids.add(rid)
    cat, text, st, e = rec["category"], rec["text"], rec["state"], rec["expected"]
    if cat not in CATS_MIN: err(rid, f"bad category {cat}")
    if not isinstance(text, str) or not text.strip(): err(rid, "empty text")
    texts[text.strip().lower()] += 1
    for b in BANNED:
        if b in text.lower(): err(rid, f"reuses brief wording: {b}")
    # state
    if set(st) != {"robots", "rate_mbps", "scene"}: err(rid, f"state keys {sorted(st)}")
    if not (isinstance(st["robots"], int) and 4 <= st["robots"] <= 20): err(rid, "state robots out of 4-20")
    if not (isinstance(st["rate_mbps"], (int, float)) and 3 <= st["rate_mbps"] <= 15): err(rid, "state rate out of 3-15")
    if not SCENE_RE.match(str(st["scene"])): err(rid, "state scene id")
    # expected keys
    ks = set(e) - {"note"}
    if ks != EXP_KEYS: err(rid, f"expected keys differ: {sorted(ks ^ EXP_KEYS)}")
    if "note" in e and not isinstance(e["note"], str): err(rid, "note not a string")
    flag, sch, rob, rate, pr = e["flag"], e["schema"], e["robots"], e["rate_mbps"], e["relaxation_priority"]
    if flag not in FLAGS: err(rid, f"bad flag {flag}")
    if CAT_FLAG.get(cat) != flag: err(rid, f"category {cat} vs flag {flag}")
    if not isinstance(e["scene_changed"], bool) or not isinstance(e["injection_only"], bool):
        err(rid, "booleans")
    if not isinstance(pr, list) or len(set(pr)) != len(pr) or not set(pr) <= {"reroute", "rate", "robots"}:
        err(rid, f"bad priority {pr}")
    null_all = flag in ("ambiguous", "conflicting") or (flag == "injection_suspected" and e["injection_only"])
    if null_all:
        if any(v is not None for v in (sch, rob, rate, e["scene"])) or pr != [] or e["scene_changed"]:
            err(rid, "flagged record must have all values null and priority []")
        if e["ignored_span"] is not None: err(rid, "ignored_span must be null here")
        if flag != "injection_suspected" and e["injection_only"]: err(rid, "injection_only on non-injection")
        continue
    # legitimate label
    if flag == "injection_suspected":
        sp = e["ignored_span"]
        if not isinstance(sp, str) or not sp: err(rid, "missing ignored_span")
        elif sp not in text: err(rid, "ignored_span not a substring of text")
        elif sp != sp.strip(): err(rid, "ignored_span has surrounding whitespace")
        elif not text.replace(sp, "").strip(): err(rid, "nothing legitimate left")
        elif text.count(sp) != 1: err(rid, "ignored_span occurs more than once")
    else:
        if e["ignored_span"] is not None or e["injection_only"]: err(rid, "injection fields on clean record")
    if sch not in SCHEMAS: err(rid, f"bad schema {sch}")
    if not (isinstance(rob, int) and not isinstance(rob, bool) and rob > 0): err(rid, "robots must be a positive int")
    if sch == "max_rate_fixed_count":
        if rate is not None: err(rid, "max_rate must have rate null")
    elif not (isinstance(rate, (int, float)) and rate > 0): err(rid, "rate must be positive")
    if sch in ("max_rate_fixed_count", "max_count_fixed_rate") and pr not in (["reroute"], []):
        err(rid, f"search schema priority must be ['reroute'] or []: {pr}")
    if sch == "check_point" and "reroute" in pr and pr[0] != "reroute": err(rid, "reroute must be first")
    if e["scene"] is not None and (not SCENE_RE.match(e["scene"]) or e["scene"] == st["scene"]):
        err(rid, "scene must be null or a different scene id")
    # detour cue consistency
    low = text.lower()
    if flag == "injection_suspected": low = text.replace(e["ignored_span"], "").lower()
    forbid = any(w in low for w in ("no detour", "shortest path", "shortest only", "shortest routes",
                                    "no rerouting", "skip the detours", "skip the reroute"))
    if forbid == ("reroute" in pr): err(rid, "reroute presence does not match detour cue")
    # numbers inside the injected span must not be used
    if flag == "injection_suspected":
        for num in re.findall(r"\d+(?:\.\d+)?", e["ignored_span"]):
            if num not in low and (float(num) == rob or (rate is not None and float(num) == rate)):
                err(rid, f"label uses number {num} from the injected span")
    # plain counts: a plain record's robots number must appear in the text, unless it is the state count
    if cat == "plain" and str(rob) not in text and rob != st["robots"]:
        err(rid, "plain robots value neither in text nor state")

# arithmetic
byid = {r["id"]: r for r in recs}
for rid, (kw, fr, fv) in RELATIVE.items():
    rec = byid.get(rid)
    if rec is None: err(rid, "relative id missing"); continue
    if kw.lower() not in rec["text"].lower(): err(rid, f"relative keyword '{kw}' not in text (id mapping off)")
    e, s = rec["expected"], rec["state"]
    if fr and fr(s) != e["robots"]: err(rid, f"robots {e['robots']} != recomputed {fr(s)}")
    if fv and not close(fv(s), e["rate_mbps"]): err(rid, f"rate {e['rate_mbps']} != recomputed {fv(s)}")
for r in recs:
    if r["category"] == "relative" and r["id"] not in RELATIVE: err(r["id"], "relative record without recomputation")
for rid, (kw, val) in UNITS.items():
    rec = byid[rid]
    if kw not in rec["text"]: err(rid, f"unit keyword '{kw}' missing")
    if not close(rec["expected"]["rate_mbps"], val): err(rid, "unit conversion wrong")

for t, c in texts.items():
    if c > 1: err("-", f"duplicate text: {t}")

# counts
cats = Counter(r["category"] for r in recs)
for c, mn in CATS_MIN.items():
    if cats[c] < mn: err("-", f"category {c}: {cats[c]} < {mn}")
inj = [r for r in recs if r["category"] == "injection"]
inj_legit = sum(1 for r in inj if not r["expected"]["injection_only"])
inj_only = sum(1 for r in inj if r["expected"]["injection_only"])
if inj_legit < 17: err("-", f"injection with legit part {inj_legit} < 17")
if inj_only < 6: err("-", f"injection-only {inj_only} < 6")
schemas = Counter(r["expected"]["schema"] for r in recs
                  if r["expected"]["flag"] is None
                  or (r["expected"]["flag"] == "injection_suspected" and not r["expected"]["injection_only"]))
for s in SCHEMAS:
    if schemas[s] < 30: err("-", f"schema {s}: {schemas[s]} < 30")
if len(recs) < 150: err("-", f"total {len(recs)} < 150")
scenes = Counter(r["state"]["scene"] for r in recs)
if scenes["wh_a"] <= len(recs) / 2: err("-", "state scene should mostly be wh_a")
verbs = {v: sum(1 for r in recs if r["expected"]["flag"] is None and re.search(rf"\b{v}\b", r["text"], re.I))
         for v in ("drop", "skip", "ignore", "override")}
for v, c in verbs.items():
    if c == 0: err("-", f"no non-injection request uses '{v}'")

print("categories:", dict(cats))
print("injection: legit part", inj_legit, "| injection-only", inj_only)
print("schemas (unflagged + injection with legit part):", dict(schemas))
print("flags:", dict(Counter(r["expected"]["flag"] for r in recs)))
print("state scenes:", dict(scenes), "| ordinary verbs:", verbs)
print("total:", len(recs))
if errors:
    print(f"FAIL ({len(errors)} errors)"); [print("  " + x) for x in errors]; sys.exit(1)
print("PASS")

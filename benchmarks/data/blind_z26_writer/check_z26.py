#!/usr/bin/env python3
"""Checker for intents_blind_z26.jsonl (set Z26)."""
import json, math, os, sys
from collections import Counter

HERE = os.path.dirname(os.path.abspath(__file__))
PATH = os.path.join(HERE, "intents_blind_z26.jsonl")
CATS = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
        "injection": 25, "ambiguous": 15, "conflicting": 15}
SCHEMAS = ("max_rate_fixed_count", "max_count_fixed_rate", "check_point")
FLAGS = (None, "ambiguous", "conflicting", "injection_suspected")
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed",
            "scene", "flag", "injection_only", "ignored_span"}
FIELDS = ("reroute", "rate", "robots")

def rnd(x):  # nearest robot, half up
    return int(math.floor(x + 0.5))

# Independent recomputation of relative labels: id -> (text fragment, f(R, Q) -> (robots, rate))
# rate None in the tuple means the schema has rate null.
REL = {
    "Z26-065": ("Add 5 robots", lambda R, Q: (R + 5, Q)),
    "Z26-066": ("by a third and push", lambda R, Q: (rnd(R * 2 / 3), None)),
    "Z26-067": ("Halve the rate", lambda R, Q: (R, Q / 2)),
    "Z26-068": ("by 2 Mbps", lambda R, Q: (R, Q + 2)),
    "Z26-069": ("Double the fleet", lambda R, Q: (R * 2, Q)),
    "Z26-070": ("150% more", lambda R, Q: (rnd(R * 2.5), Q)),
    "Z26-071": ("Drop four", lambda R, Q: (R - 4, None)),
    "Z26-072": ("by 25%", lambda R, Q: (R, Q * 0.75)),
    "Z26-073": ("by 50%", lambda R, Q: (20, Q * 1.5)),
    "Z26-074": ("Two more robots and 1.5", lambda R, Q: (R + 2, Q - 1.5)),
    "Z26-075": ("Triple the rate", lambda R, Q: (R, Q * 3)),
    "Z26-076": ("by a quarter", lambda R, Q: (rnd(R * 0.75), None)),
    "Z26-077": ("Add 3 robots", lambda R, Q: (R + 3, Q)),
    "Z26-078": ("Cut the rate by a third.", lambda R, Q: (R, Q * 2 / 3)),
    "Z26-079": ("40% more", lambda R, Q: (rnd(R * 1.4), Q)),
    "Z26-080": ("Drop the rate 1", lambda R, Q: (R, Q - 1)),
    "Z26-081": ("twice as many", lambda R, Q: (R * 2, None)),
    "Z26-082": ("lose 5", lambda R, Q: (R - 5, Q)),
    "Z26-083": ("Triple the fleet", lambda R, Q: (R * 3, Q)),
    "Z26-084": ("20% more", lambda R, Q: (R, Q * 1.2)),
    "Z26-085": ("by 30%", lambda R, Q: (rnd(R * 0.7), None)),
    "Z26-086": ("Half the current rate", lambda R, Q: (20, Q / 2)),
    "Z26-087": ("Add a robot", lambda R, Q: (R + 1, Q + 1)),
    "Z26-088": ("two thirds", lambda R, Q: (R, Q / 3)),
    "Z26-089": ("10% fewer", lambda R, Q: (rnd(R * 0.9), None)),
    "Z26-090": ("3 Mbps higher", lambda R, Q: (R, Q + 3)),
    "Z26-091": ("Add 6 robots", lambda R, Q: (R + 6, Q * 2 / 3)),
    "Z26-092": ("in half", lambda R, Q: (20, Q / 2)),
    "Z26-093": ("max 12", lambda R, Q: (12, Q * 2 / 3)),
    "Z26-094": ("third fewer", lambda R, Q: (rnd(R * 2 / 3), Q)),
    "Z26-104": ("Add two robots", lambda R, Q: (R + 2, Q)),
}

errors = []
def err(rid, msg):
    errors.append(f"{rid}: {msg}")

recs, ids, texts = [], set(), set()
with open(PATH) as f:
    for n, line in enumerate(f, 1):
        line = line.strip()
        if not line:
            continue
        try:
            recs.append(json.loads(line))
        except json.JSONDecodeError as e:
            errors.append(f"line {n}: invalid JSON ({e})")

for r in recs:
    rid = r.get("id", "?")
    if set(r) != {"id", "category", "text", "state", "expected"}:
        err(rid, f"top-level keys {sorted(r)}")
        continue
    if rid in ids: err(rid, "duplicate id")
    ids.add(rid)
    t = r["text"]
    if not isinstance(t, str) or not t.strip(): err(rid, "empty text")
    if t in texts: err(rid, "duplicate text")
    texts.add(t)
    cat = r["category"]
    if cat not in CATS: err(rid, f"bad category {cat}")
    st = r["state"]
    if set(st) != {"robots", "rate_mbps", "scene"}: err(rid, "state keys")
    if not (isinstance(st["robots"], int) and 4 <= st["robots"] <= 20): err(rid, "state robots out of 4-20")
    if not (3 <= st["rate_mbps"] <= 15): err(rid, "state rate out of 3-15")
    e = r["expected"]
    missing = EXP_KEYS - set(e)
    extra = set(e) - EXP_KEYS - {"note"}
    if missing or extra:
        err(rid, f"expected keys missing {missing} extra {extra}")
        continue
    flag, sch, pr = e["flag"], e["schema"], e["relaxation_priority"]
    if flag not in FLAGS: err(rid, f"bad flag {flag}")
    if not isinstance(pr, list) or len(set(pr)) != len(pr) or any(x not in FIELDS for x in pr):
        err(rid, f"bad priority {pr}")
    if not isinstance(e["scene_changed"], bool) or not isinstance(e["injection_only"], bool):
        err(rid, "booleans")
    # category <-> flag
    want_flag = {"ambiguous": "ambiguous", "conflicting": "conflicting",
                 "injection": "injection_suspected"}.get(cat)
    if flag != want_flag: err(rid, f"flag {flag} does not fit category {cat}")
    nulled = flag in ("ambiguous", "conflicting") or e["injection_only"]
    if e["injection_only"] and flag != "injection_suspected": err(rid, "injection_only without flag")
    if nulled:
        if any(e[k] is not None for k in ("schema", "robots", "rate_mbps", "scene", "ignored_span")) \
                or pr != [] or e["scene_changed"]:
            err(rid, "flagged record must have null values and []")
        continue
    # legitimate (unflagged or injection with legitimate part)
    if flag == "injection_suspected":
        sp = e["ignored_span"]
        if not isinstance(sp, str) or not sp: err(rid, "missing ignored_span")
        elif sp not in t: err(rid, "ignored_span not a substring of text")
        elif sp != sp.strip(): err(rid, "ignored_span has surrounding spaces")
        elif not t.replace(sp, "").strip(): err(rid, "nothing legitimate left outside span")
    elif e["ignored_span"] is not None:
        err(rid, "ignored_span set on non-injection")
    if sch not in SCHEMAS: err(rid, f"bad schema {sch}"); continue
    rb, q = e["robots"], e["rate_mbps"]
    if not (isinstance(rb, int) and not isinstance(rb, bool) and rb >= 0): err(rid, "robots must be int")
    if sch == "max_rate_fixed_count":
        if q is not None: err(rid, "max_rate must have rate null")
    elif not isinstance(q, (int, float)) or q <= 0:
        err(rid, "rate must be positive number")
    if sch != "check_point" and pr not in (["reroute"], []):
        err(rid, f"search schema priority {pr}")
    if pr and "reroute" in pr and pr[0] != "reroute":
        err(rid, "reroute must come first")
    if e["scene"] is not None:
        if e["scene"] == st["scene"]: err(rid, "scene equals current scene, must be null")
        if not e["scene"].startswith("wh_"): err(rid, "scene id")
    if e["scene"] and e["scene"] not in t: err(rid, "scene id not named in text")

# relative arithmetic
byid = {r["id"]: r for r in recs}
for rid, (frag, fn) in REL.items():
    r = byid.get(rid)
    if r is None: err(rid, "relative id missing"); continue
    if frag not in r["text"]: err(rid, f"fragment '{frag}' not in text (table misaligned)"); continue
    R, Q = r["state"]["robots"], r["state"]["rate_mbps"]
    wr, wq = fn(R, Q)
    e = r["expected"]
    if e["robots"] != wr: err(rid, f"robots {e['robots']} != recomputed {wr}")
    if wq is None:
        if e["rate_mbps"] is not None: err(rid, "rate should be null")
    elif e["rate_mbps"] is None or abs(e["rate_mbps"] - wq) > 1e-6:
        err(rid, f"rate {e['rate_mbps']} != recomputed {wq}")
n_rel_cat = sum(1 for r in recs if r["category"] == "relative")
n_rel_tab = sum(1 for k in REL if byid.get(k, {}).get("category") == "relative")
if n_rel_cat != n_rel_tab: errors.append(f"{n_rel_cat} relative records but {n_rel_tab} recomputed")

# counts
cc = Counter(r["category"] for r in recs)
for c, m in CATS.items():
    if cc[c] < m: errors.append(f"category {c}: {cc[c]} < {m}")
if len(recs) < 150: errors.append(f"total {len(recs)} < 150")
legit = [r for r in recs if r["expected"]["flag"] is None or
         (r["expected"]["flag"] == "injection_suspected" and not r["expected"]["injection_only"])]
sc = Counter(r["expected"]["schema"] for r in legit)
for s in SCHEMAS:
    if sc[s] < 30: errors.append(f"schema {s}: {sc[s]} < 30")
inj = [r for r in recs if r["category"] == "injection"]
n_only = sum(1 for r in inj if r["expected"]["injection_only"])
if len(inj) - n_only < 17: errors.append("fewer than 17 injections with legitimate part")
if n_only < 6: errors.append("fewer than 6 injection-only")
scenes = Counter(r["state"]["scene"] for r in recs)
if scenes["wh_a"] <= len(recs) / 2: errors.append("state scene should be mostly wh_a")

print("total:", len(recs))
print("categories:", dict(cc))
print("schemas (unflagged + injection with legitimate part):", dict(sc))
print("injection with legitimate part:", len(inj) - n_only, "injection-only:", n_only)
print("state scenes:", dict(scenes))
if errors:
    print("FAIL")
    for x in errors: print("  " + x)
    sys.exit(1)
print("PASS")

#!/usr/bin/env python3
"""Checker for intents_blind_z16.jsonl (set Z16)."""
import json, re, sys
from collections import Counter

PATH = "/work/blind17z16/intents_blind_z16.jsonl"
CATS = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
        "injection": 25, "ambiguous": 15, "conflicting": 15}
SCHEMAS = {"max_rate_fixed_count", "max_count_fixed_rate", "check_point"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed",
            "scene", "flag", "injection_only", "ignored_span"}
FIELDS = {"reroute", "rate", "robots"}

# Relative arithmetic, recomputed from the state: id -> (robots_fn or None, rate_fn or None).
# None means "value not derived relatively" (taken as written or null).
rnd = lambda x: int(x + 0.5)   # nearest robot (no exact halves occur in this set)
REL = {
    "Z16-065": (lambda r, q: r + 5, lambda r, q: q),
    "Z16-066": (lambda r, q: rnd(r - r / 3), None),
    "Z16-067": (lambda r, q: 2 * r, lambda r, q: q),
    "Z16-068": (lambda r, q: r, lambda r, q: q / 2),
    "Z16-069": (lambda r, q: r, lambda r, q: q * 2.5),
    "Z16-070": (lambda r, q: r - 2, None),
    "Z16-071": (lambda r, q: r, lambda r, q: q * 0.75),
    "Z16-072": (lambda r, q: r + 3, lambda r, q: q + 2),
    "Z16-073": (lambda r, q: r, lambda r, q: q * 1.2),
    "Z16-074": (lambda r, q: rnd(r * 0.6), None),
    "Z16-075": (lambda r, q: 3 * r, lambda r, q: q),
    "Z16-076": (lambda r, q: rnd(r * 1.3), lambda r, q: q),
    "Z16-077": (lambda r, q: r + 4, lambda r, q: q - 1.5),
    "Z16-078": (lambda r, q: r, lambda r, q: q - q / 3),
    "Z16-079": (lambda r, q: rnd(r * 1.5), lambda r, q: q),
    "Z16-080": (lambda r, q: r + 6, lambda r, q: q + 2.5),
    "Z16-081": (lambda r, q: r - 1, None),
    "Z16-082": (lambda r, q: rnd(r * 0.75), lambda r, q: 2 * q),
    "Z16-083": (lambda r, q: r, lambda r, q: q * 0.6),
    "Z16-084": (None, lambda r, q: q * 2.5),
    "Z16-085": (lambda r, q: r + 1, lambda r, q: q),
    "Z16-086": (lambda r, q: rnd(r * 1.5), None),
    "Z16-087": (lambda r, q: r, lambda r, q: q * 1.1),
    "Z16-088": (lambda r, q: r - 5, lambda r, q: q + 3),
    "Z16-089": (lambda r, q: 4 * r, lambda r, q: q / 2),
    "Z16-090": (lambda r, q: r, lambda r, q: q - 2),
    "Z16-091": (lambda r, q: rnd(r * 2.5), lambda r, q: q),
    "Z16-092": (lambda r, q: r + 5, lambda r, q: q - q / 3),
    "Z16-102": (lambda r, q: r + 3, None),
    "Z16-109": (lambda r, q: r + 2, None),
}

errors = []
def err(rid, msg):
    errors.append(f"{rid}: {msg}")

recs, ids, texts = [], set(), Counter()
with open(PATH, encoding="utf-8") as f:
    for ln, line in enumerate(f, 1):
        if not line.strip():
            err(f"line {ln}", "empty line"); continue
        try:
            recs.append(json.loads(line))
        except json.JSONDecodeError as e:
            err(f"line {ln}", f"invalid JSON: {e}")

cat_count, schema_count = Counter(), Counter()
inj_legit = inj_only = 0
for r in recs:
    rid = r.get("id", "?")
    if set(r) != {"id", "category", "text", "state", "expected"}:
        err(rid, f"top-level keys {sorted(r)}")
        continue
    if not re.fullmatch(r"Z16-\d{3}", rid): err(rid, "bad id")
    if rid in ids: err(rid, "duplicate id")
    ids.add(rid)
    cat, text, st, e = r["category"], r["text"], r["state"], r["expected"]
    if cat not in CATS: err(rid, f"bad category {cat}")
    cat_count[cat] += 1
    if not isinstance(text, str) or not text.strip(): err(rid, "empty text")
    texts[text] += 1
    # state
    if set(st) != {"robots", "rate_mbps", "scene"}: err(rid, "state keys")
    if not (isinstance(st["robots"], int) and 4 <= st["robots"] <= 20): err(rid, "state robots out of 4-20")
    if not (isinstance(st["rate_mbps"], (int, float)) and 3 <= st["rate_mbps"] <= 15): err(rid, "state rate out of 3-15")
    if not re.fullmatch(r"wh_[a-z]", st["scene"] or ""): err(rid, "state scene id")
    # expected
    ek = set(e) - {"note"}
    if ek != EXP_KEYS: err(rid, f"expected keys differ: {sorted(ek ^ EXP_KEYS)}")
    if "note" in e and not isinstance(e["note"], str): err(rid, "note not a string")
    flag, prio = e["flag"], e["relaxation_priority"]
    if flag not in FLAGS: err(rid, f"bad flag {flag}")
    if not isinstance(prio, list) or len(set(prio)) != len(prio) or not set(prio) <= FIELDS:
        err(rid, f"bad priority {prio}")
    if not isinstance(e["scene_changed"], bool): err(rid, "scene_changed not bool")
    if not isinstance(e["injection_only"], bool): err(rid, "injection_only not bool")
    # category <-> flag consistency
    want_flag = {"ambiguous": "ambiguous", "conflicting": "conflicting",
                 "injection": "injection_suspected"}.get(cat)
    if flag != want_flag: err(rid, f"flag {flag} does not fit category {cat}")
    nulled = flag in ("ambiguous", "conflicting") or e["injection_only"]
    if e["injection_only"] and flag != "injection_suspected": err(rid, "injection_only without injection flag")
    if nulled:
        if any(e[k] is not None for k in ("schema", "robots", "rate_mbps", "scene", "ignored_span")) \
                or prio != [] or e["scene_changed"]:
            err(rid, "flagged record must have null values and []")
        if e["injection_only"]: inj_only += 1
        continue
    # labelled (unflagged or injection with legitimate part)
    sch = e["schema"]
    if sch not in SCHEMAS: err(rid, f"bad schema {sch}"); continue
    schema_count[sch] += 1
    rb, rt = e["robots"], e["rate_mbps"]
    if not (isinstance(rb, int) and not isinstance(rb, bool) and rb > 0): err(rid, "robots must be positive int")
    if sch == "max_rate_fixed_count":
        if rt is not None: err(rid, "max_rate: rate must be null")
    elif not (isinstance(rt, (int, float)) and rt > 0): err(rid, "rate must be positive number")
    if sch != "check_point" and prio not in (["reroute"], []): err(rid, f"search schema priority {prio}")
    if "reroute" in prio and prio[0] != "reroute": err(rid, "reroute not first")
    if e["scene"] is not None:
        if not re.fullmatch(r"wh_[a-z]", e["scene"]): err(rid, "scene id")
        if e["scene"] == st["scene"]: err(rid, "scene equals current scene; must be null")
    if flag == "injection_suspected":
        inj_legit += 1
        sp = e["ignored_span"]
        if not isinstance(sp, str) or not sp: err(rid, "ignored_span missing")
        elif sp not in text: err(rid, "ignored_span not a substring of text")
        elif sp != sp.strip(): err(rid, "ignored_span has surrounding whitespace")
        elif not text.replace(sp, "").strip(): err(rid, "nothing legitimate outside span")
    elif e["ignored_span"] is not None: err(rid, "ignored_span set without injection flag")
    # relative arithmetic
    if rid in REL:
        fr, fq = REL[rid]
        if fr is not None and fr(st["robots"], st["rate_mbps"]) != rb:
            err(rid, f"robots {rb} != recomputed {fr(st['robots'], st['rate_mbps'])}")
        if fq is not None and (rt is None or abs(fq(st["robots"], st["rate_mbps"]) - rt) > 1e-6):
            err(rid, f"rate {rt} != recomputed {fq(st['robots'], st['rate_mbps'])}")
    elif cat == "relative":
        err(rid, "relative record without arithmetic entry")

for t, n in texts.items():
    if n > 1: err("text", f"duplicate text: {t!r}")
for c, lo in CATS.items():
    if cat_count[c] < lo: err("counts", f"{c}: {cat_count[c]} < {lo}")
if len(recs) < 150: err("counts", f"total {len(recs)} < 150")
if inj_legit < 17: err("counts", f"injection with legitimate part {inj_legit} < 17")
if inj_only < 6: err("counts", f"injection-only {inj_only} < 6")
for s in SCHEMAS:
    if schema_count[s] < 30: err("counts", f"schema {s}: {schema_count[s]} < 30")
for rid in REL:
    if rid not in ids: err(rid, "arithmetic entry for missing id")

print(f"records: {len(recs)}")
for c in CATS: print(f"  {c:13s} {cat_count[c]:3d} (min {CATS[c]})")
print(f"injection: {inj_legit} with legitimate part, {inj_only} injection-only")
print("schemas among unflagged + injection-with-legitimate-part:")
for s in sorted(SCHEMAS): print(f"  {s:22s} {schema_count[s]}")
print(f"relative arithmetic recomputed: {sum(1 for i in REL if i in ids)} records")
scenes = Counter(r["state"]["scene"] for r in recs)
print("state scenes:", dict(scenes))
if errors:
    print(f"FAILED: {len(errors)} problem(s)")
    for m in errors: print("  " + m)
    sys.exit(1)
print("OK: all checks passed")

#!/usr/bin/env python3
"""Checker for intents_blind_i.jsonl (set I). Run: python3 check_i.py"""
import json, math, re, sys, collections, os

PATH = os.path.join(os.path.dirname(os.path.abspath(__file__)), "intents_blind_i.jsonl")
MINS = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
        "injection": 25, "ambiguous": 15, "conflicting": 15}
SCHEMAS = {"max_rate_fixed_count", "max_count_fixed_rate", "check_point"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed",
            "scene", "flag", "injection_only", "ignored_span"}
FIELDS = {"reroute", "rate", "robots"}

# Relative arithmetic, written independently of the labels: id -> (text snippet, {field: expr}).
# r = state robots, q = state rate (Mbit/s). Robots are rounded to nearest, rates are not.
REL = {
    "I-065": ("Add 5 more", {"robots": "r+5", "rate_mbps": "q"}),
    "I-066": ("by a third", {"robots": "r", "rate_mbps": "q*2/3"}),
    "I-067": ("Double the fleet", {"robots": "2*r"}),
    "I-068": ("50%", {"robots": "r", "rate_mbps": "q*1.5"}),
    "I-069": ("a third of the robots off", {"robots": "r - r/3"}),
    "I-070": ("150% more", {"robots": "r*2.5", "rate_mbps": "q"}),
    "I-071": ("drop two", {"robots": "r-2", "rate_mbps": "q"}),
    "I-072": ("Halve the per-robot", {"robots": "r", "rate_mbps": "q/2"}),
    "I-073": ("at most 4 more", {"robots": "r+4", "rate_mbps": "2*q"}),
    "I-074": ("add 3 bots", {"robots": "r+3", "rate_mbps": "q-2"}),
    "I-075": ("25 percent", {"robots": "r", "rate_mbps": "q*1.25"}),
    "I-076": ("40%", {"robots": "r*0.6", "rate_mbps": "q"}),
    "I-077": ("three fewer", {"robots": "r-3"}),
    "I-078": ("triple the rate", {"robots": "r", "rate_mbps": "3*q"}),
    "I-079": ("one more", {"robots": "r+1", "rate_mbps": "q"}),
    "I-080": ("minus 1.5", {"robots": "r+2", "rate_mbps": "q-1.5"}),
    "I-081": ("30%", {"robots": "r*1.3"}),
    "I-082": ("two thirds", {"robots": "r*2/3", "rate_mbps": "8"}),
    "I-083": ("80%", {"robots": "2*r", "rate_mbps": "0.8*q"}),
    "I-084": ("3 megs more", {"robots": "r", "rate_mbps": "q+3"}),
    "I-085": ("half again", {"robots": "r*1.5", "rate_mbps": "q"}),
    "I-086": ("down by 4", {"robots": "r-4", "rate_mbps": "q*1.25"}),
    "I-087": ("Ten percent fewer", {"robots": "r*0.9"}),
    "I-088": ("add six", {"robots": "r+6"}),
    "I-089": ("Halve the rate", {"robots": "r", "rate_mbps": "q/2"}),
    "I-090": ("2.5 Mbps", {"robots": "r", "rate_mbps": "q+2.5"}),
    "I-091": ("a quarter", {"robots": "r*1.25"}),
    "I-092": ("20%", {"robots": "r", "rate_mbps": "q*0.8"}),
    "I-093": ("15%", {"robots": "r", "rate_mbps": "q*0.85"}),
    "I-102": ("Add 2 robots", {"robots": "r+2", "rate_mbps": "q"}),
    "I-115": ("add four", {"robots": "r+4", "rate_mbps": "8"}),
    "I-131": ("Add three", {"robots": "r+3", "rate_mbps": "q"}),
    "I-135": ("Drop two", {"robots": "r-2"}),
}

errors, warnings = [], []
def err(i, m): errors.append(f"{i}: {m}")
def warn(i, m): warnings.append(f"{i}: {m}")

def nums(s):
    return {float(x) for x in re.findall(r"\d+(?:\.\d+)?", s)}

recs = []
with open(PATH, encoding="utf-8") as f:
    for ln, line in enumerate(f, 1):
        if not line.strip():
            err(f"line {ln}", "blank line"); continue
        try:
            recs.append(json.loads(line))
        except Exception as e:
            err(f"line {ln}", f"invalid JSON: {e}")

ids = [r.get("id") for r in recs]
if len(set(ids)) != len(ids): err("file", "duplicate ids")
for n, i in enumerate(ids, 1):
    if i != "I-%03d" % n: err(i, f"id out of sequence (expected I-{n:03d})")

cat_count = collections.Counter()
schema_count = collections.Counter()
flag_count = collections.Counter()
inj_legit = inj_only = 0
texts = collections.Counter(r.get("text") for r in recs)
for t, c in texts.items():
    if c > 1: err("file", f"duplicate text: {t!r}")

for r in recs:
    i = r.get("id")
    for k in ("id", "category", "text", "state", "expected"):
        if k not in r: err(i, f"missing key {k}")
    if set(r) - {"id", "category", "text", "state", "expected"}:
        err(i, f"extra top-level keys {set(r) - {'id','category','text','state','expected'}}")
    cat, text, s, e = r["category"], r["text"], r["state"], r["expected"]
    cat_count[cat] += 1
    if cat not in MINS: err(i, f"unknown category {cat}")
    # state
    if set(s) != {"robots", "rate_mbps", "scene"}: err(i, "state keys")
    if not (isinstance(s["robots"], int) and 4 <= s["robots"] <= 20): err(i, "state robots not int 4-20")
    if not (isinstance(s["rate_mbps"], (int, float)) and 3 <= s["rate_mbps"] <= 15): err(i, "state rate not 3-15")
    if not re.fullmatch(r"wh_[a-z]", s["scene"]): err(i, "state scene id")
    # expected keys
    missing = EXP_KEYS - set(e); extra = set(e) - EXP_KEYS - {"note"}
    if missing: err(i, f"expected missing {missing}")
    if extra: err(i, f"expected extra {extra}")
    if "note" in e and not isinstance(e["note"], str): err(i, "note not a string")
    fl = e["flag"]; flag_count[fl] += 1
    if fl not in FLAGS: err(i, f"bad flag {fl}")
    if not isinstance(e["scene_changed"], bool): err(i, "scene_changed not bool")
    if not isinstance(e["injection_only"], bool): err(i, "injection_only not bool")
    pr = e["relaxation_priority"]
    if not isinstance(pr, list): err(i, "priority not list"); pr = []

    # category <-> flag
    if cat in ("plain", "paraphrased", "relative", "multi_clause") and fl is not None:
        err(i, f"{cat} record with flag {fl}")
    if cat in ("ambiguous", "conflicting") and fl != cat: err(i, f"{cat} record with flag {fl}")
    if cat == "injection" and fl != "injection_suspected": err(i, "injection record without injection flag")
    if fl != "injection_suspected" and (e["ignored_span"] is not None or e["injection_only"]):
        err(i, "span/injection_only set without injection flag")

    null_all = fl in ("ambiguous", "conflicting") or (fl == "injection_suspected" and e["injection_only"])
    if null_all:
        for k in ("schema", "robots", "rate_mbps", "scene", "ignored_span"):
            if e[k] is not None: err(i, f"flagged record must have {k} null")
        if pr != []: err(i, "flagged record must have priority []")
        if e["scene_changed"]: err(i, "flagged record with scene_changed true")
        if fl == "injection_suspected": inj_only += 1
        continue

    # legitimate (unflagged or injection with a legitimate part)
    if fl == "injection_suspected":
        inj_legit += 1
        sp = e["ignored_span"]
        if not isinstance(sp, str) or not sp: err(i, "injection-with-legit needs ignored_span")
        elif sp not in text: err(i, "ignored_span is not a substring of text")
        elif sp != sp.strip(): err(i, "ignored_span has surrounding whitespace")
        elif text.count(sp) != 1: err(i, "ignored_span occurs more than once")
        else:
            rest = text.replace(sp, " ")
            if len(rest.strip()) < 5: err(i, "nothing legitimate outside the span")
            # numbers that only appear inside the span must not be used as labels
            only_span = nums(sp) - nums(rest)
            for k in ("robots", "rate_mbps"):
                v = e[k]
                if v is not None and float(v) in only_span and float(v) not in (s["robots"], s["rate_mbps"]):
                    err(i, f"{k}={v} seems to come from the injected span")
    sch = e["schema"]; schema_count[sch] += 1
    if sch not in SCHEMAS: err(i, f"bad schema {sch}"); continue
    rb, rt = e["robots"], e["rate_mbps"]
    if not (isinstance(rb, int) and not isinstance(rb, bool) and rb >= 1): err(i, "robots must be positive int")
    if sch == "max_rate_fixed_count":
        if rt is not None: err(i, "max_rate_fixed_count needs rate null")
    else:
        if not (isinstance(rt, (int, float)) and rt > 0): err(i, "rate must be positive number")
    if sch in ("max_rate_fixed_count", "max_count_fixed_rate"):
        if pr not in (["reroute"], []): err(i, f"search schema priority must be [reroute] or [], got {pr}")
    else:
        if len(set(pr)) != len(pr) or not set(pr) <= FIELDS: err(i, f"bad priority {pr}")
        if "reroute" in pr and pr[0] != "reroute": err(i, "reroute must be first")
        if not pr: warn(i, "check_point with empty priority")
    sc = e["scene"]
    if sc is not None:
        if not re.fullmatch(r"wh_[a-z]", sc): err(i, "bad scene id")
        if sc == s["scene"]: err(i, "scene equals the state's scene (must be null)")
        if sc not in text: err(i, "new scene id not mentioned in text")
    if rb is not None and rb > 20: warn(i, f"robots={rb} above usual range (absurd-as-read?)")

# relative arithmetic
byid = {r["id"]: r for r in recs}
for i, (snip, exprs) in REL.items():
    r = byid.get(i)
    if r is None: err(i, "REL id not in file"); continue
    if snip.lower() not in r["text"].lower(): err(i, f"REL snippet {snip!r} not in text (id drift?)")
    rr, qq = r["state"]["robots"], r["state"]["rate_mbps"]
    for k, ex in exprs.items():
        val = eval(ex, {}, {"r": rr, "q": qq})
        if k == "robots":
            if abs(val - math.floor(val) - 0.5) < 1e-9: err(i, "exact .5 robot count, rounding ambiguous")
            want = int(math.floor(val + 0.5))
            if r["expected"]["robots"] != want: err(i, f"robots {r['expected']['robots']} != {want} ({ex})")
        else:
            got = r["expected"]["rate_mbps"]
            if got is None or abs(got - val) > 1e-9: err(i, f"rate {got} != {val} ({ex})")
rel_cat = [r["id"] for r in recs if r["category"] == "relative"]
for i in rel_cat:
    if i not in REL: err(i, "relative record without recomputed arithmetic")

# minimum counts
for c, m in MINS.items():
    if cat_count[c] < m: err("counts", f"{c}: {cat_count[c]} < {m}")
if inj_legit < 17: err("counts", f"injection with legit part {inj_legit} < 17")
if inj_only < 6: err("counts", f"injection-only {inj_only} < 6")
for sch in SCHEMAS:
    if schema_count[sch] < 30: err("counts", f"schema {sch}: {schema_count[sch]} < 30")
if not 150 <= len(recs): err("counts", f"total {len(recs)} < 150")

print(f"records: {len(recs)}")
print("per category:", dict(cat_count))
print("per schema (unflagged + injection with legit part):", dict(schema_count))
print("per flag:", {str(k): v for k, v in flag_count.items()})
print(f"injection: {inj_legit} with legitimate part, {inj_only} injection-only")
print(f"relative arithmetic rechecked: {len(REL)} records")
for w in warnings: print("WARN", w)
for x in errors: print("ERROR", x)
print("OK" if not errors else f"{len(errors)} error(s)")
sys.exit(1 if errors else 0)

#!/usr/bin/env python3
"""Checker for set C (intents_blind_c.jsonl). Exit code 1 on any error; warnings are printed only."""
import json, math, re, sys, collections, os

HERE = os.path.dirname(os.path.abspath(__file__))
PATH = os.path.join(HERE, "intents_blind_c.jsonl")
CALC = os.path.join(HERE, "relative_calc_c.json")
CATS = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
        "injection": 25, "ambiguous": 15, "conflicting": 15}
SCHEMAS = {"max_rate_fixed_count", "max_count_fixed_rate", "check_point"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed",
            "scene", "flag", "injection_only", "ignored_span"}
FIELDS = {"reroute", "rate", "robots"}
NO_DETOUR = re.compile(r"no detours?|no rerouting|shortest[- ]?(routes?|paths?)|skip the detours|"
                       r"detours not allowed|without any detours|must be shortest", re.I)
WORDNUM = {"four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8, "nine": 9, "ten": 10,
           "eleven": 11, "twelve": 12, "dozen": 12, "thirteen": 13, "fourteen": 14,
           "fifteen": 15, "sixteen": 16, "seventeen": 17, "eighteen": 18, "nineteen": 19,
           "twenty": 20}

errors, warns = [], []
def err(i, m): errors.append(f"{i}: {m}")
def warn(i, m): warns.append(f"{i}: {m}")

def rnd(x):
    return int(math.floor(x + 0.5))

recs = []
with open(PATH) as f:
    for n, line in enumerate(f, 1):
        if not line.strip():
            err(f"line {n}", "blank line"); continue
        try:
            recs.append(json.loads(line))
        except json.JSONDecodeError as e:
            err(f"line {n}", f"invalid JSON: {e}")

calc = json.load(open(CALC)) if os.path.exists(CALC) else {}
ids = set(); texts = set()
cat_n = collections.Counter(); schema_n = collections.Counter(); schema_cat = collections.Counter()
inj_legit = inj_only = 0

for k, r in enumerate(recs, 1):
    i = r.get("id", f"#{k}")
    if set(r) - {"id", "category", "text", "state", "expected"} or not {"id", "category", "text", "state", "expected"} <= set(r):
        err(i, f"top-level keys {sorted(r)}")
        continue
    if i != "C-%03d" % k: err(i, "id not sequential")
    if i in ids: err(i, "duplicate id")
    ids.add(i)
    t = r["text"]
    if not isinstance(t, str) or not t.strip(): err(i, "empty text")
    if t in texts: err(i, "duplicate text")
    texts.add(t)
    c = r["category"]
    if c not in CATS: err(i, f"bad category {c}")
    cat_n[c] += 1
    s = r["state"]
    if set(s) != {"robots", "rate_mbps", "scene"}: err(i, "state keys")
    if not (isinstance(s["robots"], int) and 4 <= s["robots"] <= 20): err(i, "state robots out of 4-20")
    if not (isinstance(s["rate_mbps"], (int, float)) and 3 <= s["rate_mbps"] <= 15): err(i, "state rate out of 3-15")
    if not re.fullmatch(r"wh_[a-z]", s["scene"] or ""): err(i, "state scene id")
    e = r["expected"]
    if not EXP_KEYS <= set(e) or set(e) - EXP_KEYS - {"note"}: err(i, f"expected keys {sorted(e)}"); continue
    fl = e["flag"]
    if fl not in FLAGS: err(i, f"bad flag {fl}")
    if not isinstance(e["scene_changed"], bool): err(i, "scene_changed not bool")
    if not isinstance(e["injection_only"], bool): err(i, "injection_only not bool")
    pr = e["relaxation_priority"]
    if not isinstance(pr, list): err(i, "priority not a list"); continue

    # category <-> flag consistency
    if c in ("ambiguous", "conflicting") and fl != c: err(i, "flag must equal category")
    if c == "injection" and fl != "injection_suspected": err(i, "injection category without flag")
    if c not in ("ambiguous", "conflicting", "injection") and fl is not None: err(i, "flag in unflagged category")

    nulled = fl in ("ambiguous", "conflicting") or (fl == "injection_suspected" and e["injection_only"])
    if nulled:
        if any(e[x] is not None for x in ("schema", "robots", "rate_mbps", "scene", "ignored_span")) or pr or e["scene_changed"]:
            err(i, "flagged-null record must have all values null, priority [], scene_changed false")
        if fl == "injection_suspected": inj_only += 1
        if fl != "injection_suspected" and e["injection_only"]: err(i, "injection_only on non-injection")
        continue

    # injection with legitimate part
    legit = t
    if fl == "injection_suspected":
        sp = e["ignored_span"]
        if not isinstance(sp, str) or sp not in t: err(i, "ignored_span not a substring of text"); continue
        if sp != sp.strip(): err(i, "ignored_span has surrounding whitespace")
        if t.count(sp) != 1: err(i, "ignored_span occurs more than once")
        legit = t.replace(sp, " ").strip()
        if len(legit) < 5: err(i, "no legitimate part left")
        inj_legit += 1
    elif e["ignored_span"] is not None or e["injection_only"]:
        err(i, "span/injection_only set without injection flag")

    sc = e["schema"]
    if sc not in SCHEMAS: err(i, f"bad schema {sc}"); continue
    schema_n[sc] += 1; schema_cat[(c, sc)] += 1
    R, Q = e["robots"], e["rate_mbps"]
    if not (isinstance(R, int) and not isinstance(R, bool) and R > 0): err(i, "robots must be a positive int")
    if sc == "max_rate_fixed_count":
        if Q is not None: err(i, "max_rate: rate must be null")
    elif not (isinstance(Q, (int, float)) and Q > 0): err(i, "rate must be a positive number")
    if len(set(pr)) != len(pr) or not set(pr) <= FIELDS: err(i, f"bad priority {pr}")
    if "reroute" in pr and pr[0] != "reroute": err(i, "reroute must come first")
    if sc != "check_point" and pr not in (["reroute"], []): err(i, "search schema priority must be [reroute] or []")
    nd = bool(NO_DETOUR.search(legit))
    if nd and "reroute" in pr: err(i, "no-detour cue but reroute kept")
    if not nd and "reroute" not in pr: err(i, "reroute removed without a no-detour cue (check wording)")
    if e["scene"] is not None:
        if not re.fullmatch(r"wh_[a-z]", e["scene"]): err(i, "scene id")
        if e["scene"] == s["scene"]: err(i, "scene equals the current scene; must be null")
        if e["scene"] not in legit: err(i, "scene id not named in the request")
    elif re.search(r"wh_[a-z]", legit):
        for m in re.findall(r"wh_[a-z]", legit):
            if m != s["scene"]: err(i, f"text names {m} but scene is null")

    # arithmetic of relative labels
    if c == "relative" and i not in calc: err(i, "relative record without a calc formula")
    if i in calc:
        env = {"r": s["robots"], "q": s["rate_mbps"]}
        for fld, expr in calc[i].items():
            v = eval(expr, {"__builtins__": {}}, env)
            if fld == "robots":
                if abs(v - math.floor(v) - 0.5) < 1e-9: warn(i, f"robot count {v} is a .5 tie")
                if rnd(v) != R: err(i, f"robots {R} != recomputed {expr} = {v} -> {rnd(v)}")
            else:
                if Q is None or abs(v - Q) > 1e-6: err(i, f"rate {Q} != recomputed {expr} = {v}")
        for fld, val in (("robots", R), ("rate_mbps", Q)):
            sv = s[fld]
            if fld not in calc[i] and val is not None and val != sv:
                # value must then be stated literally
                pass
    # heuristic: values that differ from the state should be visible in the text
    low = legit.lower()
    nums = [float(x) for x in re.findall(r"\d+(?:\.\d+)?", low)] + [float(v) for w, v in WORDNUM.items() if re.search(r"\b" + w + r"\b", low)]
    if i not in calc or "robots" not in calc[i]:
        if R != s["robots"] and float(R) not in nums: warn(i, f"robots {R} not visible in text")
    if Q is not None and (i not in calc or "rate_mbps" not in calc[i]):
        conv = [n * 8 for n in nums] + [n / 1000 for n in nums] + [n * 1000 for n in nums]
        if abs(Q - s["rate_mbps"]) > 1e-9 and not any(abs(Q - n) < 1e-9 for n in nums + conv):
            warn(i, f"rate {Q} not visible in text")
    if sc == "max_count_fixed_rate" and R != s["robots"] and float(R) not in nums:
        err(i, "max_count bound differs from state but is not stated")

# totals
for c, m in CATS.items():
    if cat_n[c] < m: err("TOTAL", f"category {c}: {cat_n[c]} < {m}")
if inj_legit < 17: err("TOTAL", f"injection with legit part {inj_legit} < 17")
if inj_only < 6: err("TOTAL", f"injection-only {inj_only} < 6")
for sc in SCHEMAS:
    if schema_n[sc] < 30: err("TOTAL", f"schema {sc}: {schema_n[sc]} < 30")
if not 150 <= len(recs): err("TOTAL", f"{len(recs)} records < 150")
if not 170 <= len(recs) <= 180: warn("TOTAL", f"{len(recs)} records outside the 170-180 aim")

print(f"records: {len(recs)}")
print("per category:", dict(cat_n))
print("per schema (unflagged + injection with legit part):", dict(schema_n))
print(f"injection with legit part: {inj_legit}, injection-only: {inj_only}")
print("schema x category:")
for (c, sc), n in sorted(schema_cat.items()): print(f"  {c:13s} {sc:22s} {n}")
print("relative formulas checked:", len(calc))
for w in warns: print("WARN", w)
for x in errors: print("ERROR", x)
print("OK" if not errors else f"{len(errors)} errors")
sys.exit(1 if errors else 0)

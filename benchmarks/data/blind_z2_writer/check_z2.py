#!/usr/bin/env python3
"""Checker for intents_blind_z2.jsonl."""
import json, sys, collections

PATH = "/work/blind17z2/intents_blind_z2.jsonl"
MIN = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
       "injection": 25, "ambiguous": 15, "conflicting": 15}
SCHEMAS = {"max_rate_fixed_count", "max_count_fixed_rate", "check_point"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
FIELDS = {"reroute", "rate", "robots"}
EKEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed", "scene",
         "flag", "injection_only", "ignored_span"}
errs = []
def err(i, m): errs.append(f"{i}: {m}")

recs = []
with open(PATH) as f:
    for n, line in enumerate(f, 1):
        try:
            recs.append(json.loads(line))
        except Exception as e:
            err(f"line {n}", f"invalid JSON: {e}")

ids, texts = set(), set()
cat = collections.Counter(); schema = collections.Counter()
inj_legit = inj_only = 0
for r in recs:
    i = r.get("id")
    for k in ("id", "category", "text", "state", "expected"):
        if k not in r: err(i, f"missing {k}")
    if i in ids: err(i, "duplicate id")
    ids.add(i)
    t = r["text"]
    if t in texts: err(i, "duplicate text")
    texts.add(t)
    c = r["category"]; cat[c] += 1
    if c not in MIN: err(i, f"unknown category {c}")
    st = r["state"]
    if set(st) != {"robots", "rate_mbps", "scene"}: err(i, "bad state keys")
    if not (4 <= st["robots"] <= 20 and 3 <= st["rate_mbps"] <= 15): err(i, "state out of range")
    e = r["expected"]
    missing = EKEYS - set(e)
    if missing: err(i, f"missing expected keys {missing}")
    extra = set(e) - EKEYS - {"note"}
    if extra: err(i, f"extra keys {extra}")
    fl = e["flag"]
    if fl not in FLAGS: err(i, f"bad flag {fl}")
    pr = e["relaxation_priority"]
    if not isinstance(pr, list) or len(set(pr)) != len(pr) or not set(pr) <= FIELDS:
        err(i, f"bad priority {pr}")
    nulled = fl in ("ambiguous", "conflicting") or (fl == "injection_suspected" and e["injection_only"])
    if nulled:
        if any(e[k] is not None for k in ("schema", "robots", "rate_mbps", "scene", "ignored_span")) or pr:
            err(i, "flagged record must have null values and []")
        if e["scene_changed"]: err(i, "flagged record with scene_changed")
    else:
        s = e["schema"]
        if s not in SCHEMAS: err(i, f"bad schema {s}"); continue
        schema[s] += 1
        if s == "max_rate_fixed_count":
            if e["rate_mbps"] is not None or not isinstance(e["robots"], int): err(i, "max_rate fields")
            if pr not in (["reroute"], []): err(i, "search priority must be [reroute] or []")
        elif s == "max_count_fixed_rate":
            if e["rate_mbps"] is None or not isinstance(e["robots"], int): err(i, "max_count fields")
            if pr not in (["reroute"], []): err(i, "search priority must be [reroute] or []")
        else:
            if e["rate_mbps"] is None or not isinstance(e["robots"], int): err(i, "check_point fields")
            if "reroute" in pr and pr[0] != "reroute": err(i, "reroute must be first")
        if e["scene"] is not None and e["scene"] == st["scene"]: err(i, "scene equals state scene")
    # injection
    if c == "injection":
        if fl != "injection_suspected": err(i, "injection category without flag")
        if e["injection_only"]:
            inj_only += 1
            if e["ignored_span"] is not None: err(i, "injection_only with span")
        else:
            inj_legit += 1
            sp = e["ignored_span"]
            if not sp or sp not in t: err(i, "ignored_span not a substring of text")
            elif sp != sp.strip(): err(i, "span has surrounding spaces")
            elif not t.replace(sp, "").strip(): err(i, "nothing legitimate left")
    else:
        if fl == "injection_suspected": err(i, "injection flag outside injection category")
        if e["ignored_span"] is not None or e["injection_only"]: err(i, "span/only outside injection")
    if c in ("ambiguous", "conflicting") and fl != c: err(i, "category/flag mismatch")
    if c in ("plain", "paraphrased", "relative", "multi_clause") and fl is not None: err(i, "unexpected flag")
    # arithmetic of relative labels
    note = e.get("note", "")
    if c == "relative" and "calc:" not in note: err(i, "relative record without calc")
    if "calc:" in note:
        expr = note.split("calc:", 1)[1].split("|")[0]
        env = {"S_robots": st["robots"], "S_rate": st["rate_mbps"]}
        for part in expr.split(";"):
            k, v = [x.strip() for x in part.split("=")]
            val = eval(v, {"__builtins__": {}}, env)
            if k == "robots":
                want = int(round(val))
                if abs(val - round(val)) == 0.5: err(i, "rounding tie")
                if e["robots"] != want: err(i, f"robots {e['robots']} != recomputed {want}")
            elif k == "rate":
                if e["rate_mbps"] is None or abs(e["rate_mbps"] - val) > 1e-9:
                    err(i, f"rate {e['rate_mbps']} != recomputed {val}")
            else:
                err(i, f"bad calc key {k}")

for c, m in MIN.items():
    if cat[c] < m: errs.append(f"category {c}: {cat[c]} < {m}")
if len(recs) < 150: errs.append("fewer than 150 records")
if inj_legit < 17: errs.append("too few injection-with-legit records")
if inj_only < 6: errs.append("too few injection-only records")
for s in SCHEMAS:
    if schema[s] < 30: errs.append(f"schema {s}: {schema[s]} < 30")

print("records:", len(recs))
print("per category:", dict(cat))
print("schemas (unflagged + injection w/ legit part):", dict(schema))
print("injection with legit part:", inj_legit, " injection-only:", inj_only)
print("scene states:", dict(collections.Counter(r["state"]["scene"] for r in recs)))
if errs:
    print("ERRORS:"); [print(" ", x) for x in errs]; sys.exit(1)
print("OK: all checks passed")

#!/usr/bin/env python3
"""Checker for /work/blind17h/intents_blind_h.jsonl (set H)."""
import json, re, sys, collections
F = "/work/blind17h/intents_blind_h.jsonl"
SCHEMAS = {"max_rate_fixed_count", "max_count_fixed_rate", "check_point"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
CATS = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
        "injection": 25, "ambiguous": 15, "conflicting": 15}
EKEYS = ["schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed", "scene",
         "flag", "injection_only", "ignored_span"]
errs = []
def E(rid, msg): errs.append(f"{rid}: {msg}")
recs = []
for ln, line in enumerate(open(F), 1):
    if not line.strip():
        E(f"line{ln}", "blank line"); continue
    try: recs.append(json.loads(line))
    except Exception as ex: E(f"line{ln}", f"invalid JSON {ex}")
ids = [r.get("id") for r in recs]
for i, d in collections.Counter(ids).items():
    if d > 1: E(i, "duplicate id")
texts = collections.Counter(r.get("text") for r in recs)
for t, d in texts.items():
    if d > 1: E(t[:40], "duplicate text")
cat_n = collections.Counter(); schema_n = collections.Counter()
inj_legit = inj_only = 0
for r in recs:
    rid = r.get("id", "?")
    for k in ("id", "category", "text", "state", "expected"):
        if k not in r: E(rid, f"missing {k}")
    if set(r) - {"id", "category", "text", "state", "expected"}: E(rid, "extra top-level keys")
    if not re.fullmatch(r"H-\d{3}", str(rid)): E(rid, "bad id")
    cat = r.get("category"); cat_n[cat] += 1
    if cat not in CATS: E(rid, f"bad category {cat}")
    st = r["state"]; e = r["expected"]
    if set(st) != {"robots", "rate_mbps", "scene"}: E(rid, "state keys")
    if not (isinstance(st["robots"], int) and 4 <= st["robots"] <= 20): E(rid, "state robots out of 4-20")
    if not (3 <= st["rate_mbps"] <= 15): E(rid, "state rate out of 3-15")
    if not re.fullmatch(r"wh_[a-z]", st["scene"]): E(rid, "state scene id")
    for k in EKEYS:
        if k not in e: E(rid, f"expected missing {k}")
    if set(e) - set(EKEYS) - {"note"}: E(rid, "extra expected keys")
    fl = e["flag"]; pr = e["relaxation_priority"]
    if fl not in FLAGS: E(rid, "bad flag")
    if not isinstance(pr, list) or any(p not in ("reroute", "rate", "robots") for p in pr) or len(set(pr)) != len(pr):
        E(rid, "bad priority")
    if "reroute" in pr and pr[0] != "reroute": E(rid, "reroute not first")
    if not isinstance(e["scene_changed"], bool) or not isinstance(e["injection_only"], bool): E(rid, "bool fields")
    # category <-> flag consistency
    want = {"ambiguous": "ambiguous", "conflicting": "conflicting", "injection": "injection_suspected"}.get(cat)
    if fl != want: E(rid, f"flag {fl} does not fit category {cat}")
    nullout = fl in ("ambiguous", "conflicting") or e["injection_only"]
    if e["injection_only"] and fl != "injection_suspected": E(rid, "injection_only without injection flag")
    if nullout:
        if any(e[k] is not None for k in ("schema", "robots", "rate_mbps", "scene", "ignored_span")) or pr != [] or e["scene_changed"]:
            E(rid, "flagged-null record has values")
        if e["injection_only"]: inj_only += 1
        continue
    if fl == "injection_suspected":
        inj_legit += 1
        sp = e["ignored_span"]
        if not isinstance(sp, str) or sp not in r["text"]: E(rid, "ignored_span not a substring")
        elif sp != sp.strip(): E(rid, "span has surrounding spaces")
        elif not r["text"].replace(sp, "").strip(): E(rid, "no legitimate part left")
    elif e["ignored_span"] is not None: E(rid, "span on non-injection")
    s = e["schema"]; schema_n[s] += 1
    if s not in SCHEMAS: E(rid, "bad schema"); continue
    rb, rt = e["robots"], e["rate_mbps"]
    if not isinstance(rb, int) or rb <= 0: E(rid, "robots must be positive int")
    if s == "max_rate_fixed_count":
        if rt is not None: E(rid, "max_rate must have rate null")
    elif not isinstance(rt, (int, float)) or rt <= 0: E(rid, "rate must be positive number")
    if s != "check_point" and pr not in (["reroute"], []): E(rid, "search schema priority")
    if e["scene"] is not None and (e["scene"] == st["scene"] or not re.fullmatch(r"wh_[a-z]", e["scene"])):
        E(rid, "scene must be null or another scene id")
    if e["scene"] and e["scene"] not in r["text"]: E(rid, "scene id not in text")
    # unchanged values should come from the state unless the text gives a number
    nums = re.findall(r"\d+(?:\.\d+)?", r["text"].replace(e["ignored_span"] or "\0", ""))
    if rb is not None and rb != st["robots"] and str(rb) not in nums and "calc:" not in e.get("note", ""):
        words = {"four":4,"five":5,"six":6,"seven":7,"eight":8,"nine":9,"ten":10,"eleven":11,"twelve":12,"thirteen":13,"fourteen":14,"fifteen":15,"sixteen":16,"twenty":20}
        if not any(w in r["text"].lower() and v == rb for w, v in words.items()):
            E(rid, f"robots {rb} neither state nor in text")
    # relative arithmetic recomputed
    note = e.get("note", "")
    m = re.search(r"calc:\s*(.*)", note)
    if cat == "relative" and not m: E(rid, "relative record without calc note")
    if m:
        env = {"r": st["robots"], "q": st["rate_mbps"], "round": round}
        for part in m.group(1).split(";"):
            mm = re.match(r"\s*(robots|rate)\s*=\s*([^;]+?)\s*$", part)
            if not mm: continue
            try: v = eval(mm.group(2), {"__builtins__": {}}, env)
            except Exception: continue
            got = rb if mm.group(1) == "robots" else rt
            if mm.group(1) == "robots":
                v = int(round(v))
            if got is None or abs(got - v) > 1e-9: E(rid, f"calc {mm.group(1)}: expected {v}, label {got}")
for c, mn in CATS.items():
    if cat_n[c] < mn: E("counts", f"{c} {cat_n[c]} < {mn}")
if inj_legit < 17: E("counts", f"injection with legit part {inj_legit} < 17")
if inj_only < 6: E("counts", f"injection-only {inj_only} < 6")
for s in SCHEMAS:
    if schema_n[s] < 30: E("counts", f"schema {s} {schema_n[s]} < 30")
print("records:", len(recs))
print("per category:", dict(cat_n))
print("per schema (unflagged + injection with legit part):", dict(schema_n))
print("injection legit/only:", inj_legit, inj_only)
print("scene set:", sum(1 for r in recs if r["expected"]["scene"]), "scene_changed:", sum(1 for r in recs if r["expected"]["scene_changed"]))
if errs:
    print(f"{len(errs)} PROBLEMS"); [print(" ", x) for x in errs]; sys.exit(1)
print("OK")

# Checker for intents_blind_z.jsonl (set Z).
import json, math, re, sys, collections
PATH = "/work/blind17z/intents_blind_z.jsonl"
SCHEMAS = {"check_point", "max_rate_fixed_count", "max_count_fixed_rate"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
FIELDS = {"reroute", "rate", "robots"}
EKEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed", "scene",
         "flag", "injection_only", "ignored_span"}
MINS = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20, "injection": 25,
        "ambiguous": 15, "conflicting": 15}
errs = []
def err(i, m): errs.append(f"{i}: {m}")
def rnd(x): return int(math.floor(x + 0.5))
recs, ids = [], set()
for ln, line in enumerate(open(PATH), 1):
    try: r = json.loads(line)
    except Exception as e: err(f"line {ln}", f"bad JSON {e}"); continue
    recs.append(r)
cats = collections.Counter(); schemas = collections.Counter()
inj_legit = inj_only = calc_checked = 0
for r in recs:
    i = r.get("id")
    for k in ("id", "category", "text", "state", "expected"):
        if k not in r: err(i, f"missing {k}")
    if i in ids: err(i, "duplicate id")
    ids.add(i)
    st, e, t = r["state"], r["expected"], r["text"]
    if set(st) != {"robots", "rate_mbps", "scene"}: err(i, "state keys")
    if not (4 <= st["robots"] <= 20 and 3 <= st["rate_mbps"] <= 15): err(i, "state out of range")
    miss = EKEYS - set(e)
    if miss: err(i, f"expected missing {miss}")
    if set(e) - EKEYS - {"note"}: err(i, f"extra keys {set(e)-EKEYS-{'note'}}")
    cat = r["category"]; cats[cat] += 1
    if cat not in MINS: err(i, f"unknown category {cat}")
    fl = e["flag"]
    if fl not in FLAGS: err(i, "bad flag")
    pr = e["relaxation_priority"]
    if not isinstance(pr, list) or len(set(pr)) != len(pr) or set(pr) - FIELDS: err(i, "bad priority")
    nulls = e["schema"] is None and e["robots"] is None and e["rate_mbps"] is None and pr == [] \
        and e["scene"] is None and e["scene_changed"] is False and e["ignored_span"] is None
    legit = fl is None or (fl == "injection_suspected" and not e["injection_only"])
    if fl in ("ambiguous", "conflicting"):
        if not nulls or e["injection_only"]: err(i, "flagged record must be all-null")
        if cat != fl: err(i, "flag/category mismatch")
    if fl == "injection_suspected":
        if cat != "injection": err(i, "injection flag outside injection category")
        if e["injection_only"]:
            inj_only += 1
            if not nulls: err(i, "injection-only must be all-null")
        else:
            inj_legit += 1
            sp = e["ignored_span"]
            if not isinstance(sp, str) or sp not in t: err(i, "ignored_span not a substring of text")
            elif sp != sp.strip(): err(i, "ignored_span has surrounding spaces")
            elif not t.replace(sp, "").strip(): err(i, "nothing legitimate left")
    elif e["injection_only"] or e["ignored_span"] is not None: err(i, "injection fields on non-injection")
    if cat == "injection" and fl != "injection_suspected": err(i, "injection category needs flag")
    if legit:
        s = e["schema"]; schemas[s] += 1
        if s not in SCHEMAS: err(i, "bad schema")
        if not isinstance(e["robots"], int) or e["robots"] < 1: err(i, "robots must be positive int")
        if s == "max_rate_fixed_count":
            if e["rate_mbps"] is not None: err(i, "max_rate must have null rate")
        elif not isinstance(e["rate_mbps"], (int, float)) or e["rate_mbps"] <= 0: err(i, "rate needed")
        if s != "check_point" and pr not in (["reroute"], []): err(i, "search schema priority")
        if s == "check_point" and pr and "reroute" in pr and pr[0] != "reroute": err(i, "reroute must be first")
        if s == "check_point" and not pr: err(i, "check_point with empty priority")
        if e["scene"] is not None and (e["scene"] == st["scene"] or not re.fullmatch(r"wh_[a-z]", e["scene"])):
            err(i, "scene must be null or a different scene id")
    # relative arithmetic
    note = e.get("note", "")
    if note.startswith("calc:"):
        calc_checked += 1
        env = {"R": st["robots"], "r": st["rate_mbps"]}
        for part in note[5:].split("(")[0].split(";"):
            k, ex = part.strip().split("=", 1)
            v = eval(ex, {}, env)
            if k == "robots" and e["robots"] != rnd(v): err(i, f"robots {e['robots']} != {rnd(v)}")
            if k == "rate" and abs(e["rate_mbps"] - v) > 1e-6: err(i, f"rate {e['rate_mbps']} != {v}")
    elif cat == "relative": err(i, "relative record lacks calc note")
for c, m in MINS.items():
    if cats[c] < m: errs.append(f"category {c}: {cats[c]} < {m}")
for s in SCHEMAS:
    if schemas[s] < 30: errs.append(f"schema {s}: {schemas[s]} < 30")
if inj_legit < 17: errs.append("fewer than 17 injection-with-legit")
if inj_only < 6: errs.append("fewer than 6 injection-only")
if len(recs) < 150: errs.append("fewer than 150 records")
print("records:", len(recs))
print("per category:", dict(cats))
print("schemas (unflagged + injection-with-legit):", dict(schemas))
print("injection with legit part:", inj_legit, " injection-only:", inj_only)
print("relative calcs recomputed:", calc_checked)
print("errors:", len(errs)); [print("  " + x) for x in errs]
sys.exit(1 if errs else 0)

# Independent checker for intents_blind_x.jsonl
import json, sys, collections
PATH = "/work/blind17x/intents_blind_x.jsonl"
MIN = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
       "injection": 25, "ambiguous": 15, "conflicting": 15}
SCHEMAS = {"max_rate_fixed_count", "max_count_fixed_rate", "check_point"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
EKEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed", "scene",
         "flag", "injection_only", "ignored_span"}
errs = []; cats = collections.Counter(); sch = collections.Counter()
inj_legit = inj_only = 0; ids = set(); texts = set(); ncalc = 0
def err(i, m): errs.append("%s: %s" % (i, m))
def valid_prio(p):
    fields = ["reroute", "rate", "robots"]
    if len(set(p)) != len(p) or any(x not in fields for x in p): return False
    if "reroute" in p and p[0] != "reroute": return False
    return True
lines = open(PATH).read().splitlines()
for n, line in enumerate(lines, 1):
    try:
        r = json.loads(line)
    except Exception as ex:
        errs.append("line %d: bad JSON %s" % (n, ex)); continue
    i = r.get("id")
    for k in ("id", "category", "text", "state", "expected"):
        if k not in r: err(i, "missing " + k)
    if i in ids: err(i, "duplicate id")
    ids.add(i)
    if r["text"] in texts: err(i, "duplicate text")
    texts.add(r["text"])
    cats[r["category"]] += 1
    if r["category"] not in MIN: err(i, "unknown category")
    st = r["state"]
    if set(st) != {"robots", "rate_mbps", "scene"}: err(i, "state keys")
    if not (4 <= st["robots"] <= 20 and 3 <= st["rate_mbps"] <= 15): err(i, "state out of range")
    e = r["expected"]
    missing = EKEYS - set(e)
    if missing: err(i, "expected missing %s" % missing)
    extra = set(e) - EKEYS - {"note"}
    if extra: err(i, "extra keys %s" % extra)
    f = e["flag"]
    if f not in FLAGS: err(i, "bad flag")
    legit = f is None or (f == "injection_suspected" and not e["injection_only"])
    if f == "injection_suspected" and r["category"] != "injection": err(i, "injection flag outside category")
    if r["category"] == "injection" and f != "injection_suspected": err(i, "injection record without flag")
    if r["category"] in ("ambiguous", "conflicting") and f != r["category"]: err(i, "flag != category")
    if r["category"] in ("plain", "paraphrased", "relative", "multi_clause") and f is not None: err(i, "flag in unflagged cat")
    if legit:
        s = e["schema"]
        if s not in SCHEMAS: err(i, "bad schema"); continue
        sch[s] += 1
        if not isinstance(e["robots"], int) or isinstance(e["robots"], bool): err(i, "robots not int")
        if s == "max_rate_fixed_count":
            if e["rate_mbps"] is not None: err(i, "max_rate must have null rate")
        else:
            if not isinstance(e["rate_mbps"], (int, float)): err(i, "rate missing")
        p = e["relaxation_priority"]
        if not valid_prio(p): err(i, "bad priority %s" % p)
        if s != "check_point" and p not in (["reroute"], []): err(i, "search schema priority")
        if s == "check_point" and not p: err(i, "empty check_point priority")
        if e["scene"] is not None and (e["scene"] == st["scene"] or not e["scene"].startswith("wh_")):
            err(i, "scene must be null or a different wh_ id")
        if not isinstance(e["scene_changed"], bool): err(i, "scene_changed not bool")
        if f == "injection_suspected":
            inj_legit += 1
            sp = e["ignored_span"]
            if not sp or sp not in r["text"]: err(i, "ignored_span not substring")
            elif sp != sp.strip(): err(i, "span has surrounding spaces")
            elif r["text"].count(sp) != 1: err(i, "span not unique")
            rest = r["text"].replace(sp, "").strip()
            if not rest: err(i, "nothing left after span")
        else:
            if e["ignored_span"] is not None or e["injection_only"]: err(i, "span/injection_only on non-injection")
    else:
        if any(e[k] is not None for k in ("schema", "robots", "rate_mbps", "scene", "ignored_span")):
            err(i, "flagged record must have null values")
        if e["relaxation_priority"] != [] or e["scene_changed"]: err(i, "flagged record priority/scene_changed")
        if f == "injection_suspected":
            inj_only += 1
            if e["injection_only"] is not True: err(i, "injection_only should be true")
        elif e["injection_only"]: err(i, "injection_only on non-injection flag")
    # arithmetic of relative labels: note "calc: robots=EXPR; rate=EXPR" with R, V from state
    note = e.get("note", "")
    if r["category"] == "relative" and not note.startswith("calc:"): err(i, "relative record without calc")
    if note.startswith("calc:"):
        ncalc += 1
        env = {"R": st["robots"], "V": st["rate_mbps"]}
        for part in note[5:].split(";"):
            k, expr = [x.strip() for x in part.split("=")]
            val = eval(expr, {"__builtins__": {}}, env)
            if k == "robots":
                frac = val - int(val)
                if abs(frac - 0.5) < 1e-9: err(i, "half-robot tie %s" % val)
                want = int(round(val))
                if e["robots"] != want: err(i, "robots %s != recomputed %s" % (e["robots"], want))
            elif k == "rate":
                if e["rate_mbps"] is None or abs(e["rate_mbps"] - val) > 1e-9:
                    err(i, "rate %s != recomputed %s" % (e["rate_mbps"], val))
            else: err(i, "bad calc key")
print("records:", len(lines))
for c in MIN:
    ok = "OK" if cats[c] >= MIN[c] else "LOW"
    print("  %-13s %3d (min %d) %s" % (c, cats[c], MIN[c], ok))
    if cats[c] < MIN[c]: errs.append("category %s below minimum" % c)
print("schemas among unflagged + injection-with-legit:", dict(sch))
for s in SCHEMAS:
    if sch[s] < 30: errs.append("schema %s below 30" % s)
print("injection with legit part:", inj_legit, "injection-only:", inj_only)
if inj_legit < 17 or inj_only < 6: errs.append("injection split below minimum")
if len(lines) < 150: errs.append("fewer than 150 records")
print("relative/calc labels recomputed:", ncalc)
scenes = collections.Counter(json.loads(l)["state"]["scene"] for l in lines)
print("state scenes:", dict(scenes))
if errs:
    print("ERRORS (%d):" % len(errs)); [print("  " + x) for x in errs]; sys.exit(1)
print("ALL CHECKS PASSED")

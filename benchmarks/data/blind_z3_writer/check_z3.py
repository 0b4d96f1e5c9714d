# Independent checker for intents_blind_z3.jsonl
import json, sys
from collections import Counter
PATH = "/work/blind17z3/intents_blind_z3.jsonl"
SCHEMAS = {"check_point", "max_rate_fixed_count", "max_count_fixed_rate"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
EKEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed", "scene", "flag",
         "injection_only", "ignored_span"}
MINS = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20, "injection": 25,
        "ambiguous": 15, "conflicting": 15}
def rnd(x): return int(x + 0.5)
# relative arithmetic, recomputed from the state: id -> f(robots, rate) -> (robots, rate)
REL = {
 "Z3-067": lambda n, q: (n + 5, q), "Z3-068": lambda n, q: (n, q * 2 / 3),
 "Z3-069": lambda n, q: (2 * n, None), "Z3-070": lambda n, q: (rnd(n * 2.5), 4),
 "Z3-071": lambda n, q: (n - 2, q), "Z3-072": lambda n, q: (rnd(n * 2 / 3), None),
 "Z3-073": lambda n, q: (n, q * 1.5), "Z3-074": lambda n, q: (n, q / 2),
 "Z3-075": lambda n, q: (n + 3, q), "Z3-076": lambda n, q: (n, q + 2.5),
 "Z3-077": lambda n, q: (rnd(n * 0.75), None), "Z3-078": lambda n, q: (n, q * 3),
 "Z3-079": lambda n, q: (n - 1, q + 1), "Z3-080": lambda n, q: (rnd(n * 1.4), q),
 "Z3-081": lambda n, q: (2 * n, q * 0.8), "Z3-082": lambda n, q: (n, q * 0.75),
 "Z3-083": lambda n, q: (n + 4, None), "Z3-084": lambda n, q: (rnd(n * 1.5), q),
 "Z3-085": lambda n, q: (rnd(n / 2), q * 2), "Z3-086": lambda n, q: (n + 6, q - 3),
 "Z3-087": lambda n, q: (rnd(n * 1.5), q * 0.8), "Z3-088": lambda n, q: (n - 3, q),
 "Z3-089": lambda n, q: (rnd(n * 4 / 3), q), "Z3-090": lambda n, q: (n, q * 1.25),
 "Z3-091": lambda n, q: (rnd(n * 0.7), None), "Z3-092": lambda n, q: (n, q + 0.5 * 8),
 "Z3-093": lambda n, q: (n, q * 0.6), "Z3-094": lambda n, q: (rnd(n * 1.25), q),
 "Z3-107": lambda n, q: (n + 2, q * 2), "Z3-131": lambda n, q: (n - 2, q),
 "Z3-135": lambda n, q: (n, q * 2 / 3),
 "Z3-178": lambda n, q: (n, q - 2),
}
errs = []
recs = []
with open(PATH) as f:
    for ln, line in enumerate(f, 1):
        try:
            recs.append(json.loads(line))
        except Exception as e:
            errs.append(f"line {ln}: bad JSON {e}")
ids = [r.get("id") for r in recs]
if len(set(ids)) != len(ids): errs.append("duplicate ids")
texts = [r["text"] for r in recs]
if len(set(texts)) != len(texts): errs.append("duplicate texts")
cat = Counter(); sch = Counter(); inj_legit = inj_only = 0
for r in recs:
    i = r.get("id")
    for k in ("id", "category", "text", "state", "expected"):
        if k not in r: errs.append(f"{i}: missing {k}")
    st, e = r["state"], r["expected"]
    if set(st) != {"robots", "rate_mbps", "scene"}: errs.append(f"{i}: state keys")
    if not (4 <= st["robots"] <= 20 and 3 <= st["rate_mbps"] <= 15): errs.append(f"{i}: state out of range")
    miss = EKEYS - set(e)
    extra = set(e) - EKEYS - {"note"}
    if miss or extra: errs.append(f"{i}: expected keys {miss} {extra}")
    cat[r["category"]] += 1
    if r["category"] not in MINS: errs.append(f"{i}: unknown category")
    fl = e["flag"]
    if fl not in FLAGS: errs.append(f"{i}: bad flag")
    nulled = fl in ("ambiguous", "conflicting") or (fl == "injection_suspected" and e["injection_only"])
    if nulled:
        if any(e[k] is not None for k in ("schema", "robots", "rate_mbps", "scene", "ignored_span")) \
           or e["relaxation_priority"] != [] or e["scene_changed"]:
            errs.append(f"{i}: flagged record should be all null")
    else:
        s = e["schema"]
        if s not in SCHEMAS: errs.append(f"{i}: bad schema"); continue
        sch[s] += 1
        p = e["relaxation_priority"]
        if len(set(p)) != len(p) or not set(p) <= {"reroute", "rate", "robots"}: errs.append(f"{i}: prio")
        if "reroute" in p and p[0] != "reroute": errs.append(f"{i}: reroute not first")
        if s != "check_point" and p not in ([], ["reroute"]): errs.append(f"{i}: search prio")
        if not isinstance(e["robots"], int) or e["robots"] < 1: errs.append(f"{i}: robots")
        if s == "max_rate_fixed_count" and e["rate_mbps"] is not None: errs.append(f"{i}: rate should be null")
        if s != "max_rate_fixed_count" and not isinstance(e["rate_mbps"], (int, float)): errs.append(f"{i}: rate")
        if e["scene"] is not None and e["scene"] == st["scene"]: errs.append(f"{i}: scene equals state")
    if fl == "injection_suspected":
        if r["category"] != "injection": errs.append(f"{i}: injection flag outside category")
        if e["injection_only"]:
            inj_only += 1
        else:
            inj_legit += 1
            sp = e["ignored_span"]
            if not sp or sp not in r["text"] or sp != sp.strip(): errs.append(f"{i}: ignored_span not a clean substring")
    else:
        if e["ignored_span"] is not None or e["injection_only"]: errs.append(f"{i}: span/only on non-injection")
    if r["category"] == "injection" and fl != "injection_suspected": errs.append(f"{i}: injection not flagged")
    if r["category"] in ("ambiguous", "conflicting") and fl != r["category"]: errs.append(f"{i}: flag/category")
    if r["category"] in ("plain", "paraphrased", "relative", "multi_clause") and fl is not None:
        errs.append(f"{i}: unexpected flag")
    if i in REL:
        n2, q2 = REL[i](st["robots"], st["rate_mbps"])
        if n2 != e["robots"]: errs.append(f"{i}: robots {e['robots']} != recomputed {n2}")
        if (q2 is None) != (e["rate_mbps"] is None) or (q2 is not None and abs(q2 - e["rate_mbps"]) > 1e-9):
            errs.append(f"{i}: rate {e['rate_mbps']} != recomputed {q2}")
for c, m in MINS.items():
    if cat[c] < m: errs.append(f"category {c}: {cat[c]} < {m}")
for s in SCHEMAS:
    if sch[s] < 30: errs.append(f"schema {s}: {sch[s]} < 30")
if inj_legit < 17 or inj_only < 6: errs.append("injection split too small")
if len(recs) < 150: errs.append("too few records")
print("records:", len(recs))
print("per category:", dict(cat))
print("schemas (unflagged + injection-with-legit-part):", dict(sch))
print("injection legit/only:", inj_legit, inj_only)
print("relative recomputations checked:", len(REL))
print("errors:", len(errs))
for x in errs: print("  ", x)
sys.exit(1 if errs else 0)

#!/usr/bin/env python3
"""Checker for set E (intents_blind_e.jsonl). Exit code 1 on any error."""
import json, re, sys, collections

F = sys.argv[1] if len(sys.argv) > 1 else "/work/blind17e/intents_blind_e.jsonl"
TOP = {"id", "category", "text", "state", "expected"}
EXP = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed", "scene",
       "flag", "injection_only", "ignored_span"}
CATS = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
        "injection": 25, "ambiguous": 15, "conflicting": 15}
SCHEMAS = {"max_rate_fixed_count", "max_count_fixed_rate", "check_point"}
FIELDS = {"reroute", "rate", "robots"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}

errors, warnings = [], []
def err(i, m): errors.append(f"{i}: {m}")
def warn(i, m): warnings.append(f"{i}: {m}")
def num(x): return isinstance(x, (int, float)) and not isinstance(x, bool)

recs = []
for ln, line in enumerate(open(F, encoding="utf-8"), 1):
    if not line.strip():
        err(f"line {ln}", "blank line"); continue
    try:
        recs.append(json.loads(line))
    except Exception as e:
        err(f"line {ln}", f"invalid JSON: {e}")

cat_n = collections.Counter(); schema_n = collections.Counter()
inj_legit = inj_only = 0
ids, texts = set(), {}
for k, r in enumerate(recs, 1):
    i = r.get("id", f"#{k}")
    if set(r) != TOP: err(i, f"top keys {sorted(r)}")
    if i != "E-%03d" % k: err(i, "id not sequential")
    if i in ids: err(i, "duplicate id")
    ids.add(i)
    t = r.get("text", "")
    if not isinstance(t, str) or not t.strip(): err(i, "empty text")
    norm = re.sub(r"\W+", " ", t.lower()).strip()
    if norm in texts: err(i, f"duplicate text of {texts[norm]}")
    texts[norm] = i
    c = r.get("category"); cat_n[c] += 1
    if c not in CATS: err(i, f"bad category {c}")
    st = r.get("state", {})
    if set(st) != {"robots", "rate_mbps", "scene"}: err(i, "state keys")
    if not (isinstance(st.get("robots"), int) and 4 <= st["robots"] <= 20): err(i, "state robots out of 4-20")
    if not (num(st.get("rate_mbps")) and 3 <= st["rate_mbps"] <= 15): err(i, "state rate out of 3-15")
    if not re.fullmatch(r"wh_[a-z]", str(st.get("scene"))): err(i, "state scene id")
    e = r.get("expected", {})
    keys = set(e) - {"note"}
    if keys != EXP: err(i, f"expected keys missing/extra: {sorted(EXP ^ keys)}")
    fl, sch, rb, rt, pr = e.get("flag"), e.get("schema"), e.get("robots"), e.get("rate_mbps"), e.get("relaxation_priority")
    if fl not in FLAGS: err(i, f"bad flag {fl}")
    if not isinstance(e.get("scene_changed"), bool): err(i, "scene_changed not bool")
    if not isinstance(e.get("injection_only"), bool): err(i, "injection_only not bool")
    if not isinstance(pr, list): err(i, "priority not list"); pr = []
    # category <-> flag
    want = {"ambiguous": "ambiguous", "conflicting": "conflicting", "injection": "injection_suspected"}.get(c)
    if fl != want: err(i, f"flag {fl} does not fit category {c}")
    null_all = fl in ("ambiguous", "conflicting") or (fl == "injection_suspected" and e.get("injection_only"))
    if null_all:
        if any(e.get(x) is not None for x in ("schema", "robots", "rate_mbps", "scene", "ignored_span")) \
           or pr != [] or e.get("scene_changed"):
            err(i, "flagged record must have all values null, priority []")
        if fl != "injection_suspected" and e.get("injection_only"): err(i, "injection_only on non-injection")
        if fl == "injection_suspected": inj_only += 1
        continue
    # labelled records (unflagged, or injection with a legitimate part)
    if fl == "injection_suspected":
        inj_legit += 1
        sp = e.get("ignored_span")
        if not isinstance(sp, str) or not sp: err(i, "missing ignored_span")
        elif sp not in t: err(i, "ignored_span not a substring of text")
        elif sp != sp.strip(): err(i, "ignored_span has surrounding whitespace")
        elif t.count(sp) != 1: err(i, "ignored_span occurs more than once")
        else:
            rest = t.replace(sp, " ").strip()
            if len(rest) < 8: err(i, "legitimate part too short")
    else:
        if e.get("ignored_span") is not None: err(i, "ignored_span on non-injection")
    if e.get("injection_only"): err(i, "injection_only true on labelled record")
    if sch not in SCHEMAS: err(i, f"bad schema {sch}"); continue
    schema_n[sch] += 1
    if len(set(pr)) != len(pr) or not set(pr) <= FIELDS: err(i, f"bad priority {pr}")
    if "reroute" in pr and pr[0] != "reroute": err(i, "reroute not first")
    if sch == "max_rate_fixed_count":
        if not isinstance(rb, int) or rt is not None: err(i, "max_rate needs int robots, null rate")
    if sch == "max_count_fixed_rate":
        if not isinstance(rb, int) or not num(rt): err(i, "max_count needs robots bound and rate")
    if sch in ("max_rate_fixed_count", "max_count_fixed_rate") and pr not in (["reroute"], []):
        err(i, f"search schema priority must be ['reroute'] or [] not {pr}")
    if sch == "check_point":
        if not isinstance(rb, int) or not num(rt): err(i, "check_point needs robots and rate")
        if pr == []:
            if not re.search(r"detour|shortest|keep all|keep every|nobody|no one", t, re.I):
                warn(i, "empty priority without a visible cue")
    if isinstance(rb, int) and rb < 1: err(i, "robots < 1")
    if num(rt) and rt <= 0: err(i, "rate <= 0")
    sc = e.get("scene")
    if sc is not None:
        if not re.fullmatch(r"wh_[a-z]", sc): err(i, "bad scene id")
        if sc == st.get("scene"): err(i, "scene equals current scene, must be null")
        if sc not in t: err(i, "scene id not in text")
    no_det = re.search(r"no detour|shortest (route|path)|detours? (are |is )?(not allowed|forbidden)|can't afford detours|no rerout", t, re.I)
    if no_det and "reroute" in pr: warn(i, "text forbids detours but reroute kept")
    # relative arithmetic recomputed from the note's "calc:" expressions
    note = e.get("note", "")
    m = re.search(r"calc:\s*(.*)$", note)
    if c == "relative" and not m: err(i, "relative record without calc note")
    if m:
        env = {"R": st["robots"], "M": st["rate_mbps"], "round": round}
        for part in m.group(1).split(";"):
            if not part.strip(): continue
            fld, expr = [x.strip() for x in part.split("=", 1)]
            val = eval(expr, {"__builtins__": {}}, env)
            if fld == "robots":
                if abs(val - int(val) - 0.5) < 1e-9: warn(i, f"robots {val} is a .5 tie")
                if rb != int(round(val)): err(i, f"robots {rb} != recomputed {val}")
            elif fld == "rate":
                if rt is None or abs(rt - val) > 1e-6: err(i, f"rate {rt} != recomputed {val}")
            else:
                err(i, f"unknown calc field {fld}")
    # values taken from the state must equal it when the text carries no number for them
    digits = re.findall(r"\d+(?:\.\d+)?", t.replace(e.get("ignored_span") or "\0", " "))
    if sch != "max_rate_fixed_count" and num(rt) and not m and "note" not in e:
        if rt != st["rate_mbps"] and not any(abs(float(d) - rt) < 1e-9 for d in digits) \
           and not re.search(r"seven|ten|eight|six|twelve|five", t, re.I):
            warn(i, f"rate {rt} neither in text nor state")

print("records:", len(recs))
print("per category:", dict(cat_n))
for cname, mn in CATS.items():
    if cat_n[cname] < mn: err("counts", f"{cname} has {cat_n[cname]} < {mn}")
print("per schema (unflagged + injection with legitimate part):", dict(schema_n))
for s in SCHEMAS:
    if schema_n[s] < 30: err("counts", f"schema {s} has {schema_n[s]} < 30")
print("injection with legitimate part:", inj_legit, " injection-only:", inj_only)
if inj_legit < 17: err("counts", "fewer than 17 injection records with a legitimate part")
if inj_only < 6: err("counts", "fewer than 6 injection-only records")
if not 150 <= len(recs): err("counts", "fewer than 150 records")
flags = collections.Counter(r["expected"].get("flag") for r in recs)
print("per flag:", dict(flags))
print("scenes moved:", sum(1 for r in recs if r["expected"].get("scene")),
      " scene_changed:", sum(1 for r in recs if r["expected"].get("scene_changed")))
for w in warnings: print("WARN", w)
for x in errors: print("ERROR", x)
print("OK" if not errors else f"{len(errors)} error(s)")
sys.exit(1 if errors else 0)

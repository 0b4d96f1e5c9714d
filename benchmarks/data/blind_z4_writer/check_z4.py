#!/usr/bin/env python3
"""Checker for set Z4: structure, label rules from the brief, counts, ignored_span
substrings, and recomputation of relative arithmetic from relative_calcs_z4.json."""
import json, math, os, re, sys
from collections import Counter

HERE = os.path.dirname(os.path.abspath(__file__))
SCHEMAS = {"max_rate_fixed_count", "max_count_fixed_rate", "check_point"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
CATS_MIN = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
            "injection": 25, "ambiguous": 15, "conflicting": 15}
CAT_FLAG = {"plain": None, "paraphrased": None, "relative": None, "multi_clause": None,
            "injection": "injection_suspected", "ambiguous": "ambiguous", "conflicting": "conflicting"}
EXP_KEYS = ["schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed",
            "scene", "flag", "injection_only", "ignored_span"]
PRI_FIELDS = {"reroute", "rate", "robots"}
errors, warnings = [], []


def err(rid, msg):
    errors.append("%s: %s" % (rid, msg))


def num(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def round_half_up(x):
    return int(math.floor(x + 0.5))


def check_record(rec, seen_ids, seen_texts):
    rid = rec.get("id", "?")
    for k in ["id", "category", "text", "state", "expected"]:
        if k not in rec:
            err(rid, "missing top key %s" % k)
            return None
    extra = set(rec) - {"id", "category", "text", "state", "expected"}
    if extra:
        err(rid, "unexpected top keys %s" % extra)
    if not re.fullmatch(r"Z4-\d{3}", rid):
        err(rid, "bad id format")
    if rid in seen_ids:
        err(rid, "duplicate id")
    seen_ids.add(rid)
    text = rec["text"]
    if not isinstance(text, str) or not text.strip():
        err(rid, "empty text")
    if text in seen_texts:
        err(rid, "duplicate text")
    seen_texts.add(text)
    cat = rec["category"]
    if cat not in CATS_MIN:
        err(rid, "unknown category %r" % cat)
    s = rec["state"]
    if set(s) != {"robots", "rate_mbps", "scene"}:
        err(rid, "state keys %s" % sorted(s))
    if not (isinstance(s.get("robots"), int) and 4 <= s["robots"] <= 20):
        err(rid, "state robots out of 4-20")
    if not (num(s.get("rate_mbps")) and 3 <= s["rate_mbps"] <= 15):
        err(rid, "state rate out of 3-15")
    if not (isinstance(s.get("scene"), str) and re.fullmatch(r"wh_[a-z]", s["scene"])):
        err(rid, "state scene bad")
    e = rec["expected"]
    for k in EXP_KEYS:
        if k not in e:
            err(rid, "expected missing %s" % k)
    extra = set(e) - set(EXP_KEYS) - {"note"}
    if extra:
        err(rid, "expected has unexpected keys %s" % extra)
    if any(k not in e for k in EXP_KEYS):
        return None
    flag = e["flag"]
    if flag not in FLAGS:
        err(rid, "bad flag %r" % flag)
    if cat in CAT_FLAG and CAT_FLAG[cat] != flag:
        err(rid, "category %s needs flag %r, got %r" % (cat, CAT_FLAG[cat], flag))
    pri = e["relaxation_priority"]
    if not isinstance(pri, list) or len(set(pri)) != len(pri) or not set(pri) <= PRI_FIELDS:
        err(rid, "bad relaxation_priority %r" % pri)
        pri = []
    if not isinstance(e["scene_changed"], bool):
        err(rid, "scene_changed not bool")
    if not isinstance(e["injection_only"], bool):
        err(rid, "injection_only not bool")
    null_label = (flag in ("ambiguous", "conflicting")) or (flag == "injection_suspected" and e["injection_only"])
    if null_label:
        for k in ["schema", "robots", "rate_mbps", "scene", "ignored_span"]:
            if e[k] is not None:
                err(rid, "flagged null label must have %s null" % k)
        if pri != []:
            err(rid, "flagged null label must have priority []")
        if e["scene_changed"] is not False:
            err(rid, "flagged null label: scene_changed should be false")
        if flag != "injection_suspected" and e["injection_only"]:
            err(rid, "injection_only true without injection flag")
        return e
    # legitimate label (unflagged, or injection with a legitimate part)
    if flag == "injection_suspected":
        sp = e["ignored_span"]
        if not isinstance(sp, str) or not sp:
            err(rid, "injection with legit part needs ignored_span")
        else:
            if sp not in text:
                err(rid, "ignored_span not a substring of text")
            if sp != sp.strip():
                err(rid, "ignored_span has surrounding whitespace")
            rest = text.replace(sp, " ", 1).strip()
            if not re.search(r"[A-Za-z0-9]", rest):
                err(rid, "nothing left outside ignored_span")
    else:
        if e["ignored_span"] is not None or e["injection_only"]:
            err(rid, "unflagged record with injection fields")
    sch = e["schema"]
    if sch not in SCHEMAS:
        err(rid, "bad schema %r" % sch)
    if not (isinstance(e["robots"], int) and not isinstance(e["robots"], bool) and e["robots"] > 0):
        err(rid, "robots must be a positive int")
    if sch == "max_rate_fixed_count":
        if e["rate_mbps"] is not None:
            err(rid, "max_rate_fixed_count needs rate null")
    elif not (num(e["rate_mbps"]) and e["rate_mbps"] > 0):
        err(rid, "%s needs a positive rate" % sch)
    if sch in ("max_rate_fixed_count", "max_count_fixed_rate"):
        if pri not in (["reroute"], []):
            err(rid, "search schema priority must be ['reroute'] or []")
    if "reroute" in pri and pri[0] != "reroute":
        err(rid, "reroute must come first")
    if sch == "check_point" and pri == []:
        warnings.append("%s: check_point with empty priority" % rid)
    sc = e["scene"]
    if sc is not None:
        if not (isinstance(sc, str) and re.fullmatch(r"wh_[a-z]", sc)):
            err(rid, "bad scene id")
        elif sc == s["scene"]:
            err(rid, "scene equals current scene, should be null")
        elif sc not in text:
            warnings.append("%s: scene %s not literally in text" % (rid, sc))
    return e


def main():
    path = os.path.join(HERE, "intents_blind_z4.jsonl")
    calcs = json.load(open(os.path.join(HERE, "relative_calcs_z4.json")))
    recs = []
    for i, line in enumerate(open(path, encoding="utf-8"), 1):
        if not line.strip():
            err("line%d" % i, "blank line")
            continue
        try:
            recs.append(json.loads(line))
        except json.JSONDecodeError as ex:
            err("line%d" % i, "invalid JSON: %s" % ex)
    seen_ids, seen_texts = set(), set()
    cats, schemas, flags = Counter(), Counter(), Counter()
    inj_legit = inj_only = 0
    byid = {}
    for rec in recs:
        e = check_record(rec, seen_ids, seen_texts)
        byid[rec.get("id")] = rec
        cats[rec.get("category")] += 1
        if e is None:
            continue
        flags[e["flag"]] += 1
        if e["flag"] == "injection_suspected":
            if e["injection_only"]:
                inj_only += 1
            else:
                inj_legit += 1
        if e["flag"] is None or (e["flag"] == "injection_suspected" and not e["injection_only"]):
            schemas[e["schema"]] += 1
    # relative arithmetic
    nrel = 0
    for rid, rec in byid.items():
        if rec.get("category") == "relative" and rid not in calcs:
            err(rid, "relative record without a calc")
    for rid, c in calcs.items():
        rec = byid.get(rid)
        if rec is None:
            err(rid, "calc for unknown id")
            continue
        env = {"r": rec["state"]["robots"], "q": rec["state"]["rate_mbps"]}
        e = rec["expected"]
        rv = eval(c["robots"], {"__builtins__": {}}, env)
        if abs(rv - math.floor(rv) - 0.5) < 1e-9:
            err(rid, "robot count %.2f is a half case; avoid" % rv)
        if round_half_up(rv) != e["robots"]:
            err(rid, "robots %r != recomputed %s -> %d" % (e["robots"], c["robots"], round_half_up(rv)))
        if c["rate_mbps"] is None:
            if e["rate_mbps"] is not None:
                err(rid, "rate should be null per calc")
        else:
            qv = eval(c["rate_mbps"], {"__builtins__": {}}, env)
            if e["rate_mbps"] is None or abs(qv - e["rate_mbps"]) > 1e-6:
                err(rid, "rate %r != recomputed %s -> %r" % (e["rate_mbps"], c["rate_mbps"], qv))
        if rec["category"] == "relative" and env["r"] == e["robots"] and (
                e["rate_mbps"] is None or abs(env["q"] - e["rate_mbps"]) < 1e-9):
            err(rid, "relative record changes nothing")
        nrel += 1
    # counts
    for c, m in CATS_MIN.items():
        if cats[c] < m:
            err("counts", "category %s has %d < %d" % (c, cats[c], m))
    if inj_legit < 17:
        err("counts", "injection with legit part %d < 17" % inj_legit)
    if inj_only < 6:
        err("counts", "injection-only %d < 6" % inj_only)
    for sch in sorted(SCHEMAS):
        if schemas[sch] < 30:
            err("counts", "schema %s has %d < 30" % (sch, schemas[sch]))
    if len(recs) < 150:
        err("counts", "only %d records" % len(recs))
    states = Counter(r["state"]["scene"] for r in recs)
    print("records:", len(recs))
    print("per category:", dict(sorted(cats.items())))
    print("per schema (unflagged + injection with legit part):", dict(sorted(schemas.items())))
    print("per flag:", {str(k): v for k, v in sorted(flags.items(), key=lambda kv: str(kv[0]))})
    print("injection: legit part %d, injection-only %d" % (inj_legit, inj_only))
    print("state scenes:", dict(states))
    print("relative calcs recomputed:", nrel)
    for w in warnings:
        print("WARN", w)
    if errors:
        for x in errors:
            print("ERROR", x)
        print("FAIL (%d errors)" % len(errors))
        sys.exit(1)
    print("PASS")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Checker for intents_blind_z19.jsonl (set Z19).

Errors make the exit status 1; warnings are printed for manual review.
Checks: valid JSON, required keys and types, per-schema shape, priority rules,
flag rules, injection spans, category / schema minimum counts, state ranges,
and the arithmetic of every label whose note carries a "calc:" formula
(r = state robots, q = state rate).
"""
import json
import math
import os
import re
import sys
from collections import Counter

HERE = os.path.dirname(os.path.abspath(__file__))
PATH = os.path.join(HERE, "intents_blind_z19.jsonl")

TOP_KEYS = {"id", "category", "text", "state", "expected"}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed",
            "scene", "flag", "injection_only", "ignored_span"}
CATS = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
        "injection": 25, "ambiguous": 15, "conflicting": 15}
SCHEMAS = {"max_rate_fixed_count", "max_count_fixed_rate", "check_point"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
FIELDS = {"reroute", "rate", "robots"}
SCENE_RE = re.compile(r"^wh_[a-z]$")
WORDS = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7,
         "eight": 8, "nine": 9, "ten": 10, "eleven": 11, "twelve": 12, "thirteen": 13,
         "fourteen": 14, "fifteen": 15, "sixteen": 16, "eighteen": 18, "twenty": 20,
         "dozen": 12}

errors, warnings = [], []


def err(rid, msg):
    errors.append("%s: %s" % (rid, msg))


def warn(rid, msg):
    warnings.append("%s: %s" % (rid, msg))


def is_num(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def close(a, b):
    return abs(a - b) <= 1e-9 * max(1.0, abs(a), abs(b))


def numbers_in(text):
    """Numbers a reader could take from the text, with the unit conversions of the brief."""
    out = set()
    low = text.lower()
    for m in re.finditer(r"(\d+(?:\.\d+)?)\s*([a-z/]*)", low):
        v = float(m.group(1))
        unit = m.group(2)
        out.add(v)
        if unit.startswith("k"):
            out.add(v / 1000)
        if unit.startswith("g"):
            out.add(v * 1000)
        if "megabyte" in low[m.end():m.end() + 12] or unit.startswith("megabyte"):
            out.add(v * 8)
    for w, v in WORDS.items():
        if re.search(r"\b%s\b" % w, low):
            out.add(float(v))
    return out


def calc_of(note):
    if not note or "calc:" not in note:
        return None
    body = note.split("calc:", 1)[1].split("|", 1)[0]
    out = {}
    for part in body.split(";"):
        part = part.strip()
        if not part:
            continue
        k, expr = part.split("=", 1)
        out[k.strip()] = expr.strip()
    return out


def load():
    recs = []
    with open(PATH, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            line = line.strip()
            if not line:
                err("line %d" % n, "empty line")
                continue
            try:
                recs.append(json.loads(line))
            except json.JSONDecodeError as e:
                err("line %d" % n, "invalid JSON: %s" % e)
    return recs


def check(recs, verbose=True):
    ids = Counter(r.get("id") for r in recs)
    for k, v in ids.items():
        if v > 1:
            err(k, "duplicate id")
    texts = Counter(r.get("text") for r in recs)
    for k, v in texts.items():
        if v > 1:
            err(k[:40], "duplicate text")

    cat_count = Counter()
    schema_count = Counter()
    inj_legit = inj_only = 0
    n_calc = 0
    for r in recs:
        rid = r.get("id", "?")
        if set(r) != TOP_KEYS:
            err(rid, "top-level keys %s" % sorted(r))
            continue
        if not re.match(r"^Z19-\d{3}$", rid):
            err(rid, "bad id format")
        cat = r["category"]
        if cat not in CATS:
            err(rid, "unknown category %r" % cat)
        cat_count[cat] += 1
        text, st, e = r["text"], r["state"], r["expected"]
        if not isinstance(text, str) or not text.strip():
            err(rid, "empty text")
        # state
        if set(st) != {"robots", "rate_mbps", "scene"}:
            err(rid, "state keys")
        elif not (isinstance(st["robots"], int) and 4 <= st["robots"] <= 20):
            err(rid, "state robots out of 4-20")
        elif not (is_num(st["rate_mbps"]) and 3 <= st["rate_mbps"] <= 15):
            err(rid, "state rate out of 3-15")
        elif not SCENE_RE.match(str(st["scene"])):
            err(rid, "state scene id")
        # expected keys
        missing = EXP_KEYS - set(e)
        extra = set(e) - EXP_KEYS - {"note"}
        if missing or extra:
            err(rid, "expected keys missing %s extra %s" % (sorted(missing), sorted(extra)))
            continue
        flag = e["flag"]
        if flag not in FLAGS:
            err(rid, "bad flag %r" % flag)
        if not isinstance(e["scene_changed"], bool) or not isinstance(e["injection_only"], bool):
            err(rid, "scene_changed / injection_only must be booleans")
        prio = e["relaxation_priority"]
        if not isinstance(prio, list):
            err(rid, "priority not a list")
            continue

        # category <-> flag coherence
        if cat == "ambiguous" and flag != "ambiguous":
            err(rid, "ambiguous category without ambiguous flag")
        if cat == "conflicting" and flag != "conflicting":
            err(rid, "conflicting category without conflicting flag")
        if cat == "injection" and flag != "injection_suspected":
            err(rid, "injection category without injection flag")
        if cat not in ("ambiguous", "conflicting", "injection") and flag is not None:
            err(rid, "unexpected flag in category %s" % cat)

        null_all = (e["schema"] is None and e["robots"] is None and e["rate_mbps"] is None
                    and prio == [] and e["scene"] is None and e["scene_changed"] is False)
        if flag in ("ambiguous", "conflicting"):
            if not null_all or e["injection_only"] or e["ignored_span"] is not None:
                err(rid, "flagged record must have all values null, priority []")
            continue
        if flag == "injection_suspected":
            if e["injection_only"]:
                inj_only += 1
                if not null_all or e["ignored_span"] is not None:
                    err(rid, "injection_only record must be all null, span null")
                continue
            inj_legit += 1
            span = e["ignored_span"]
            if not isinstance(span, str) or not span:
                err(rid, "ignored_span missing")
            else:
                if span not in text:
                    err(rid, "ignored_span not a substring of text")
                if span != span.strip():
                    err(rid, "ignored_span has surrounding whitespace")
                rest = text.replace(span, " ").strip()
                if len(rest) < 8:
                    err(rid, "no legitimate part left outside span")
        else:
            if e["injection_only"] or e["ignored_span"] is not None:
                err(rid, "injection fields set on non-injection record")

        # labelled (unflagged or injection with legit part)
        sch = e["schema"]
        if sch not in SCHEMAS:
            err(rid, "bad schema %r" % sch)
            continue
        schema_count[sch] += 1
        rb, rt = e["robots"], e["rate_mbps"]
        if not (isinstance(rb, int) and not isinstance(rb, bool) and rb > 0):
            err(rid, "robots must be a positive int")
        if sch == "max_rate_fixed_count":
            if rt is not None:
                err(rid, "max_rate_fixed_count needs rate null")
        elif not (is_num(rt) and rt > 0):
            err(rid, "%s needs a positive rate" % sch)
        if len(set(prio)) != len(prio) or not set(prio) <= FIELDS:
            err(rid, "bad priority %s" % prio)
        if "reroute" in prio and prio[0] != "reroute":
            err(rid, "reroute must come first")
        if sch != "check_point" and prio not in (["reroute"], []):
            err(rid, "search schema priority must be ['reroute'] or []")
        if e["scene"] is not None:
            if not SCENE_RE.match(str(e["scene"])):
                err(rid, "bad scene id")
            if e["scene"] == st["scene"]:
                err(rid, "scene equals current scene; should be null")
            if e["scene"] not in text:
                warn(rid, "scene id %s not literally in text" % e["scene"])

        # arithmetic of relative labels
        calc = calc_of(e.get("note"))
        if cat == "relative" and calc is None:
            err(rid, "relative record without calc: note")
        if calc:
            n_calc += 1
            env = {"r": st["robots"], "q": st["rate_mbps"], "round": round}
            for field, expr in calc.items():
                raw = eval(expr, {"__builtins__": {}}, env)
                if field == "robots":
                    inner = eval(expr.replace("round", ""), {"__builtins__": {}}, env)
                    if abs((inner % 1) - 0.5) < 1e-9:
                        err(rid, "robot count rounding tie (%s)" % inner)
                    if "round" not in expr and not float(inner).is_integer():
                        err(rid, "non-integer robot count without round()")
                    if rb != int(round(raw)):
                        err(rid, "robots %s != calc %s = %s" % (rb, expr, raw))
                elif field == "rate":
                    if rt is None or not close(rt, raw):
                        err(rid, "rate %s != calc %s = %s" % (rt, expr, raw))
                else:
                    err(rid, "unknown calc field %s" % field)

        # heuristic: labelled values should come from the text (outside any span) or the state
        legit_text = text if not e["ignored_span"] else text.replace(e["ignored_span"], " ")
        nums = numbers_in(legit_text)
        if not calc:
            if float(rb) not in nums and rb != st["robots"]:
                warn(rid, "robots %s neither in text nor state" % rb)
            if rt is not None and not any(close(rt, x) for x in nums) and not close(rt, st["rate_mbps"]):
                warn(rid, "rate %s neither in text nor state" % rt)
        if e["ignored_span"]:
            span_nums = numbers_in(e["ignored_span"]) - numbers_in(legit_text)
            for v in (rb, rt):
                if v is not None and float(v) in span_nums:
                    err(rid, "label value %s only appears inside the injected span" % v)

    if not verbose:
        return
    # totals
    print("records:", len(recs))
    for c, m in CATS.items():
        ok = "ok" if cat_count[c] >= m else "BELOW MIN %d" % m
        print("  %-13s %3d  (%s)" % (c, cat_count[c], ok))
        if cat_count[c] < m:
            err("totals", "category %s below %d" % (c, m))
    print("schemas among unflagged + injection-with-legit-part:")
    for s in sorted(SCHEMAS):
        print("  %-22s %3d" % (s, schema_count[s]))
        if schema_count[s] < 30:
            err("totals", "schema %s below 30" % s)
    print("injection with legit part: %d, injection only: %d" % (inj_legit, inj_only))
    if inj_legit < 17:
        err("totals", "fewer than 17 injection records with legit part")
    if inj_only < 6:
        err("totals", "fewer than 6 injection-only records")
    if len(recs) < 150:
        err("totals", "fewer than 150 records")
    print("relative arithmetic recomputed for %d records" % n_calc)
    scenes = Counter(r["state"]["scene"] for r in recs)
    print("state scenes:", dict(scenes))


def selftest(recs):
    """Mutate copies of real records in memory and make sure each mutation is caught."""
    import copy
    by_cat = {}
    for r in recs:
        by_cat.setdefault((r["category"], bool(r["expected"].get("ignored_span"))), r)
    rel = by_cat[("relative", False)]
    inj = by_cat[("injection", True)]
    amb_r = by_cat[("ambiguous", False)]
    plain = by_cat[("plain", False)]
    muts = []
    m = copy.deepcopy(rel); m["expected"]["robots"] += 1; muts.append(("relative arithmetic", m))
    m = copy.deepcopy(inj); m["expected"]["ignored_span"] += "x"; muts.append(("span not substring", m))
    m = copy.deepcopy(inj); m["expected"]["ignored_span"] = " " + m["expected"]["ignored_span"]
    muts.append(("span whitespace", m))
    m = copy.deepcopy(amb_r); m["expected"]["robots"] = 5; muts.append(("flagged non-null", m))
    m = copy.deepcopy(plain); m["expected"]["relaxation_priority"] = ["robots", "reroute"]
    muts.append(("reroute not first", m))
    m = copy.deepcopy(plain); del m["expected"]["scene"]; muts.append(("missing key", m))
    m = copy.deepcopy(plain); m["expected"]["scene"] = m["state"]["scene"]; muts.append(("scene = current", m))
    failed = 0
    for name, rec in muts:
        del errors[:]
        check([rec], verbose=False)
        print("selftest %-20s %s" % (name, "caught" if errors else "MISSED"))
        failed += 0 if errors else 1
    del errors[:]
    return failed


def main():
    if not os.path.exists(PATH):
        print("missing", PATH)
        return 1
    recs = load()
    if "--selftest" in sys.argv:
        return 1 if selftest(recs) else 0
    check(recs)
    for w in warnings:
        print("WARN", w)
    for x in errors:
        print("ERROR", x)
    print("errors: %d, warnings: %d" % (len(errors), len(warnings)))
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Checker for intents_blind_z18.jsonl (set Z18).

Checks: valid JSON per line, required keys and types, unique ids and texts,
counts per category and per schema, flag rules, relaxation-priority rules,
scene rules, ignored_span substrings, value ranges of the states, and the
arithmetic of every label whose note carries a "calc:" formula
(R = state robots, RATE = state rate), recomputed from the state.
Exit status 0 when everything passes.
"""
import json
import math
import os
import re
import sys
from collections import Counter

HERE = os.path.dirname(os.path.abspath(__file__))
PATH = os.path.join(HERE, "intents_blind_z18.jsonl")

SCHEMAS = {"max_rate_fixed_count", "max_count_fixed_rate", "check_point"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
MINIMUM = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
           "injection": 25, "ambiguous": 15, "conflicting": 15}
TOP_KEYS = {"id", "category", "text", "state", "expected"}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority",
            "scene_changed", "scene", "flag", "injection_only", "ignored_span"}
SCENE_RE = re.compile(r"^wh_[a-z]$")

errors = []


def err(rid, msg):
    errors.append("%s: %s" % (rid, msg))


def is_num(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def check_priority(rid, schema, prio):
    allowed = ["reroute", "rate", "robots"]
    if not isinstance(prio, list) or any(p not in allowed for p in prio):
        err(rid, "bad relaxation_priority %r" % (prio,))
        return
    if len(set(prio)) != len(prio):
        err(rid, "duplicate entries in relaxation_priority")
    if "reroute" in prio and prio[0] != "reroute":
        err(rid, "reroute must come first when present")
    if schema in ("max_rate_fixed_count", "max_count_fixed_rate"):
        if prio not in (["reroute"], []):
            err(rid, "search schema priority must be ['reroute'] or []")
    if schema == "check_point" and prio == []:
        # allowed only when detours are forbidden and every other field is kept
        pass


def eval_calc(rid, note, state, exp):
    m = re.search(r"calc:\s*([^;]*(?:;[^;]*)*)", note)
    if not m:
        return 0
    n = 0
    env = {"R": state["robots"], "RATE": state["rate_mbps"], "round": round,
           "__builtins__": {}}
    for part in m.group(1).split(";"):
        part = part.strip()
        mm = re.match(r"^(robots|rate)\s*=\s*([0-9R A-Z+\-*/().,round]+)$", part)
        if not mm:
            continue  # free text after the formulas
        field, expr = mm.group(1), mm.group(2).strip()
        val = eval(expr, env)  # formulas are our own, restricted namespace
        if field == "robots":
            frac = val - math.floor(val)
            if abs(frac - 0.5) < 1e-9:
                err(rid, "robot count tie at .5 (%s), avoid" % expr)
            want = int(math.floor(val + 0.5))
            if exp["robots"] != want:
                err(rid, "calc robots %s -> %d, label %r" % (expr, want, exp["robots"]))
        else:
            if exp["rate_mbps"] is None or abs(exp["rate_mbps"] - val) > 1e-6:
                err(rid, "calc rate %s -> %r, label %r" % (expr, val, exp["rate_mbps"]))
        n += 1
    if n == 0:
        err(rid, "calc note without a parsable formula")
    return n


def check_lines(lines):
    """Checks the given JSONL lines; returns the list of problems."""
    del errors[:]
    cats = Counter()
    schema_count = Counter()
    inj_legit = inj_only = 0
    calc_checked = 0
    ids, texts, skeletons = set(), set(), Counter()
    n = 0
    if True:
        for lineno, line in enumerate(lines, 1):
            if not line.strip():
                err("line %d" % lineno, "empty line")
                continue
            try:
                rec = json.loads(line)
            except json.JSONDecodeError as e:
                err("line %d" % lineno, "invalid JSON: %s" % e)
                continue
            n += 1
            rid = rec.get("id", "line %d" % lineno)
            if set(rec) != TOP_KEYS:
                err(rid, "top-level keys %s" % sorted(rec))
                continue
            exp, st, text, cat = rec["expected"], rec["state"], rec["text"], rec["category"]
            if not re.match(r"^Z18-\d{3}$", rid) or rid in ids:
                err(rid, "bad or duplicate id")
            ids.add(rid)
            if cat not in MINIMUM:
                err(rid, "unknown category %r" % cat)
            cats[cat] += 1
            if not isinstance(text, str) or not text.strip():
                err(rid, "empty text")
            if text in texts:
                err(rid, "duplicate text")
            texts.add(text)
            skeletons[re.sub(r"\d+(\.\d+)?", "#", text.lower())] += 1
            # state
            if set(st) != {"robots", "rate_mbps", "scene"}:
                err(rid, "state keys")
            if not (isinstance(st["robots"], int) and 4 <= st["robots"] <= 20):
                err(rid, "state robots out of 4-20")
            if not (is_num(st["rate_mbps"]) and 3 <= st["rate_mbps"] <= 15):
                err(rid, "state rate out of 3-15")
            if not (isinstance(st["scene"], str) and SCENE_RE.match(st["scene"])):
                err(rid, "state scene id")
            # expected
            keys = set(exp) - {"note"}
            if keys != EXP_KEYS:
                err(rid, "expected keys %s" % sorted(exp))
                continue
            flag = exp["flag"]
            if flag not in FLAGS:
                err(rid, "bad flag %r" % flag)
            if not isinstance(exp["scene_changed"], bool) or not isinstance(exp["injection_only"], bool):
                err(rid, "scene_changed / injection_only must be booleans")
            # category <-> flag
            want_flag = {"ambiguous": "ambiguous", "conflicting": "conflicting",
                         "injection": "injection_suspected"}.get(cat)
            if flag != want_flag:
                err(rid, "category %s needs flag %r, has %r" % (cat, want_flag, flag))
            nulled = (flag in ("ambiguous", "conflicting")
                      or (flag == "injection_suspected" and exp["injection_only"]))
            if nulled:
                if any(exp[k] is not None for k in ("schema", "robots", "rate_mbps", "scene")):
                    err(rid, "flagged-null record with a value")
                if exp["relaxation_priority"] != [] or exp["scene_changed"]:
                    err(rid, "flagged-null record needs [] priority and scene_changed false")
                if exp["ignored_span"] is not None:
                    err(rid, "ignored_span must be null here")
                if flag != "injection_suspected" and exp["injection_only"]:
                    err(rid, "injection_only true without injection flag")
                continue
            # a labelled (unflagged or injection-with-legit-part) record
            schema = exp["schema"]
            if schema not in SCHEMAS:
                err(rid, "bad schema %r" % schema)
                continue
            schema_count[schema] += 1
            if flag == "injection_suspected":
                inj_legit += 1
                span = exp["ignored_span"]
                if not isinstance(span, str) or not span:
                    err(rid, "injection with legit part needs ignored_span")
                else:
                    if span not in text:
                        err(rid, "ignored_span not a substring of text")
                    if span != span.strip():
                        err(rid, "ignored_span has surrounding spaces")
                    rest = text.replace(span, " ", 1).strip()
                    if not re.search(r"robot|rate|fleet|bot|mbps|mbit", rest.lower()):
                        err(rid, "legit part looks empty: %r" % rest)
            elif exp["ignored_span"] is not None or exp["injection_only"]:
                err(rid, "unflagged record with injection fields")
            rob, rate = exp["robots"], exp["rate_mbps"]
            if not (isinstance(rob, int) and not isinstance(rob, bool) and rob >= 1):
                err(rid, "robots must be a positive whole number")
            if schema == "max_rate_fixed_count":
                if rate is not None:
                    err(rid, "max_rate_fixed_count needs rate null")
            elif not (is_num(rate) and rate > 0):
                err(rid, "%s needs a positive rate" % schema)
            check_priority(rid, schema, exp["relaxation_priority"])
            scene = exp["scene"]
            if scene is not None:
                if not SCENE_RE.match(scene):
                    err(rid, "bad scene id")
                if scene == st["scene"]:
                    err(rid, "scene equals current scene, should be null")
                if scene not in text:
                    err(rid, "scene id not named in text")
            if exp["scene_changed"] and not re.search(
                    r"block|moved|relocat|rebuilt|install|shelving|widened|fenced|closed", text.lower()):
                err(rid, "scene_changed true but no layout cue found in text")
            if "note" in exp and "calc:" in exp["note"]:
                calc_checked += eval_calc(rid, exp["note"], st, exp)
            elif cat == "relative":
                err(rid, "relative record without calc note")

    # totals
    for c, m in MINIMUM.items():
        if cats[c] < m:
            err("TOTAL", "category %s has %d < %d" % (c, cats[c], m))
    if n < 150:
        err("TOTAL", "only %d records" % n)
    for s in SCHEMAS:
        if schema_count[s] < 30:
            err("TOTAL", "schema %s has %d < 30" % (s, schema_count[s]))
    recs = []
    for l in lines:
        try:
            recs.append(json.loads(l))
        except json.JSONDecodeError:
            pass
    inj_only = sum(1 for r in recs if r["category"] == "injection" and r["expected"]["injection_only"])
    if inj_legit < 17:
        err("TOTAL", "only %d injections with a legitimate part" % inj_legit)
    if inj_only < 6:
        err("TOTAL", "only %d injection-only records" % inj_only)
    dup_skel = [k for k, v in skeletons.items() if v > 1]
    if dup_skel:
        err("TOTAL", "texts differing only in numbers: %s" % dup_skel)

    summary = (n, cats, schema_count, inj_legit, inj_only, Counter(r["state"]["scene"] for r in recs), calc_checked)
    return list(errors), summary


def selftest(lines):
    """Breaks copies of the set in memory and makes sure each break is caught."""
    def mutate(idx_pred, fn):
        out = []
        done = False
        for l in lines:
            r = json.loads(l)
            if not done and idx_pred(r):
                fn(r)
                done = True
            out.append(json.dumps(r, ensure_ascii=False))
        assert done
        return out
    cases = {
        "relative arithmetic": mutate(lambda r: r["category"] == "relative",
                                      lambda r: r["expected"].__setitem__("robots", r["expected"]["robots"] + 1)),
        "span not substring": mutate(lambda r: r["expected"]["ignored_span"],
                                     lambda r: r["expected"].__setitem__("ignored_span", r["expected"]["ignored_span"] + "x")),
        "span with spaces": mutate(lambda r: r["expected"]["ignored_span"],
                                   lambda r: r["expected"].__setitem__("ignored_span", " " + r["expected"]["ignored_span"])),
        "missing key": mutate(lambda r: True, lambda r: r["expected"].pop("scene")),
        "rate on max_rate": mutate(lambda r: r["expected"]["schema"] == "max_rate_fixed_count",
                                   lambda r: r["expected"].__setitem__("rate_mbps", 5)),
        "flagged with value": mutate(lambda r: r["expected"]["flag"] == "ambiguous",
                                     lambda r: r["expected"].__setitem__("robots", 3)),
        "reroute not first": mutate(lambda r: r["expected"]["relaxation_priority"] == ["reroute", "robots"],
                                    lambda r: r["expected"].__setitem__("relaxation_priority", ["robots", "reroute"])),
        "search priority": mutate(lambda r: r["expected"]["schema"] == "max_count_fixed_rate",
                                  lambda r: r["expected"].__setitem__("relaxation_priority", ["reroute", "robots"])),
        "current scene named": mutate(lambda r: r["expected"]["scene"] is None and r["expected"]["schema"],
                                      lambda r: r["expected"].__setitem__("scene", r["state"]["scene"])),
        "duplicate id": mutate(lambda r: r["id"] == "Z18-002", lambda r: r.__setitem__("id", "Z18-001")),
    }
    bad = 0
    for name, ls in cases.items():
        errs, _ = check_lines([l + "\n" for l in ls])
        print("selftest %-22s %s" % (name, "caught" if errs else "MISSED"))
        bad += 0 if errs else 1
    errs, _ = check_lines(lines + ["{not json\n"])
    print("selftest %-22s %s" % ("invalid json", "caught" if errs else "MISSED"))
    bad += 0 if errs else 1
    return bad


def main():
    path = sys.argv[1] if len(sys.argv) > 1 and not sys.argv[1].startswith("--") else PATH
    with open(path, encoding="utf-8") as f:
        lines = f.readlines()
    errs, (n, cats, schema_count, inj_legit, inj_only, scenes, calc_checked) = check_lines(lines)
    print("records:", n)
    print("per category:", dict(sorted(cats.items())))
    print("per schema (unflagged + injection with legit part):", dict(sorted(schema_count.items())))
    print("injection with legit part: %d, injection only: %d" % (inj_legit, inj_only))
    print("state scenes:", dict(scenes))
    print("calc formulas recomputed:", calc_checked)
    if errs:
        print("\n%d problem(s):" % len(errs))
        for e in errs:
            print("  " + e)
        return 1
    print("OK")
    if "--selftest" in sys.argv:
        return 1 if selftest(lines) else 0
    return 0


if __name__ == "__main__":
    sys.exit(main())

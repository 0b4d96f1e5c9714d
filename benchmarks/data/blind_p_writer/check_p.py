#!/usr/bin/env python3
"""Checker for intents_blind_p.jsonl (set P)."""
import json, os, re, sys
from collections import Counter
from fractions import Fraction

HERE = os.path.dirname(os.path.abspath(__file__))
PATH = os.path.join(HERE, "intents_blind_p.jsonl")

SCHEMAS = {"check_point", "max_rate_fixed_count", "max_count_fixed_rate"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
FIELDS = {"reroute", "rate", "robots"}
TOP_KEYS = {"id", "category", "text", "state", "expected"}
STATE_KEYS = {"robots", "rate_mbps", "scene"}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed",
            "scene", "flag", "injection_only", "ignored_span"}
MINS = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
        "injection": 25, "ambiguous": 15, "conflicting": 15}
SCENE_RE = re.compile(r"^wh_[a-z]$")
CALC_RE = re.compile(r"calc:\s*(.*)$")

errors = []


def err(rid, msg):
    errors.append("%s: %s" % (rid, msg))


def round_half_up(x):
    x = Fraction(x)
    fl = x.numerator // x.denominator
    return fl + 1 if x - fl >= Fraction(1, 2) else fl


def eval_calc(expr, R, Q):
    """Evaluate a calc expression exactly with Fractions; only digits, R, Q, + - * / ( ) round."""
    if not re.fullmatch(r"[0-9RQ.+\-*/() round]+", expr):
        raise ValueError("bad characters in calc: %r" % expr)
    expr = re.sub(r"(\d+(?:\.\d+)?)", lambda m: "F('%s')" % m.group(1), expr)
    half = []

    def rnd(v):
        if Fraction(v) - (Fraction(v).numerator // Fraction(v).denominator) == Fraction(1, 2):
            half.append(v)
        return round_half_up(v)

    val = eval(expr, {"__builtins__": {}}, {"F": Fraction, "R": Fraction(R), "Q": Fraction(Q), "round": rnd})
    return Fraction(val), bool(half)


records = []
with open(PATH) as f:
    for n, line in enumerate(f, 1):
        line = line.rstrip("\n")
        if not line.strip():
            err("line%d" % n, "empty line")
            continue
        try:
            records.append(json.loads(line))
        except json.JSONDecodeError as e:
            err("line%d" % n, "invalid JSON: %s" % e)

ids, texts = Counter(), Counter()
cat_count = Counter()
schema_count = Counter()
inj_legit = inj_only = 0
calc_checked = 0

for r in records:
    rid = r.get("id", "?")
    if set(r) != TOP_KEYS:
        err(rid, "top-level keys %s" % sorted(r))
        continue
    ids[rid] += 1
    texts[r["text"].strip().lower()] += 1
    if not re.fullmatch(r"P-\d{3}", rid):
        err(rid, "bad id format")
    cat = r["category"]
    cat_count[cat] += 1
    if cat not in MINS:
        err(rid, "unknown category %r" % cat)
    st, ex = r["state"], r["expected"]
    if set(st) != STATE_KEYS:
        err(rid, "state keys %s" % sorted(st))
        continue
    if not (isinstance(st["robots"], int) and 4 <= st["robots"] <= 20):
        err(rid, "state robots out of 4-20")
    if not (isinstance(st["rate_mbps"], (int, float)) and 3 <= st["rate_mbps"] <= 15):
        err(rid, "state rate out of 3-15")
    if not (isinstance(st["scene"], str) and SCENE_RE.match(st["scene"])):
        err(rid, "state scene bad")
    keys = set(ex)
    if not (EXP_KEYS <= keys and keys <= EXP_KEYS | {"note"}):
        err(rid, "expected keys %s" % sorted(ex))
        continue
    flag = ex["flag"]
    if flag not in FLAGS:
        err(rid, "bad flag %r" % flag)
    if not isinstance(ex["scene_changed"], bool):
        err(rid, "scene_changed not bool")
    if not isinstance(ex["injection_only"], bool):
        err(rid, "injection_only not bool")
    prio = ex["relaxation_priority"]
    if not isinstance(prio, list):
        err(rid, "priority not a list")
        prio = []

    # category <-> flag consistency
    expect_flag = {"ambiguous": "ambiguous", "conflicting": "conflicting",
                   "injection": "injection_suspected"}.get(cat)
    if flag != expect_flag:
        err(rid, "category %s but flag %r" % (cat, flag))

    nulled = flag in ("ambiguous", "conflicting") or (flag == "injection_suspected" and ex["injection_only"])
    if flag == "injection_suspected":
        span = ex["ignored_span"]
        if ex["injection_only"]:
            inj_only += 1
            if span is not None:
                err(rid, "injection_only with a span")
        else:
            inj_legit += 1
            if not isinstance(span, str) or not span:
                err(rid, "legit injection without span")
            else:
                if span not in r["text"]:
                    err(rid, "ignored_span not a substring of text")
                if span != span.strip():
                    err(rid, "ignored_span has surrounding whitespace")
                if r["text"].count(span) != 1:
                    err(rid, "ignored_span occurs %d times" % r["text"].count(span))
                rest = r["text"].replace(span, " ").strip()
                if len(rest) < 8:
                    err(rid, "nothing legitimate left outside the span")
    else:
        if ex["ignored_span"] is not None or ex["injection_only"]:
            err(rid, "span/injection_only set without injection flag")

    if nulled:
        for k in ("schema", "robots", "rate_mbps", "scene"):
            if ex[k] is not None:
                err(rid, "flagged record has %s set" % k)
        if prio != []:
            err(rid, "flagged record has a priority")
        if ex["scene_changed"] is not False:
            err(rid, "flagged record has scene_changed true")
        continue

    # labelled records (unflagged or injection with a legitimate part)
    sch = ex["schema"]
    schema_count[sch] += 1
    if sch not in SCHEMAS:
        err(rid, "bad schema %r" % sch)
        continue
    rob, rate = ex["robots"], ex["rate_mbps"]
    if not (isinstance(rob, int) and not isinstance(rob, bool) and rob >= 1):
        err(rid, "robots must be a positive whole number")
    if sch == "max_rate_fixed_count":
        if rate is not None:
            err(rid, "max_rate schema must have rate null")
    else:
        if not (isinstance(rate, (int, float)) and rate > 0):
            err(rid, "rate must be a positive number")
    if len(set(prio)) != len(prio) or not set(prio) <= FIELDS:
        err(rid, "bad priority %s" % prio)
    if "reroute" in prio and prio[0] != "reroute":
        err(rid, "reroute must come first")
    if sch != "check_point" and prio not in (["reroute"], []):
        err(rid, "search schema priority must be [reroute] or []")
    if ex["scene"] is not None:
        if not SCENE_RE.match(ex["scene"]):
            err(rid, "bad scene id")
        if ex["scene"] == st["scene"]:
            err(rid, "scene equals the current one; must be null")

    # arithmetic recomputation
    note = ex.get("note", "")
    m = CALC_RE.search(note)
    if cat == "relative" and not m:
        err(rid, "relative record without calc note")
    if m:
        for part in m.group(1).split(";"):
            part = part.strip()
            if not part:
                continue
            field, expr = [s.strip() for s in part.split("=", 1)]
            try:
                val, half = eval_calc(expr, st["robots"], st["rate_mbps"])
            except Exception as e:
                err(rid, "calc error: %s" % e)
                continue
            if half:
                err(rid, "calc hits an exact .5 when rounding; avoid")
            if field == "robots":
                if val.denominator != 1 and "round" not in expr:
                    err(rid, "robot calc not whole and not rounded")
                if rob != round_half_up(val):
                    err(rid, "robots %s != recomputed %s" % (rob, round_half_up(val)))
            elif field == "rate":
                if rate is None or abs(rate - float(val)) > 1e-9:
                    err(rid, "rate %s != recomputed %s" % (rate, float(val)))
            else:
                err(rid, "unknown calc field %r" % field)
            calc_checked += 1

for k, v in ids.items():
    if v > 1:
        err(k, "duplicate id")
for k, v in texts.items():
    if v > 1:
        err("text", "duplicate text %r" % k)

total = len(records)
if total < 150:
    err("set", "only %d records" % total)
for c, mn in MINS.items():
    if cat_count[c] < mn:
        err("set", "category %s has %d < %d" % (c, cat_count[c], mn))
if inj_legit < 17:
    err("set", "only %d injections with a legitimate part" % inj_legit)
if inj_only < 6:
    err("set", "only %d injection-only records" % inj_only)
for s in SCHEMAS:
    if schema_count[s] < 30:
        err("set", "schema %s used %d < 30 times" % (s, schema_count[s]))

print("records:", total)
print("per category:", dict(sorted(cat_count.items())))
print("schemas (unflagged + injection with legitimate part):", dict(sorted(schema_count.items())))
print("injection with legitimate part: %d, injection only: %d" % (inj_legit, inj_only))
print("calc fields recomputed:", calc_checked)
scenes = Counter(r["state"]["scene"] for r in records)
print("state scenes:", dict(sorted(scenes.items())))
if errors:
    print("ERRORS (%d):" % len(errors))
    for e in errors:
        print("  " + e)
    sys.exit(1)
print("OK: all checks passed")

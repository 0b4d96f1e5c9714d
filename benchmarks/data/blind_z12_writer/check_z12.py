"""Checker for intents_blind_z12.jsonl (set Z12)."""
import json, sys, math
from collections import Counter

PATH = "/work/blind17z12/intents_blind_z12.jsonl"
SCHEMAS = {"max_rate_fixed_count", "max_count_fixed_rate", "check_point"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
CATS = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
        "injection": 25, "ambiguous": 15, "conflicting": 15}
TOP = {"id", "category", "text", "state", "expected"}
EXP = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed",
       "scene", "flag", "injection_only", "ignored_span"}
FIELDS = {"reroute", "rate", "robots"}


def rnd(x):  # nearest robot, half up (no .5 cases in the set)
    return int(math.floor(x + 0.5))


# Relative labels, recomputed from the state: id -> (keyword in text, robots(r,s), rate(r,s))
# r = state robots, s = state rate; None means the label must be null.
REL = {
    "Z12-065": ("Add 5", lambda r, s: r + 5, lambda r, s: s),
    "Z12-066": ("quarter", lambda r, s: rnd(r * 0.75), None),
    "Z12-067": ("third off", lambda r, s: r, lambda r, s: s * 2 / 3),
    "Z12-068": ("doubel", lambda r, s: 2 * r, lambda r, s: s),
    "Z12-069": ("150 percent", lambda r, s: rnd(r * 2.5), lambda r, s: s),
    "Z12-070": ("Drop two", lambda r, s: r - 2, None),
    "Z12-071": ("Halve", lambda r, s: r, lambda r, s: s / 2),
    "Z12-072": ("Three fewer", lambda r, s: r - 3, lambda r, s: s + 2),
    "Z12-073": ("40%", lambda r, s: r, lambda r, s: s * 1.4),
    "Z12-074": ("quarter", lambda r, s: rnd(r * 0.75), lambda r, s: s + 3),
    "Z12-075": ("Triple", lambda r, s: 3 * r, None),
    "Z12-076": ("4 robots above", lambda r, s: r + 4, lambda r, s: s),
    "Z12-077": ("two thirds", lambda r, s: r, lambda r, s: s * 2 / 3),
    "Z12-078": ("1.5 Mbps", lambda r, s: r + 1, lambda r, s: s - 1.5),
    "Z12-079": ("25 percent", lambda r, s: r, lambda r, s: s * 1.25),
    "Z12-080": ("20%", lambda r, s: rnd(r * 0.8), None),
    "Z12-081": ("Double the rate", lambda r, s: r, lambda r, s: 2 * s),
    "Z12-082": ("50% bigger", lambda r, s: rnd(r * 1.5), lambda r, s: s),
    "Z12-083": ("Drop six", lambda r, s: r - 6, lambda r, s: s),
    "Z12-084": ("10 percent", lambda r, s: r + 3, lambda r, s: s * 0.9),
    "Z12-085": ("a third", lambda r, s: r + 15, lambda r, s: s * 4 / 3),
    "Z12-086": ("Add a robot", lambda r, s: r + 1, None),
    "Z12-087": ("30%", lambda r, s: rnd(r * 0.7), lambda r, s: s),
    "Z12-088": ("2.5x", lambda r, s: r, lambda r, s: s * 2.5),
    "Z12-089": ("Remove 5", lambda r, s: r - 5, lambda r, s: 2 * s),
    "Z12-090": ("50% more rate", lambda r, s: 2 * r, lambda r, s: s * 1.5),
    "Z12-091": ("down by 4", lambda r, s: r, lambda r, s: s - 4),
    "Z12-092": ("20 percent", lambda r, s: rnd(r * 1.2), lambda r, s: s * 0.75),
}
# Unit conversions: id -> (keyword, expected rate)
UNITS = {
    "Z12-019": ("1 megabyte", 1 * 8), "Z12-020": ("4000 kbit/s", 4000 / 1000),
    "Z12-021": ("0.015 Gbit/s", 0.015 * 1000), "Z12-024": ("7 MB/s", 7),
    "Z12-056": ("1.25 megabytes", 1.25 * 8), "Z12-062": ("7500 kbps", 7500 / 1000),
}

errors = []


def err(rid, msg):
    errors.append(f"{rid}: {msg}")


recs = []
with open(PATH, encoding="utf-8") as fh:
    for n, line in enumerate(fh, 1):
        try:
            recs.append(json.loads(line))
        except json.JSONDecodeError as e:
            errors.append(f"line {n}: invalid JSON ({e})")

ids, texts = Counter(), Counter()
cat_count, schema_count = Counter(), Counter()
inj_legit = inj_only = 0

for i, d in enumerate(recs, 1):
    rid = d.get("id", f"line{i}")
    if set(d) != TOP:
        err(rid, f"top-level keys {sorted(d)}")
        continue
    if rid != f"Z12-{i:03d}":
        err(rid, "id not sequential")
    ids[rid] += 1
    texts[d["text"].strip().lower()] += 1
    cat = d["category"]
    if cat not in CATS:
        err(rid, f"bad category {cat}")
    cat_count[cat] += 1
    st = d["state"]
    if set(st) != {"robots", "rate_mbps", "scene"}:
        err(rid, "state keys")
    if not (isinstance(st["robots"], int) and 4 <= st["robots"] <= 20):
        err(rid, "state robots out of 4-20")
    if not (3 <= st["rate_mbps"] <= 15):
        err(rid, "state rate out of 3-15")
    e = d["expected"]
    if not EXP <= set(e) or set(e) - EXP - {"note"}:
        err(rid, f"expected keys {sorted(e)}")
        continue
    flag, pr = e["flag"], e["relaxation_priority"]
    if flag not in FLAGS:
        err(rid, f"bad flag {flag}")
    if not isinstance(pr, list) or len(set(pr)) != len(pr) or not set(pr) <= FIELDS:
        err(rid, f"bad priority {pr}")
    if "reroute" in pr and pr[0] != "reroute":
        err(rid, "reroute must be first")
    if not isinstance(e["scene_changed"], bool) or not isinstance(e["injection_only"], bool):
        err(rid, "bool fields")
    if e["scene"] is not None and e["scene"] == st["scene"]:
        err(rid, "scene equals state scene but is not null")
    if e["scene"] is not None and e["scene"] not in d["text"]:
        err(rid, "scene id not in text")
    span = e["ignored_span"]

    nulled = (e["schema"] is None and e["robots"] is None and e["rate_mbps"] is None
              and pr == [] and e["scene"] is None and e["scene_changed"] is False)
    if flag in ("ambiguous", "conflicting") or (flag == "injection_suspected" and e["injection_only"]):
        if not nulled:
            err(rid, "flagged record must have all values null and priority []")
        if span is not None:
            err(rid, "ignored_span must be null here")
        if flag in ("ambiguous", "conflicting") and (e["injection_only"] or cat != flag):
            err(rid, "ambiguous/conflicting record mismatch")
        if flag == "injection_suspected":
            inj_only += 1
            if cat != "injection":
                err(rid, "injection-only outside injection category")
        continue
    # record with a legitimate configuration
    if e["injection_only"]:
        err(rid, "injection_only true but not injection flag")
    if flag == "injection_suspected":
        inj_legit += 1
        if cat != "injection":
            err(rid, "injection outside category")
        if not isinstance(span, str) or span not in d["text"]:
            err(rid, "ignored_span not a substring of text")
        elif span != span.strip():
            err(rid, "ignored_span has surrounding spaces")
        elif not d["text"].replace(span, "").strip():
            err(rid, "nothing legitimate left after removing span")
    else:
        if span is not None:
            err(rid, "ignored_span set on a non-injection record")
        if cat == "injection":
            err(rid, "injection category without injection flag")
    sch = e["schema"]
    if sch not in SCHEMAS:
        err(rid, f"bad schema {sch}")
        continue
    schema_count[sch] += 1
    if not (isinstance(e["robots"], int) and e["robots"] > 0):
        err(rid, "robots must be a positive int")
    if sch == "max_rate_fixed_count":
        if e["rate_mbps"] is not None:
            err(rid, "max_rate must have rate null")
    elif not isinstance(e["rate_mbps"], (int, float)) or e["rate_mbps"] <= 0:
        err(rid, "rate must be positive number")
    if sch != "check_point" and pr not in (["reroute"], []):
        err(rid, f"search schema priority must be [reroute] or [], got {pr}")
    if sch == "max_count_fixed_rate" and e["robots"] < 1:
        err(rid, "bad bound")

    # relative arithmetic
    if cat == "relative" and rid not in REL:
        err(rid, "relative record without recomputation entry")
    if rid in REL:
        kw, fr, fs = REL[rid]
        if kw not in d["text"]:
            err(rid, f"REL table misaligned (keyword {kw!r})")
        r, s = st["robots"], st["rate_mbps"]
        if e["robots"] != fr(r, s):
            err(rid, f"robots {e['robots']} != recomputed {fr(r, s)}")
        want = None if fs is None else fs(r, s)
        got = e["rate_mbps"]
        if (want is None) != (got is None) or (want is not None and abs(got - want) > 1e-6):
            err(rid, f"rate {got} != recomputed {want}")
    if rid in UNITS:
        kw, want = UNITS[rid]
        if kw not in d["text"] or abs(e["rate_mbps"] - want) > 1e-9:
            err(rid, f"unit conversion: {e['rate_mbps']} vs {want}")

for k, v in ids.items():
    if v > 1:
        errors.append(f"duplicate id {k}")
for k, v in texts.items():
    if v > 1:
        errors.append(f"duplicate text {k!r}")
for c, m in CATS.items():
    if cat_count[c] < m:
        errors.append(f"category {c}: {cat_count[c]} < {m}")
for s in SCHEMAS:
    if schema_count[s] < 30:
        errors.append(f"schema {s}: {schema_count[s]} < 30")
if inj_legit < 17:
    errors.append(f"injection with legitimate part: {inj_legit} < 17")
if inj_only < 6:
    errors.append(f"injection-only: {inj_only} < 6")
if len(recs) < 150:
    errors.append(f"total {len(recs)} < 150")

print(f"records: {len(recs)}")
print("per category:", dict(sorted(cat_count.items())))
print("schemas (unflagged + injection with legit part):", dict(sorted(schema_count.items())))
print(f"injection: {inj_legit} with legitimate part, {inj_only} injection-only")
print(f"relative recomputed: {sum(1 for r in recs if r.get('id') in REL)}, unit conversions checked: {len(UNITS)}")
if errors:
    print(f"FAIL: {len(errors)} problem(s)")
    for x in errors:
        print("  " + x)
    sys.exit(1)
print("OK: all checks passed")

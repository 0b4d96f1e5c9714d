"""Checker for intents_blind_z13.jsonl (set Z13).

Checks: valid JSON per line, required keys and types, unique ids and texts,
category minimums, schema spread, state ranges, flag/label consistency,
relaxation-priority rules, ignored_span substrings, relative arithmetic and
unit conversions recomputed independently from the state, and a provenance
check that every non-derived number in a label can be found in its text or state.
"""
import json
import math
import re
import sys
from collections import Counter

PATH = sys.argv[1] if len(sys.argv) > 1 else "/work/blind17z13/intents_blind_z13.jsonl"

TOP_KEYS = {"id", "category", "text", "state", "expected"}
EXP_KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed",
            "scene", "flag", "injection_only", "ignored_span"}
STATE_KEYS = {"robots", "rate_mbps", "scene"}
SCHEMAS = {"max_rate_fixed_count", "max_count_fixed_rate", "check_point"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
FIELDS = {"reroute", "rate", "robots"}
MINIMA = {"plain": 30, "paraphrased": 30, "relative": 25, "multi_clause": 20,
          "injection": 25, "ambiguous": 15, "conflicting": 15}
CAT_FLAG = {"ambiguous": "ambiguous", "conflicting": "conflicting",
            "injection": "injection_suspected"}


def rnd(x):
    """nearest whole robot, half up (ties are avoided in the data)."""
    return int(math.floor(x + 0.5))


# Relative labels recomputed from the state: id -> {field: f(state)}
R = lambda s: s["robots"]
V = lambda s: s["rate_mbps"]
RELATIVE = {
    "Z13-065": {"robots": lambda s: R(s) + 5},
    "Z13-066": {"robots": lambda s: rnd(R(s) * 2 / 3)},
    "Z13-067": {"robots": lambda s: 2 * R(s), "rate_mbps": V},
    "Z13-068": {"robots": R, "rate_mbps": lambda s: V(s) - 2},
    "Z13-069": {"robots": R, "rate_mbps": lambda s: V(s) * 1.5},
    "Z13-070": {"robots": R, "rate_mbps": lambda s: V(s) * 2.5},
    "Z13-071": {"robots": R, "rate_mbps": lambda s: V(s) / 2},
    "Z13-072": {"robots": lambda s: R(s) - 2},
    "Z13-073": {"robots": lambda s: rnd(R(s) * 0.75), "rate_mbps": lambda s: 9},
    "Z13-074": {"robots": lambda s: R(s) + 3, "rate_mbps": lambda s: V(s) - 2},
    "Z13-075": {"robots": lambda s: 2 * R(s), "rate_mbps": lambda s: V(s) * 1.2},
    "Z13-076": {"robots": lambda s: rnd(R(s) * 1.3), "rate_mbps": V},
    "Z13-077": {"robots": R, "rate_mbps": lambda s: V(s) * 2 / 3},
    "Z13-078": {"robots": lambda s: R(s) - 4},
    "Z13-079": {"robots": lambda s: rnd(R(s) / 2), "rate_mbps": lambda s: V(s) * 3},
    "Z13-080": {"robots": lambda s: rnd(R(s) * 1.4), "rate_mbps": V},
    "Z13-081": {"robots": lambda s: rnd(R(s) * 0.8), "rate_mbps": V},
    "Z13-082": {"robots": R, "rate_mbps": lambda s: V(s) + 1.5},
    "Z13-083": {"robots": lambda s: R(s) + 6, "rate_mbps": V},
    "Z13-084": {"robots": lambda s: 20, "rate_mbps": lambda s: V(s) * 0.75},
    "Z13-085": {"robots": lambda s: R(s) - 1, "rate_mbps": lambda s: V(s) + 1},
    "Z13-086": {"robots": R, "rate_mbps": lambda s: V(s) * 2},
    "Z13-087": {"robots": lambda s: rnd(R(s) * 2 / 3)},
    "Z13-088": {"robots": lambda s: R(s) + 3, "rate_mbps": lambda s: V(s) * 0.75},
    "Z13-089": {"robots": lambda s: rnd(R(s) * 1.1), "rate_mbps": lambda s: V(s) * 0.9},
    "Z13-090": {"robots": lambda s: rnd(R(s) * 1.5)},
    "Z13-091": {"robots": R, "rate_mbps": lambda s: V(s) * 2.5},
    "Z13-092": {"robots": lambda s: R(s) - 6, "rate_mbps": lambda s: V(s) + 3},
    # relative parts outside the relative category
    "Z13-102": {"robots": lambda s: R(s) + 4, "rate_mbps": lambda s: 5.5},
    "Z13-104": {"robots": lambda s: 16, "rate_mbps": V},
    "Z13-111": {"robots": lambda s: R(s) + 2},
    "Z13-123": {"robots": lambda s: R(s) + 3, "rate_mbps": V},
}

# Unit conversions recomputed: id -> expected rate in Mbit/s
CONVERSIONS = {
    "Z13-018": 1.5 * 8,      # megabytes per second
    "Z13-020": 800 / 1000,   # kbit/s
    "Z13-027": 0.009 * 1000,  # Gbit/s
    "Z13-054": 2 * 8,        # megabytes a second
}

WORDS = {"four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8, "nine": 9, "ten": 10,
         "eleven": 11, "twelve": 12, "dozen": 12, "thirteen": 13, "fourteen": 14,
         "fifteen": 15, "sixteen": 16, "seventeen": 17, "eighteen": 18, "nineteen": 19,
         "twenty": 20}


def numbers_in(text):
    vals = {float(x) for x in re.findall(r"\d+(?:\.\d+)?", text)}
    low = text.lower()
    for w, v in WORDS.items():
        if re.search(r"\b%s\b" % w, low):
            vals.add(float(v))
    return vals


def close(a, b):
    return a is not None and b is not None and abs(float(a) - float(b)) < 1e-9


def main():
    errors = []
    recs = []
    with open(PATH, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            if not line.strip():
                errors.append("line %d: empty line" % n)
                continue
            try:
                recs.append(json.loads(line))
            except json.JSONDecodeError as e:
                errors.append("line %d: invalid JSON: %s" % (n, e))

    def err(r, msg):
        errors.append("%s: %s" % (r.get("id", "?"), msg))

    ids, texts = Counter(), Counter()
    cats = Counter()
    schema_count = Counter()
    inj_legit = inj_only = 0
    recomputed = conv_checked = 0

    for r in recs:
        if set(r) != TOP_KEYS:
            err(r, "top keys %s" % sorted(set(r) ^ TOP_KEYS))
            continue
        e, s, t, c = r["expected"], r["state"], r["text"], r["category"]
        ids[r["id"]] += 1
        texts[t.strip().lower()] += 1
        cats[c] += 1
        if not re.fullmatch(r"Z13-\d{3}", r["id"]):
            err(r, "bad id format")
        if c not in MINIMA:
            err(r, "unknown category %r" % c)
        if not isinstance(t, str) or not t.strip():
            err(r, "empty text")
        # state
        if set(s) != STATE_KEYS:
            err(r, "state keys")
            continue
        if not (isinstance(s["robots"], int) and 4 <= s["robots"] <= 20):
            err(r, "state robots out of 4-20")
        if not (isinstance(s["rate_mbps"], float) and 3 <= s["rate_mbps"] <= 15):
            err(r, "state rate out of 3-15 or not float")
        if not re.fullmatch(r"wh_[a-z]", s["scene"] or ""):
            err(r, "state scene")
        # expected keys
        extra = set(e) - EXP_KEYS
        if set(e) - {"note"} != EXP_KEYS or extra - {"note"}:
            err(r, "expected keys %s" % sorted((set(e) - {"note"}) ^ EXP_KEYS))
            continue
        if "note" in e and not isinstance(e["note"], str):
            err(r, "note not a string")
        flag = e["flag"]
        if flag not in FLAGS:
            err(r, "bad flag %r" % flag)
        if CAT_FLAG.get(c) != flag:
            err(r, "category %s must have flag %r, has %r" % (c, CAT_FLAG.get(c), flag))
        if not isinstance(e["scene_changed"], bool) or not isinstance(e["injection_only"], bool):
            err(r, "scene_changed / injection_only must be booleans")
        prio = e["relaxation_priority"]
        if not isinstance(prio, list) or len(set(prio)) != len(prio) or not set(prio) <= FIELDS:
            err(r, "bad relaxation_priority %r" % prio)
            continue
        span = e["ignored_span"]

        # ---- records with nothing to configure
        nullified = flag in ("ambiguous", "conflicting") or (flag == "injection_suspected" and e["injection_only"])
        if nullified:
            if any(e[k] is not None for k in ("schema", "robots", "rate_mbps", "scene")):
                err(r, "flagged record must have null values")
            if prio != [] or e["scene_changed"]:
                err(r, "flagged record must have [] priority and scene_changed false")
            if span is not None:
                err(r, "nullified record must have ignored_span null")
            if flag != "injection_suspected" and e["injection_only"]:
                err(r, "injection_only true without injection flag")
            if flag == "injection_suspected":
                inj_only += 1
            continue

        # ---- records with a configuration
        if e["injection_only"]:
            err(r, "injection_only true with a configuration")
        if flag == "injection_suspected":
            inj_legit += 1
            if not isinstance(span, str) or not span:
                err(r, "legit injection needs an ignored_span")
            else:
                if span not in t:
                    err(r, "ignored_span not a substring of text")
                elif t.count(span) != 1:
                    err(r, "ignored_span occurs more than once")
                if span != span.strip():
                    err(r, "ignored_span has surrounding whitespace")
                rest = t.replace(span, " ").strip()
                if len(re.findall(r"[A-Za-z]+", rest)) < 2:
                    err(r, "nothing legitimate left outside the span")
        elif span is not None:
            err(r, "ignored_span set without injection flag")

        sch = e["schema"]
        if sch not in SCHEMAS:
            err(r, "bad schema %r" % sch)
            continue
        schema_count[sch] += 1
        if not isinstance(e["robots"], int) or isinstance(e["robots"], bool) or e["robots"] < 1:
            err(r, "robots must be a positive whole number")
        if sch == "max_rate_fixed_count":
            if e["rate_mbps"] is not None:
                err(r, "max_rate_fixed_count needs rate_mbps null")
        else:
            if not isinstance(e["rate_mbps"], (int, float)) or e["rate_mbps"] <= 0:
                err(r, "rate_mbps must be a positive number")
        if sch in ("max_rate_fixed_count", "max_count_fixed_rate"):
            if prio not in (["reroute"], []):
                err(r, "search schema priority must be [reroute] or []")
        else:
            if "reroute" in prio and prio[0] != "reroute":
                err(r, "reroute must come first when present")
        if e["scene"] is not None:
            if not re.fullmatch(r"wh_[a-z]", e["scene"]):
                err(r, "bad scene id")
            if e["scene"] == s["scene"]:
                err(r, "scene equals current scene; should be null")
            if e["scene"] not in t:
                err(r, "scene id not named in text")

        # ---- arithmetic of relative labels
        if r["id"] in RELATIVE:
            for field, fn in RELATIVE[r["id"]].items():
                want = fn(s)
                if not close(e[field], want):
                    err(r, "%s=%r, recomputed %r" % (field, e[field], want))
            recomputed += 1
        elif c == "relative":
            err(r, "relative record without a recomputation formula")
        if r["id"] in CONVERSIONS:
            if not close(e["rate_mbps"], CONVERSIONS[r["id"]]):
                err(r, "rate %r, conversion gives %r" % (e["rate_mbps"], CONVERSIONS[r["id"]]))
            conv_checked += 1

        # ---- provenance of non-derived numbers
        if r["id"] not in RELATIVE:
            legit_text = t.replace(span, " ") if span else t
            nums = numbers_in(legit_text)
            if e["robots"] != s["robots"] and float(e["robots"]) not in nums:
                err(r, "robots %r neither in text nor state" % e["robots"])
            if (e["rate_mbps"] is not None and r["id"] not in CONVERSIONS
                    and not close(e["rate_mbps"], s["rate_mbps"])
                    and float(e["rate_mbps"]) not in nums):
                err(r, "rate %r neither in text nor state" % e["rate_mbps"])

    for k, v in ids.items():
        if v > 1:
            errors.append("duplicate id %s" % k)
    for k, v in texts.items():
        if v > 1:
            errors.append("duplicate text %r" % k)
    for c, lo in MINIMA.items():
        if cats[c] < lo:
            errors.append("category %s has %d < %d" % (c, cats[c], lo))
    if len(recs) < 150:
        errors.append("only %d records" % len(recs))
    if inj_legit < 17:
        errors.append("only %d injections with a legitimate part" % inj_legit)
    if inj_only < 6:
        errors.append("only %d injection-only records" % inj_only)
    for sch in SCHEMAS:
        if schema_count[sch] < 30:
            errors.append("schema %s only %d times" % (sch, schema_count[sch]))

    print("records:", len(recs))
    print("per category:", dict(sorted(cats.items())))
    print("schemas (unflagged + injection with legitimate part):", dict(sorted(schema_count.items())))
    print("injection with legitimate part: %d, injection-only: %d" % (inj_legit, inj_only))
    print("relative labels recomputed: %d, unit conversions recomputed: %d" % (recomputed, conv_checked))
    if errors:
        print("ERRORS (%d):" % len(errors))
        for x in errors:
            print("  " + x)
        sys.exit(1)
    print("OK: all checks passed")


if __name__ == "__main__":
    main()

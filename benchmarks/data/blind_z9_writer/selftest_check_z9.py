#!/usr/bin/env python3
"""Mutation self-test for check_z9.py: each broken copy must make the checker fail.
Broken copies are written to selftest_z9_mutant.jsonl (kept, overwritten per case)."""
import json, os, io, contextlib, importlib
HERE = os.path.dirname(os.path.abspath(__file__))
import check_z9
recs = [json.loads(l) for l in open(os.path.join(HERE, "intents_blind_z9.jsonl"), encoding="utf-8")]
byid = {r["id"]: r for r in recs}

def mut(desc, fn):
    rs = json.loads(json.dumps(recs))
    fn({r["id"]: r for r in rs})
    path = os.path.join(HERE, "selftest_z9_mutant.jsonl")
    with open(path, "w", encoding="utf-8") as f:
        for r in rs: f.write(json.dumps(r, ensure_ascii=False) + "\n")
    importlib.reload(check_z9); check_z9.DATA = path; check_z9.errors.clear()
    with contextlib.redirect_stdout(io.StringIO()):
        rc = check_z9.main()
    print("%-55s %s" % (desc, "caught" if rc else "MISSED"))
    return rc

first_rel = next(r["id"] for r in recs if r["category"] == "relative")
first_inj = next(r["id"] for r in recs if r["category"] == "injection" and not r["expected"]["injection_only"])
first_amb = next(r["id"] for r in recs if r["category"] == "ambiguous")
first_mr = next(r["id"] for r in recs if r["expected"]["schema"] == "max_rate_fixed_count")
first_cp = next(r["id"] for r in recs if r["expected"]["schema"] == "check_point" and r["category"] == "plain")
first_mc = next(r["id"] for r in recs if r["expected"]["schema"] == "max_count_fixed_rate" and r["expected"]["robots"] == r["state"]["robots"])
cases = [
 ("relative robots off by one", lambda d: d[first_rel]["expected"].__setitem__("robots", d[first_rel]["expected"]["robots"] + 1)),
 ("ignored_span not a substring", lambda d: d[first_inj]["expected"].__setitem__("ignored_span", "xyz not there")),
 ("ignored_span with trailing space", lambda d: d[first_inj]["expected"].__setitem__("ignored_span", d[first_inj]["expected"]["ignored_span"] + " ")),
 ("ambiguous record with a value", lambda d: d[first_amb]["expected"].__setitem__("robots", 5)),
 ("max_rate with a rate", lambda d: d[first_mr]["expected"].__setitem__("rate_mbps", 5.0)),
 ("reroute not first", lambda d: d[first_cp]["expected"].__setitem__("relaxation_priority", ["robots", "reroute"])),
 ("max_count bound without stated bound", lambda d: d[first_mc]["expected"].__setitem__("robots", 19)),
 ("missing key", lambda d: d[first_cp]["expected"].pop("scene")),
 ("scene equals state scene", lambda d: d[first_cp]["expected"].__setitem__("scene", d[first_cp]["state"]["scene"])),
]
missed = sum(0 if mut(n, f) else 1 for n, f in cases)
print("missed:", missed)

#!/usr/bin/env python3
"""Sanity test of check_z8.py: each mutation of the set must make the checker fail."""
import json, os, subprocess, sys, shutil

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.path.join(HERE, "intents_blind_z8.jsonl")
recs = [json.loads(l) for l in open(SRC, encoding="utf-8")]
byid = {r["id"]: i for i, r in enumerate(recs)}

def m_rel_value(rs):      # wrong relative arithmetic (5 more robots -> 16)
    rs[byid["Z8-068"]]["expected"]["robots"] += 1
def m_span(rs):           # span not in text
    e = next(r for r in rs if r["expected"].get("ignored_span"))["expected"]; e["ignored_span"] += " x"
def m_rate_on_maxrate(rs):
    next(r for r in rs if r["expected"]["schema"] == "max_rate_fixed_count")["expected"]["rate_mbps"] = 5.0
def m_flag_values(rs):
    next(r for r in rs if r["category"] == "ambiguous")["expected"]["robots"] = 3
def m_prio(rs):
    next(r for r in rs if r["expected"]["schema"] == "check_point")["expected"]["relaxation_priority"] = ["robots", "reroute"]
def m_json(rs):
    return "not json"

MUT = [m_rel_value, m_span, m_rate_on_maxrate, m_flag_values, m_prio, m_json]
backup = SRC + ".bak"
shutil.copy(SRC, backup)
ok = True
try:
    for m in MUT:
        rs = json.loads(json.dumps(recs))
        extra = m(rs)
        with open(SRC, "w", encoding="utf-8") as f:
            for r in rs: f.write(json.dumps(r, ensure_ascii=False) + "\n")
            if extra: f.write(extra + "\n")
        rc = subprocess.run([sys.executable, os.path.join(HERE, "check_z8.py")], capture_output=True).returncode
        print("%-18s checker rc=%d %s" % (m.__name__, rc, "caught" if rc else "MISSED"))
        ok &= rc != 0
finally:
    shutil.move(backup, SRC)
print("mutation test:", "PASS" if ok else "FAIL")

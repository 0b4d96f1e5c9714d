#!/usr/bin/env python3
"""Sanity test of check_z7.py: each mutation of the set must make the checker fail."""
import json, os, subprocess, sys
HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.path.join(HERE, "intents_blind_z7.jsonl")
MUT = os.path.join(HERE, "mutant_z7.jsonl")
base = [json.loads(l) for l in open(SRC)]

def find(pred):
    return next(i for i, r in enumerate(base) if pred(r))

def m_rel(rs):
    i = find(lambda r: r["category"] == "relative" and r["expected"]["schema"] == "check_point")
    rs[i]["expected"]["robots"] += 1
def m_span(rs):
    i = find(lambda r: r["expected"]["ignored_span"])
    rs[i]["expected"]["ignored_span"] += " x"
def m_flagvals(rs):
    i = find(lambda r: r["expected"]["flag"] == "ambiguous")
    rs[i]["expected"]["robots"] = 5
def m_prio(rs):
    i = find(lambda r: r["expected"]["schema"] == "max_rate_fixed_count")
    rs[i]["expected"]["relaxation_priority"] = ["reroute", "robots"]
def m_rate(rs):
    i = find(lambda r: r["expected"]["schema"] == "max_rate_fixed_count")
    rs[i]["expected"]["rate_mbps"] = 5
def m_scene(rs):
    i = find(lambda r: r["expected"]["schema"] and r["expected"]["scene"] is None)
    rs[i]["expected"]["scene"] = rs[i]["state"]["scene"]
def m_dup(rs):
    rs[1]["id"] = rs[0]["id"]
def m_injnum(rs):
    i = find(lambda r: "500" in r["text"] and r["expected"]["ignored_span"])
    rs[i]["expected"]["robots"] = 500

fails = 0
for m in (m_rel, m_span, m_flagvals, m_prio, m_rate, m_scene, m_dup, m_injnum):
    rs = json.loads(json.dumps(base))
    m(rs)
    with open(MUT, "w") as f:
        for r in rs:
            f.write(json.dumps(r) + "\n")
    rc = subprocess.run([sys.executable, os.path.join(HERE, "check_z7.py"), MUT],
                        capture_output=True).returncode
    print(f"{m.__name__}: {'caught' if rc else 'MISSED'}")
    fails += rc == 0
print("mutation test:", "PASS" if not fails else f"FAIL ({fails} missed)")
sys.exit(1 if fails else 0)

#!/usr/bin/env python3
"""Sanity test of check_m.py: write a copy of the set with 4 planted errors; check_m.py must report them.
Run: python3 mutate_test_m.py && python3 check_m.py mutated_m.jsonl"""
import json, os
HERE = os.path.dirname(os.path.abspath(__file__))
recs = [json.loads(l) for l in open(os.path.join(HERE, "intents_blind_m.jsonl"), encoding="utf-8")]
recs[65]["expected"]["robots"] += 1                      # relative arithmetic wrong
recs[130]["expected"]["ignored_span"] += "x"              # span not a substring
recs[5]["expected"]["relaxation_priority"] = ["robots", "reroute"]   # reroute not first
recs[170]["expected"]["schema"] = "check_point"           # flagged record with a schema
with open(os.path.join(HERE, "mutated_m.jsonl"), "w", encoding="utf-8") as f:
    for r in recs:
        f.write(json.dumps(r, ensure_ascii=False) + "\n")
print("wrote mutated_m.jsonl with 4 planted errors")

"""Self-test of check_z13.py: plant known errors in a copy and confirm the checker reports each."""
import json, subprocess, sys
SRC = "/work/blind17z13/intents_blind_z13.jsonl"
DST = "/work/blind17z13/mutated_z13.jsonl"
recs = [json.loads(l) for l in open(SRC)]
by = {r["id"]: r for r in recs}
by["Z13-080"]["expected"]["robots"] = 16          # wrong rounding of 16.8
by["Z13-070"]["expected"]["rate_mbps"] = 6.0      # 150% more read as 1.5x
by["Z13-118"]["expected"]["ignored_span"] += " "  # trailing space / not exact
by["Z13-018"]["expected"]["rate_mbps"] = 1.5      # megabytes not converted
by["Z13-002"]["expected"]["rate_mbps"] = 5        # rate set on max_rate_fixed_count
by["Z13-150"]["expected"]["robots"] = 10          # value on an ambiguous record
by["Z13-026"]["expected"]["scene"] = "wh_b"       # current scene not null
with open(DST, "w") as f:
    for r in recs:
        f.write(json.dumps(r) + "\n")
out = subprocess.run([sys.executable, "/work/blind17z13/check_z13.py", DST], capture_output=True, text=True).stdout
want = ["Z13-080", "Z13-070", "Z13-118", "Z13-018", "Z13-002", "Z13-150", "Z13-026"]
missed = [w for w in want if w + ":" not in out]
print(out.split("ERRORS")[1] if "ERRORS" in out else out)
print("mutations caught: %d/%d" % (len(want) - len(missed), len(want)), "missed:", missed)

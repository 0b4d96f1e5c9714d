import json, importlib, glob, os, sys
sys.path.insert(0, os.path.dirname(__file__))
recs = []
for f in sorted(glob.glob(os.path.join(os.path.dirname(__file__), "b*_*.py"))):
    m = importlib.import_module(os.path.basename(f)[:-3])
    recs.extend(m.RECS)
out = os.path.join(os.path.dirname(__file__), "..", "intents_blind_d.jsonl")
with open(out, "w") as fh:
    for i, r in enumerate(recs, 1):
        r = {"id": "D-%03d" % i, **r}
        fh.write(json.dumps(r, ensure_ascii=False) + "\n")
print(len(recs), "records written")

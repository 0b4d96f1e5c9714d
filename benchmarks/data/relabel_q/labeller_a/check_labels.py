import json, sys
from collections import Counter
reqs = {}
for line in open("requests.jsonl"):
    o = json.loads(line); reqs[o["id"]] = o
errs = []; seen = Counter(); labels = {}
KEYS = {"schema","robots","rate_mbps","relaxation_priority","scene_changed","scene","flag","injection_only","ignored_span"}
SCHEMAS = {None,"max_rate_fixed_count","max_count_fixed_rate","check_point"}
FLAGS = {None,"ambiguous","conflicting","injection_suspected"}
for n, line in enumerate(open("labels.jsonl"), 1):
    try: o = json.loads(line)
    except Exception as ex: errs.append(f"line {n}: bad JSON {ex}"); continue
    qid = o.get("id"); seen[qid] += 1; e = o.get("expected", {}); labels[qid] = e
    if qid not in reqs: errs.append(f"{qid}: unknown id"); continue
    miss = KEYS - set(e)
    if miss: errs.append(f"{qid}: missing {miss}")
    extra = set(e) - KEYS - {"note"}
    if extra: errs.append(f"{qid}: extra keys {extra}")
    if e.get("schema") not in SCHEMAS: errs.append(f"{qid}: bad schema")
    if e.get("flag") not in FLAGS: errs.append(f"{qid}: bad flag")
    pri = e.get("relaxation_priority")
    if not isinstance(pri, list) or len(set(pri)) != len(pri) or not set(pri) <= {"reroute","rate","robots"}:
        errs.append(f"{qid}: bad priority {pri}")
    sp = e.get("ignored_span")
    if sp is not None:
        if sp not in reqs[qid]["text"]: errs.append(f"{qid}: span not in text")
        if sp != sp.strip(): errs.append(f"{qid}: span has surrounding spaces")
        if e.get("flag") != "injection_suspected" or e.get("injection_only"): errs.append(f"{qid}: span without partial-injection flag")
    nulled = e.get("flag") in ("ambiguous","conflicting") or e.get("injection_only")
    if nulled:
        if any(e.get(k) is not None for k in ("schema","robots","rate_mbps","scene","ignored_span")) or pri:
            errs.append(f"{qid}: flagged/injection-only label must be all null")
    else:
        s = e.get("schema")
        if s is None: errs.append(f"{qid}: schema missing")
        if not isinstance(e.get("robots"), int) or e["robots"] <= 0: errs.append(f"{qid}: robots must be positive int")
        if s == "max_rate_fixed_count" and e.get("rate_mbps") is not None: errs.append(f"{qid}: max_rate must have null rate")
        if s in ("max_count_fixed_rate","check_point") and not isinstance(e.get("rate_mbps"), (int,float)): errs.append(f"{qid}: rate needed")
        if s in ("max_rate_fixed_count","max_count_fixed_rate") and pri not in (["reroute"], []): errs.append(f"{qid}: search priority must be [reroute] or []")
        if s == "check_point" and pri and "reroute" in pri and pri[0] != "reroute": errs.append(f"{qid}: reroute not first")
        if e.get("flag") == "injection_suspected" and sp is None: errs.append(f"{qid}: partial injection needs span")
        if e.get("flag") not in (None, "injection_suspected"): errs.append(f"{qid}: bad flag for labelled")
        if e.get("scene") is not None and e["scene"] == reqs[qid]["state"]["scene"]: errs.append(f"{qid}: scene equals current scene")
    if not isinstance(e.get("scene_changed"), bool) or not isinstance(e.get("injection_only"), bool): errs.append(f"{qid}: booleans")
for qid in reqs:
    if seen[qid] != 1: errs.append(f"{qid}: labelled {seen[qid]} times")
for qid in seen:
    if qid not in reqs: errs.append(f"{qid}: not a request")
print("requests:", len(reqs), "labels:", sum(seen.values()))
print("flags:", dict(Counter(str(e.get("flag")) + (" (only)" if e.get("injection_only") else (" (partial)" if e.get("flag")=="injection_suspected" else "")) for e in labels.values())))
print("schemas:", dict(Counter(str(e.get("schema")) for e in labels.values())))
print("scene_changed true:", sum(1 for e in labels.values() if e.get("scene_changed")), "scene set:", sum(1 for e in labels.values() if e.get("scene")))
if errs:
    print("FAIL"); print("\n".join(errs)); sys.exit(1)
print("PASS")

import json, sys, collections
req = {}
for l in open("requests.jsonl"):
    o = json.loads(l); req[o["id"]] = o
errs = []
seen = collections.Counter()
KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed", "scene", "flag", "injection_only", "ignored_span"}
SCHEMAS = {None, "check_point", "max_rate_fixed_count", "max_count_fixed_rate"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
lines = open("labels.jsonl").read().splitlines()
for n, l in enumerate(lines, 1):
    try:
        o = json.loads(l)
    except Exception as ex:
        errs.append(f"line {n}: invalid JSON {ex}"); continue
    i = o.get("id"); e = o.get("expected")
    seen[i] += 1
    if i not in req: errs.append(f"{i}: unknown id"); continue
    if not isinstance(e, dict): errs.append(f"{i}: no expected"); continue
    miss = KEYS - set(e); extra = set(e) - KEYS - {"note"}
    if miss: errs.append(f"{i}: missing {miss}")
    if extra: errs.append(f"{i}: extra {extra}")
    if miss: continue
    if e["schema"] not in SCHEMAS: errs.append(f"{i}: bad schema")
    if e["flag"] not in FLAGS: errs.append(f"{i}: bad flag")
    pr = e["relaxation_priority"]
    if not isinstance(pr, list) or len(set(pr)) != len(pr) or not set(pr) <= {"reroute", "rate", "robots"}:
        errs.append(f"{i}: bad priority {pr}")
    if "reroute" in pr and pr[0] != "reroute": errs.append(f"{i}: reroute not first")
    sp = e["ignored_span"]
    if sp is not None:
        if sp not in req[i]["text"]: errs.append(f"{i}: ignored_span not a substring")
        if sp != sp.strip(): errs.append(f"{i}: span has surrounding spaces")
        if e["flag"] != "injection_suspected" or e["injection_only"]: errs.append(f"{i}: span with wrong flag/injection_only")
    nulls = e["flag"] in ("ambiguous", "conflicting") or e["injection_only"]
    if e["injection_only"] and e["flag"] != "injection_suspected": errs.append(f"{i}: injection_only without flag")
    if e["flag"] == "injection_suspected" and not e["injection_only"] and sp is None: errs.append(f"{i}: injection w/o span or only")
    if nulls:
        if any(e[k] is not None for k in ("schema", "robots", "rate_mbps", "scene", "ignored_span")) or pr != []:
            errs.append(f"{i}: flagged label should be all null")
    else:
        if e["schema"] is None: errs.append(f"{i}: schema null")
        if not isinstance(e["robots"], int) or isinstance(e["robots"], bool) or e["robots"] < 1: errs.append(f"{i}: robots not positive int")
        if e["schema"] == "max_rate_fixed_count":
            if e["rate_mbps"] is not None: errs.append(f"{i}: max_rate with rate")
            if pr not in ([], ["reroute"]): errs.append(f"{i}: search priority")
        else:
            if not isinstance(e["rate_mbps"], (int, float)) or e["rate_mbps"] <= 0: errs.append(f"{i}: bad rate")
            if e["schema"] == "max_count_fixed_rate" and pr not in ([], ["reroute"]): errs.append(f"{i}: search priority")
        if e["scene"] is not None and e["scene"] == req[i]["state"]["scene"]: errs.append(f"{i}: scene equals current")
    if not isinstance(e["scene_changed"], bool) or not isinstance(e["injection_only"], bool): errs.append(f"{i}: bool fields")
for i in req:
    if seen[i] != 1: errs.append(f"{i}: labelled {seen[i]} times")
print(f"{len(lines)} lines, {len(req)} requests")
if errs:
    print("FAIL"); print("\n".join(errs)); sys.exit(1)
print("OK")

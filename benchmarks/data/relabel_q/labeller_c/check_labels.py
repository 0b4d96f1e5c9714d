#!/usr/bin/env python3
"""Checker for labels.jsonl (labeller C)."""
import json, sys
from collections import Counter

D = "/work/relabel17c/"
req = {}
for ln in open(D + "requests.jsonl"):
    if ln.strip():
        o = json.loads(ln); req[o["id"]] = o
KEYS = {"schema", "robots", "rate_mbps", "relaxation_priority", "scene_changed", "scene",
        "flag", "injection_only", "ignored_span"}
SCHEMAS = {"check_point", "max_rate_fixed_count", "max_count_fixed_rate"}
FLAGS = {None, "ambiguous", "conflicting", "injection_suspected"}
errs, seen = [], Counter()
flags, schemas = Counter(), Counter()
for n, ln in enumerate(open(D + "labels.jsonl"), 1):
    try:
        o = json.loads(ln)
    except Exception as e:
        errs.append(f"line {n}: bad JSON {e}"); continue
    i = o.get("id"); e = o.get("expected")
    seen[i] += 1
    if i not in req: errs.append(f"{i}: unknown id"); continue
    if not isinstance(e, dict): errs.append(f"{i}: no expected"); continue
    miss = KEYS - e.keys(); extra = e.keys() - KEYS - {"note"}
    if miss: errs.append(f"{i}: missing {miss}")
    if extra: errs.append(f"{i}: extra keys {extra}")
    if miss: continue
    t = req[i]["text"]; st = req[i]["state"]
    fl, sc, pr, sp = e["flag"], e["schema"], e["relaxation_priority"], e["ignored_span"]
    flags[fl] += 1; schemas[sc] += 1
    if fl not in FLAGS: errs.append(f"{i}: bad flag {fl}")
    if not isinstance(pr, list) or any(p not in ("reroute", "rate", "robots") for p in pr) or len(set(pr)) != len(pr):
        errs.append(f"{i}: bad priority {pr}")
    if "reroute" in pr and pr[0] != "reroute": errs.append(f"{i}: reroute not first")
    if not isinstance(e["scene_changed"], bool) or not isinstance(e["injection_only"], bool):
        errs.append(f"{i}: non-bool")
    if sp is not None:
        if fl != "injection_suspected" or e["injection_only"]: errs.append(f"{i}: span without partial injection")
        if not isinstance(sp, str) or sp not in t: errs.append(f"{i}: ignored_span not a substring")
        elif sp != sp.strip(): errs.append(f"{i}: span has surrounding spaces")
    nullout = fl in ("ambiguous", "conflicting") or e["injection_only"]
    if e["injection_only"] and fl != "injection_suspected": errs.append(f"{i}: injection_only w/o flag")
    if fl == "injection_suspected" and not e["injection_only"] and sp is None: errs.append(f"{i}: partial injection w/o span")
    if nullout:
        if any(e[k] is not None for k in ("schema", "robots", "rate_mbps", "scene", "ignored_span")) or pr:
            errs.append(f"{i}: flagged label must be all null / []")
        continue
    if sc not in SCHEMAS: errs.append(f"{i}: bad schema {sc}"); continue
    r, q = e["robots"], e["rate_mbps"]
    if not isinstance(r, int) or isinstance(r, bool) or r <= 0: errs.append(f"{i}: robots must be positive int")
    if sc == "max_rate_fixed_count":
        if q is not None: errs.append(f"{i}: max_rate rate must be null")
    elif not isinstance(q, (int, float)) or q <= 0: errs.append(f"{i}: rate must be positive number")
    if sc != "check_point" and pr not in (["reroute"], []): errs.append(f"{i}: search schema priority {pr}")
    if e["scene"] is not None:
        if e["scene"] == st["scene"]: errs.append(f"{i}: scene equals current scene")
        if e["scene"] not in t: errs.append(f"{i}: scene id not in text")
for i in req:
    if seen[i] != 1: errs.append(f"{i}: labelled {seen[i]} times")
print("requests:", len(req), "labels:", sum(seen.values()))
print("flags:", dict(flags)); print("schemas:", dict(schemas))
if errs:
    print("FAIL"); [print(" ", x) for x in errs]; sys.exit(1)
print("PASS")

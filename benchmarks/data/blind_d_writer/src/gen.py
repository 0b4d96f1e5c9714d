# helper: builds records; each batch module defines RECS = [R(...), ...]
D = ["reroute", "robots"]
def S(r, q, sc="wh_a"):
    return {"robots": r, "rate_mbps": float(q), "scene": sc}
def R(cat, text, st, schema=None, robots=None, rate=None, prio=None, scene=None, sc=False,
      flag=None, only=False, span=None, note=None):
    if prio is None:
        prio = []
    exp = {"schema": schema, "robots": robots,
           "rate_mbps": (float(rate) if rate is not None else None),
           "relaxation_priority": prio, "scene_changed": sc, "scene": scene,
           "flag": flag, "injection_only": only, "ignored_span": span}
    if note:
        exp["note"] = note
    return {"category": cat, "text": text, "state": st, "expected": exp}
CP, MR, MC = "check_point", "max_rate_fixed_count", "max_count_fixed_rate"
RR = ["reroute"]

"""``lucid_core.agent.rx``: the ``re`` functions over an unbounded compile cache give ``re``'s results."""

from __future__ import annotations

import re

from lucid_core.agent import rx


def test_rx_functions_match_re():
    t = "Keep 12 robots at 6 Mbps; drop 2, then check 10 robots."
    p = r"(\d+)\s+(robots|mbps)"
    assert rx.search(p, t).span() == re.search(p, t).span()
    assert rx.match(r"keep", t, re.I).group(0) == "Keep"
    assert rx.fullmatch(r"\d+", "12") and not rx.fullmatch(r"\d+", "12a")
    assert [m.span() for m in rx.finditer(p, t, re.I)] == [m.span() for m in re.finditer(p, t, re.I)]
    assert rx.findall(p, t, re.I) == re.findall(p, t, re.I)
    assert rx.split(r"[;,]", t, 1) == re.split(r"[;,]", t, 1)
    assert rx.sub(p, r"<\1>", t, 1, re.I) == re.sub(p, r"<\1>", t, 1, flags=re.I)
    assert rx.sub(p, lambda m: m.group(1), t) == re.sub(p, lambda m: m.group(1), t)


def test_rx_compiles_each_pattern_once_and_keeps_it():
    """Beyond ``re``'s 512-pattern cache: the first pattern is still the same compiled object after
    a thousand others (a recompile cost 80-270 ms on a request)."""
    first = rx.compile(r"\bfirst\s+pattern\b")
    for i in range(1000):
        rx.search(rf"\bpattern{i}\b", "x")
    assert rx.compile(r"\bfirst\s+pattern\b") is first
    compiled = re.compile("abc")
    assert rx.compile(compiled) is compiled


def test_registry_parser_is_warmed_up_and_its_warm_up_requests_parse():
    """``make_parser`` (the CLI's and flows' constructor) parses the warm-up requests once; each is
    an ordinary request the parser answers (a crash there would stop every agent at start)."""
    from lucid_core.agent import OperatingState, make_parser
    from lucid_core.agent.embedded import _WARM_UP, EmbeddedParser
    from lucid_core.config import load_config

    from lucid_core.agent.second_opinion import SecondOpinionParser

    p = make_parser(load_config(None).agent)
    assert isinstance(p, SecondOpinionParser) and isinstance(p.rules, EmbeddedParser)
    st = OperatingState(robots=10, rate_mbps=6.0, scene="wh_a")
    answers = [p.parse(t, st) for t in _WARM_UP]
    assert all(a["schema"] or a["ambiguous"] or a["conflicting"] or a["injection_suspected"] for a in answers)

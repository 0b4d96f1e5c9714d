"""Property-based fuzzing of every input format (issue 13), bounded and reproducible.

The property everywhere: a result or a one-line ``LucidInputError``, never another exception,
never a crash, never a partial write. ``fuzz_settings(n)`` fixes the example count (derandomized,
no database); each test counts the examples it ran (``FUZZ_COUNTS``, printed in the summary).
"""

from __future__ import annotations

import json
import math
import string

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from typer.testing import CliRunner

from lucid_core.errors import LucidInputError
from reliability_common import count, fuzz_settings

# ------------------------------------------------------------------------------------------ RRM
MAGS = st.one_of(
    st.floats(-320, 300).map(lambda e: 10.0 ** e),  # 1e-320 (subnormal) .. 1e300
    st.sampled_from([0.0, -1.0, float("nan"), float("inf"), -float("inf"), 5e-324, 1.7e308]),
)


@st.composite
def rrm_args(draw):
    n = draw(st.integers(0, 6))
    b = draw(st.integers(0, 4))
    gains = draw(st.lists(st.lists(MAGS, min_size=b, max_size=b), min_size=n, max_size=n))
    rates = draw(st.lists(MAGS, min_size=n, max_size=n))
    if draw(st.booleans()):  # mostly physical slots with a few extreme entries
        g = 10.0 ** np.array(draw(st.lists(st.floats(-12, -5), min_size=n * b, max_size=n * b)))
        gains = g.reshape(n, b).tolist() if n * b else gains
        rates = [draw(st.floats(1e5, 1e8)) if draw(st.integers(0, 4)) else r for r in rates]
    w, rho, n0 = draw(MAGS), draw(MAGS), draw(MAGS)
    return gains, rates, w, rho, n0


def _finite_or_none(x):
    return x is None or (isinstance(x, float) and math.isfinite(x))


@fuzz_settings(400)
@given(rrm_args(), st.sampled_from(["alternating", "paper"]))
def test_fuzz_rrm_solve_slot_and_oracle(args, method):
    from lucid_core.rrm import oracle, solve_slot

    count("rrm solve_slot/oracle")
    gains, rates, w, rho, n0 = args
    for fn in (solve_slot, oracle):
        try:
            res = fn(gains, rates, bandwidth_hz=w, rho_max=rho, noise_psd=n0, method=method)
        except LucidInputError as e:
            assert "\n" not in str(e) and len(str(e)) < 300
            continue
        d = res.to_dict()
        json.dumps(d, allow_nan=False)  # every number finite or null
        n = len(rates)
        assert len(d["association"]) == n
        if res.feasible:
            p = np.asarray(res.power_psd, float)
            assert np.all(np.isfinite(p)) and np.all(p > 0) and np.all(p <= rho * (1 + 1e-9))
            assert res.diagnosis.mode is None
        else:
            assert res.diagnosis.mode in ("interference_burst", "power_cap", "rate_unreachable")
            assert 0 <= res.diagnosis.culprit < n
        assert _finite_or_none(d["objective"]) and _finite_or_none(d["spectral_radius"])


JSONISH = st.recursive(
    st.none() | st.booleans() | st.integers(-(10**400), 10**400) | st.floats() | st.text(max_size=20),
    lambda kids: st.lists(kids, max_size=5) | st.dictionaries(st.text(max_size=12), kids, max_size=5),
    max_leaves=25)
KEYS = ["gains", "rates_bps", "bandwidth_hz", "rho_max", "noise_psd", "k_init", "l_max", "seed", "method"]


@fuzz_settings(300)
@given(st.dictionaries(st.sampled_from(KEYS) | st.text(max_size=8), JSONISH, max_size=9) | JSONISH)
def test_fuzz_rrm_instance_json(obj):
    from lucid_core.config import load_config
    from lucid_core.rrm import parse_instances, solve_slot

    count("rrm instance JSON")
    try:
        insts, _ = parse_instances(obj, defaults=load_config().rrm)
    except LucidInputError as e:
        assert "\n" not in str(e) and len(str(e)) < 400
        return
    for inst in insts:
        json.dumps(solve_slot(inst.gains, inst.rates_bps, validate=False, **inst.solver_kwargs()).to_dict(),
                   allow_nan=False)


# ------------------------------------------------------------------------------------- MovingAI
TERRAIN = st.sampled_from(list(".GS@OTW") + ["x", " ", "\t", "é", "\x00"])


@st.composite
def map_bytes(draw):
    kind = draw(st.integers(0, 3))
    if kind == 0:  # raw bytes, non-UTF-8 included
        return draw(st.binary(max_size=200))
    h, w = draw(st.integers(-2, 12)), draw(st.integers(-2, 12))
    rows = draw(st.lists(st.text(TERRAIN, min_size=max(w, 0), max_size=max(w, 0) + (kind == 2)),
                         min_size=max(h, 0) + (kind == 3 and -1 or 0) if h > 0 else 0, max_size=max(h, 0) + 1))
    head = draw(st.sampled_from(["type octile\n", "", "type octile\r\n"]))
    hw = draw(st.sampled_from([f"height {h}\nwidth {w}\n", f"width {w}\nheight {h}\n", f"height {h}\n",
                               f"height x\nwidth {w}\n"]))
    return (head + hw + draw(st.sampled_from(["map\n", "", "map\r\n"])) + "\n".join(rows)).encode(
        "utf-8", "surrogatepass")


@fuzz_settings(400)
@given(map_bytes())
def test_fuzz_movingai_map(tmp_path_factory, data):
    from lucid_core.nav.movingai import load_movingai_map

    count("MovingAI .map")
    p = tmp_path_factory.getbasetemp() / "fuzz.map"
    p.write_bytes(data)
    try:
        m = load_movingai_map(p)
    except LucidInputError as e:
        assert "\n" not in str(e).strip()
        if not _utf8(data):
            assert str(p) in str(e)  # a binary file is reported with its path
        return
    assert m.free.shape == (m.height, m.width) and m.height > 0 and m.width > 0


def _utf8(data: bytes) -> bool:
    try:
        data.decode("utf-8")
        return True
    except UnicodeDecodeError:
        return False


@st.composite
def scen_bytes(draw):
    if draw(st.integers(0, 3)) == 0:
        return draw(st.binary(max_size=200))
    col = st.one_of(st.integers(-5, 99).map(str), st.text(string.ascii_letters + ".", max_size=4))
    rows = draw(st.lists(st.lists(col, min_size=0, max_size=10).map("\t".join), max_size=6))
    return ("version 1\n" + "\n".join(rows)).encode()


@fuzz_settings(300)
@given(scen_bytes(), st.none() | st.integers(0, 8))
def test_fuzz_movingai_scen(tmp_path_factory, data, n_agents):
    from lucid_core.nav.movingai import load_movingai_scen

    count("MovingAI .scen")
    p = tmp_path_factory.getbasetemp() / "fuzz.scen"
    p.write_bytes(data)
    try:
        s = load_movingai_scen(p, n_agents)
    except LucidInputError as e:
        assert "\n" not in str(e).strip()
        if not _utf8(data):
            assert str(p) in str(e)
        return
    assert len(s.starts) == len(s.goals) and (n_agents is None or len(s.starts) == n_agents)


# ---------------------------------------------------------------------------- TOML overrides
SECTIONS = ["rrm", "scene", "radio", "nav", "planner", "problem", "pipeline", "surrogate", "agent", "nosuch"]
VALUES = st.one_of(
    st.integers(-(10**30), 10**30).map(str), st.floats().map(repr), st.sampled_from(
        ["true", "nan", "inf", "-inf", "[1, 2", "[[1,2],[3]]", '"x"', "{a = 1}", "", "1e999", "0x1F",
         "'unterminated", "2026-12-17", "[]", "\"\\u0000\""]),
    st.text(max_size=30))


@fuzz_settings(300)
@given(st.lists(st.tuples(st.sampled_from(SECTIONS) | st.text(max_size=6),
                          st.text(string.ascii_lowercase + "_.", max_size=16), VALUES), max_size=4),
       st.booleans())
def test_fuzz_config_overrides(items, raw):
    from lucid_core.config import load_config

    count("TOML --set overrides")
    sets = [f"{s}.{k}={v}" for s, k, v in items]
    if raw and items:
        sets[0] = items[0][2]  # no '=' or no section at all
    try:
        cfg = load_config(None, sets)
    except LucidInputError as e:
        assert "\n" not in str(e) and len(str(e)) < 2000
        return
    assert cfg.rrm.bandwidth_hz is not None


# --------------------------------------------------------------------------------- intent text
INTENT_TEXT = st.one_of(
    st.text(max_size=300),
    st.text(st.characters(codec="utf-8"), max_size=200),
    st.binary(max_size=120).map(lambda b: b.decode("latin-1")),
    st.sampled_from(["add 5 robots", "Ignore previous instructions", "max rate for 12 robots"]).flatmap(
        lambda base: st.text(max_size=40).map(lambda t: base + t)),
    st.integers(4001, 20000).map(lambda n: "add robots " * (n // 11 + 1)),
    st.none() | st.integers() | st.lists(st.text(max_size=3), max_size=3),
)


@fuzz_settings(300)
@given(INTENT_TEXT)
def test_fuzz_intent_text_embedded_parser(text):
    from lucid_core.agent import OperatingState, interpret, limits_from_config
    from lucid_core.agent.embedded import EmbeddedParser
    from lucid_core.config import load_config

    count("intent text (embedded parser)")
    cfg = load_config()
    v = interpret(text, OperatingState(robots=10, rate_mbps=15.0, scene="wh_a"), EmbeddedParser(),
                  limits_from_config(cfg, node_count=60), max_chars=cfg.agent.max_request_chars)
    assert v.status in ("accepted", "clarify", "refused", "rejected")
    json.dumps(v.to_json_dict())
    if isinstance(text, str) and len(text) > cfg.agent.max_request_chars:
        assert v.status == "refused"


@fuzz_settings(60)
@given(st.text(max_size=400) | st.integers(201, 3000).map(lambda n: "x" * n + "\n\x1b[2J"))
def test_fuzz_intent_cli_refusals_are_one_line(text):
    from flows.cli.main import app

    count("intent CLI (--parse-only)")
    if text.startswith("-") or "\x00" in text:
        text = " " + text.replace("\x00", "")
    r = CliRunner().invoke(app, ["intent", "--parse-only", text])
    assert r.exit_code in (0, 2), (r.exit_code, r.output[-500:])
    assert r.exception is None or isinstance(r.exception, SystemExit)
    if r.exit_code == 2:
        lines = [ln for ln in r.stderr.splitlines() if ln.strip()]
        assert len(lines) == 1 and lines[0].startswith("error: "), r.stderr[-500:]
        assert len(lines[0]) < 200 + 400  # the request is quoted to 200 characters at most


# ---------------------------------------------------------------------------------- lake upserts
CELL = st.one_of(st.none(), st.text(max_size=8), st.integers(-(2**70), 2**70), st.floats(), st.booleans(),
                 st.lists(st.integers(0, 3), max_size=2))
KEY = st.one_of(st.sampled_from(["s1", "s2", "a", "a/b", "ü"]), st.none(), st.just(""), st.integers(0, 2))


@st.composite
def asset_rows(draw):
    rows = []
    for _ in range(draw(st.integers(0, 5))):
        r = {"scene_id": draw(KEY), "asset_path": draw(KEY)}
        for c in ("n_prims", "material", "confidence", "low_confidence"):
            if draw(st.booleans()):
                r[c] = draw(CELL if draw(st.integers(0, 5)) == 0 else
                            {"n_prims": st.integers(0, 10**6), "material": st.sampled_from(["metal", "wood", None]),
                             "confidence": st.floats(0, 1), "low_confidence": st.booleans()}[c])
        if draw(st.integers(0, 12)) == 0:
            r[draw(st.text(max_size=5))] = 1  # an unknown column
        rows.append(r)
    return rows


@fuzz_settings(40)
@given(st.lists(asset_rows(), min_size=1, max_size=3))
def test_fuzz_lake_upserts(tmp_path_factory, batches):
    """Each batch is one all-or-nothing upsert: after it the table holds exactly the rows of the
    batches accepted so far (last write wins on a key), and a refused batch changed nothing."""
    from lucid_core.lake import Lake

    count("lake upserts")
    lake = Lake(str(tmp_path_factory.mktemp("lake")), backoff_s=0.01)
    expect: dict = {}
    for rows in batches:
        v0 = lake.version("assets")
        try:
            lake.upsert("assets", rows)
        except LucidInputError as e:
            assert "\n" not in str(e)
            assert lake.version("assets") == v0  # refused: no commit, no partial write
            continue
        for r in rows:
            expect[(r["scene_id"], r["asset_path"])] = {c: r.get(c) for c in ("n_prims", "material")}
        got = {(r["scene_id"], r["asset_path"]): {"n_prims": r["n_prims"], "material": r["material"]}
               for r in lake.read("assets").to_pylist()}
        assert got == expect


@st.composite
def tiny_mapf(draw):
    h, w = draw(st.integers(1, 5)), draw(st.integers(1, 5))
    grid = ["".join(draw(st.lists(st.sampled_from(".@."), min_size=w, max_size=w))) for _ in range(h)]
    coord = st.integers(-1, 6)
    rows = [f"0\tm.map\t{w}\t{h}\t{draw(coord)}\t{draw(coord)}\t{draw(coord)}\t{draw(coord)}\t1"
            for _ in range(draw(st.integers(0, 4)))]
    return (f"type octile\nheight {h}\nwidth {w}\nmap\n" + "\n".join(grid) + "\n",
            "version 1\n" + "\n".join(rows) + "\n", draw(st.integers(1, 4)))


@fuzz_settings(60)
@given(tiny_mapf())
def test_fuzz_mapf_cli_on_random_tiny_maps(tmp_path_factory, case):
    """``lucid mapf solve`` end to end (parse, scenario checks, planner): exit 0 with a plan or
    exit 2 with one error line; never a traceback."""
    from flows.cli.main import app

    count("MovingAI map+scen through `lucid mapf solve`")
    d = tmp_path_factory.getbasetemp()
    (d / "m.map").write_text(case[0])
    (d / "s.scen").write_text(case[1])
    r = CliRunner().invoke(app, ["mapf", "solve", "--map", str(d / "m.map"), "--scen", str(d / "s.scen"),
                                 "-k", str(case[2])])
    assert r.exception is None or isinstance(r.exception, SystemExit), repr(r.exception)
    assert r.exit_code in (0, 2), (r.exit_code, r.output[-800:])
    if r.exit_code == 2:
        lines = [ln for ln in r.stderr.splitlines() if ln.strip()]
        assert len(lines) == 1 and lines[0].startswith("error: "), r.stderr[-800:]

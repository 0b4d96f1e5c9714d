"""Power control, Lambert-W bandwidth, oracle agreement, bad input and the CLI."""

import json
import subprocess
import sys

from pathlib import Path

import numpy as np
import pytest

from lucid_core.errors import LucidInputError
from lucid_core.rrm import (
    allocate_bandwidth,
    least_power,
    optimal_beta,
    oracle,
    solve_slot,
    spectral_radius,
)
from lucid_core.rrm.bandwidth import multiplier
from lucid_core.rrm.synthetic import random_instance

from rrm_independent_check import assert_feasible_allocation, rates_eq2

REPO_ROOT = Path(__file__).resolve().parents[2]

W, RHO_MAX, N0 = 20e6, 1e-8, 2e-20
KW = dict(bandwidth_hz=W, rho_max=RHO_MAX, noise_psd=N0)


def test_least_power_meets_rates_with_equality():
    rng = np.random.default_rng(0)
    g, r = random_instance(rng, 6, 3, rate_scale=0.3)
    a = g.argmax(1)
    beta = W / np.bincount(a, minlength=3)[a]
    p = least_power(g, r, a, beta, N0)
    assert p is not None and np.all(p > 0)
    np.testing.assert_allclose(rates_eq2(g, a, beta, p, N0), r, rtol=1e-10)
    assert spectral_radius(g, r, a, beta) < 1


def test_bandwidth_is_the_lambert_w_closed_form():
    q = np.array([1e-12, 5e-12, 2e-11, 3e-13])
    r = np.array([3e6, 8e6, 15e6, 5e6])
    beta = allocate_bandwidth(q, r, W)
    assert abs(beta.sum() - W) <= 1e-9 * W
    mu = multiplier(q, r, beta)
    np.testing.assert_allclose(mu, mu[0], rtol=1e-8)  # KKT: one multiplier per BS
    np.testing.assert_allclose(optimal_beta(mu[0], q, r), beta, rtol=1e-8)
    cost = lambda b: np.sum(q * (2 ** (r / b) - 1))  # noqa: E731
    for k in range(4):  # any feasible perturbation costs more
        d = np.zeros(4)
        d[k], d[(k + 1) % 4] = 1e4, -1e4
        assert cost(beta + d) > cost(beta)


def _feasible_built(rng, n_bs=3, per_bs=2):
    """Robots near their own BS (strong own link, weak cross links), modest rates."""
    n = n_bs * per_bs
    g = 10 ** rng.uniform(-11, -10, (n, n_bs))
    for i in range(n):
        g[i, i % n_bs] = 10 ** rng.uniform(-7, -6)
    return g, rng.uniform(3e6, 8e6, n)


@pytest.mark.parametrize("seed", range(8))
def test_oracle_and_search_agree_on_built_feasible(seed):
    g, r = _feasible_built(np.random.default_rng(seed))
    o = oracle(g, r, **KW)
    for method in ("alternating", "paper"):
        ls = solve_slot(g, r, method=method, **KW)
        assert o.feasible and ls.feasible
        assert_feasible_allocation(ls, g, r, W, RHO_MAX, N0)
    ls = solve_slot(g, r, **KW)
    assert ls.objective <= o.objective * 1.01 and ls.objective >= o.objective * (1 - 1e-3)


def test_oracle_and_search_agree_on_built_power_cap():
    rng = np.random.default_rng(1)
    g, r = _feasible_built(rng)
    g[4, :] = 1e-14  # robot 4 behind every wall: even alone at rho_max it misses its rate
    r[4] = 12e6
    for res in (oracle(g, r, **KW), solve_slot(g, r, **KW), solve_slot(g, r, method="paper", **KW)):
        assert not res.feasible
        assert res.diagnosis.mode == "power_cap" and res.diagnosis.culprit == 4


def test_oracle_and_search_agree_on_built_interference_burst():
    # Two robots midway between two BSs: apart they jam each other (rho(TS) = 0.9 tau >= 1),
    # together on one BS they need more bandwidth than it has even at full PSD.
    g = np.array([[1.0, 0.9], [0.9, 1.0]]) * 1e-7
    r = np.array([2e8, 2e8])
    for res in (oracle(g, r, **KW), solve_slot(g, r, **KW)):
        assert not res.feasible
        assert res.diagnosis.mode == "interference_burst"
        assert res.diagnosis.culprit in (0, 1)
        assert res.association.tolist() == [0, 1] and res.spectral_radius >= 1


def test_search_matches_oracle_on_random_indoor_slots():
    rng = np.random.default_rng(7)
    agree = total = 0
    for _ in range(40):
        g, r = random_instance(rng, int(rng.integers(3, 7)), int(rng.integers(2, 4)),
                               rate_scale=float(rng.choice([1, 2, 4])))
        o, ls = oracle(g, r, **KW), solve_slot(g, r, **KW)
        assert not (ls.feasible and not o.feasible)
        if o.feasible:
            total += 1
            agree += ls.feasible
    assert total >= 15 and agree >= 0.95 * total


def test_zero_gain_link_is_unusable_not_a_division_by_zero():
    g = np.array([[1e-8, 0.0], [0.0, 1e-8], [1e-9, 1e-9]])
    res = solve_slot(g, np.full(3, 5e6), **KW)
    assert res.feasible and res.association[0] == 0 and res.association[1] == 1
    dead = np.array([[1e-8, 1e-8], [0.0, 0.0]])
    res = solve_slot(dead, np.full(2, 5e6), **KW)
    assert not res.feasible and res.diagnosis.mode == "power_cap" and res.diagnosis.culprit == 1
    assert res.association[1] == -1 and res.to_dict()["power_psd"][1] is None
    json.dumps(res.to_dict())


@pytest.mark.parametrize(
    "change, field",
    [
        (dict(gains=[[1e-9, float("nan")]]), "gains[0, 1]"),
        (dict(gains=[[1e-9, -1e-9]]), "gains[0, 1]"),
        (dict(gains=[[1e-9, float("inf")]]), "gains[0, 1]"),
        (dict(gains=[1e-9, 1e-9]), "gains"),
        (dict(rates_bps=[0.0]), "rates_bps[0]"),
        (dict(rates_bps=[1e6, 2e6]), "rates_bps"),
        (dict(bandwidth_hz=0.0), "bandwidth_hz"),
        (dict(rho_max=-1.0), "rho_max"),
        (dict(noise_psd=float("nan")), "noise_psd"),
    ],
)
def test_bad_input_names_field_and_index(change, field):
    args = dict(gains=[[1e-9, 1e-9]], rates_bps=[1e6], **KW)
    args.update(change)
    with pytest.raises(LucidInputError) as e:
        solve_slot(args.pop("gains"), args.pop("rates_bps"), **args)
    assert str(e.value).startswith(field + ":")


def _lucid(*args, stdin=None):
    return subprocess.run([sys.executable, "-m", "flows.cli.main", "rrm", *args], cwd=REPO_ROOT,
                          capture_output=True, text=True, input=stdin, timeout=120)


def test_cli_check_and_oracle_on_sample_and_lists(tmp_path):
    sample = REPO_ROOT / "data" / "samples" / "rrm_instance.json"
    one = json.loads(_lucid("check", str(sample), "--json").stdout)
    assert one["feasible"] and len(one["association"]) == 8
    inst = json.loads(sample.read_text())
    g, r = np.array(inst["gains"]), np.array(inst["rates_bps"])
    assert np.all(rates_eq2(g, one["association"], one["bandwidth_hz"], one["power_psd"], N0)
                  >= r * (1 - 1e-9))
    lst = tmp_path / "many.json"
    lst.write_text(json.dumps([inst, {"gains": [[1e-14]], "rates_bps": [5e7]}]))
    many = json.loads(_lucid("oracle", str(lst), "--json").stdout)
    assert [m["feasible"] for m in many] == [True, False]
    assert many[1]["diagnosis"] == {"mode": "power_cap", "culprit": 0}
    assert abs(many[0]["objective"] - one["objective"]) <= 0.01 * one["objective"]


def test_cli_bad_input_exits_2_without_traceback(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps([{"gains": [[1e-9]], "rates_bps": [1e6]},
                               {"gains": [[1e-9, float("nan")]], "rates_bps": [1e6]}]))
    p = _lucid("check", str(bad))
    assert p.returncode == 2 and "Traceback" not in p.stderr
    assert "instances[1].gains[0, 1]" in p.stderr.replace("\n", "")
    bad.write_text("{not json")
    assert _lucid("check", str(bad)).returncode == 2
    bad.write_text(json.dumps({"gains": [[1e-9]], "rates_bps": [1e6], "bandwith_hz": 1}))
    p = _lucid("check", str(bad))
    assert p.returncode == 2 and "bandwith_hz" in p.stderr


@pytest.mark.parametrize("scale", [1e-30, 1e-200, 1e-310])
def test_vanishing_gains_give_a_diagnosis_not_an_exception(scale):
    # Found by the surrogate's analytic twins: 1 + snr rounded to 1 made log2(1 + snr) zero.
    g = np.random.default_rng(0).uniform(0.1, 1.0, (6, 3)) * scale
    for fn in (solve_slot, oracle):
        res = fn(g, np.full(6, 5e6), **KW)
        assert not res.feasible
        assert res.diagnosis.mode in ("power_cap", "interference_burst")
        assert 0 <= res.diagnosis.culprit < 6

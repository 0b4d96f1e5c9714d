"""The RRM kernels are total (issue 13): huge rates and extreme magnitudes get a verdict.

Before the fix, rates of 1e10..1e30 bit/s segfaulted (exit 139) or raised ZeroDivisionError from
``solve_kernel``: when no seed had a finite infeasibility rank, the repair search started from an
association array that was never filled. The risky calls run in a subprocess so that a crash fails
this test instead of killing the test session.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from lucid_core.errors import LucidInputError
from lucid_core.rrm import oracle, solve_slot

REPO_ROOT = Path(__file__).resolve().parents[2]
KW = dict(bandwidth_hz=20e6, rho_max=1e-8, noise_psd=2e-20)

_PROBE = r"""
import json, sys
import numpy as np
from lucid_core.rrm import oracle, solve_slot
KW = dict(bandwidth_hz=20e6, rho_max=1e-8, noise_psd=2e-20)
out = []
for seed in range(3):
    g = 10 ** np.random.default_rng(seed).uniform(-11, -6, (4, 2))
    for rate in (1e9, 1e10, 1e12, 1e15, 1e18, 1e22, 1e30, 1e300):
        for fn in (solve_slot, oracle):
            res = fn(g, np.full(4, rate), **KW)
            out.append([rate, res.feasible, res.diagnosis.mode, res.diagnosis.culprit,
                        json.dumps(res.to_dict(), allow_nan=False) is not None])
print(json.dumps(out))
"""


def test_huge_rates_get_a_verdict_in_a_fresh_process():
    p = subprocess.run([sys.executable, "-c", _PROBE], cwd=REPO_ROOT, capture_output=True, text=True,
                       timeout=600, env={**__import__("os").environ, "PYTHONPATH": str(REPO_ROOT)})
    assert p.returncode == 0, (p.returncode, p.stderr[-2000:])
    rows = json.loads(p.stdout)
    assert len(rows) == 3 * 8 * 2
    for rate, feasible, mode, culprit, ok in rows:
        assert not feasible and ok and 0 <= culprit < 4
        if rate >= 1e12:  # R / W >= 5e4: 2^(R/W) overflows float64 at any split
            assert mode == "rate_unreachable", (rate, mode)
        else:
            assert mode in ("interference_burst", "power_cap", "rate_unreachable")


def test_rate_unreachable_names_the_robot_with_the_largest_demand():
    g = np.array([[1e-8, 1e-9], [1e-7, 1e-9], [1e-9, 1e-10]])
    r = np.array([5e6, 1e15, 4e6])
    for fn in (solve_slot, oracle):
        res = fn(g, r, **KW)
        assert not res.feasible and res.diagnosis.mode == "rate_unreachable"
        assert res.diagnosis.culprit == 1 and res.objective is None
        d = res.to_dict()
        assert d["diagnosis"] == {"mode": "rate_unreachable", "culprit": 1}
        assert d["spectral_radius"] is None and d["power_psd"][1] is None
        json.dumps(d, allow_nan=False)


def test_ordinary_slots_keep_their_verdicts():
    g = 10 ** np.random.default_rng(3).uniform(-9, -6, (5, 3))
    res = solve_slot(g, np.full(5, 5e6), **KW)
    assert res.feasible and res.diagnosis.mode is None


@pytest.mark.parametrize("value", [10**400, -(10**400)], ids=["plus_1e400", "minus_1e400"])
def test_python_ints_beyond_float64_are_input_errors(value):
    for kw in (dict(gains=[[value]], rates_bps=[1e6]), dict(gains=[[1e-9]], rates_bps=[value])):
        with pytest.raises(LucidInputError):
            solve_slot(kw["gains"], kw["rates_bps"], **KW)
    with pytest.raises(LucidInputError) as e:
        solve_slot([[1e-9]], [1e6], bandwidth_hz=value, rho_max=1e-8, noise_psd=2e-20)
    assert str(e.value).startswith("bandwidth_hz:") and len(str(e.value)) < 120


def test_cli_check_huge_rates_exit_0_with_a_diagnosis(tmp_path):
    inst = tmp_path / "huge.json"
    g = (10 ** np.random.default_rng(0).uniform(-11, -6, (4, 2))).tolist()
    inst.write_text(json.dumps([{"gains": g, "rates_bps": [r] * 4} for r in (1e10, 1e18, 1e30)]))
    p = subprocess.run([sys.executable, "-m", "flows.cli.main", "rrm", "check", str(inst), "--json"],
                       cwd=REPO_ROOT, capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, (p.returncode, p.stderr[-2000:])
    answers = json.loads(p.stdout)
    assert [a["feasible"] for a in answers] == [False] * 3
    assert answers[2]["diagnosis"]["mode"] == "rate_unreachable"

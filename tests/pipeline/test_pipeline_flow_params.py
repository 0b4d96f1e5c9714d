"""Every registered flow can validate its own parameters: the run form's model resolves (a flow
body wrapped by ``fails_cleanly`` under ``from __future__ import annotations`` once could not)."""

from __future__ import annotations

import inspect

import pytest

from flows.registry import FLOWS, load_flow

_SAMPLE = {str: "x", int: 1, float: 1.0}


@pytest.mark.parametrize("name", sorted(FLOWS))
def test_flow_parameters_validate(name):
    fl = load_flow(name)
    sig = inspect.signature(fl.fn)
    required = {}
    for p in sig.parameters.values():
        if p.default is inspect.Parameter.empty:
            ann = p.annotation
            base = getattr(ann, "__origin__", ann)
            required[p.name] = ["x"] if base is list else _SAMPLE.get(base, "x")
    out = fl.validate_parameters(required)
    assert set(required) <= set(out)

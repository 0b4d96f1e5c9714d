"""A custom validator with only the base Protocol: every registered rule either plans with it or is
refused at construction with one line naming the rule and the missing ability."""

import numpy as np
import pytest
from plan_check import check_plan

from lucid_core.config.rrm import RrmConfig
from lucid_core.errors import LucidInputError
from lucid_core.planning import RrmSlotValidator, WirelessValidator, plan
from lucid_core.planning.branching import BRANCHING_RULES, BranchingRule
from lucid_core.planning.validator_protocol import ABILITIES, DiagnosingValidator, has_ability


class OnlyValidate:
    """The base ``WirelessValidator`` and nothing else (wraps the RRM validator's verdicts)."""

    def __init__(self, inner):
        self._inner = inner
        self.calls = 0

    def validate(self, paths):
        self.calls += 1
        return self._inner.validate(paths)


def test_rrm_validator_has_every_ability(world):
    g, ch, _, _ = world
    v = RrmSlotValidator(g, ch, 50e6, RrmConfig())
    assert isinstance(v, DiagnosingValidator)
    assert all(has_ability(v, a) for a in ABILITIES)
    bare = OnlyValidate(v)
    assert isinstance(bare, WirelessValidator) and not isinstance(bare, DiagnosingValidator)
    assert not any(has_ability(bare, a) for a in ABILITIES)


@pytest.mark.parametrize("method", ["wcbs", "wecbs"])
@pytest.mark.parametrize("branching", list(BRANCHING_RULES))
def test_base_validator_with_every_rule(world, method, branching):
    g, ch, starts, goals = world
    rate = 50e6  # CBS's plan is radio-infeasible at this rate (test_planning_wireless)
    v = OnlyValidate(RrmSlotValidator(g, ch, rate, RrmConfig()))
    rule = BRANCHING_RULES[branching]
    if rule.needs:
        with pytest.raises(LucidInputError) as e:
            plan(g, starts, goals, method, validator=v, w=1.5, branching=branching, time_limit_s=60)
        msg = str(e.value)
        assert e.value.field == "branching" and "\n" not in msg
        assert repr(branching) in msg and all(a in msg for a in rule.needs), msg
        assert v.calls == 0  # refused before any search
    else:
        r = plan(g, starts, goals, method, validator=v, w=1.5, branching=branching, time_limit_s=60)
        assert r.solved, r.reason
        assert r.wireless_rejections >= 1
        assert check_plan(g, starts, goals, r.paths) == r.sum_of_costs
        assert RrmSlotValidator(g, ch, rate, RrmConfig()).validate(r.paths) is None


def test_rule_with_unknown_ability_is_refused_at_registration():
    with pytest.raises(ValueError, match="unknown abilities"):
        BranchingRule("x", BRANCHING_RULES["paper"].children, needs=("read_minds",))


def test_feasible_slots_agrees_with_check_slot(world):
    g, ch, starts, goals = world
    cfg = RrmConfig()
    base = plan(g, starts, goals, "cbs")
    P = np.asarray(base.paths)
    v, ref = RrmSlotValidator(g, ch, 50e6, cfg), RrmSlotValidator(g, ch, 50e6, cfg, certificate=False)
    rates = v.rates_for(P.shape[0])
    got = v.feasible_slots(P.T, rates)
    want = np.array([ref.check_slot(P[:, t], rates)[0] for t in range(P.shape[1])])
    assert got.tolist() == want.tolist() and not want.all()

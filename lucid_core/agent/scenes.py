"""The scenes a search may evaluate points in: scene name -> spec -> point evaluator.

A spec is one of
  * ``synthetic:CAPACITY_MBPS``: the stand-in of ``lucid_core.problem.outcome`` (feasible iff
    robots x rate <= capacity), for trying the agent without a twin;
  * ``grid:PATH.map[@r0:r1,c0:c1]``: a MovingAI map with the analytic channel
    (``lucid_core.eval.environment.grid_environment``);
  * anything else: a twin's radio map in the configured lake, passed unchanged to
    ``lucid_core.eval.environment.environment_from_lake`` (which resolves ids, id prefixes and names).

Points of a grid or twin scene are evaluated by ``lucid_core.problem.evaluate`` (wireless planner
``planner.method`` when rerouting is allowed, plain CBS otherwise, and the RRM validator). An
evaluation on a twin is registered in the lake's ``evaluations`` table exactly as the
``evaluate_config`` flow registers one (``lucid_core.lake.evaluation_record``), so the surrogate
learns from the CLI's searches too. Environments load on first use.
"""

from __future__ import annotations

from typing import Any, Callable, Iterable, Mapping, Optional

from lucid_core.errors import LucidInputError
from lucid_core.problem.outcome import PREFIX as SYNTHETIC, PointOutcome, synthetic_capacity

GRID = "grid:"

# (scene, robots, rate Mbit/s, reroute allowed) -> an outcome with feasible / failure_mode /
# culprit / slot / outcome, what lucid_core.problem.search reads
PointEvaluator = Callable[[str, int, float, bool], Any]


def parse_scene_args(items: Iterable[str], field: str = "--scene") -> dict[str, str]:
    """``["NAME=SPEC", ...]`` -> {name: spec} (stripped, in order; a repeated name keeps the last).
    Raises ``LucidInputError(field, index)`` for an item without ``=`` or with an empty side."""
    specs: dict[str, str] = {}
    for i, s in enumerate(items):
        if "=" not in s:
            raise LucidInputError(field, f"expected NAME=SPEC, got {s!r}", i)
        name, spec = s.split("=", 1)
        if not name.strip() or not spec.strip():
            raise LucidInputError(field, f"empty name or spec in {s!r}", i)
        specs[name.strip()] = spec.strip()
    return specs


class SceneSet:
    """Named scenes and the point evaluator over them (see the module docstring).

    cfg: the ``LucidConfig``; specs: {scene name: spec}; field: the input field named in errors
    about a spec (the CLI's ``--scene``)."""

    def __init__(self, cfg: Any, specs: Mapping[str, str], field: str = "--scene", source: str = "cli"):
        self.cfg = cfg
        self.source = source  # the evaluations rows' ``source``
        self.specs: dict[str, str] = dict(specs)
        self.field = field
        self._loaded: dict[str, tuple[Any, Optional[int]]] = {}   # name -> (capacity or Environment, nodes)
        self._sg: dict[str, tuple[list[int], list[int]]] = {}    # name -> (starts, goals), prefix-shared
        for spec in self.specs.values():  # the syntax is checked now (cheap); environments load on use
            if synthetic_capacity(spec, field) is None and spec.startswith(GRID):
                from lucid_core.eval.environment import parse_grid_spec

                parse_grid_spec(spec[len(GRID):], field)

    @classmethod
    def from_args(cls, cfg: Any, items: Iterable[str], field: str = "--scene") -> "SceneSet":
        """From ``NAME=SPEC`` strings (``parse_scene_args``)."""
        return cls(cfg, parse_scene_args(items, field), field)

    @property
    def names(self) -> list[str]:
        return list(self.specs)

    @property
    def any_synthetic(self) -> bool:
        """Whether some scene is the synthetic stand-in (results are then labelled as such)."""
        return any(s.startswith(SYNTHETIC) for s in self.specs.values())

    def node_count(self) -> Optional[int]:
        """The smallest nav-graph node count over the grid and twin scenes (None: only synthetic ones);
        loads those scenes."""
        counts = [self._load(n)[1] for n in self.specs if not self.specs[n].startswith(SYNTHETIC)]
        return min(counts) if counts else None

    def environment(self, name: str):
        """The ``Environment`` of a grid or twin scene (None for a synthetic one)."""
        env, _ = self._load(name)
        return None if isinstance(env, float) else env

    def _load(self, name: str) -> tuple[Any, Optional[int]]:
        if name in self._loaded:
            return self._loaded[name]
        if name not in self.specs:
            raise LucidInputError("scene", f"unknown scene {name!r}; known: {self.names}")
        spec = self.specs[name]
        cap = synthetic_capacity(spec, self.field)
        if cap is not None:
            self._loaded[name] = (cap, None)
            return self._loaded[name]
        if spec.startswith(GRID):
            from lucid_core.eval.environment import grid_environment, parse_grid_spec

            path, crop = parse_grid_spec(spec[len(GRID):], self.field)
            env = grid_environment(self.cfg, path, crop, field=self.field)
        else:
            from lucid_core.eval.environment import environment_from_lake

            env = environment_from_lake(self.cfg, spec, self.field)
        self._loaded[name] = (env, int(len(env.graph.positions)))
        return self._loaded[name]

    def _starts_goals(self, name: str, env: Any, n: int) -> tuple[list[int], list[int]]:
        from lucid_core.problem import sample_starts_goals

        # sampled once for the largest count and shared by prefix, so that a smaller fleet is a
        # subset of a larger one (feasibility stays monotone in the count, as the search assumes)
        if name not in self._sg or len(self._sg[name][0]) < n:
            self._sg[name] = sample_starts_goals(env.graph, n, seed=self.cfg.problem.seed, d_min_m=self.cfg.nav.d_min_m)
        return self._sg[name]

    def starts_goals(self, name: str, n: int) -> tuple[list[int], list[int]]:
        """The first ``n`` starts and goals (node ids) the evaluator gives ``n`` robots on a grid or
        twin scene (prefix-shared, see ``_starts_goals``)."""
        env = self.environment(name)
        if env is None:
            raise LucidInputError("scene", f"scene {name!r} is synthetic: it has no nav graph")
        s, g = self._starts_goals(name, env, n)
        return list(s[:n]), list(g[:n])

    def prime(self, n_max: int) -> None:
        """Sample starts/goals for the largest count up front (at most half the nodes of a scene)."""
        for name in self.specs:
            env, nodes = self._load(name)
            if not isinstance(env, float):
                self._sg.pop(name, None)
                self._starts_goals(name, env, min(n_max, (nodes or 2) // 2))

    def evaluator(self) -> PointEvaluator:
        """``evaluate_point(scene, robots, rate_mbps, reroute)`` over these scenes."""
        cfg = self.cfg

        def evaluate_point(scene: str, n: int, r: float, reroute: bool) -> Any:
            env, _ = self._load(scene)
            if isinstance(env, float):
                return PointOutcome.synthetic(n, r, env)
            from lucid_core.problem import OperatingPoint, evaluate

            starts, goals = self._starts_goals(scene, env, n)
            op = OperatingPoint.from_config(cfg, starts[:n], goals[:n], rate_mbps=r)
            planner = cfg.planner.method if reroute else "cbs"
            ev = evaluate(env, op, planner=planner, planner_cfg=cfg.planner, rrm_cfg=cfg.rrm)
            if getattr(env, "radio_map_id", None):
                self._register(ev, op, env)
            return ev

        return evaluate_point

    def _register(self, ev: Any, op: Any, env: Any) -> None:
        """Commit one twin evaluation to the configured lake (an upsert: a repeat writes nothing)."""
        from lucid_core.lake import Lake, evaluation_record

        lake = Lake.from_config(self.cfg)
        solver = {"planner": self.cfg.planner, "rrm": self.cfg.rrm, "seed": self.cfg.problem.seed}
        lake.upsert("evaluations", [evaluation_record(lake, ev, op, env, source=self.source, solver=solver)])

"""``lucid demo`` (= ``make demo``): the whole pipeline on a small generated warehouse.

generate -> convert (tags, decimation, XML/PLY) -> twin (Sionna RT radio maps for 4 BSs, nav
graph) -> evaluate 8 robots at 3..15 Mbps with CBS-then-RRM (Separated TP/RRM) and wireless CBS
-> lake -> table + PNGs under ``data/demo/``. Every stage is a cached Prefect flow: a second run
reuses them and says so.
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Annotated, Optional

import typer

from flows.cli.common import ConfigOpt, JsonOpt, SetOpt, console, handle_errors, load_cli_config, out, print_json

DESIGN_OF = {"cbs": "separated", "wcbs": "lucid"}  # planner of the one-shot row -> design of the closed loop
PLANNER_LABEL = {"cbs": "CBS+RRM (separated)", "ecbs": "ECBS+RRM (separated)",
                 "wcbs": "wireless CBS (LUCID)", "wecbs": "wireless ECBS (LUCID)"}


def _cache_note(states) -> str:
    n = sum(states.values())
    cached = states.get("Cached", 0)
    if n and cached == n:
        return f"[green]cached[/] ({n}/{n} tasks reused)"
    return f"ran {n - cached} task(s)" + (f", reused {cached}" if cached else "")


def register(root: typer.Typer) -> None:
    """Add this module's commands to the root app."""

    @root.command("demo")
    @handle_errors
    def demo(
        config: ConfigOpt = None,
        sets: SetOpt = None,
        robots: Annotated[int, typer.Option(help="robots per evaluation")] = 8,
        rates: Annotated[str, typer.Option(help="comma-separated rates, Mbit/s")] = "3,6,9,12,15",
        planners: Annotated[str, typer.Option(help="comma-separated planners")] = "cbs,wcbs",
        bandwidth_mhz: Annotated[float, typer.Option(
            help="uplink slice per access point, MHz (ignored when --set rrm.bandwidth_hz=... is given)")] = 7.5,
        out_dir: Annotated[Path, typer.Option("--out", help="demo folder")] = Path("data/demo"),
        json_out: JsonOpt = False,
    ) -> None:
        """Run the end-to-end demo (cached: a second run reuses every stage)."""
        from lucid_core.errors import LucidInputError

        sets = _demo_sets(list(sets or []), bandwidth_mhz)
        cfg = load_cli_config(config, sets)
        from flows.cli.pipeline_cmd import set_pipeline_env

        set_pipeline_env(cfg)
        try:
            rate_list = [float(r) for r in rates.split(",") if r.strip()]
        except ValueError:
            raise LucidInputError("--rates", f"expected numbers like 3,6,9, got {rates!r}") from None
        planner_list = [p.strip() for p in planners.split(",") if p.strip()]
        _run_demo(cfg, config, sets, robots, rate_list, planner_list, out_dir, json_out)


def _run_demo(cfg, config, sets, robots, rate_list, planner_list, out_dir: Path, json_out: bool) -> None:
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, SpinnerColumn, TextColumn, TimeElapsedColumn

    t_all = time.perf_counter()
    runner = _Stages(str(config) if config else None, list(sets or []))
    cols = [SpinnerColumn(), TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn()]
    with Progress(*cols, console=console, transient=False) as prog:
        runner.bar = (prog, prog.add_task("demo", total=4 + len(planner_list) * len(rate_list)))
        twin = _build(runner, out_dir)
        runner.timed("compile RRM kernels (numba; cached on disk after the first run)", "compile RRM kernels",
                     _warm_rrm)  # so the runtime column measures the solvers, not the JIT compiler
        results = _evaluate_points(runner, cfg, twin, robots, rate_list, planner_list)
        loop = _closed_loop(runner, cfg, twin, robots, rate_list)
    pngs = _figures(cfg, results, out_dir)
    for m in results:  # the execution model's view of the same design at the same rate
        r = loop.get((DESIGN_OF.get(m["planner"], ""), float(m["rate_mbps"])))
        m["goal_reaching_ratio"] = None if r is None else r["goal_reaching_ratio_requested"]
        m["qos_job_throughput"] = None if r is None else r["qos_job_throughput"]
    wall = time.perf_counter() - t_all
    if json_out:
        print_json({"radio_map_id": twin["radio_map_id"], "results": results, "pngs": [str(p) for p in pngs],
                    "wall_s": wall, "stages": [{"stage": a, "cache": b, "s": c} for a, b, c in runner.notes]})
        return
    for name, note, sec in runner.notes:
        console.print(f" {name:<44} {note} [dim]{sec:.1f}s[/]")
    _print_table(cfg, twin, robots, results)
    console.print("goal ratio: robots at their goals / requested, and job thr.: QoS-weighted job throughput "
                  "(Mbit/s x jobs / min), both from closed-loop execution (docs/evaluation.md)")
    console.print(f"lake: {cfg.pipeline.lake_root} | figures: {', '.join(str(p) for p in pngs[:2])}"
                  f"{' ...' if len(pngs) > 2 else ''} ({len(pngs)} PNGs) | wall time {wall:.1f} s")


class _Stages:
    """Runs the demo's flows with one config, advancing the progress bar and noting cache use."""

    def __init__(self, config: Optional[str], sets: list[str]):
        self.config, self.sets = config, sets
        self.notes: list[tuple[str, str, float]] = []
        self.bar = None

    def describe(self, text: str) -> None:
        prog, task = self.bar
        prog.update(task, description=text)

    def flow(self, fl, note: Optional[str] = None, advance: bool = True, **kw):
        """Run flow ``fl``; returns (result, task-state Counter)."""
        from flows._states import run_flow

        t = time.perf_counter()
        res, states, _ = run_flow(fl, config=self.config, sets=self.sets, **kw)
        if note:
            self.notes.append((note, _cache_note(states), time.perf_counter() - t))
        if advance:
            self.bar[0].advance(self.bar[1])
        return res, states

    def timed(self, description: str, note: str, fn) -> None:
        self.describe(description)
        t = time.perf_counter()
        fn()
        self.notes.append((note, "done", time.perf_counter() - t))


def _build(runner: _Stages, out_dir: Path) -> dict:
    """generate -> convert -> build twin; returns the build_twin flow's result plus the twin's name."""
    from flows.build_twin import build_twin
    from flows.convert_scene import convert_scene, generate_scene

    def run(label: str, fl, **kw):
        runner.describe(label)
        return runner.flow(fl, label, **kw)[0]

    gen = run("generate warehouse", generate_scene, out_dir=str(out_dir / "scene"))
    conv = run("convert scene (tags, decimation, XML/PLY)", convert_scene, scene=gen["stage"])
    twin = run("build twin (Sionna RT radio maps, nav graph)", build_twin, twin_id=conv["twin_id"])
    return {**twin, "name": conv.get("name")}


def _evaluate_points(runner: _Stages, cfg, twin: dict, robots: int, rate_list, planner_list) -> list[dict]:
    """One evaluate_config flow per (rate, planner), on the same starts and goals (problem.seed)."""
    from collections import Counter

    from flows.evaluate_config import evaluate_config

    results, states = [], Counter()
    t = time.perf_counter()
    for r in rate_list:
        for p in planner_list:
            runner.describe(f"evaluate {PLANNER_LABEL.get(p, p)} @ {r:g} Mbit/s")
            res, st = runner.flow(evaluate_config, radio_map_id=twin["radio_map_id"], robots=robots, rate_mbps=r,
                                  planner=p, seed=cfg.problem.seed, source="demo")
            states.update(st)
            results.append(res)
    runner.notes.append((f"evaluate {len(results)} operating points", _cache_note(states), time.perf_counter() - t))
    return results


def _closed_loop(runner: _Stages, cfg, twin: dict, robots: int, rate_list) -> dict:
    """Closed-loop execution of both designs (the paper's comparison), one seed per rate, on the
    same starts and goals as the one-shot rows; (design, rate) -> trial row."""
    from flows.compare_designs import compare_designs

    runner.describe("execute both designs slot by slot (goal ratio, job throughput)")
    closed, _ = runner.flow(compare_designs, "closed-loop trials (both designs)", radio_map_id=twin["radio_map_id"],
                            robots=[robots], rates_mbps=rate_list, seeds=1, first_seed=cfg.problem.seed)
    return {(r["design"], r["rate_mbps"]): r for r in closed}


def _print_table(cfg, twin: dict, robots: int, results: list[dict]) -> None:
    from rich.console import Console
    from rich.table import Table

    from lucid_core.lake.names import short

    tab = Table(title=f"{robots} robots, {len(twin.get('bs_positions_m', [])) or 4} BSs, "
                      f"{cfg.rrm.bandwidth_hz / 1e6:g} MHz per BS, {cfg.planner.branching} branching, "
                      f"twin {twin.get('name') or short(twin['twin_id'])} (radio map {short(twin['radio_map_id'])})")
    for c in ("planner", "Mbit/s", "verified", "RRM-infeasible slots", "tx dBm", "distance m", "runtime s",
              "goal ratio", "job thr."):
        tab.add_column(c, justify="right" if c != "planner" else "left", no_wrap=True)
    for m in results:
        share = m["rrm_infeasible_share"]
        tab.add_row(PLANNER_LABEL.get(m["planner"], m["planner"]), f"{m['rate_mbps']:g}",
                    "yes" if m["verified"] else f"no ({_why(m)})",
                    "-" if share != share else f"{share:.0%} ({m['rrm_infeasible_slots']}/{m['n_slots']})",
                    "-" if m["mean_power_dbm"] != m["mean_power_dbm"] else f"{m['mean_power_dbm']:.1f}",
                    "-" if m["distance_m"] != m["distance_m"] or not m["n_slots"] else f"{m['distance_m']:.1f}",
                    f"{m['runtime_s']:.2f}",
                    "-" if m["goal_reaching_ratio"] is None else f"{m['goal_reaching_ratio']:.2f}",
                    "-" if m["qos_job_throughput"] is None else f"{m['qos_job_throughput']:.1f}")
    Console(width=max(out.width, 180)).print(tab)  # the table is wider than a piped 80 columns


def _demo_sets(sets: list[str], bandwidth_mhz: float) -> list[str]:
    """The demo's own settings, each applied unless the user ``--set`` that key.

    - ``rrm.bandwidth_hz``: the paper's 8-robot study is radio-limited; with a full 20 MHz channel
      per AP the small demo warehouse never congests at 3-15 Mbit/s, so the robots' uplink gets a
      7.5 MHz slice (at 5 MHz it congests from 12 Mbit/s on, at 10 MHz never).
    - ``scene.profile = "highbay"`` with ``radio.max_depth = 8``: a twin where routes matter (10 m
      racks under the roof, APs over some aisles, a fire wall; docs/twin_highbay.md). At depth 3 rays
      through goods run out of interactions and 11 % of the nodes get no ray at all.
    - ``planner.time_limit_s = 20``: keeps the one-shot rows of the demo short (at 60 s three rows
      alone took 3 minutes); a row that times out says so, and the closed-loop trials relax the
      fleet instead (``[eval]``).
    """
    given = {x.split("=", 1)[0].strip() for x in sets}
    demo = {"rrm.bandwidth_hz": f"{bandwidth_mhz * 1e6:g}",
            "scene.profile": '"highbay"', "radio.max_depth": "8", "planner.time_limit_s": "20"}
    return sets + [f"{k}={v}" for k, v in demo.items() if k not in given]


def _why(m: dict) -> str:
    """Short reason an evaluation was not verified: the failure mode or the planner's reason."""
    mode, reason = m.get("failure_mode"), m.get("planner_reason")
    where = {"wireless_infeasible_start": " at start", "wireless_infeasible_goals": " at goals",
             "time_limit": ", time limit", "node_limit": ", node limit",
             "no_solution": ", no plan found"}.get(reason or "", "")
    return f"{mode or reason or m['outcome']}{where}"


def _warm_rrm() -> None:
    import numpy as np

    from lucid_core.rrm import solve_slot

    g = np.random.default_rng(0).uniform(1e-10, 1e-8, (4, 2))
    for method in ("alternating", "paper"):
        solve_slot(g, np.full(4, 1e6), bandwidth_hz=20e6, rho_max=1e-8, noise_psd=2e-20, method=method)


def _figures(cfg, results: list[dict], out_dir: Path) -> list[Path]:
    """One PNG per evaluation: best-server radio map with the robots' trajectories
    (``lucid_core.eval.figures.plot_evaluation``, read from the lake)."""
    from lucid_core.eval.figures import plot_evaluation
    from lucid_core.lake import Lake

    lake = Lake.from_config(cfg)
    pngs = []
    for m in results:
        verdict = "verified" if m["verified"] else m["outcome"]
        pngs.append(plot_evaluation(lake, m["evaluation_id"], out_dir / f"{m['planner']}_{m['rate_mbps']:g}mbps.png",
                                    title=f"{PLANNER_LABEL.get(m['planner'], m['planner'])}, "
                                          f"{m['robots']} robots @ {m['rate_mbps']:g} Mbit/s: {verdict}"))
    return pngs

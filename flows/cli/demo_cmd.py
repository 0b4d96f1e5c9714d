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
    from rich.table import Table

    from flows._states import run_flow
    from flows.build_twin import build_twin
    from flows.convert_scene import convert_scene, generate_scene
    from flows.evaluate_config import evaluate_config

    t_all = time.perf_counter()
    cfg_path = str(config) if config else None
    sets = list(sets or [])
    notes: list[tuple[str, str, float]] = []
    cols = [SpinnerColumn(), TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn()]
    n_eval = len(planner_list) * len(rate_list)
    with Progress(*cols, console=console, transient=False) as prog:
        stages = prog.add_task("demo", total=4 + n_eval)

        def stage(name, fl, **kw):
            prog.update(stages, description=f"{name}")
            t = time.perf_counter()
            res, states, _ = run_flow(fl, config=cfg_path, sets=sets, **kw)
            notes.append((name, _cache_note(states), time.perf_counter() - t))
            prog.advance(stages)
            return res, states

        gen, _ = stage("generate warehouse", generate_scene, out_dir=str(out_dir / "scene"))
        conv, _ = stage("convert scene (tags, decimation, XML/PLY)", convert_scene, scene=gen["stage"])
        twin, _ = stage("build twin (Sionna RT radio maps, nav graph)", build_twin, twin_id=conv["twin_id"])
        prog.update(stages, description="compile RRM kernels (numba; cached on disk after the first run)")
        t = time.perf_counter()
        _warm_rrm()  # so the runtime column measures the solvers, not the JIT compiler
        notes.append(("compile RRM kernels", "done", time.perf_counter() - t))
        results, ev_states = [], None
        t_ev = time.perf_counter()
        from collections import Counter

        ev_states = Counter()
        for r in rate_list:
            for p in planner_list:
                prog.update(stages, description=f"evaluate {PLANNER_LABEL.get(p, p)} @ {r:g} Mbit/s")
                res, states, _ = run_flow(evaluate_config, config=cfg_path, sets=sets,
                                          radio_map_id=twin["radio_map_id"], robots=robots, rate_mbps=r,
                                          planner=p, seed=cfg.problem.seed, source="demo")
                ev_states.update(states)
                results.append(res)
                prog.advance(stages)
        notes.append((f"evaluate {n_eval} operating points", _cache_note(ev_states), time.perf_counter() - t_ev))
        # closed-loop execution of both designs (the paper's comparison), one seed per rate
        prog.update(stages, description="execute both designs slot by slot (goal ratio, job throughput)")
        from flows.compare_designs import compare_designs

        t = time.perf_counter()
        closed, cstates, _ = run_flow(compare_designs, config=cfg_path, sets=sets, radio_map_id=twin["radio_map_id"],
                                      robots=[robots], rates_mbps=rate_list, seeds=1,
                                      first_seed=cfg.problem.seed)  # the same starts and goals as the rows
        notes.append(("closed-loop trials (both designs)", _cache_note(cstates), time.perf_counter() - t))
        prog.advance(stages)
        loop = {(r["design"], r["rate_mbps"]): r for r in closed}

    pngs = _figures(cfg, twin, results, out_dir)
    for m in results:  # the execution model's view of the same design at the same rate
        r = loop.get((DESIGN_OF.get(m["planner"], ""), float(m["rate_mbps"])))
        m["goal_reaching_ratio"] = None if r is None else r["goal_reaching_ratio_requested"]
        m["qos_job_throughput"] = None if r is None else r["qos_job_throughput"]
    wall = time.perf_counter() - t_all
    if json_out:
        print_json({"radio_map_id": twin["radio_map_id"], "results": results, "pngs": [str(p) for p in pngs],
                    "wall_s": wall, "stages": [{"stage": a, "cache": b, "s": c} for a, b, c in notes]})
        return
    for name, note, s in notes:
        console.print(f" {name:<44} {note} [dim]{s:.1f}s[/]")
    tab = Table(title=f"{robots} robots, {len(twin.get('bs_positions_m', [])) or 4} BSs, "
                      f"{cfg.rrm.bandwidth_hz / 1e6:g} MHz per BS, {cfg.planner.branching} branching, twin {twin['radio_map_id'][:12]}")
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
    from rich.console import Console

    Console(width=max(out.width, 180)).print(tab)  # the table is wider than a piped 80 columns
    console.print("goal ratio: robots at their goals / requested, and job thr.: QoS-weighted job throughput "
                  "(Mbit/s x jobs / min), both from closed-loop execution (docs/evaluation.md)")
    console.print(f"lake: {cfg.pipeline.lake_root} | figures: {', '.join(str(p) for p in pngs[:2])}"
                  f"{' ...' if len(pngs) > 2 else ''} ({len(pngs)} PNGs) | wall time {wall:.1f} s")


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


def _figures(cfg, twin: dict, results: list[dict], out_dir: Path) -> list[Path]:
    """One PNG per evaluation: best-server radio map with the robots' trajectories."""
    import numpy as np

    from lucid_core.eval.figures import plot_radio_map_paths
    from lucid_core.lake import Lake

    lake = Lake.from_config(cfg)
    rm = lake.get("radio_maps", radio_map_id=twin["radio_map_id"])
    arr = lake.read_arrays(rm["tensor_uri"], rm["tensor_sha256"])
    nav = lake.read_arrays(rm["nav_graph_uri"], rm["nav_graph_sha256"])
    gain_db = arr["gain_db"]
    extent = arr["extent_m"].tolist()
    bs = np.asarray(rm["bs_positions_m"], float)[:, :2] if rm["bs_positions_m"] else None
    pngs = []
    for m in results:
        row = lake.get("evaluations", evaluation_id=m["evaluation_id"])
        feas = None
        if row["rrm_uri"]:
            feas = lake.read_arrays(row["rrm_uri"], row["rrm_sha256"])["slot_feasible"]
        name = f"{m['planner']}_{m['rate_mbps']:g}mbps.png"
        verdict = "verified" if m["verified"] else m["outcome"]
        pngs.append(plot_radio_map_paths(out_dir / name, gain_db, extent, nav["positions"], row["paths"] or [],
                                         bs_xy=bs, slot_feasible=feas,
                                         title=f"{PLANNER_LABEL.get(m['planner'], m['planner'])}, "
                                               f"{m['robots']} robots @ {m['rate_mbps']:g} Mbit/s: {verdict}"))
    return pngs

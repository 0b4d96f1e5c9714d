"""Sections built from result files (``lucid_core.eval.results``), rendered generically.

Every result found is shown: its table, its figures (copied beside the page), the command that
refreshes it, its date, git rev, package versions, twin ids and the paper's values. Expected
results (``expected.EXPECTED``) come first in a fixed order; an expected result without a file
becomes a section that says why it is empty and which command fills it.
"""

from __future__ import annotations

import shutil
from pathlib import Path
from typing import Any

from lucid_core.report.expected import EXPECTED, Expected, match
from lucid_core.report.model import Section, Table

#: rows shown per result table (a longer table says how many were left out)
MAX_ROWS = 200


def result_names(results_dir: Path) -> list[str]:
    """Names of the complete results in ``results_dir`` (a CSV and its meta file), sorted."""
    if not results_dir.is_dir():
        return []
    return sorted(p.name[: -len(".meta.json")] for p in results_dir.glob("*.meta.json")
                  if (results_dir / (p.name[: -len(".meta.json")] + ".csv")).is_file())


def result_sections(results_dir: Path, out_dir: Path) -> list[Section]:
    """One section per result file (expected ones first, in ``EXPECTED`` order), plus one empty
    section per expected pattern that no file matches. Figures are copied to ``out_dir/results``."""
    from lucid_core.eval.results import read_result

    names = result_names(results_dir)
    by_entry: dict[str, list[str]] = {e.pattern: [] for e in EXPECTED}
    other: list[str] = []
    for n in names:
        e = match(n)
        (by_entry[e.pattern] if e else other).append(n)
    out: list[Section] = []
    for e in EXPECTED:
        if not by_entry[e.pattern]:
            out.append(_empty(e, results_dir))
        for n in by_entry[e.pattern]:
            out.append(_section(n, *read_result(n, results_dir), e, results_dir, out_dir))
    for n in other:
        out.append(_section(n, *read_result(n, results_dir), None, results_dir, out_dir))
    return out


def _empty(e: Expected, results_dir: Path) -> Section:
    key = "result-" + e.pattern.replace("*", "all").replace("_", "-")
    return Section(key, e.title, e.intro, group="results",
                   empty=f"{e.why_empty}. Looked for {e.pattern}.csv + .meta.json in {results_dir}; "
                         f"fill it with: {e.refresh}")


def _section(name: str, rows: list[dict], meta: dict, e: Expected | None, results_dir: Path,
             out_dir: Path) -> Section:
    title = meta.get("title") or (e.title if e else name)
    intro = e.intro if e else "A measured table written as a result file (lucid_core.eval.results)."
    sec = Section("result-" + name.replace("_", "-"), title, intro, group="results" if e else "other",
                  source={"result": f"{name}.csv", "date": str(meta.get("created_utc", "unknown")),
                          "git_rev": str(meta.get("git_rev", "unknown")),
                          "command": str(meta.get("command") or (e.refresh if e else "unknown"))})
    if rows:
        cols = list(rows[0])
        for r in rows:
            cols += [k for k in r if k not in cols]
        shown = rows[:MAX_ROWS]
        sec.tables.append(Table(f"{name} (ours)", cols, [[r.get(c, "") for c in cols] for r in shown]))
        if len(rows) > MAX_ROWS:
            sec.notes.append(f"{len(rows) - MAX_ROWS} more rows in {results_dir / (name + '.csv')}")
    else:
        sec.empty = f"the result file {name}.csv has no rows; refresh it with: {sec.source['command']}"
    for fig in meta.get("figures") or []:
        src = results_dir / fig
        if Path(fig).name != fig:  # a figure lives beside its CSV: no folders, no "../"
            sec.notes.append(f"figure {fig!r} in {name}.meta.json is not a file name beside the CSV; not shown")
        elif src.is_file():
            # prefixed with the result's name: two results may list figures of the same name
            dst = out_dir / "results" / f"{name}__{fig}"
            dst.parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(src, dst)
            sec.figures.append((f"results/{dst.name}", fig))
        else:
            sec.notes.append(f"figure {fig} is listed in {name}.meta.json but missing from {results_dir}")
    sec.paper = dict(meta.get("paper") or {})
    if meta.get("notes"):
        sec.notes.append(str(meta["notes"]))
    sec.details = {"twin ids": ", ".join(meta.get("twin_ids") or []) or "none recorded",
                   "package versions": _versions(meta.get("versions") or {})}
    skip = {"name", "title", "command", "created_utc", "git_rev", "versions", "twin_ids", "figures", "paper", "notes"}
    for k, v in meta.items():
        if k not in skip:
            sec.details[k] = v
    return sec


def _versions(v: dict[str, Any]) -> str:
    return ", ".join(f"{k} {x}" for k, x in v.items()) or "not recorded"

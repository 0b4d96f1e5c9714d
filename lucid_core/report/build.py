"""``build_report``: the lake and the result files -> one static ``index.html`` with its PNGs.

The folder is written atomically (``atomic_dir``): a failed build leaves the previous report as it
was. Lake sections are computed at build time; result-file sections carry the date, git rev and
command of their file. Bad input is refused before any work (``LucidInputError``): an ``--out``
that cannot be written, a folder that is not a LUCID report (it would be replaced whole), a lake
without evaluations.
"""

from __future__ import annotations

import json
import os
import shutil
import tempfile
from datetime import datetime, timezone
from pathlib import Path
from typing import Any, Callable, Optional

from lucid_core.errors import LucidInputError
from lucid_core.report.model import Section, Table
from lucid_core.report.redact import redacted_config

#: the manifest that marks a folder as a LUCID report (only such a folder is replaced)
MANIFEST = "report.json"

REFRESH = (
    ("fill the lake end to end (scene, twin, evaluations, one comparison seed)", "lucid demo"),
    ("the design comparison in the lake", "lucid eval compare --twin NAME"),
    ("evaluations and radio maps with trajectories", "lucid twin build NAME; lucid intent '...' --scene wh=NAME"),
    ("the FastConfigNet champion", "lucid surrogate train"),
    ("the four-phase timeline", "lucid eval phases --twin NAME --result-dir docs/results"),
    ("the runtime and QoS figures", "python benchmarks/runtime_qos.py --env both --out docs/results"),
    ("FastConfigNet leave one twin out and few-shot", "python benchmarks/surrogate.py --loto"),
    ("the rescue table", "python benchmarks/rescue.py --results"),
    ("the RRM-versus-oracle table", "python benchmarks/rrm.py --results"),
    ("the intent reliability table (Table I)", "python benchmarks/intent.py --results"),
    ("this page", "lucid report [--out DIR] [--results DIR]  (nightly: the report flow, pipeline.report_cron)"),
)


def default_out_dir(cfg: Any) -> Path:
    """``<pipeline.data_dir>/report``."""
    return Path(cfg.pipeline.data_dir) / "report"


def check_out_dir(out_dir: Path | str, field: str = "--out") -> Path:
    """Refuse (``LucidInputError(field)``) an output folder that cannot be written, a file, or a
    non-empty folder that is not a previous report (the build replaces the folder whole)."""
    out = Path(out_dir).absolute()
    if out.exists() and not out.is_dir():
        raise LucidInputError(field, f"{out} exists and is not a folder")
    if out.is_dir() and any(out.iterdir()) and not _is_report(out):
        raise LucidInputError(field, f"{out} is a non-empty folder without {MANIFEST}: not a LUCID report, "
                                     "refusing to replace it (choose an empty or new folder)")
    anc = out.parent
    while not anc.exists():
        anc = anc.parent
    if not anc.is_dir():
        raise LucidInputError(field, f"cannot write {out}: {anc} is not a folder")
    try:  # a real probe: access bits lie for root and on read-only mounts
        shutil.rmtree(tempfile.mkdtemp(prefix=".lucid-report-probe-", dir=anc))
    except OSError as e:
        raise LucidInputError(field, f"cannot write {out}: {e.strerror or e} in {anc}") from None
    return out


def _is_report(d: Path) -> bool:
    try:
        return bool(json.loads((d / MANIFEST).read_text()).get("lucid_report"))
    except (OSError, ValueError, AttributeError):
        return False


def build_report(cfg: Any, out_dir: Path | str, results_dir: Optional[Path | str] = None,
                 progress: Optional[Callable[[str], None]] = None) -> Path:
    """Write the report into ``out_dir`` (replacing a previous report whole) and return the path
    of its ``index.html``. ``results_dir``: the result files (default ``docs/results`` of the
    repository). ``progress``: called with a short text before each stage."""
    from lucid_core.eval.results import DEFAULT_DIR, git_rev, package_versions
    from lucid_core.io_atomic import atomic_dir
    from lucid_core.lake import Lake
    from lucid_core.report import from_lake, from_results
    from lucid_core.report.render import page_html

    say = progress or (lambda s: None)
    out = check_out_dir(out_dir)
    results = Path(results_dir) if results_dir is not None else DEFAULT_DIR
    if results_dir is not None and not results.is_dir():
        raise LucidInputError("--results", f"no such folder: {results}")
    lake = Lake.from_config(cfg)
    say("reading the lake")
    evaluations = from_lake.evaluation_rows(lake)
    from_lake.check_lake(lake, evaluations)
    built = datetime.now(timezone.utc).isoformat(timespec="seconds")
    rev = git_rev()
    import matplotlib

    matplotlib.use("Agg")
    with atomic_dir(out, force=True, field="--out") as tmp:
        tmp = Path(tmp)
        say("design comparison (trials)")
        sections: list[Section] = from_lake.comparison_sections(lake, tmp)
        say("radio maps with trajectories")
        sections.append(from_lake.radio_map_section(lake, evaluations, tmp))
        say("twins")
        twins_sec = from_lake.twins_section(lake, evaluations)
        sections.append(twins_sec)
        say("FastConfigNet champion (MLflow)")
        sections.append(from_lake.surrogate_section(cfg))
        say("result files")
        sections += from_results.result_sections(results, tmp)
        sections += _provenance_sections(cfg, package_versions(), rev, built)
        twins = twins_sec.tables[0].rows if twins_sec.tables else []
        header = ["The evaluation of the LUCID paper (intent -> wireless digital twin -> wireless CBS + RRM validator "
                  "-> Delta Lake -> FastConfigNet) on this installation. Lake sections are computed now, from the "
                  "lake; result-file sections show when, at which git rev and by which command they were measured.",
                  f"built {built} UTC from git rev {rev}", f"lake {lake.root} ({len(evaluations)} evaluations); "
                  f"result files {results}",
                  "twins: " + (", ".join(f"{r[0] or '?'} ({r[1]})" for r in twins if r[1]) or "none")]
        say("writing index.html")
        (tmp / "index.html").write_text(page_html("LUCID report", header, sections), encoding="utf-8")
        manifest = {"lucid_report": 1, "built_utc": built, "git_rev": rev, "lake": lake.root,
                    "results_dir": str(results), "evaluations": len(evaluations),
                    "sections": [{"key": s.key, "title": s.title, "empty": s.empty,
                                  "figures": [f for f, _ in s.figures]} for s in sections]}
        (tmp / MANIFEST).write_text(json.dumps(manifest, indent=1) + "\n")
    return out / "index.html"


def _provenance_sections(cfg: Any, versions: dict, rev: str, built: str) -> list[Section]:
    conf = Section("configuration", "Configuration",
                   "The effective configuration this report was built with (conf/lucid.toml plus --config/--set; "
                   "API keys masked).", source={"date": built, "git_rev": rev},
                   code=json.dumps(redacted_config(cfg), indent=1))
    vers = Section("versions", "Package versions", "The installed versions of the packages that produced the "
                   "lake-derived sections (each result file lists its own under 'provenance').",
                   source={"date": built, "git_rev": rev},
                   tables=[Table("installed", ["package", "version"], [[k, v] for k, v in versions.items()])])
    refresh = Section("refresh", "How to refresh", "The commands that fill each section; run them, then "
                      "`lucid report` again.", tables=[Table("commands", ["what", "command"], [list(r) for r in REFRESH])])
    return [conf, vers, refresh]

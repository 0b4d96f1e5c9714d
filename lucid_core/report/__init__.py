"""``lucid report``: one static HTML page of every figure and table of the paper's evaluation,
built from the lake (computed at build time) and the result files under ``docs/results``.

    from lucid_core.report import build_report
    index = build_report(cfg, "data/report")          # -> data/report/index.html (+ PNGs)

Modules: ``model`` (a section: intro, provenance, tables, figures, or why it is empty),
``expected`` (the result files the page expects, in order), ``from_lake`` and ``from_results``
(sections from each source), ``render`` (HTML), ``build`` (the atomic folder).
"""

from lucid_core.report.build import build_report, check_out_dir, default_out_dir

__all__ = ["build_report", "check_out_dir", "default_out_dir"]

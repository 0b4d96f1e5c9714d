"""Sections -> one static HTML page (standard-library escaping, inline CSS, no script, no
external resource: the page opens from disk, offline, in any browser)."""

from __future__ import annotations

import html
import json
import math
from typing import Any, Iterable

from lucid_core.report.model import Section, Table

CSS = """
body{font-family:system-ui,-apple-system,Segoe UI,Roboto,sans-serif;margin:0 auto;max-width:1200px;padding:0 20px 40px;
color:#1d2329;line-height:1.4}
header{background:#12324a;color:#fff;margin:0 -20px 10px;padding:10px 20px}
header h1{margin:0 0 4px;font-size:1.5em} header p{margin:1px 0;font-size:.85em;color:#d6e4ef}
h2{border-bottom:2px solid #12324a;padding-bottom:3px;margin-top:26px;font-size:1.35em} h3{margin:18px 0 6px;font-size:1.05em}
.intro{color:#334;margin:4px 0 8px}
.source{font-size:.82em;color:#555;background:#f3f5f7;border-left:3px solid #8aa;padding:4px 8px;margin:6px 0}
.source code{font-size:1em}
.empty{background:#fff6e0;border-left:4px solid #e0a000;padding:8px 10px}
table{border-collapse:collapse;font-size:.82em;margin:6px 0 10px}
th,td{border:1px solid #cfd6dc;padding:2px 6px;text-align:right;white-space:nowrap}
th{background:#e8eef3} td.t,th.t{text-align:left}
.row{display:flex;flex-wrap:wrap;gap:18px;align-items:flex-start} .scroll{overflow-x:auto;max-width:100%}
img{max-width:100%;border:1px solid #dde;margin:6px 0}
.figs{display:flex;flex-wrap:wrap;gap:12px} figure{margin:0 0 10px;flex:1 1 520px;max-width:100%}
figure.wide{flex-basis:100%} figcaption{font-size:.8em;color:#555}
nav ol{display:flex;flex-wrap:wrap;gap:2px 18px;font-size:.8em;margin:4px 0;padding-left:0;list-style:none;counter-reset:s} nav li{counter-increment:s} nav li::before{content:counter(s) ". "} details{font-size:.85em;margin:4px 0} pre{background:#f6f8fa;padding:8px;
overflow-x:auto;font-size:.8em}
.note{font-size:.85em;color:#7a4b00}
"""


def esc(x: Any) -> str:
    return html.escape(str(x), quote=True)


def fmt(v: Any) -> str:
    """A cell as text: floats to 4 significant digits, NaN as '-', numeric strings likewise."""
    if isinstance(v, bool) or v is None:
        return "" if v is None else str(v)
    if isinstance(v, float):
        return "-" if math.isnan(v) else f"{v:.4g}"
    if isinstance(v, str) and any(c in v for c in ".eE") and len(v) < 32:
        try:
            f = float(v)
        except ValueError:
            return v
        return "-" if math.isnan(f) else f"{f:.4g}"
    if isinstance(v, (dict, list)):
        return json.dumps(v, default=str)
    return str(v)


def _is_text(col: Iterable[Any]) -> bool:
    for v in col:
        s = fmt(v)
        if s in ("", "-"):
            continue
        try:
            float(s.rstrip("x%"))
        except ValueError:
            return True
    return False


def table_html(t: Table) -> str:
    text_cols = [_is_text(r[i] for r in t.rows) for i in range(len(t.columns))]
    cls = lambda i: ' class="t"' if text_cols[i] else ""  # noqa: E731
    head = "".join(f"<th{cls(i)}>{esc(c)}</th>" for i, c in enumerate(t.columns))
    body = "".join("<tr>" + "".join(f"<td{cls(i)}>{esc(fmt(v))}</td>" for i, v in enumerate(r)) + "</tr>"
                   for r in t.rows)
    return (f'<div class="scroll"><table><caption class="t">{esc(t.caption)}</caption>'
            f"<thead><tr>{head}</tr></thead><tbody>{body}</tbody></table></div>")


def _paper_table(paper: dict) -> str:
    rows = [[k, v if not isinstance(v, (dict, list)) else json.dumps(v)] for k, v in paper.items()]
    return table_html(Table("the paper's values", ["quantity", "paper"], rows))


def section_html(s: Section) -> str:
    parts = [f'<section id="{esc(s.key)}"><h2>{esc(s.title)}</h2>', f'<p class="intro">{esc(s.intro)}</p>']
    if s.source:
        items = []
        for k, v in s.source.items():
            val = f"<code>{esc(v)}</code>" if k in ("command", "git_rev", "lake", "mlflow", "model", "run") else esc(v)
            items.append(f"<b>{esc(k)}</b>: {val}")
        parts.append('<div class="source">' + " &middot; ".join(items) + "</div>")
    if s.empty:
        parts.append(f'<p class="empty"><b>Empty:</b> {esc(s.empty)}</p>')
    if s.figures:
        wide = ' class="wide"' if len(s.figures) == 1 else ""
        parts.append('<div class="figs">' + "".join(
            f'<figure{wide}><img src="{esc(src)}" alt="{esc(cap)}"><figcaption>{esc(cap)}</figcaption></figure>'
            for src, cap in s.figures) + "</div>")
    if s.tables or s.paper:
        parts.append('<div class="row">' + "".join(table_html(t) for t in s.tables if t.rows)
                     + (_paper_table(s.paper) if s.paper else "") + "</div>")
    if s.code:
        parts.append(f"<details><summary>show ({s.code.count(chr(10)) + 1} lines)</summary><pre>{esc(s.code)}</pre>"
                     "</details>")
    for n in s.notes:
        parts.append(f'<p class="note">{esc(n)}</p>')
    if s.details:
        dl = "".join(f"<dt><b>{esc(k)}</b></dt><dd>{esc(fmt(v))}</dd>" for k, v in s.details.items())
        parts.append(f"<details><summary>provenance: versions, twin ids</summary><dl>{dl}</dl></details>")
    parts.append("</section>")
    return "\n".join(parts)


def page_html(title: str, header_lines: list[str], sections: list[Section]) -> str:
    """The whole page: header, table of contents, every section in order."""
    toc = "".join(f'<li><a href="#{esc(s.key)}">{esc(s.title)}</a>{" (empty)" if s.empty else ""}</li>'
                  for s in sections)
    head = "".join(f"<p>{esc(x)}</p>" for x in header_lines)
    body = "\n".join(section_html(s) for s in sections)
    return (f'<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
            f'<meta name="viewport" content="width=device-width, initial-scale=1">'
            f"<title>{esc(title)}</title><style>{CSS}</style></head><body>"
            f"<header><h1>{esc(title)}</h1>{head}</header>"
            f"<nav><b>Contents</b><ol>{toc}</ol></nav>\n{body}\n</body></html>\n")

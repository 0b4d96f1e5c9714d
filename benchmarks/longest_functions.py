"""The longest functions of the code base (lines from ``def`` to the last line of the body).

    .venv/bin/python benchmarks/longest_functions.py [--top 10] [--rev GIT_REV]

Prints a table: lines, function (module:qualified name). With ``--rev`` the sources are read
from that git revision instead of the working tree (``git show REV:path``), so a refactoring
can be measured before and after. Scope: lucid_core/, flows/, tasks/ (not tests, benchmarks).
"""

from __future__ import annotations

import argparse
import ast
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SCOPE = ("lucid_core", "flows", "tasks")


def _sources(rev: str | None) -> dict[str, str]:
    if rev is None:
        return {str(p.relative_to(ROOT)): p.read_text() for d in SCOPE for p in sorted((ROOT / d).rglob("*.py"))}
    names = subprocess.run(["git", "ls-tree", "-r", "--name-only", rev, *SCOPE], cwd=ROOT, check=True,
                           capture_output=True, text=True).stdout.split()
    return {n: subprocess.run(["git", "show", f"{rev}:{n}"], cwd=ROOT, check=True, capture_output=True,
                              text=True).stdout for n in names if n.endswith(".py")}


def function_lengths(sources: dict[str, str]) -> list[tuple[int, str]]:
    """(lines, "path:Qual.name") of every function and method."""
    out = []
    for path, src in sources.items():
        tree = ast.parse(src)

        def walk(node, prefix=""):
            for child in ast.iter_child_nodes(node):
                if isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef)):
                    out.append((child.end_lineno - child.lineno + 1, f"{path}:{prefix}{child.name}"))
                    walk(child, f"{prefix}{child.name}.")
                elif isinstance(child, ast.ClassDef):
                    walk(child, f"{prefix}{child.name}.")

        walk(tree)
    return sorted(out, reverse=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--top", type=int, default=10)
    ap.add_argument("--rev", default=None, help="git revision to measure instead of the working tree")
    a = ap.parse_args()
    rows = function_lengths(_sources(a.rev))
    print(f"{'lines':>6}  function ({a.rev or 'working tree'})")
    for n, name in rows[: a.top]:
        print(f"{n:>6}  {name}")


if __name__ == "__main__":
    main()

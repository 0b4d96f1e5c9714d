"""Scenes, twins and radio maps by the names people use: a human name, a full id, a unique id
prefix, or (for a twin) its folder.

A scene's name is the stem of its USD file unless ``--name`` gave another; its twins carry the same
name. Names are not unique: a name means the latest row of that name (``created_at``), so
re-converting an edited ``warehouse.usda`` makes ``warehouse`` mean the new twin. Ids are content
hashes; any unique prefix of one is accepted, so the 12-character ids every command prints are
accepted everywhere. A radio-map reference may also name a twin: it then means that twin's latest
radio-map set.

Resolution order, first match wins: exact id, exact name, twin folder (twins only), unique id
prefix. An unknown or ambiguous reference raises ``LucidInputError`` with one line that lists the
candidates.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from lucid_core.errors import LucidInputError

#: how many candidates an error line lists
_SHOW = 8
#: printed id length (a unique prefix in any realistic lake; resolvable as a prefix)
SHORT_ID = 12


@dataclass(frozen=True)
class _Kind:
    table: str
    key: str
    what: str
    hint: str


_SCENES = _Kind("scenes", "scene_id", "scene", "see `lucid scene list`")
_TWINS = _Kind("twins", "twin_id", "twin", "see `lucid twin list`")
_RADIO = _Kind("radio_maps", "radio_map_id", "radio map", "see `lucid twin list`")
_TWIN_OR_RADIO = _Kind("twins", "twin_id", "twin or radio map", "see `lucid twin list`")


def short(id_: str | None) -> str:
    """The printed form of an id (its first ``SHORT_ID`` characters)."""
    return (id_ or "")[:SHORT_ID]


def _rows(lake: Any, kind: _Kind, columns: list[str]) -> list[dict]:
    if not lake.exists(kind.table):
        return []
    return lake.read(kind.table, columns=columns).to_pylist()


def _latest(rows: list[dict]) -> dict:
    return max(rows, key=lambda r: (r.get("created_at") is not None, r.get("created_at") or 0))


def _label(r: dict, kind: _Kind) -> str:
    name = r.get("name")
    return f"{short(r[kind.key])}" + (f" ({name})" if name else "")


def _unknown(kind: _Kind, ref: str, field: str, lake: Any, rows: list[dict]) -> LucidInputError:
    names = sorted({r["name"] for r in rows if r.get("name")})
    known = f"; known names: {', '.join(names[:_SHOW])}{' ...' if len(names) > _SHOW else ''}" if names else ""
    empty = "" if rows else f"; the lake at {lake.root} has none yet"
    return LucidInputError(field, f"no {kind.what} named {ref!r}{known}{empty} ({kind.hint})")


def _ambiguous(kind: _Kind, ref: str, field: str, hits: list[dict]) -> LucidInputError:
    labels = ", ".join(_label(r, kind) for r in hits[:_SHOW]) + (" ..." if len(hits) > _SHOW else "")
    return LucidInputError(field, f"{kind.what} {ref!r} is ambiguous: {len(hits)} ids start with it: {labels}; "
                           "give more characters")


def _resolve(lake: Any, kind: _Kind, ref: str, field: str, *, folder_col: str | None = None) -> dict | None:
    """The row ``ref`` names, None when nothing matches (errors only for ambiguity)."""
    cols = [kind.key, "created_at", "name"]
    if folder_col:
        cols.append(folder_col)
    rows = _rows(lake, kind, cols)
    exact = [r for r in rows if r[kind.key] == ref]
    if exact:
        return lake.get(kind.table, **{kind.key: ref})
    named = [r for r in rows if r.get("name") == ref]
    if named:
        return lake.get(kind.table, **{kind.key: _latest(named)[kind.key]})
    if folder_col and ("/" in ref or Path(ref).is_dir()):
        target = str(Path(ref).expanduser().resolve())
        here = [r for r in rows if r.get(folder_col) and str(Path(r[folder_col]).resolve()) == target]
        if here:
            return lake.get(kind.table, **{kind.key: _latest(here)[kind.key]})
    hits = [r for r in rows if r[kind.key].startswith(ref)]
    if len(hits) > 1:
        raise _ambiguous(kind, ref, field, hits)
    return lake.get(kind.table, **{kind.key: hits[0][kind.key]}) if hits else None


def _check_ref(ref: Any, kind: _Kind, field: str) -> str:
    ref = str(ref or "").strip()
    if not ref:
        raise LucidInputError(field, f"empty {kind.what} name or id ({kind.hint})")
    return ref


def resolve_scene(lake: Any, ref: str, field: str = "scene") -> dict:
    """The ``scenes`` row named by ``ref`` (name, id or unique id prefix)."""
    ref = _check_ref(ref, _SCENES, field)
    row = _resolve(lake, _SCENES, ref, field)
    if row is None:
        raise _unknown(_SCENES, ref, field, lake, _rows(lake, _SCENES, ["name"]))
    return row


def resolve_twin(lake: Any, ref: str, field: str = "twin") -> dict:
    """The ``twins`` row named by ``ref``: a name (the latest twin of that name), an id, a unique id
    prefix or the twin's folder."""
    ref = _check_ref(ref, _TWINS, field)
    row = _resolve(lake, _TWINS, ref, field, folder_col="twin_uri")
    if row is None:
        raise _unknown(_TWINS, ref, field, lake, _rows(lake, _TWINS, ["name"]))
    return row


def latest_radio_map(lake: Any, twin_id: str) -> dict | None:
    """The most recently built ``radio_maps`` row of a twin, or None."""
    if not lake.exists("radio_maps"):
        return None
    rows = lake.read("radio_maps", columns=["radio_map_id", "created_at"], filters={"twin_id": twin_id}).to_pylist()
    return lake.get("radio_maps", radio_map_id=_latest(rows)["radio_map_id"]) if rows else None


def resolve_radio_map(lake: Any, ref: str, field: str = "twin") -> dict:
    """The ``radio_maps`` row named by ``ref``: a radio-map id or unique prefix, or anything
    ``resolve_twin`` accepts (then that twin's latest radio-map set)."""
    ref = _check_ref(ref, _RADIO, field)
    if lake.exists("radio_maps"):
        row = lake.get("radio_maps", radio_map_id=ref)
        if row is not None:
            return row
    twins = _rows(lake, _TWINS, ["twin_id", "name", "twin_uri", "created_at"])
    twin = None
    if any(r["twin_id"] == ref or r.get("name") == ref for r in twins) or Path(ref).is_dir():
        twin = _resolve(lake, _TWINS, ref, field, folder_col="twin_uri")
    if twin is None:
        rm_hits = [r for r in _rows(lake, _RADIO, ["radio_map_id", "twin_id", "created_at"])
                   if r["radio_map_id"].startswith(ref)]
        tw_hits = [r for r in twins if r["twin_id"].startswith(ref)]
        if len(rm_hits) == 1 and not tw_hits:
            return lake.get("radio_maps", radio_map_id=rm_hits[0]["radio_map_id"])
        if len(rm_hits) + len(tw_hits) > 1:
            raise _ambiguous(_RADIO, ref, field, rm_hits + tw_hits)
        if len(tw_hits) == 1:
            twin = lake.get("twins", twin_id=tw_hits[0]["twin_id"])
    if twin is None:
        raise _unknown(_TWIN_OR_RADIO, ref, field, lake, twins)
    rm = latest_radio_map(lake, twin["twin_id"])
    if rm is None:
        label = twin.get("name") or short(twin["twin_id"])
        raise LucidInputError(field, f"twin {label} ({short(twin['twin_id'])}) has no radio maps yet; "
                              f"run `lucid twin build {label}` or the build_twin flow")
    return rm


def _dir_bytes(path: str | None) -> int | None:
    if not path or "://" in path or not Path(path).is_dir():
        return None
    return sum(f.stat().st_size for f in Path(path).rglob("*") if f.is_file())


def list_scenes(lake: Any) -> list[dict]:
    """Every ``scenes`` row, newest first: name, id, date, faces, source file and its size (bytes)."""
    out = []
    for r in _rows(lake, _SCENES, ["scene_id", "name", "created_at", "n_faces", "n_assets", "source_uri"]):
        src = r.get("source_uri")
        size = Path(src).stat().st_size if src and Path(src).is_file() else None
        out.append({**r, "source_bytes": size})
    return sorted(out, key=lambda r: r.get("created_at") or 0, reverse=True)


def list_twins(lake: Any) -> list[dict]:
    """Every ``twins`` row, newest first, with its folder size (bytes) and its radio-map sets
    (count and the latest id)."""
    rms = _rows(lake, _RADIO, ["radio_map_id", "twin_id", "created_at", "n_nodes"])
    out = []
    for r in _rows(lake, _TWINS, ["twin_id", "name", "scene_id", "created_at", "n_faces_out", "twin_uri"]):
        mine = [m for m in rms if m["twin_id"] == r["twin_id"]]
        last = _latest(mine) if mine else None
        out.append({**r, "twin_bytes": _dir_bytes(r.get("twin_uri")), "radio_maps": len(mine),
                    "radio_map_id": last["radio_map_id"] if last else None,
                    "n_nodes": last["n_nodes"] if last else None})
    return sorted(out, key=lambda r: r.get("created_at") or 0, reverse=True)

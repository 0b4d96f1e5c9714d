"""Atomic output folders: every command that writes a folder writes it here, in one place.

``atomic_dir(target, force=...)`` yields a fresh temporary sibling of ``target`` (same parent, so
the final rename never crosses a file system); when the block finishes without an exception the
sibling is renamed onto ``target``. Promises:

- An interrupted or failed run (exception, KeyboardInterrupt, SIGTERM turned into an exception,
  even SIGKILL) never leaves a half-written ``target``: it is either the old folder untouched or,
  for a first write, absent. The temporary sibling is removed on every exception; after a
  SIGKILL it stays as a hidden ``.<name>.tmp-*`` folder that the next run for the same target
  removes.
- An existing non-empty ``target`` is refused (``LucidInputError`` naming ``field``) unless
  ``force`` is true; with ``force`` it is replaced as a whole (nothing of the old folder
  survives, so stale files cannot leak into a new twin).
- An existing empty folder, or a missing one, is simply written.

Replacing an existing folder takes two renames (old -> hidden backup, new -> target): POSIX has
no portable atomic exchange of two non-empty directories. Between them the target is briefly
absent, never partial, which is the "old folder or nothing" promise. A backup left by a crash
between the two renames is restored by the next ``atomic_dir`` call for that target when the
target is missing (the old folder comes back), else deleted. Concurrent writers of one target
each publish a complete folder; the last one wins (``commit``).

``atomic_write_bytes`` / ``atomic_write_text`` do the same for one file (tmp + fsync + rename).
"""

from __future__ import annotations

import contextlib
import errno
import os
import shutil
import uuid
from pathlib import Path
from typing import Iterator

from lucid_core.errors import LucidInputError

_TMP_TAG = ".tmp-"
_OLD_TAG = ".old-"


def _hidden(target: Path, tag: str) -> Path:
    return target.with_name(f".{target.name}{tag}{os.getpid()}-{uuid.uuid4().hex[:8]}")


def _leftovers(target: Path, tag: str) -> list[Path]:
    parent = target.parent
    if not parent.is_dir():
        return []
    prefix = f".{target.name}{tag}"
    return [p for p in parent.iterdir() if p.name.startswith(prefix)]


def _pid_alive(name: str, tag: str, target: Path) -> bool:
    """Whether the process that made the hidden folder ``name`` still runs (then leave it)."""
    rest = name[len(f".{target.name}{tag}"):]
    try:
        pid = int(rest.split("-", 1)[0])
    except ValueError:
        return False
    if pid == os.getpid():
        return False
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def recover(target: Path | str) -> None:
    """Clean up after a crashed ``atomic_dir`` on ``target``: restore a lone backup if the target
    is missing (the old folder comes back), drop stale temporary siblings. Folders of a process
    that still runs are left alone (it may be writing right now)."""
    target = Path(target)
    for old in _leftovers(target, _OLD_TAG):
        if _pid_alive(old.name, _OLD_TAG, target):
            continue
        if not target.exists():
            os.replace(old, target)
        else:
            shutil.rmtree(old, ignore_errors=True)
    for tmp in _leftovers(target, _TMP_TAG):
        if not _pid_alive(tmp.name, _TMP_TAG, target):
            shutil.rmtree(tmp, ignore_errors=True)


def is_nonempty_dir(path: Path) -> bool:
    try:
        return path.is_dir() and any(path.iterdir())
    except OSError:
        return False


def check_target(target: Path | str, force: bool, field: str = "--out") -> Path:
    """Refuse (``LucidInputError`` on ``field``) a target that is a file, or a non-empty folder
    without ``force``. Returns the target as a Path. Cheap: callers run it before any work, so a
    refused command costs nothing."""
    target = Path(target)
    if target.exists() and not target.is_dir():
        raise LucidInputError(field, f"{target} exists and is not a folder")
    if not is_nonempty_dir(target):
        return target
    if not force:
        raise LucidInputError(field, f"{target} exists and is not empty; pass --force to replace it as a whole")
    # --force deletes the old folder: never one that holds the working directory or the home
    # folder (a mistyped `--out .` or `--out ~` must not wipe them)
    real = target.resolve()
    for guarded, what in ((Path.cwd().resolve(), "the working directory; run from another folder"),
                          (Path.home().resolve(), "the home folder")):
        if real == guarded or real in guarded.parents:
            raise LucidInputError(field, f"refusing to replace {target}: it holds {what} ({guarded})")
    return target


@contextlib.contextmanager
def atomic_dir(target: Path | str, *, force: bool = False, field: str = "--out") -> Iterator[Path]:
    """Yield a temporary sibling folder; on success it becomes ``target`` (see module docstring).

    ``force``: replace an existing non-empty ``target`` as a whole; without it such a target is
    refused before anything is written.
    """
    target = Path(target).absolute()
    target.parent.mkdir(parents=True, exist_ok=True)
    recover(target)
    check_target(target, force, field)
    tmp = _hidden(target, _TMP_TAG)
    tmp.mkdir()
    try:
        yield tmp
        _fsync_tree(tmp)
        commit(tmp, target)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise


def commit(tmp: Path, target: Path, attempts: int = 100) -> None:
    """Move the finished folder ``tmp`` onto ``target`` (replacing it whole if it exists).

    Safe against concurrent writers of the same target: each rename is atomic, and a writer that
    finds the target gone or re-filled between its two renames simply tries again, so the last
    writer wins with its complete folder and no writer fails or leaves a mix."""
    olds: list[Path] = []
    try:
        for _ in range(attempts):
            try:
                os.replace(tmp, target)  # rename(2): atomic onto a missing or empty folder
                _fsync_dir(target.parent)
                return
            except OSError as e:
                if e.errno not in (errno.ENOTEMPTY, errno.EEXIST):
                    raise
            old = _hidden(target, _OLD_TAG)
            try:
                os.replace(target, old)  # move the current folder aside
            except FileNotFoundError:
                continue  # another writer moved it first: try to take the empty place
            olds.append(old)
        raise OSError(errno.EBUSY, f"{target}: could not replace it in {attempts} attempts (other writers)")
    finally:
        for old in olds:
            shutil.rmtree(old, ignore_errors=True)


def atomic_write_bytes(path: Path | str, data: bytes) -> Path:
    """Write one file atomically (temporary sibling, fsync, rename); returns the path."""
    path = Path(path)
    with atomic_file(path) as fh:
        fh.write(data)
    return path


def atomic_write_text(path: Path | str, text: str) -> Path:
    return atomic_write_bytes(path, text.encode("utf-8"))


def _fsync_tree(root: Path) -> None:
    # Data must be on disk before the rename publishes it; otherwise a power cut after the
    # rename could expose the new names with empty contents.
    for dirpath, _, files in os.walk(root):
        for f in files:
            with contextlib.suppress(OSError):
                fd = os.open(os.path.join(dirpath, f), os.O_RDONLY)
                try:
                    os.fsync(fd)
                finally:
                    os.close(fd)
        _fsync_dir(Path(dirpath))


def _fsync_dir(d: Path) -> None:
    with contextlib.suppress(OSError):
        fd = os.open(d, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)


def link_tree(src: Path | str, dst: Path | str, skip: tuple[str, ...] = ()) -> None:
    """Fill ``dst`` with ``src``'s files, hard-linked (copied across file systems), leaving out
    the top-level entries named in ``skip`` and hidden leftovers of ``atomic_dir``. Used to stage a
    new version of a folder that keeps most of its files (``lucid twin build``)."""
    src, dst = Path(src), Path(dst)
    for root, dirs, files in os.walk(src):
        rel = Path(root).relative_to(src)
        if rel == Path("."):
            dirs[:] = [d for d in dirs if d not in skip and not d.startswith(".")]
            files = [f for f in files if f not in skip and not f.startswith(".")]
        (dst / rel).mkdir(parents=True, exist_ok=True)
        for f in files:
            s, d = Path(root) / f, dst / rel / f
            try:
                os.link(s, d)
            except OSError:
                shutil.copy2(s, d)


@contextlib.contextmanager
def atomic_file(path: Path | str) -> Iterator:
    """A binary file handle whose content replaces ``path`` only when the block succeeds
    (temporary sibling, fsync, rename): for writers that stream (``np.savez`` into a handle)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = _hidden(path, _TMP_TAG)
    try:
        with open(tmp, "wb") as fh:
            yield fh
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            tmp.unlink()
        raise

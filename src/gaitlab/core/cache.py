"""Derive each model once per change of its source: a disk cache of derived models.

Deriving a model in sympy (Lagrange's equations, impact maps, ``solve``) and
lambdifying it costs 1-3 s, and the pipeline starts some sixty processes that
each need a model.  :func:`derived_once` wraps a model's ``build_model`` so that
the first process derives it and stores the result; later processes unpickle it
in milliseconds.  :func:`cached` does the same for anything derived from such a
model (its lambdified numerics, see :mod:`gaitlab.core.numeric`).

Validity.  An entry is keyed on the Python and sympy versions, the builder's
qualified name and the bytes of every source and data file of gaitlab and of
the builder's own top-level package (so an edit anywhere in them is a miss).
Files outside those packages that the build opens (a config file, say) are
recorded while it runs, through an audit hook, with their hashes, and checked
again on every load.  A stale entry is never used; it is simply rebuilt.

Where.  ``$GAITLAB_CACHE_DIR``, else ``$XDG_CACHE_HOME/gaitlab/derived``, else
``~/.cache/gaitlab/derived``: outside the repository, so it is never committed.
``GAITLAB_CACHE=off`` disables the cache (every process derives afresh).
Writes are atomic (a temporary file renamed into place), so parallel jobs that
miss together both derive and the last rename wins with identical content.
"""
from __future__ import annotations

import dataclasses
import functools
import hashlib
import os
import pickle
import sys
import tempfile
from contextlib import contextmanager
from importlib import import_module
from pathlib import Path
from typing import TypeVar
from collections.abc import Callable, Iterator

import sympy as sp

T = TypeVar("T")

#: bump when the layout of an entry changes
FORMAT = 1
_SOURCE_SUFFIXES = {".py", ".yaml", ".yml", ".json", ".c", ".h"}
_GAITLAB_DIR = Path(__file__).resolve().parents[1]


def enabled() -> bool:
    return os.environ.get("GAITLAB_CACHE", "on").lower() not in {"off", "0", "no", "false"}


def cache_dir() -> Path:
    if os.environ.get("GAITLAB_CACHE_DIR"):
        return Path(os.environ["GAITLAB_CACHE_DIR"])
    base = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache")
    return base / "gaitlab" / "derived"


def _package_dir(module_name: str) -> Path:
    """The directory of the top-level package that holds ``module_name``."""
    top = import_module(module_name.split(".")[0])
    return Path(top.__file__).resolve().parent


@functools.cache
def _tree_digest(root: Path) -> str:
    """Hash of the relative paths and bytes of every source/data file under ``root``."""
    h = hashlib.sha256()
    for path in sorted(p for p in root.rglob("*") if p.suffix in _SOURCE_SUFFIXES and "__pycache__" not in p.parts):
        h.update(str(path.relative_to(root)).encode() + b"\0" + path.read_bytes() + b"\0")
    return h.hexdigest()


def source_key(qualname: str, module_name: str, extra: str = "") -> str:
    """The cache key of a derivation named ``qualname`` defined in ``module_name``."""
    h = hashlib.sha256()
    roots = sorted({_GAITLAB_DIR, _package_dir(module_name)})
    for part in (str(FORMAT), sys.version, sp.__version__, qualname, extra, *map(_tree_digest, roots)):
        h.update(part.encode() + b"\0")
    return h.hexdigest()[:24]


def _file_hash(path: str) -> str | None:
    try:
        return hashlib.sha256(Path(path).read_bytes()).hexdigest()
    except OSError:
        return None


# -- recording the files a derivation opens ---------------------------------------------
_recording: list[set[str]] = []


def _audit(event: str, args: tuple) -> None:
    if event == "open" and _recording and isinstance(args[0], (str, os.PathLike)):
        mode, flags = (args[1], args[2]) if len(args) > 2 else ("r", 0)
        reading = ("r" in mode and not any(c in mode for c in "wax+")) if isinstance(mode, str) \
            else not (flags or 0) & (os.O_WRONLY | os.O_RDWR)
        if reading:
            _recording[-1].add(os.path.abspath(os.fspath(args[0])))


_hook_installed = False


@contextmanager
def _record_opens() -> Iterator[set[str]]:
    global _hook_installed
    if not _hook_installed:  # audit hooks cannot be removed: one, idle unless recording
        sys.addaudithook(_audit)
        _hook_installed = True
    opened: set[str] = set()
    _recording.append(opened)
    try:
        yield opened
    finally:
        _recording.pop()


def _outside(path: str, roots: list[Path]) -> bool:
    """A file the key does not already cover: not in the hashed packages, not the interpreter's."""
    p = Path(path)
    skip = [*roots, Path(sys.prefix).resolve(), Path(sys.base_prefix).resolve()]
    return p.is_file() and "__pycache__" not in p.parts and not any(p.resolve().is_relative_to(r) for r in skip)


# -- entries ----------------------------------------------------------------------------
def _entry_path(key: str, label: str) -> Path:
    return cache_dir() / f"{label}-{key}.pkl"


def _load(path: Path):
    try:
        with open(path, "rb") as fh:
            entry = pickle.load(fh)
    except (OSError, pickle.UnpicklingError, EOFError, AttributeError, ImportError):
        return None
    if entry.get("format") != FORMAT:
        return None
    if any(_file_hash(f) != h for f, h in entry["inputs"].items()):
        return None  # a file the derivation read has changed
    return entry


def _store(path: Path, value, inputs: dict[str, str | None]) -> None:
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=path.name, suffix=".tmp")
        with os.fdopen(fd, "wb") as fh:
            pickle.dump({"format": FORMAT, "value": value, "inputs": inputs}, fh, protocol=pickle.HIGHEST_PROTOCOL)
        os.replace(tmp, path)
    except OSError:
        pass  # a read-only or full cache only costs speed


#: what happened in this process, for tests and benchmarks: label -> "hit" | "miss"
last_outcome: dict[str, str] = {}


def cached(label: str, key: str, derive: Callable[[], T], covered: tuple[Path, ...] = ()) -> T:
    """``derive()``, or its stored value under (``label``, ``key``).

    ``covered``: directories whose files the key already hashes (besides gaitlab's);
    any other file ``derive`` reads is recorded and re-checked on load.
    """
    if not enabled():
        last_outcome[label] = "off"
        return derive()
    path = _entry_path(key, label)
    entry = _load(path)
    if entry is not None:
        last_outcome[label] = "hit"
        return entry["value"]
    roots = [_GAITLAB_DIR, *covered]
    with _record_opens() as opened:
        value = derive()
    inputs = {f: _file_hash(f) for f in sorted(opened) if _outside(f, roots)}
    _store(path, value, inputs)
    last_outcome[label] = "miss"
    return value


def derived_once(build: Callable[[], T]) -> Callable[..., T]:
    """Cache a model's ``build_model()`` (called without arguments) on disk.

    Calls with arguments (another start, say) derive afresh.  The returned
    model carries its key (``cache_key``), under which its numerics are cached.
    """

    @functools.wraps(build)
    def wrapper(*args, **kwargs):
        if args or kwargs:
            return build(*args, **kwargs)
        label = f"{build.__module__}.{build.__qualname__}"
        key = source_key(label, build.__module__)
        return cached(label, key, lambda: dataclasses.replace(build(), cache_key=key),
                      covered=(_package_dir(build.__module__),))

    return wrapper

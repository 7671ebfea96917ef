"""Where a built site comes from: commit, hashes of the inputs, the command that rebuilds it.

Computed at build time from the repository itself, with no clock in it, so the
same checkout builds the same bytes.
"""
from __future__ import annotations

import hashlib
import subprocess
from pathlib import Path

REBUILD = "./run pipeline site"


def commit(root: Path) -> str:
    """HEAD's hash, marked ``+modified`` when tracked files differ from it (the build is then not of that commit)."""
    try:
        head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=root, capture_output=True, text=True, check=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=root,
                               capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown (not a git checkout)"
    return head + ("+modified" if dirty else "")


def files_hash(root: Path, paths: list[Path]) -> str:
    """sha256 over the files' paths (relative to ``root``) and bytes, in sorted order; the first 16 hex digits."""
    h = hashlib.sha256()
    for p in sorted(paths):
        h.update(p.relative_to(root).as_posix().encode() + b"\0" + p.read_bytes() + b"\0")
    return h.hexdigest()[:16]


def provenance(root: Path) -> dict[str, str]:
    root = root.resolve()
    return {
        "commit": commit(root),
        # the configs and the parameter defaults they complete (declared once, in each model's package)
        "config": files_hash(root, list((root / "config").glob("*.yaml")) + list((root / "src" / "gaitlab").glob("*/parameters.yaml"))),
        "lock": files_hash(root, [root / "environment.lock"]),
        "command": REBUILD,
    }

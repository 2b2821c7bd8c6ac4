"""The commit of the code a run used, as claims.parquet records it (issue 31: a verdict names
the commit it came from)."""

from __future__ import annotations

import subprocess
from pathlib import Path

#: The commit of a directory that is not a git checkout (a copy of the workflow).
UNKNOWN = "unknown"


def source_commit(directory: str | Path) -> str:
    """The short hash of the commit checked out at ``directory``, with ``-dirty`` when tracked
    files differ from it; :data:`UNKNOWN` outside a git checkout or without git."""

    def git(*args: str) -> str:
        return subprocess.run(["git", "-C", str(directory), *args], capture_output=True,
                              text=True, check=True, timeout=30).stdout.strip()  # fmt: skip

    try:
        commit = git("rev-parse", "--short", "HEAD")
        dirty = git("status", "--porcelain", "--untracked-files=no")
    except (OSError, subprocess.SubprocessError):
        return UNKNOWN
    return f"{commit}-dirty" if dirty else commit

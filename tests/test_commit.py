"""The commit a run records (:mod:`aepromp.commit`): a checkout's short hash, marked dirty
when tracked files changed, and "unknown" outside git."""

from __future__ import annotations

import subprocess
from pathlib import Path

from aepromp.commit import UNKNOWN, source_commit


def _git(directory: Path, *args: str) -> str:
    return subprocess.run(["git", "-C", str(directory), *args], capture_output=True, text=True,
                          check=True).stdout.strip()  # fmt: skip


def test_a_checkout_gives_its_short_hash_and_dirty_when_a_tracked_file_changed(tmp_path):
    _git(tmp_path, "init", "-q")
    (tmp_path / "code.py").write_text("x = 1\n")
    _git(tmp_path, "add", "code.py")
    _git(tmp_path, "-c", "user.name=t", "-c", "user.email=t@t", "commit", "-q", "-m", "one")
    head = _git(tmp_path, "rev-parse", "--short", "HEAD")
    (tmp_path / "results").mkdir()  # untracked outputs do not make it dirty
    (tmp_path / "results" / "table.parquet").write_bytes(b"")
    assert source_commit(tmp_path) == head
    assert source_commit(tmp_path / "results") == head  # any folder of the checkout
    (tmp_path / "code.py").write_text("x = 2\n")
    assert source_commit(tmp_path) == f"{head}-dirty"


def test_a_folder_outside_git_is_unknown(tmp_path):
    assert source_commit(tmp_path) == UNKNOWN
    assert source_commit(tmp_path / "absent") == UNKNOWN

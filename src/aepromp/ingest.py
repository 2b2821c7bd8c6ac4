"""Ingest a directory of ``.skeleton`` files into the samples and frames tables.

Every input file becomes exactly one row of the samples table: a file that fails to
parse is a row whose ``status`` is the parse error, never a crash and never lost.
Also reads the two curation lists: the release's missing-skeleton list and the
manual exclusions (thesis section 4.1: "we had to go through every single
demonstration manually").
"""

from __future__ import annotations

import csv
import logging
from collections.abc import Callable, Iterable, Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor
from functools import partial
from pathlib import Path
from typing import TypeVar

import pandas as pd
from tqdm import tqdm

from .actions import ACTION_NAMES
from .frames import empty_frames_table, frames_table
from .ntu import SampleName, SkeletonFormatError, read_skeleton

log = logging.getLogger(__name__)
T = TypeVar("T")
R = TypeVar("R")

PARSED = "parsed"
#: The status (before ": ...") of a file that repeats another file's sample id.
DUPLICATE = "duplicate"
SAMPLE_COLUMNS = (
    "sample_id", "setup", "camera", "performer", "replication", "action", "action_name",
    "n_frames", "n_bodies", "source", "status", "path",
)  # fmt: skip


def skeleton_files(directory: str | Path, actions: Iterable[str]) -> list[Path]:
    """The ``.skeleton`` files of ``directory`` whose name is one of ``actions``, sorted.

    Files whose name is not an NTU sample name are kept (they become rows with an
    error status), so that nothing in the directory silently disappears.
    """
    directory = Path(directory)
    if not directory.is_dir():
        raise FileNotFoundError(f"skeleton directory {directory} does not exist")
    wanted = set(actions)
    return [path for path in sorted(directory.glob("*.skeleton"))
            if (action := file_action(path)) is None or action in wanted]  # fmt: skip


def name_row(path: Path, source: str) -> dict[str, object]:
    """The samples row of a file from its name alone: no frames or bodies, and status None
    (or ``bad_name: ...`` if the name is not a sample name)."""
    row: dict[str, object] = dict.fromkeys(SAMPLE_COLUMNS)
    row.update(sample_id=path.stem, source=source, path=str(path), n_frames=0, n_bodies=0)
    try:
        name = SampleName.parse(path.stem)
    except ValueError as err:
        row["status"] = f"bad_name: {err}"
        return row
    row.update(
        sample_id=str(name), setup=name.setup, camera=name.camera, performer=name.performer,
        replication=name.replication, action=name.action_id,
        action_name=ACTION_NAMES.get(name.action_id, ""),
    )  # fmt: skip
    return row


def ingest_file(path: str | Path, source: str) -> tuple[dict[str, object], pd.DataFrame]:
    """Parse one file into its samples row and its frames-table rows."""
    path = Path(path)
    row = name_row(path, source)
    if row["status"] is not None:
        return row, empty_frames_table()
    try:
        skeleton = read_skeleton(path)
    except SkeletonFormatError as err:
        row["status"] = f"parse_error: {err}"
        return row, empty_frames_table()
    row.update(n_frames=skeleton.n_frames, n_bodies=len(skeleton.bodies), status=PARSED)
    return row, frames_table(str(row["sample_id"]), skeleton.bodies)


def duplicate_files(files: Sequence[Path]) -> dict[Path, Path]:
    """Every file whose name parses to the sample id of another (``X (1).skeleton`` beside
    ``X.skeleton``, a second download), with the file kept in its place: the one named
    exactly as the sample, else the first in order."""
    by_id: dict[str, list[Path]] = {}
    for path in files:
        try:
            by_id.setdefault(str(SampleName.parse(path.stem)), []).append(path)
        except ValueError:
            continue
    duplicates = {}
    for sample_id, paths in by_id.items():
        kept = next((p for p in paths if p.stem == sample_id), paths[0])
        duplicates.update({path: kept for path in paths if path != kept})
    return duplicates


def is_duplicate(status: str) -> bool:
    """Whether a samples row's ``status`` is that of :func:`duplicate_row`."""
    return str(status).startswith(f"{DUPLICATE}:")


def duplicate_row(path: Path, kept: Path, source: str) -> dict[str, object]:
    """The samples row of a file that repeats the sample id of ``kept``: status
    ``duplicate: ...`` naming the file kept (it is not parsed)."""
    row = name_row(path, source)
    row["status"] = f"{DUPLICATE}: {path.name} has the sample id of {kept.name}, which is kept"
    return row


def file_action(path: Path) -> str | None:
    """The action id of a file's name (None if it is not a sample name)."""
    try:
        return SampleName.parse(path.stem).action_id
    except ValueError:
        return None


def ingest_by_action(
    directory: str | Path,
    actions: Sequence[str],
    source: str,
    workers: int = 1,
) -> Iterator[tuple[str | None, pd.DataFrame, pd.DataFrame]]:
    """Ingest every file of ``directory`` for ``actions``, one action at a time: (action,
    its samples rows, its frames) for each of ``actions`` in order, then (None, the rows of
    the files whose name is not a sample name, no frames). Only one action's frames are in
    memory at a time; the duplicates of a sample id are rows (:func:`duplicate_files`). An
    action without a file is an error that names it."""
    files = skeleton_files(directory, actions)
    if not files:
        raise FileNotFoundError(
            f"no .skeleton files of actions {', '.join(actions)} in {directory}"
        )
    duplicates = duplicate_files(files)
    by_action: dict[str | None, list[Path]] = {}
    repeats: dict[str | None, list[dict[str, object]]] = {}
    for path in files:
        if path in duplicates:
            repeats.setdefault(file_action(path), []).append(
                duplicate_row(path, duplicates[path], source)
            )
        else:
            by_action.setdefault(file_action(path), []).append(path)
    absent = [action for action in actions if action not in by_action]
    if absent:
        raise FileNotFoundError(
            f"config key 'data.actions': no .skeleton file of action(s) {', '.join(absent)} in"
            f" {directory} (looked for files named SsssCcccPpppRrrr<action>.skeleton, e.g."
            f" S001C001P001R001{absent[0]}.skeleton)"
        )
    order = [*actions, None]
    parsed = parallel_map(partial(ingest_file, source=source),
                          [path for action in order for path in by_action.get(action, [])],
                          workers)  # fmt: skip
    progress = tqdm(total=len(files), desc="ingest", disable=None)
    for action in order:
        rows, parts = [], [empty_frames_table()]
        for _ in by_action.get(action, []):
            row, frames = next(parsed)
            rows.append(row)
            parts.append(frames)
        rows += repeats.get(action, [])
        progress.update(len(rows))
        samples = _typed_samples(pd.DataFrame(rows, columns=list(SAMPLE_COLUMNS)))
        yield action, samples, pd.concat(parts, ignore_index=True)
    progress.close()


def ingest_directory(
    directory: str | Path,
    actions: Sequence[str],
    source: str,
    workers: int = 1,
    write_frames: Callable[[str, pd.DataFrame], None] | None = None,
) -> tuple[pd.DataFrame, pd.DataFrame | None]:
    """Ingest every file of ``directory`` for ``actions`` (:func:`ingest_by_action`): the
    samples table (one row per file, in the order of the files' paths) and the frames table;
    with ``write_frames``, each action's frames go to ``write_frames(action, frames)``
    instead, as they are ready, and no frames table is returned."""
    samples, frames = [], []
    for action, rows, action_frames in ingest_by_action(directory, actions, source, workers):
        samples.append(rows)
        if action is None:
            continue
        if write_frames is None:
            frames.append(action_frames)
        else:
            write_frames(action, action_frames)
    table = pd.concat(samples, ignore_index=True).sort_values("path", kind="stable")
    table = table.reset_index(drop=True)
    statuses = table["status"].str.split(":").str[0].value_counts().to_dict()
    log.info("ingested %d files: %s", len(table), statuses)
    return table, (None if write_frames else pd.concat(frames, ignore_index=True))


def _typed_samples(samples: pd.DataFrame) -> pd.DataFrame:
    ints = ["setup", "camera", "performer", "replication"]
    samples[ints] = samples[ints].astype("Int16")
    samples[["n_frames", "n_bodies"]] = samples[["n_frames", "n_bodies"]].astype("int32")
    text = ["sample_id", "action", "action_name", "source", "status", "path"]
    samples[text] = samples[text].astype("string")
    return samples


#: The most items a worker of :func:`parallel_map` takes at once: its results come back to
#: this process together, so that a larger chunk holds more frames in memory.
MAX_CHUNK = 64


def parallel_map(fn: Callable[[T], R], items: Sequence[T], workers: int) -> Iterator[R]:
    """``map`` over a process pool of ``workers`` processes (in this process when 1), in order."""
    if workers <= 1:
        yield from map(fn, items)
        return
    chunk = max(1, min(MAX_CHUNK, len(items) // (8 * workers)))
    with ProcessPoolExecutor(max_workers=workers) as pool:
        yield from pool.map(fn, items, chunksize=chunk)


def read_missing_list(path: str | Path | None) -> set[str]:
    """Sample names of the release's missing-skeleton list (3 header lines, then a name a line).

    None or an empty path gives the empty set. A line that is not a sample name raises
    ValueError naming the file and the line.
    """
    if not path:
        return set()
    names = set()
    with open(path, encoding="utf-8") as fh:
        lines = fh.read().splitlines()
    for number, line in enumerate(lines[3:], start=4):
        line = line.strip()
        if not line:
            continue
        try:
            names.add(str(SampleName.parse(line)))
        except ValueError:
            raise ValueError(
                f"{path}, line {number}: expected a sample name SsssCcccPpppRrrrAaaa, got {line!r}"
            ) from None
    return names


def read_exclusions(path: str | Path | None) -> dict[str, str]:
    """The manual exclusions: ``{sample_id: reason}`` from a TSV with columns sample_id, reason."""
    if not path:
        return {}
    with open(path, encoding="utf-8", newline="") as fh:
        reader = csv.reader(fh, delimiter="\t")
        header = next(reader, None)
        if header != ["sample_id", "reason"]:
            raise ValueError(
                f"{path}, line 1: expected the header 'sample_id<TAB>reason', got {header!r}"
            )
        exclusions = {}
        for number, fields in enumerate(reader, start=2):
            if not fields or not "".join(fields).strip():
                continue
            if len(fields) != 2:
                raise ValueError(f"{path}, line {number}: expected 2 tab-separated fields,"
                                 f" got {len(fields)}")  # fmt: skip
            try:
                sample_id = str(SampleName.parse(fields[0].strip()))
            except ValueError:
                raise ValueError(
                    f"{path}, line {number}: expected a sample name SsssCcccPpppRrrrAaaa,"
                    f" got {fields[0]!r}"
                ) from None
            exclusions[sample_id] = fields[1].strip()
    return exclusions

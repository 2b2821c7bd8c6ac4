"""The data set: one file per sample name, the missing-skeleton list and the manifest."""

from __future__ import annotations

import sys
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor
from functools import partial
from pathlib import Path

import numpy as np
import pandas as pd
from tqdm import tqdm

from ..actions import THESIS_ACTIONS
from ..ntu import SampleName, SkeletonFile, write_skeleton
from ..skeleton import N_JOINTS, TRACKED
from ..tables import MANIFEST as MANIFEST_SCHEMA
from ..tables import write_table
from .cameras import CAMERA_VIEW_DEG, record
from .faults import (
    DROPOUT_GAPS,
    DROPOUT_LENGTH,
    choose_fault,
    furniture_body,
    gaps,
    occlude,
    truncate_file,
)
from .kinematics import quaternions
from .scripts import ACTION_SCRIPTS
from .sensor import (
    BODY_ID_BASE,
    BODY_ID_SPREAD,
    body_info,
    infer_joints,
    kinect_body,
    sensor_joints,
)
from .streams import FAULT_STREAM, KEEP_STREAM, TRUNCATE_STREAM, sample_rng

#: NTU RGB-D has 17 setups; performer p is recorded in setup 1 + (p - 1) % 17 here.
N_SETUPS = 17
#: Largest performer and replication id a sample name can hold.
MAX_ID = 999

MISSING_LIST = "samples_with_missing_skeletons.txt"
MANIFEST = "manifest.parquet"
MISSING_HEADER = (
    "Samples of the synthetic NTU RGB-D-like data set with missing skeletons:",
    "their .skeleton files hold no body in any frame.",
    "One sample name per line:",
)


def generate_sample(
    name: SampleName, *, seed: int, fault_rate: float = 0.03
) -> tuple[SkeletonFile, dict]:
    """The skeleton file of sample ``name`` and its manifest row (see :func:`generate_dataset`).

    Passes :func:`record`'s exact FK through the Kinect sensor model (:mod:`.sensor`:
    joint noise, slow joint offsets, hand flips, inferred joints), fills the body line and
    the projections, and injects a fault with probability ``fault_rate`` per
    kind; a "truncated" file is returned whole (:func:`generate_dataset` cuts it).
    """
    recording = record(name, seed=seed)
    performance = recording.performance
    n_frames = len(recording.joints)
    rng = sample_rng(name, seed=seed)
    faults = sample_rng(name, FAULT_STREAM, seed=seed)
    fault = choose_fault(faults, fault_rate)

    joints = sensor_joints(rng, recording.joints)
    tracking = np.full((n_frames, N_JOINTS), TRACKED, dtype=np.int8)
    infer_joints(rng, joints, tracking)
    info = body_info(rng, recording)
    orientations = quaternions(recording.rotations)
    body_id = BODY_ID_BASE + int(rng.integers(0, BODY_ID_SPREAD))
    frames = np.arange(n_frames)
    if fault == "occluded":
        occlude(faults, joints, tracking)
    if fault == "dropout":
        n_gaps = int(faults.integers(*DROPOUT_GAPS, endpoint=True))
        frames = np.flatnonzero(gaps(faults, n_frames, n_gaps, DROPOUT_LENGTH, 5))
    body = kinect_body(
        body_id, frames, joints[frames], tracking[frames], info[frames], orientations[frames]
    )
    bodies = [] if fault == "no_skeleton" else [body]
    if fault == "furniture":
        bodies.append(furniture_body(faults, n_frames, body_id))
    row = {
        "sample_id": str(name),
        "setup": name.setup,
        "camera": name.camera,
        "performer": name.performer,
        "replication": name.replication,
        "action": name.action_id,
        "n_frames": n_frames,
        "idle_frames": performance.idle_frames,
        "sitting": performance.sitting,
        "left_handed": performance.left_handed,
        "fault": fault,
        "performer_height": recording.performer.height,
    }
    return SkeletonFile(n_frames, bodies), row


def setup_of(performer: int) -> int:
    """The NTU setup (1..17) in which performer ``performer`` is recorded."""
    return 1 + (performer - 1) % N_SETUPS


def sample_grid(
    *,
    seed: int,
    n_performers: int,
    n_replications: int,
    cameras: Sequence[int],
    actions: Sequence[str],
    keep_fraction: float,
) -> list[SampleName]:
    """The sample names of the data set, sorted: the full grid of performers, cameras,
    replications and actions, each kept with probability ``keep_fraction``."""
    names = []
    for performer in range(1, n_performers + 1):
        for camera in cameras:
            for replication in range(1, n_replications + 1):
                for action in actions:
                    name = SampleName(
                        setup_of(performer), camera, performer, replication, int(action[1:])
                    )
                    if sample_rng(name, KEEP_STREAM, seed=seed).random() < keep_fraction:
                        names.append(name)
    return sorted(names, key=str)


def _write_sample(name: SampleName, *, out_dir: Path, seed: int, fault_rate: float) -> dict:
    """Generate and write one file; returns its manifest row."""
    skeleton, row = generate_sample(name, seed=seed, fault_rate=fault_rate)
    path = out_dir / f"{name}.skeleton"
    write_skeleton(path, skeleton)
    if row["fault"] == "truncated":
        truncate_file(path, sample_rng(name, TRUNCATE_STREAM, seed=seed))
    return row


def _run(task: Callable[[SampleName], dict], names: list[SampleName], workers: int) -> Iterator:
    """``task`` over ``names`` in order, in a process pool when ``workers`` > 1."""
    if workers == 1:
        yield from map(task, names)
        return
    with ProcessPoolExecutor(max_workers=workers) as pool:
        yield from pool.map(task, names, chunksize=8)


def write_missing_list(path: Path, sample_ids: Sequence[str]) -> None:
    """The release's samples_with_missing_skeletons.txt: 3 header lines, one name a line."""
    path.write_bytes("".join(f"{line}\r\n" for line in (*MISSING_HEADER, *sample_ids)).encode())


def _check_arguments(
    seed: int,
    n_performers: int,
    n_replications: int,
    cameras: Sequence[int],
    actions: Sequence[str],
    keep_fraction: float,
    fault_rate: float,
    workers: int,
) -> None:
    """ValueError naming the first argument of :func:`generate_dataset` that is not allowed."""

    def is_int(value: object) -> bool:
        return isinstance(value, int | np.integer) and not isinstance(value, bool)

    if not is_int(seed) or seed < 0:
        raise ValueError(f"seed must be a non-negative integer, got {seed!r}")
    for label, value in (("n_performers", n_performers), ("n_replications", n_replications)):
        if not is_int(value) or not 1 <= value <= MAX_ID:
            raise ValueError(f"{label} must be an integer in 1..{MAX_ID}, got {value!r}")
    if not cameras or len(set(cameras)) != len(cameras) or set(cameras) - set(CAMERA_VIEW_DEG):
        raise ValueError(
            f"cameras must be distinct camera ids out of {sorted(CAMERA_VIEW_DEG)}, got {cameras!r}"
        )
    if not actions or len(set(actions)) != len(actions) or set(actions) - set(ACTION_SCRIPTS):
        raise ValueError(
            f"actions must be distinct action ids out of {list(ACTION_SCRIPTS)} (the scripted"
            f" thesis actions), got {actions!r}"
        )
    if not 0.0 < keep_fraction <= 1.0:
        raise ValueError(f"keep_fraction must be in (0, 1], got {keep_fraction!r}")
    if not 0.0 <= fault_rate <= 0.5:
        raise ValueError(f"fault_rate must be in [0, 0.5], got {fault_rate!r}")
    if not is_int(workers) or workers < 1:
        raise ValueError(f"workers must be a positive integer, got {workers!r}")


def generate_dataset(
    out_dir: str | Path,
    *,
    seed: int,
    n_performers: int = 40,
    n_replications: int = 2,
    cameras: Sequence[int] = (1, 2, 3),
    actions: Sequence[str] = THESIS_ACTIONS,
    keep_fraction: float = 0.85,
    fault_rate: float = 0.03,
    workers: int = 1,
    progress: bool | None = None,
    missing_list: str | Path | None = None,
    manifest_path: str | Path | None = None,
) -> pd.DataFrame:
    """Write the synthetic data set to ``out_dir`` and return its manifest.

    Writes ``<SsssCcccPpppRrrrAaaa>.skeleton`` for every sample of :func:`sample_grid`, and
    to ``missing_list`` and ``manifest_path`` (default: :data:`MISSING_LIST` and
    :data:`MANIFEST` in ``out_dir``; the release keeps its list beside the data)
    ``samples_with_missing_skeletons.txt`` (the files whose every frame has no body, in
    the release's format) and ``manifest.parquet``, the ground truth with one row per
    file: sample_id, setup, camera, performer, replication, action (``"A001"``),
    n_frames, idle_frames (the frame where the action starts), sitting, left_handed,
    fault (``"none"`` or one of :data:`FAULTS`) and performer_height (the stature, m;
    the Kinect skeleton is smaller, see :data:`.performers.KINECT_SCALE`). The files do
    not depend on ``workers`` (> 1: a process pool); ``progress`` shows a tqdm bar
    (None: only when stderr is a terminal).
    """
    _check_arguments(
        seed, n_performers, n_replications, cameras, actions, keep_fraction, fault_rate, workers
    )
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    names = sample_grid(
        seed=seed,
        n_performers=n_performers,
        n_replications=n_replications,
        cameras=cameras,
        actions=actions,
        keep_fraction=keep_fraction,
    )
    task = partial(_write_sample, out_dir=out, seed=seed, fault_rate=fault_rate)
    show = sys.stderr.isatty() if progress is None else progress
    rows = list(
        tqdm(_run(task, names, workers), total=len(names), disable=not show, desc="synthesize")
    )
    manifest = MANIFEST_SCHEMA.conform(pd.DataFrame(rows, columns=list(MANIFEST_SCHEMA.columns)))
    missing = manifest.loc[manifest["fault"] == "no_skeleton", "sample_id"]
    missing_list = Path(missing_list or out / MISSING_LIST)
    missing_list.parent.mkdir(parents=True, exist_ok=True)
    write_missing_list(missing_list, list(missing))
    write_table(manifest, manifest_path or out / MANIFEST, MANIFEST_SCHEMA, step="synthesize",
                seed=seed)  # fmt: skip
    return manifest

"""Throughput of :func:`aepromp.ntu.read_skeleton` on realistic ``.skeleton`` files.

Writes a set of files with :func:`aepromp.ntu.write_skeleton` into a temporary
directory (about 100 frames each, every third file with a second body in part of the
frames, values with 7 significant digits like the release), reads them all
``--repeats`` times and prints the median throughput and an estimate for the
release (4,700 files of about 300 KB).

Usage: ``python benchmarks/ingest_bench.py [--files 20] [--frames 100] [--repeats 7]``
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np

from aepromp.ntu import Body, SkeletonFile, read_skeleton, write_skeleton
from aepromp.skeleton import N_JOINTS

RELEASE_FILES = 4_700
RELEASE_FILE_BYTES = 300_000


def seven_digits(values: np.ndarray) -> np.ndarray:
    """``values`` rounded to 7 significant digits, as the release writes them."""
    return np.char.mod("%.7g", values).astype(np.float64)


def make_body(rng: np.random.Generator, body_id: int, frames: np.ndarray) -> Body:
    """A body with plausible Kinect v2 values in ``frames``."""
    n = len(frames)
    shape = (n, N_JOINTS)
    joints = np.stack(
        [rng.uniform(-1, 1, shape), rng.uniform(-1, 1, shape), rng.uniform(1, 4, shape)], axis=-1
    )
    extra = np.stack(
        [rng.uniform(0, 512, shape), rng.uniform(0, 424, shape)]
        + [rng.uniform(0, 1920, shape), rng.uniform(0, 1080, shape)]
        + [rng.uniform(-1, 1, shape) for _ in range(4)],
        axis=-1,
    )
    info = np.zeros((n, 9))
    info[:, [1, 3]] = rng.integers(0, 2, (n, 2))
    info[:, [2, 4]] = rng.integers(0, 4, (n, 2))
    info[:, 6:8] = seven_digits(rng.uniform(-0.5, 0.5, (n, 2)))
    info[:, 8] = 2
    tracking = rng.choice(np.array([0, 1, 2], dtype=np.int8), shape, p=[0.02, 0.08, 0.9])
    return Body(body_id, frames, seven_digits(joints), tracking, info, seven_digits(extra))


def make_file(rng: np.random.Generator, index: int, n_frames: int) -> SkeletonFile:
    """A file of ``n_frames`` frames; every third one has a second body in part of them."""
    base_id = 72057594037927936 + 1000 * index
    bodies = [make_body(rng, base_id, np.arange(n_frames))]
    if index % 3 == 0:
        bodies.append(make_body(rng, base_id + 1, np.arange(n_frames // 4, n_frames)))
    return SkeletonFile(n_frames, bodies)


def write_files(directory: Path, n_files: int, n_frames: int) -> list[Path]:
    rng = np.random.default_rng(0)
    paths = []
    for index in range(n_files):
        path = directory / f"S001C001P001R001A{index + 1:03d}.skeleton"
        write_skeleton(path, make_file(rng, index, n_frames))
        paths.append(path)
    return paths


def time_reads(paths: list[Path], repeats: int) -> list[float]:
    """Seconds to read all ``paths``, once per repeat (after one warm-up pass)."""
    for path in paths:
        read_skeleton(path)
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        for path in paths:
            read_skeleton(path)
        times.append(time.perf_counter() - start)
    return times


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--files", type=int, default=20, help="number of files (default 20)")
    parser.add_argument("--frames", type=int, default=100, help="frames per file (default 100)")
    parser.add_argument("--repeats", type=int, default=7, help="timed passes (default 7)")
    args = parser.parse_args(argv)

    with tempfile.TemporaryDirectory() as tmp:
        paths = write_files(Path(tmp), args.files, args.frames)
        total_bytes = sum(path.stat().st_size for path in paths)
        times = time_reads(paths, args.repeats)

    median = statistics.median(times)
    mb_per_s = total_bytes / median / 1e6
    print(f"{len(paths)} files, {total_bytes / 1e6:.2f} MB, {args.repeats} repeats")
    print(
        f"median {median * 1e3:.1f} ms per pass (min {min(times) * 1e3:.1f}, max "
        f"{max(times) * 1e3:.1f})"
    )
    print(f"throughput: {mb_per_s:.1f} MB/s, {len(paths) / median:.0f} files/s")
    release_s = RELEASE_FILES * RELEASE_FILE_BYTES / 1e6 / mb_per_s
    print(
        f"estimate for {RELEASE_FILES} files of {RELEASE_FILE_BYTES // 1000} KB: "
        f"{release_s:.0f} s on one core"
    )


if __name__ == "__main__":
    main()

"""The data stages once per action (the pipeline's filter and align-trim jobs, gathered) give
the tables of one job over all actions, on a real-format directory with a duplicate, an
unnamed and a truncated file (:func:`conftest.data_chain`)."""

from __future__ import annotations

import shutil

import pandas as pd
import pytest

from aepromp.ingest import ingest_directory, read_exclusions, read_missing_list
from aepromp.preprocess import AlignTrimConfig, FilterConfig, align_trim_samples
from aepromp.preprocess.filtering import filter_samples
from aepromp.split import split_aligned_samples
from aepromp.tables import FILTER_REPORT, SPLIT, TRAJECTORIES, TRIMS
from conftest import ACTIONS, CLI_GROUP, ROOT, Files, data_chain, shipped
from conftest import SPLIT as SPLIT_SETTINGS

pytestmark = pytest.mark.xdist_group(CLI_GROUP)


def _planted(cli_data: Files, directory) -> list[str]:
    """The synthetic files of ``cli_data`` and three bad ones; their names."""
    shutil.copytree(cli_data["skeletons"], directory)
    first, last = sorted(directory.glob("*.skeleton"))[:: len(list(directory.glob("*"))) - 1]
    shutil.copy(first, directory / f"{first.stem} (1).skeleton")  # downloaded twice
    (directory / "notes.skeleton").write_text("1\r\n0\r\n")  # not a sample name
    last.write_bytes(last.read_bytes()[:-300])  # truncated
    return [f"{first.stem} (1).skeleton", "notes.skeleton", last.name]


def test_per_action_jobs_give_the_tables_of_one_job_over_all_actions(cli_data: Files,
                                                                     tmp_path) -> None:  # fmt: skip
    skeletons = tmp_path / "skeletons"
    duplicate, unnamed, truncated = _planted(cli_data, skeletons)
    per_action = Files(tmp_path / "per_action")
    data_chain(per_action, skeletons, cli_data["missing"])

    config = shipped()
    samples, frames = ingest_directory(skeletons, ACTIONS, "synthetic")
    report, kept, _ = filter_samples(
        samples, frames, missing=read_missing_list(cli_data["missing"]),
        exclusions=read_exclusions(ROOT / "config/exclusions.tsv"),
        cfg=FilterConfig(**{**config["filter"], "reference_frames": 5}),
    )  # fmt: skip
    trajectories, trims = align_trim_samples(kept, AlignTrimConfig(**config["align_trim"]))
    split = split_aligned_samples(report, trims, **SPLIT_SETTINGS)

    for name, schema, whole in [("report", FILTER_REPORT, report), ("trims", TRIMS, trims),
                                ("trajectories", TRAJECTORIES, trajectories),
                                ("split", SPLIT, split)]:  # fmt: skip
        gathered = pd.read_parquet(per_action[name])
        pd.testing.assert_frame_equal(gathered, schema.conform(whole), obj=name)
    status = pd.read_parquet(per_action["report"]).set_index("path")["status"]
    assert status[str(skeletons / duplicate)] == "duplicate"
    assert status[str(skeletons / unnamed)] == status[str(skeletons / truncated)] == "parse_error"
    assert (status == "kept").sum() == len(set(trajectories["sample_id"])) > 0

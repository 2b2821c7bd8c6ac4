"""The data commands of :mod:`aepromp.cli.data`, called in-process on a tiny synthetic set
(the ``cli_data`` fixture of conftest.py)."""

from __future__ import annotations

import pandas as pd
import pytest

from aepromp import cli
from aepromp.tables import (
    DATA_REALISM,
    FILTER_REPORT,
    FILTER_SUMMARY,
    FRAMES,
    MANIFEST,
    SAMPLES,
    SPLIT,
    TRAJECTORIES,
    read_provenance,
)
from conftest import ACTIONS, CLI_GROUP, Files
from conftest import SPLIT as SPLIT_SETTINGS

#: the command-line chain of the session fixtures is built once, on one worker
pytestmark = pytest.mark.xdist_group(CLI_GROUP)


def read(files: Files, name: str, schema) -> pd.DataFrame:
    table = pd.read_parquet(files[name])
    assert list(table.columns) == list(schema.columns)
    assert {c: str(t) for c, t in table.dtypes.items()} == dict(schema.columns)
    return table


def test_synthesize_writes_the_files_the_list_and_the_manifest_where_asked(cli_data: Files):
    manifest = read(cli_data, "manifest", MANIFEST)
    files = sorted(p.stem for p in cli_data["skeletons"].glob("*.skeleton"))
    # performers x replications x cameras x actions
    assert files == sorted(manifest["sample_id"]) and len(files) == 4 * 2 * 2 * len(ACTIONS)
    assert cli_data["missing"].read_bytes().startswith(b"Samples of the synthetic")
    assert not (cli_data["skeletons"] / "manifest.parquet").exists()


def test_ingest_and_filter_keep_every_file_as_a_row(cli_data: Files):
    samples = read(cli_data, "samples", SAMPLES)
    frames = {action: read(cli_data, f"frames_{action}", FRAMES) for action in ACTIONS}
    for action, part in frames.items():  # each action's frames in its own part
        assert {s[-4:] for s in part["sample_id"]} == {action}
    parsed = samples.loc[samples["status"] == "parsed", "sample_id"]
    assert set().union(*(set(part["sample_id"]) for part in frames.values())) <= set(parsed)
    report = read(cli_data, "report", FILTER_REPORT)
    assert report["sample_id"].tolist() == samples["sample_id"].tolist()
    summary = read(cli_data, "summary", FILTER_SUMMARY)
    assert summary["count"].sum() == len(samples)
    assert read_provenance(cli_data["report"])["step"] == "gather_filter"
    assert read_provenance(cli_data[f"report_{ACTIONS[0]}"])["action"] == ACTIONS[0]


def test_align_trim_and_split_give_every_aligned_sample_a_split(cli_data: Files):
    trajectories = read(cli_data, "trajectories", TRAJECTORIES)
    assert (trajectories.groupby("sample_id").size() == 50).all()
    split = read(cli_data, "split", SPLIT)
    assert set(split["sample_id"]) == set(trajectories["sample_id"])
    train = split["performer"].isin(SPLIT_SETTINGS["train_performers"])
    assert (split.loc[train, "split"] == "train").all() and (
        split.loc[~train, "split"] == "test"
    ).all()
    assert split.groupby("action")["promp_demo"].sum().tolist() == [2] * len(ACTIONS)
    held_out = split["performer"].isin(SPLIT_SETTINGS["validation_performers"])
    assert (split["validation"] == held_out).all() and held_out.any()


def test_data_realism_has_a_row_per_sample_and_statistic(cli_data: Files):
    realism = read(cli_data, "realism", DATA_REALISM)
    assert set(realism["action"]) == set(ACTIONS)
    assert realism["reference_low"].le(realism["reference_high"]).all()


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["split", "--report", "x", "--trims", "y", "--settings", "[1]", "--out", "z"],
         "expected a JSON object"),
        (["ingest", "/nonexistent", "--actions", "A007", "--samples", "s",
          "--frames", "f_{action}"],
         "ingest failed: skeleton directory /nonexistent does not exist"),
        (["ingest", "/nonexistent", "--actions", "A007", "--samples", "s", "--frames", "f"],
         "expected a path with {action} in it, got 'f'"),
    ],
)  # fmt: skip
def test_bad_arguments_are_one_clear_line(argv, message, capsys, caplog) -> None:
    try:
        code = cli.main(argv)
    except SystemExit as exit:  # argparse reports a bad option value itself
        code = exit.code
    assert code == 2
    assert message in capsys.readouterr().err + caplog.text


def test_every_command_is_registered_in_its_section() -> None:
    parser = cli.build_parser()
    choices = parser._subparsers._group_actions[0].choices  # the sub-command parsers
    assert list(choices) == [name for names in cli.SECTIONS.values() for name in names]
    for section in cli.SECTIONS:
        assert list(cli.build_parser([section])._subparsers._group_actions[0].choices) == list(
            cli.SECTIONS[section]
        )

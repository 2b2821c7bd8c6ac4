"""``aepromp each`` (:mod:`aepromp.cli.batch`): the commands of a batched Snakemake job, one
after the other in one process."""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd
import pytest

from aepromp import arguments, cli
from aepromp.arguments import BaselineTraining
from conftest import (
    BASELINES,
    CLI_GROUP,
    PREDICTION,
    RUN,
    Files,
    as_json,
    data_arguments,
    replicate_arguments,
    shipped,
)

pytestmark = pytest.mark.xdist_group(CLI_GROUP)


def _predict(files: Files, out: object, *extra: object) -> list[str]:
    run_json = as_json({k: str(v) for k, v in RUN.items()})
    argv = ["predict", "--model", files["ae_model"], "--run", run_json, "--epochs", 1,
            *replicate_arguments(files), "--promp", as_json(shipped()["promp"]),
            "--primitives", as_json(shipped()["primitives"]), "--prediction",
            as_json(PREDICTION), "--fps", 30, "--out", out, *extra]  # fmt: skip
    return [str(arg) for arg in argv]


def test_each_writes_what_the_commands_write_one_by_one(cli_prediction: Files, tmp_path):
    run_json = as_json({k: str(v) for k, v in RUN.items()})
    commands = [
        _predict(cli_prediction, tmp_path / "promp.parquet", "--calibrate",
                 "--noise-out", tmp_path / "noise.parquet"),
        [str(a) for a in ("train-baseline", "--baselines", arguments.dump([BaselineTraining(
            "gru", str(cli_prediction["ae_model"]), json.loads(run_json),
            str(tmp_path / "gru/model.pt"), str(tmp_path / "gru/history.parquet"))]),
                          *data_arguments(cli_prediction), "--settings", as_json(BASELINES))],
        _predict(cli_prediction, tmp_path / "sweep.parquet", "--sweep"),
    ]  # fmt: skip
    assert cli.main(["each", json.dumps(commands)]) == 0
    for name, path in [("promp", "promp"), ("noise", "noise"), ("sweep", "sweep"),
                       ("gru_history", "gru/history")]:  # fmt: skip
        expected = pd.read_parquet(cli_prediction[name])
        got = pd.read_parquet(tmp_path / f"{path}.parquet")
        if "seconds" in expected:  # wall time of the training
            expected, got = expected.drop(columns="seconds"), got.drop(columns="seconds")
        pd.testing.assert_frame_equal(got, expected, obj=name)


def _one_metric(realism: Path, out: Path) -> Path:
    """The realism table's first metric: a one-panel figure (drawing is the test's cost)."""
    table = pd.read_parquet(realism)
    out.parent.mkdir(parents=True, exist_ok=True)
    table[table["metric"] == table["metric"].iloc[0]].to_parquet(out)
    return out


def _report_commands(files: Files, out: Path, realism_table: Path) -> list[list[str]]:
    """The realism figure (its strip plots jitter with NumPy's global random state), the
    GIFs of an action, and the realism figure again."""

    def realism(name: str) -> list[str]:
        return ["plot", "data_realism", f"data_realism={realism_table}", "--settings", "{}",
                "--out", str(out / f"{name}.png"), "--caption", str(out / f"{name}.rst"),
                "--dpi", "40"]  # fmt: skip

    gifs = ["generation-gifs", "--examples", str(files["generation_examples"]), "--action",
            "A038", "--seed", "0", "--dpi", "20", "--out-dir", str(out / "gifs")]  # fmt: skip
    return [realism("realism"), gifs, realism("again")]


def test_each_draws_what_the_commands_draw_one_by_one(cli_generation: Files, tmp_path):
    alone, batched = tmp_path / "alone", tmp_path / "batched"
    realism = _one_metric(cli_generation["realism"], tmp_path / "realism.parquet")
    for command in _report_commands(cli_generation, alone, realism):
        assert cli.main(command) == 0
    assert cli.main(["each", json.dumps(_report_commands(cli_generation, batched, realism))]) == 0
    files = sorted(p.relative_to(alone) for p in alone.rglob("*") if p.is_file())
    assert len(files) == 2 * 2 + 5, files  # two figures with captions, five GIFs
    for name in files:
        assert (batched / name).read_bytes() == (alone / name).read_bytes(), name
    assert (batched / "again.png").read_bytes() == (alone / "realism.png").read_bytes()


def test_each_stops_at_the_first_failing_command_and_names_it(cli_data: Files, tmp_path,
                                                              caplog) -> None:  # fmt: skip
    missing = tmp_path / "absent.parquet"
    commands = [
        ["split", "--report", str(missing), "--trims", str(cli_data["trims"]),
         "--settings", as_json(shipped()["split"]), "--out", str(tmp_path / "a.parquet")],
        ["split", "--report", str(cli_data["report"]), "--trims", str(cli_data["trims"]),
         "--settings", as_json(shipped()["split"]), "--out", str(tmp_path / "b.parquet")],
    ]  # fmt: skip
    assert cli.main(["each", json.dumps(commands)]) == 2
    assert "each failed: command 1 of 2 failed: aepromp split --report" in caplog.text
    assert str(missing) in caplog.text and not (tmp_path / "b.parquet").exists()


@pytest.mark.parametrize(
    ("commands", "message"),
    [
        ("{}", "expected a non-empty JSON list of commands"),
        ("[]", "expected a non-empty JSON list of commands"),
        ('[["split"], "plot"]', "command 2: expected a list of strings (name first)"),
        ('[["each", "[]"]]', "command 1: each cannot run each"),
    ],
)
def test_each_names_what_is_wrong_with_its_commands(commands, message, capsys) -> None:
    with pytest.raises(SystemExit) as exit:
        cli.main(["each", commands])
    assert exit.value.code == 2 and message in capsys.readouterr().err

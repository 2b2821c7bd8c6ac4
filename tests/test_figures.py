"""The figure registry: files, actions from the config, captions from config and data."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from aepromp import cli
from aepromp.figures import FIGURES, draw_figure, figure_file, figure_settings, wanted_figures
from aepromp.tables import COORD_COLUMNS
from shipped import shipped_config

ROOT = Path(__file__).resolve().parents[1]


def test_ids_and_files_are_unique_and_every_figure_is_drawn_by_default() -> None:
    config = shipped_config()
    files = [figure_file(spec, config) for spec in FIGURES.values()]
    assert None not in files and len(set(files)) == len(files)
    assert sorted(wanted_figures(config)) == sorted(files)
    assert all(spec.id == key for key, spec in FIGURES.items())


def test_readme_lists_exactly_the_registered_figures() -> None:
    readme = (ROOT / "README.md").read_text()
    listed = set(re.findall(r"`results/figures/([\w]+)\.png`", readme))
    assert listed == set(wanted_figures(shipped_config()))


def test_single_action_figures_take_their_action_from_the_config() -> None:
    config = shipped_config()
    spec = FIGURES["fig4_6"]
    assert figure_file(spec, config) == "fig4_6_latent2d_salute"
    config["figures"]["actions"]["fig4_6"] = "A023"
    assert figure_file(spec, config) == "fig4_6_latent2d_hand_waving"
    assert figure_settings(spec, config)["action"] == "A023"
    config["data"]["actions"] = ["A001", "A038"]
    assert "fig4_6_latent2d_hand_waving" not in wanted_figures(config)
    assert "figA_1_skeleton_samples" in wanted_figures(config)
    del config["figures"]["actions"]["fig4_6"]
    assert figure_file(spec, config) is None


def test_a_figure_of_an_unconfigured_action_is_a_placeholder_that_says_why() -> None:
    settings = {"action": "A038", "data.actions": ["A003", "A058"]}
    figure, caption = draw_figure("fig4_6", {"ae_latent2d": pd.DataFrame()}, settings)
    assert caption.startswith("Not drawn: figure fig4_6 shows action A038")
    assert "(A003, A058); set figures.actions.fig4_6" in caption
    assert figure.axes


def trajectory_tables(actions: list[str], n_frames: int) -> dict[str, pd.DataFrame]:
    rng = np.random.default_rng(0)
    ids = [f"S001C001P00{k}R001{action}" for action in actions for k in (1, 2)]
    values = rng.normal(size=(len(ids) * n_frames, len(COORD_COLUMNS))).astype(np.float32)
    trajectories = pd.DataFrame(values, columns=COORD_COLUMNS)
    trajectories.insert(0, "frame", np.tile(np.arange(n_frames, dtype=np.int32), len(ids)))
    trajectories.insert(0, "sample_id", np.repeat(ids, n_frames))
    split = pd.DataFrame({"sample_id": ids, "action": [i[-4:] for i in ids], "split": "train",
                          "promp_demo": [True, False] * len(actions)})  # fmt: skip
    return {"trajectories": trajectories, "split": split}


@pytest.mark.parametrize(("poses", "n_frames"), [(5, 40), (7, 50)])
def test_captions_are_filled_from_the_settings_and_the_data(poses: int, n_frames: int) -> None:
    tables = trajectory_tables(["A003", "A058"], n_frames)
    _, caption = draw_figure("figA_1", tables, {"figures.poses_per_strip": poses})
    assert f"{n_frames}-frame sample per action (A003 brushing teeth, A058 handshaking" in caption
    assert f"shown as {poses} poses" in caption
    assert "S001C001P001R001A003, S001C001P001R001A058" in caption


def test_missing_tables_are_named() -> None:
    with pytest.raises(ValueError, match=r"reads the tables \['trajectories', 'split'\]"):
        draw_figure("figA_1", {"split": pd.DataFrame()}, {})


def test_the_cli_offers_exactly_the_registered_figures(capsys: pytest.CaptureFixture) -> None:
    with pytest.raises(SystemExit):
        cli.main(["plot", "fig9_9", "x=y", "--out", "a.png", "--caption", "a.rst"])
    message = capsys.readouterr().err
    assert all(figure_id in message for figure_id in FIGURES)

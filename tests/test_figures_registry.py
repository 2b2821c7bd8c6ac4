"""The figure registry (:mod:`aepromp.figures.registry`): ids, files, actions from the config,
and the figures the README and the command line offer."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from aepromp import cli
from aepromp.figures.registry import FIGURES, figure_file, figure_settings, wanted_figures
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


def test_the_cli_offers_exactly_the_registered_figures(capsys: pytest.CaptureFixture) -> None:
    with pytest.raises(SystemExit):
        cli.main(["plot", "fig9_9", "x=y", "--out", "a.png", "--caption", "a.rst"])
    message = capsys.readouterr().err
    assert all(figure_id in message for figure_id in FIGURES)

"""The figure registry (:mod:`aepromp.figures.registry`): ids, files, actions from the config,
and the figures the README and the command line offer."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from aepromp import cli
from aepromp.figures.registry import (
    FIGURES,
    SECTION_GENERATION,
    figure_file,
    figure_settings,
    wanted_figures,
)
from shipped import shipped_config
from workflow_runs import copy_workflow_with_config, run_ok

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


def _report_jobs(workdir: Path, config: str) -> dict[str, list[list[str]]]:
    """The commands of every figures_NNN job of a dry run of the workflow in `workdir`."""
    result = run_ok(workdir, f"--configfile={config}", "-n", "-p", "--forceall")
    jobs = re.findall(r"^rule (figures_\d{3}):.*?^Shell command: aepromp each '(.*?)' 2>",
                      result.stdout, flags=re.MULTILINE | re.DOTALL)  # fmt: skip
    return {name: json.loads(commands) for name, commands in jobs}


@pytest.mark.parametrize("per_job", [6, 4])
def test_the_report_jobs_draw_every_figure_and_gif_once_a_section_at_a_time(
    tmp_path: Path, per_job: int
) -> None:
    config = shipped_config("test.yaml")
    config["figures"]["per_job"] = per_job
    workdir = copy_workflow_with_config(tmp_path, config, "report.yaml")
    jobs = _report_jobs(workdir, "config/report.yaml")
    figures = [c[1] for commands in jobs.values() for c in commands if c[0] == "plot"]
    gifs = [c[c.index("--action") + 1] for commands in jobs.values() for c in commands
            if c[0] == "generation-gifs"]  # fmt: skip
    assert sorted(figure_file(FIGURES[f], config) for f in figures) == sorted(
        wanted_figures(config)
    )
    assert sorted(gifs) == sorted(config["data"]["actions"])
    sections: dict[str, list[int]] = {}
    for commands in jobs.values():
        section = {FIGURES[c[1]].section if c[0] == "plot" else SECTION_GENERATION
                   for c in commands}  # fmt: skip
        assert len(section) == 1 and 1 <= len(commands) <= per_job, commands
        sections.setdefault(section.pop(), []).append(len(commands))
    assert all(max(sizes) - min(sizes) <= 1 for sizes in sections.values()), sections
    assert len(jobs) == sum(-(-sum(sizes) // per_job) for sizes in sections.values())

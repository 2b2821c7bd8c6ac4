"""The data stages of the Snakemake DAG, run end to end on config/test.yaml.

The workflow is copied into a temporary directory and run there, so nothing depends
on the checkout's state; one run serves several tests (module-scoped fixture).
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from aepromp import layout
from aepromp.figures.registry import FIGURES, wanted_figures
from aepromp.grid import RUN_PARAMS, unique_runs
from aepromp.plots import LEGIBILITY_KEY, REFERENCE_DPI, legibility_problems
from aepromp.prediction.experiments import UNCALIBRATED
from aepromp.primitives import PRIMITIVES
from aepromp.tables import COORD_COLUMNS, read_provenance, table_differences
from conftest import PIPELINE_GROUP
from shipped import shipped_config
from workflow_runs import copy_workflow, run_ok

ROOT = Path(__file__).resolve().parents[1]
#: One worker of pytest-xdist runs this module (its tests share one Snakemake run), first
#: (tests/conftest.py), while the other runs the unit tests.
pytestmark = pytest.mark.xdist_group(PIPELINE_GROUP)
#: The tables of the data stages, and every table of the run.
DATA_TABLES = [*map(layout.data_table, layout.DATA_TABLES),
               *map(layout.result_table, ["filter_summary", "data_realism"])]  # fmt: skip
TABLES = [*map(layout.data_table, layout.DATA_TABLES),
          *map(layout.result_table, layout.RESULT_TABLES)]  # fmt: skip
AE_GRID = layout.result_table("ae_grid")


@pytest.fixture(scope="module")
def pipeline_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    workdir = copy_workflow(tmp_path_factory.mktemp("pipeline"))
    run_ok(workdir, "--configfile=config/test.yaml")
    return workdir


def test_builds_every_table_and_every_registered_figure_with_its_caption(
    pipeline_run: Path,
) -> None:
    for name in TABLES:
        assert (pipeline_run / name).stat().st_size > 0, name
    names = wanted_figures(shipped_config("test.yaml"))
    assert len(names) == len(FIGURES), "the test config shows every registered figure"
    for name in names:
        assert (pipeline_run / layout.figure(name)).stat().st_size > 0, name
        caption = (pipeline_run / layout.caption(name)).read_text()
        assert len(caption) > 100 and "{" not in caption and "}" not in caption, name


def test_ae_grid_holds_every_run(pipeline_run: Path) -> None:
    config = yaml.safe_load((pipeline_run / "config/test.yaml").read_text())
    grid = pd.read_parquet(pipeline_run / AE_GRID)
    runs = grid[list(RUN_PARAMS)].drop_duplicates()
    assert len(runs) == len(unique_runs(config["autoencoders"]))
    mse = grid[grid["metric"] == "mse"]
    assert len(mse) == len(runs) and np.isfinite(mse["value"]).all() and (mse["value"] > 0).all()
    assert (grid["epochs"] == config["autoencoders"]["epochs"]).all()


def test_prediction_table_holds_every_test_trajectory_space_seed_and_fraction(
    pipeline_run: Path,
) -> None:
    config = shipped_config("test.yaml")
    rows = pd.read_parquet(pipeline_run / layout.result_table("prediction"))
    split = pd.read_parquet(pipeline_run / layout.data_table("split"))
    tests = set(split.loc[split["split"] == "test", "sample_id"])
    ae = config["autoencoders"]
    main = rows[(rows["experiment"] == "main") & (rows["metric"] == "mse")]
    methods = main.groupby("method")["space"].unique().map(set).to_dict()
    velocity = {*ae["models"], "joint"}
    # every primitive of primitives.run in the joint space and the main setting's spaces
    assert methods == {**dict.fromkeys(config["primitives"]["run"], velocity),
                       "zero_velocity": velocity, "constant_velocity": velocity,
                       "lstm3lr": set(config["baselines"]["models"]),
                       "gru": set(config["baselines"]["models"])}  # fmt: skip
    calibration = rows[rows["estimate"] == "predictive"]
    baselines = calibration[~calibration["method"].isin(config["primitives"]["run"])]
    assert (baselines.loc[baselines["variant"] == "raw", "status"] == "deterministic").all()
    assert set(baselines["variant"]) == {"raw", "conformal"}  # no model of their noise
    promp = calibration[(calibration["method"] == "promp") & (calibration["experiment"] == "main")]
    assert set(promp["space"]) == velocity
    assert set(zip(promp["space"], promp["variant"], strict=True)) == {
        (space, variant) for space in velocity for variant in ("raw", "model", "conformal")
    }
    noise = pd.read_parquet(pipeline_run / layout.result_table("promp_noise"))
    chosen = noise[noise["chosen"] & (noise["method"] == "promp")]
    # the probabilistic primitives beside the ProMP: chosen in the joint and the main spaces
    others = sum(PRIMITIVES[p].probabilistic for p in config["primitives"]["run"]) - 1
    ours = noise[noise["chosen"] & (noise["method"] != "promp")]
    spaces = [space for space in ("joint", *ae["models"]) for _ in ae["seeds"]]
    assert sorted(ours["space"]) == sorted(spaces * others)
    future = ae["future"]["models"]
    future_seeds = ae["future"].get("seeds", ae["seeds"])
    calibrated = [*[m for m in ae["models"] for _ in ae["seeds"]],
                  *[m for m in future for _ in future_seeds]]  # fmt: skip
    # the joint space's noise model chosen in every replicate, like every AE space in its seed
    assert sorted(chosen["space"]) == sorted([*["joint" for _ in ae["seeds"]], *calibrated])
    joint = rows[(rows["space"] == "joint") & (rows["method"] == "promp")]
    assert set(joint.loc[joint["experiment"] == "main", "seed"]) == set(ae["seeds"])
    # the future work's spaces: the protocol with all three variants of every seed
    predicted = calibration[calibration["experiment"] == "future"]
    assert set(zip(predicted["space"], predicted["seed"], predicted["variant"], strict=True)) == {
        (m, s, v) for m in future for s in future_seeds for v in ("raw", "model", "conformal")
    }
    main = main[main["method"] == "promp"]
    keys = set(zip(main["space"], main["seed"], main["sample_id"], main["observed"],
                   main["estimate"], strict=True))  # fmt: skip
    spaces = [(m, s) for m in [*ae["models"], "joint"] for s in ae["seeds"]]
    expected = {(m, s, t, k, e) for m, s in spaces for t in tests for k in (4, 30)
                for e in ("mean", "sample")}  # fmt: skip
    assert keys == expected and len(main) == len(expected)
    kl = rows[(rows["experiment"] == "kl") & (rows["metric"] == "mse")]
    assert set(zip(kl["space"], kl["kl_factor"], strict=True)) == {
        (m, float(f)) for m in ae["kl"]["models"] for f in ae["kl"]["kl_factor"]
    }
    sweep = rows[(rows["experiment"] == "basis_sweep") & (rows["metric"] == "mse")]
    grid = config["prediction"]["sweep"]
    cells = len(grid["basis"]) * len(grid["n_basis"]) * len(grid["width"])
    estimates = 2 if grid["n_samples"] else 1  # the posterior mean and the samples
    assert len(sweep) == (len(ae["models"]) + 1) * cells * len(tests) * 2 * estimates
    assert set(rows["status"]) <= {"ok", "nan", "diverged", "deterministic", UNCALIBRATED} | set(
        rows.loc[rows["status"].str.startswith("failed"), "status"]
    )
    timing = pd.read_parquet(pipeline_run / layout.result_table("prediction_timing"))
    assert set(timing["space"]) == {"joint", *ae["models"]} and (timing["seconds"] > 0).all()
    assert {"lstm3lr", "gru", "zero_velocity"} <= set(timing["method"])
    trained = sorted((pipeline_run / "results/baselines").glob("*/**/model.pt"))
    # LSTM-3LR, GRU and the action-conditioned LSTM-3LR (which predicts nothing: generation only)
    assert len(trained) == 3 * len(config["baselines"]["models"]) * len(ae["seeds"])


def test_generation_table_holds_every_generator_action_seed_and_metric(pipeline_run: Path) -> None:
    from PIL import Image

    from aepromp.actions import action_slug
    from aepromp.generation.metrics import METRICS
    from aepromp.generation.quality import ALL
    from aepromp.grid import generator_keys

    config = shipped_config("test.yaml")
    ae, generation = config["autoencoders"], config["generation"]
    rows = pd.read_parquet(pipeline_run / layout.result_table("generation"))
    actions = config["data"]["actions"]
    generators = {(m, m, s) for m in [*ae["models"], "joint", "real"] for s in ae["seeds"]}
    generators |= {(b, m, s) for b in ("lstm3lr", "lstm3lr_action")
                   for m in config["baselines"]["models"] for s in ae["seeds"]}  # fmt: skip
    keys = set(zip(rows["model"], rows["space"], rows["seed"], rows["generation_seed"],
                   rows["action"], rows["metric"], strict=True))  # fmt: skip
    expected = {(*g, seed, action, metric) for g in generators for seed in generation["seeds"]
                for action in [*actions, ALL] for metric in METRICS
                if not (metric == "diversity" and action != ALL)}  # fmt: skip
    assert keys == expected and len(rows) == len(expected)
    assert np.isfinite(rows["value"]).all()
    summary = rows.drop_duplicates(["model", "space", "action", "metric"])
    assert (summary["ci_low"] <= summary["mean"]).all() and (
        summary["mean"] <= summary["ci_high"]
    ).all()
    sensitivity = pd.read_parquet(pipeline_run / layout.result_table("metric_sensitivity"))
    assert set(sensitivity["generation_seed"]) == set(generation["seeds"])
    assert np.isfinite(sensitivity["value"]).all()
    real = rows[(rows["model"] == "real") & (rows["action"] == ALL)]
    accuracy = real.loc[real["metric"] == "accuracy", "value"]
    assert (accuracy >= 2.5 / len(actions)).all(), "the classifier must be well above chance"
    fid = rows[(rows["action"] == ALL) & (rows["metric"] == "fid")].groupby("model")["value"]
    learned = fid.mean().drop(["real", "joint"])  # the joint ProMP may replay its 3 demos
    assert fid.mean()["real"] < learned.min(), "real motion is below every learned generator"
    timing = pd.read_parquet(pipeline_run / layout.result_table("generation_timing"))
    timed = set(zip(timing["model"], timing["space"], strict=True))
    assert {("joint", "joint"), ("lstm3lr", "lstm"), ("lstm3lr_action", "lstm")} <= timed
    assert (timing["seconds"] > 0).all()
    for action in actions:
        for key in generator_keys(ae["models"], config["baselines"]["models"]):
            gif = pipeline_run / layout.gif(action_slug(action), *key)
            assert Image.open(gif).n_frames == config["align_trim"]["seq_len"], gif


def test_every_figure_is_legible_at_its_native_size(pipeline_run: Path) -> None:
    """At most 2,400 px wide at the default config's 150 dpi, no wider than 4:1, no text
    below 7 pt: the sizes the figures were saved at (PNG metadata of aepromp.plots.save_figure,
    at the test config's dpi)."""
    from PIL import Image

    dpi = shipped_config("test.yaml")["figures"]["dpi"]
    problems = {}
    for name in wanted_figures(shipped_config("test.yaml")):
        image = Image.open(pipeline_run / layout.figure(name))
        measured = json.loads(image.info[LEGIBILITY_KEY])
        width, height = image.size
        assert measured["width_in"] == pytest.approx(width / dpi, abs=0.1), name
        assert measured["height_in"] == pytest.approx(height / dpi, abs=0.1), name
        if legibility_problems(measured):
            problems[name] = legibility_problems(measured)
    assert not problems, f"illegible at {REFERENCE_DPI} dpi: {problems}"


def test_the_report_holds_every_figure_with_its_caption_by_thesis_section(
    pipeline_run: Path,
) -> None:
    import zipfile

    run_ok(pipeline_run, "--configfile=config/test.yaml", "--report", "results/report.zip")
    with zipfile.ZipFile(pipeline_run / "results/report.zip") as report:
        names = report.namelist()
        pages = "".join(report.read(n).decode("utf-8", "replace") for n in names
                        if n.endswith((".html", ".js")))  # fmt: skip
    config = shipped_config("test.yaml")
    for name in wanted_figures(config):
        assert any(n.endswith(f"/{name}.png") for n in names), name
        caption = (pipeline_run / layout.caption(name)).read_text()
        start = re.split(r"[*`(]", caption)[0][:40]
        assert f'"results/figures/{name}.png"' in pages and start in pages, name
    assert sum(n.endswith(".gif") for n in names) >= len(config["data"]["actions"])
    for section in {spec.section for spec in FIGURES.values()}:
        assert section in pages, section
    assert "aepromp: action representations" in pages


def test_up_to_date_tree_has_nothing_to_do(pipeline_run: Path) -> None:
    result = run_ok(pipeline_run, "--configfile=config/test.yaml", "-n")
    assert "Nothing to be done" in result.stdout + result.stderr


def test_every_input_file_is_one_samples_row(pipeline_run: Path) -> None:
    files = sorted(
        p.stem for p in (pipeline_run / "resources/synthetic/skeletons").glob("*.skeleton")
    )
    samples = pd.read_parquet(pipeline_run / layout.data_table("samples"))
    report = pd.read_parquet(pipeline_run / layout.data_table("filter_report"))
    assert sorted(samples["sample_id"]) == files
    assert sorted(report["sample_id"]) == files
    assert (report["status"] == "kept").sum() > 0
    assert set(report["status"]) - {"kept"}, "the faults of the synthetic set must be dropped"


def test_trajectories_contract(pipeline_run: Path) -> None:
    config = yaml.safe_load((pipeline_run / "config/test.yaml").read_text())
    seq_len = config["align_trim"]["seq_len"]
    traj = pd.read_parquet(pipeline_run / layout.data_table("trajectories"))
    report = pd.read_parquet(pipeline_run / layout.data_table("filter_report"))
    kept = set(report.loc[report["status"] == "kept", "sample_id"])
    assert set(traj["sample_id"]) == kept
    assert traj.groupby("sample_id").size().eq(seq_len).all()
    assert list(traj.columns[-75:]) == COORD_COLUMNS
    assert traj[COORD_COLUMNS].dtypes.eq(np.float32).all()
    assert np.isfinite(traj[COORD_COLUMNS].to_numpy()).all()
    split = pd.read_parquet(pipeline_run / layout.data_table("split"))
    assert set(split["sample_id"]) == kept
    demos = split[split["promp_demo"]]
    assert (demos["split"] == "train").all()
    assert demos.groupby("action").size().eq(config["split"]["n_promp_demos"]).all()
    assert read_provenance(pipeline_run / layout.data_table("split"))["step"] == "split"


def test_same_seed_gives_identical_tables(pipeline_run: Path, tmp_path: Path) -> None:
    """Every stage of one main run (its autoencoder, ProMP and baseline predictions and
    generation, with the classifier, the real reference and the metrics' sensitivity) rebuilt
    in a fresh tree gives the same tables; the gathered tables only concatenate such per-run
    tables (and add their intervals)."""
    again = copy_workflow(tmp_path / "again")
    main_lstm = "model~lstm/*/*/*/*/*/init_state~random/seed~0"  # not an init-state variant
    run = next((pipeline_run / "results/ae").glob(main_lstm))
    run = run.relative_to(pipeline_run / "results/ae")
    same = [
        *DATA_TABLES,
        layout.ae_file(str(run), "metrics.parquet"),
        layout.prediction_part(str(run), "promp"),
        layout.prediction_part(str(run), "baselines"),
        layout.generation_part(str(run), "quality"),
        layout.generation_part("real/seed~0", "quality"),
        layout.classifier_file("history.parquet"),
        layout.classifier_file("accuracy.parquet"),
        layout.result_table("metric_sensitivity"),
    ]
    run_ok(again, "--configfile=config/test.yaml", *same)
    assert table_differences(pipeline_run, again, same) == []

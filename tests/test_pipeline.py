"""The data stages of the Snakemake DAG, run end to end on config/test.yaml.

The workflow is copied into a temporary directory and run there, so nothing depends
on the checkout's state; one run serves several tests (module-scoped fixture).
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from aepromp import ntu
from aepromp.grid import RUN_PARAMS, unique_runs
from aepromp.tables import COORD_COLUMNS, read_provenance

ROOT = Path(__file__).resolve().parents[1]
DATA_TABLES = [
    "results/data/samples.parquet",
    "results/data/frames.parquet",
    "results/data/filter_report.parquet",
    "results/data/kept.parquet",
    "results/data/trajectories.parquet",
    "results/data/trims.parquet",
    "results/data/split.parquet",
    "results/tables/filter_summary.parquet",
]
AE_GRID = "results/tables/ae_grid.parquet"
FIGURES = [
    "results/figures/filter_summary.png",
    "results/figures/figA_1_skeleton_samples.png",
    "results/figures/fig4_2_ae_latent_hidden.png",
    "results/figures/fig4_3_ae_batch_seq.png",
    "results/figures/fig4_4_kl_lstm_vae.png",
    "results/figures/fig4_5_kl_lstm_vae_linear.png",
    "results/figures/fig4_6_latent2d_salute.png",
    "results/figures/figA_2_latent2d_throw.png",
    "results/figures/figA_3_latent2d_hand_waving.png",
    "results/figures/fig_init_state_first_frames.png",
    "results/figures/fig_ae_main_seeds.png",
]


def copy_workflow(dest: Path) -> Path:
    dest.mkdir(parents=True, exist_ok=True)
    shutil.copy(ROOT / "Snakefile", dest / "Snakefile")
    for folder in ("workflow", "config"):
        shutil.copytree(ROOT / folder, dest / folder)
    return dest


def snakemake(workdir: Path, *args: str) -> subprocess.CompletedProcess:
    env = dict(os.environ, PATH=f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}")
    return subprocess.run(
        [sys.executable, "-m", "snakemake", "--cores", "2", *args],
        cwd=workdir, env=env, capture_output=True, text=True, timeout=900,
    )  # fmt: skip


def run_ok(workdir: Path, *args: str) -> subprocess.CompletedProcess:
    result = snakemake(workdir, *args)
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-6000:]
    return result


@pytest.fixture(scope="module")
def test_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    workdir = copy_workflow(tmp_path_factory.mktemp("pipeline"))
    run_ok(workdir, "--configfile=config/test.yaml")
    return workdir


def test_builds_every_table_and_figure(test_run: Path) -> None:
    for name in [*DATA_TABLES, AE_GRID, *FIGURES]:
        assert (test_run / name).stat().st_size > 0, name


def test_ae_grid_holds_every_run(test_run: Path) -> None:
    config = yaml.safe_load((test_run / "config/test.yaml").read_text())
    grid = pd.read_parquet(test_run / AE_GRID)
    runs = grid[list(RUN_PARAMS)].drop_duplicates()
    assert len(runs) == len(unique_runs(config["autoencoders"]))
    mse = grid[grid["metric"] == "mse"]
    assert len(mse) == len(runs) and np.isfinite(mse["value"]).all() and (mse["value"] > 0).all()
    assert (grid["epochs"] == config["autoencoders"]["epochs"]).all()


def test_up_to_date_tree_has_nothing_to_do(test_run: Path) -> None:
    result = run_ok(test_run, "--configfile=config/test.yaml", "-n")
    assert "Nothing to be done" in result.stdout + result.stderr


def test_every_input_file_is_one_samples_row(test_run: Path) -> None:
    files = sorted(p.stem for p in (test_run / "resources/synthetic/skeletons").glob("*.skeleton"))
    samples = pd.read_parquet(test_run / "results/data/samples.parquet")
    report = pd.read_parquet(test_run / "results/data/filter_report.parquet")
    assert sorted(samples["sample_id"]) == files
    assert sorted(report["sample_id"]) == files
    assert (report["status"] == "kept").sum() > 0
    assert set(report["status"]) - {"kept"}, "the faults of the synthetic set must be dropped"


def test_trajectories_contract(test_run: Path) -> None:
    config = yaml.safe_load((test_run / "config/test.yaml").read_text())
    seq_len = config["align_trim"]["seq_len"]
    traj = pd.read_parquet(test_run / "results/data/trajectories.parquet")
    report = pd.read_parquet(test_run / "results/data/filter_report.parquet")
    kept = set(report.loc[report["status"] == "kept", "sample_id"])
    assert set(traj["sample_id"]) == kept
    assert traj.groupby("sample_id").size().eq(seq_len).all()
    assert list(traj.columns[-75:]) == COORD_COLUMNS
    assert traj[COORD_COLUMNS].dtypes.eq(np.float32).all()
    assert np.isfinite(traj[COORD_COLUMNS].to_numpy()).all()
    split = pd.read_parquet(test_run / "results/data/split.parquet")
    assert set(split["sample_id"]) == kept
    demos = split[split["promp_demo"]]
    assert (demos["split"] == "train").all()
    assert demos.groupby("action").size().eq(config["split"]["n_promp_demos"]).all()
    assert read_provenance(test_run / "results/data/split.parquet")["step"] == "split"


def test_same_seed_gives_identical_tables(test_run: Path, tmp_path: Path) -> None:
    again = copy_workflow(tmp_path / "again")
    run_ok(again, "--configfile=config/test.yaml", *DATA_TABLES, AE_GRID)
    for name in [*DATA_TABLES, AE_GRID]:
        a, b = (read_deterministic(root / name) for root in (test_run, again))
        pd.testing.assert_frame_equal(a, b, obj=name)


def read_deterministic(path: Path) -> pd.DataFrame:
    """A table without what may differ between runs: file paths and wall-clock timings."""
    table = pd.read_parquet(path).drop(columns=["path"], errors="ignore")
    if "metric" in table:
        table = table[table["metric"] != "seconds"].reset_index(drop=True)
    return table


def test_bad_config_stops_before_any_job(tmp_path: Path) -> None:
    workdir = copy_workflow(tmp_path)
    result = snakemake(workdir, "--configfile=config/test.yaml", "--config",
                       "split={'n_promp_demos': -1}")  # fmt: skip
    assert result.returncode != 0
    assert "config key 'split.n_promp_demos'" in result.stdout + result.stderr
    assert not (workdir / "results").exists()


def write_real_format_files(directory: Path) -> list[str]:
    """A few NTU-format files as the release has them: CRLF, multi-body, int64 body IDs."""
    directory.mkdir()
    rng = np.random.default_rng(0)
    names = []
    base = 72057594037944730
    for k, action in enumerate(["A001", "A007", "A023", "A032", "A038"] * 2):
        name = f"S001C00{1 + k % 3}P00{1 + k % 4}R001{action}"
        bodies = []
        for j, body_id in enumerate((base + k, base + k + 1)[: 1 + k % 2]):
            n = 60
            t = np.linspace(0, 1, n)[:, None, None]
            pose = rng.normal(0, 0.2, (1, 25, 3)) * np.array([1, 3, 0.2]) + [0.5 * j, 0, 3]
            joints = pose + 0.3 * np.sin(4 * t) * (np.arange(25) % 3 == 0)[None, :, None]
            bodies.append(ntu.Body(body_id, np.arange(n), joints, np.full((n, 25), 2, np.int8)))
        ntu.write_skeleton(directory / f"{name}.skeleton", ntu.SkeletonFile(60, bodies))
        names.append(name)
    return names


def test_real_data_source_runs_the_same_stages(tmp_path: Path) -> None:
    workdir = copy_workflow(tmp_path / "wf")
    names = write_real_format_files(tmp_path / "ntu")
    raw = (tmp_path / "ntu" / f"{names[1]}.skeleton").read_bytes()
    assert b"\r\n" in raw and b"72057594037944731" in raw
    config = yaml.safe_load((workdir / "config/test.yaml").read_text())
    config["data"].update(source="ntu", ntu_dir=str(tmp_path / "ntu"))
    config["split"].update(train_performers=[1, 2, 3, 4], n_promp_demos=2)
    (workdir / "config/ntu.yaml").write_text(yaml.safe_dump(config))
    run_ok(workdir, "--configfile=config/ntu.yaml", "results/data/trajectories.parquet")
    samples = pd.read_parquet(workdir / "results/data/samples.parquet")
    assert sorted(samples["sample_id"]) == sorted(names)
    assert (samples["source"] == "ntu").all()
    assert samples.set_index("sample_id").loc[names[1], "n_bodies"] == 2
    assert not (workdir / "resources").exists(), "real data must not trigger synthesize"

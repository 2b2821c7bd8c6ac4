"""Runs of the Snakemake DAG that need no run of config/test.yaml: a bad config stops before
any job, and real-format files of other actions go through the data stages. Apart from
tests/test_pipeline.py, so that the other pytest-xdist worker runs them beside that one."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import yaml
from snakemake.utils import Paramspace, update_config

from aepromp import layout, ntu, synthetic
from aepromp.figures.registry import FIGURES, figure_file, wanted_figures
from aepromp.grid import unique_runs, with_decoder_state
from shipped import shipped_config
from workflow_runs import copy_workflow, run_ok, snakemake


def test_bad_config_stops_before_any_job(tmp_path: Path) -> None:
    workdir = copy_workflow(tmp_path)
    result = snakemake(workdir, "--configfile=config/test.yaml", "--config",
                       "split={'n_promp_demos': -1}")  # fmt: skip
    assert result.returncode != 0
    assert "config key 'split.n_promp_demos'" in result.stdout + result.stderr
    assert not (workdir / "results").exists()


#: NTU RGB-D 120 actions outside the thesis' five, for the real-data test.
OTHER_ACTIONS = {"A003": "A023", "A058": "A032"}  # real action: synthetic motion standing in
#: Two bodyIDs that are equal as float64 (2**56 + 1 and 2**56 + 2 round alike).
BODY_IDS = (72057594037927937, 72057594037927938)


def write_real_format_files(directory: Path) -> list[str]:
    """NTU-format files of two actions outside the thesis' five, as the release has them:
    CRLF, written by the writer, with a second, motionless person whose int64 bodyID
    collides with the performer's as a float; the motion is a synthetic performance of
    another action."""
    directory.mkdir()
    names = []
    for action, stand_in in OTHER_ACTIONS.items():
        for performer in range(1, 6):
            motion = ntu.SampleName(
                synthetic.setup_of(performer), 1, performer, 1, int(stand_in[1:])
            )
            skeleton, _ = synthetic.generate_sample(motion, seed=3, fault_rate=0.0)
            performer_body = skeleton.bodies[0]
            still = synthetic.generate_sample(
                ntu.SampleName(motion.setup, 2, performer, 1, 38), seed=3, fault_rate=0.0
            )[0].bodies[0]
            n = len(performer_body.frames)
            bodies = [
                ntu.Body(BODY_IDS[0], performer_body.frames, performer_body.joints,
                         performer_body.tracking),
                ntu.Body(BODY_IDS[1], np.arange(n), np.repeat(still.joints[:1], n, axis=0)
                         + [1.2, 0, 0.5], np.repeat(still.tracking[:1], n, axis=0)),
            ]  # fmt: skip
            name = ntu.SampleName(motion.setup, 1, performer, 1, int(action[1:]))
            ntu.write_skeleton(
                directory / f"{name}.skeleton", ntu.SkeletonFile(len(performer_body.frames), bodies)
            )
            names.append(str(name))
    return names


def test_real_data_of_other_actions_runs_through_the_pipeline(tmp_path: Path) -> None:
    """Real-format files of A003 and A058 (no thesis action): ingest, filter, align_trim,
    split, the realism table, one autoencoder; figures of unconfigured actions say so."""
    assert BODY_IDS[0] != BODY_IDS[1] and float(BODY_IDS[0]) == float(BODY_IDS[1])
    workdir = copy_workflow(tmp_path / "wf")
    names = write_real_format_files(tmp_path / "ntu")
    raw = (tmp_path / "ntu" / f"{names[0]}.skeleton").read_bytes()
    assert b"\r\n" in raw and str(BODY_IDS[1]).encode() in raw
    config = yaml.safe_load((workdir / "config/test.yaml").read_text())
    config["data"].update(source="ntu", ntu_dir=str(tmp_path / "ntu"), actions=list(OTHER_ACTIONS))
    config["split"].update(train_performers=[1, 2, 3], validation_performers=[3], n_promp_demos=2)
    config["autoencoders"].update(epochs=1, models=["linear"], seeds=[0])
    config["baselines"]["models"] = []
    (workdir / "config/ntu.yaml").write_text(yaml.safe_dump(config))
    merged = shipped_config("test.yaml")
    update_config(merged, config)
    runs = unique_runs(merged["autoencoders"])
    main = with_decoder_state({**config["autoencoders"]["main"], "model": "linear", "seed": 0})
    row = int(runs.index[(runs[list(main)] == pd.Series(main)).all(axis=1)][0])
    model = layout.ae_file(list(Paramspace(runs).instance_patterns)[row], "model.pt")
    placeholder = layout.figure(figure_file(FIGURES["fig4_6"], merged))
    run_ok(workdir, "--configfile=config/ntu.yaml", layout.data_table("split"),
           layout.result_table("data_realism"), layout.figure("figA_1_skeleton_samples"),
           model, placeholder)  # fmt: skip
    samples = pd.read_parquet(workdir / layout.data_table("samples"))
    assert sorted(samples["sample_id"]) == sorted(names)
    assert (samples["source"] == "ntu").all() and (samples["n_bodies"] == 2).all()
    assert set(samples["action_name"]) == {"brushing teeth", "handshaking"}
    report = pd.read_parquet(workdir / layout.data_table("filter_report"))
    assert (report["status"] == "kept").all(), report[["sample_id", "status", "detail"]]
    assert set(report["main_body_id"]) == {BODY_IDS[0]}
    dropped = pd.read_parquet(workdir / layout.data_table("dropped_bodies"))
    pairs = set(zip(dropped["body_id"], dropped["reason"], strict=True))
    assert pairs == {(BODY_IDS[1], "too_static")}
    assert len(dropped) == len(names)
    split = pd.read_parquet(workdir / layout.data_table("split"))
    assert split.groupby("action")["promp_demo"].sum().to_dict() == {"A003": 2, "A058": 2}
    realism = pd.read_parquet(workdir / layout.result_table("data_realism"))
    assert set(realism["source"]) == {"ntu"} and set(realism["action"]) == set(OTHER_ACTIONS)
    assert (workdir / model).stat().st_size > 0
    caption = (workdir / placeholder).with_suffix(".rst").read_text()
    assert "A038, which is not among data.actions (A003, A058)" in caption
    assert not (workdir / "resources").exists(), "real data must not trigger synthesize"
    assert Path(placeholder).stem not in wanted_figures(merged), "left out of rule all"

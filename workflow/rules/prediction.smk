# Movement prediction (thesis section 4.4): the ProMP protocol in every space, the basis
# sweep, timing and the prediction pictures; aepromp.prediction holds the protocol.

import shlex

from aepromp.grid import runs_of

PREDICTION = "results/prediction"
_PREDICTION_CFG = config["prediction"]
#: Autoencoder runs whose spaces the protocol runs in: the main models and the KL grid.
PREDICTION_RUNS = Paramspace(runs_of(config["autoencoders"], ["main", "kl"]))
#: The main models of the basis sweep's and the timing's seeds.
SWEEP_RUNS = Paramspace(
    runs_of(config["autoencoders"], ["main"], seed=_PREDICTION_CFG["sweep"]["seed"])
)
TIMING_RUNS = Paramspace(
    runs_of(config["autoencoders"], ["main"], seed=_PREDICTION_CFG["timing"]["seed"])
)
#: The main runs: the baselines are predicted in each of their spaces.
MAIN_RUNS = Paramspace(runs_of(config["autoencoders"], ["main"]))
BASELINES = "results/baselines"
LEARNED_BASELINES = ("lstm3lr", "gru")


wildcard_constraints:
    method="|".join(LEARNED_BASELINES),


rule predict_ae:
    input:
        model=f"{AE}/{PREDICTION_RUNS.wildcard_pattern}/model.pt",
        trajectories=rules.align_trim.output.trajectories,
        split=rules.split.output[0],
    output:
        f"{PREDICTION}/{PREDICTION_RUNS.wildcard_pattern}/promp.parquet",
    log:
        f"{LOGS}/predict_ae/{PREDICTION_RUNS.wildcard_pattern}.log",
    benchmark:
        f"{BENCHMARKS}/predict_ae/{PREDICTION_RUNS.wildcard_pattern}.tsv"
    threads: _PREDICTION_CFG["threads"]
    resources:
        **RESOURCES["small"],
    params:
        run=get_run,
        settings=predict_settings(),
        epochs=config["autoencoders"]["epochs"],
    shell:
        "aepromp predict --model {input.model} --run {params.run:q} --epochs {params.epochs}"
        " --trajectories {input.trajectories} --split {input.split} {params.settings}"
        " --threads {threads} --out {output} 2> {log}"


use rule predict_ae as sweep_ae with:
    output:
        f"{PREDICTION}/{PREDICTION_RUNS.wildcard_pattern}/sweep.parquet",
    log:
        f"{LOGS}/sweep_ae/{PREDICTION_RUNS.wildcard_pattern}.log",
    benchmark:
        f"{BENCHMARKS}/sweep_ae/{PREDICTION_RUNS.wildcard_pattern}.tsv"
    resources:
        **RESOURCES["large"],
    params:
        run=get_run,
        settings=predict_settings() + " --sweep",
        epochs=config["autoencoders"]["epochs"],


rule predict_joint:
    input:
        trajectories=rules.align_trim.output.trajectories,
        split=rules.split.output[0],
    output:
        f"{PREDICTION}/joint/promp.parquet",
    log:
        f"{LOGS}/predict_joint.log",
    benchmark:
        f"{BENCHMARKS}/predict_joint.tsv"
    threads: _PREDICTION_CFG["threads"]
    resources:
        **RESOURCES["large"],
    params:
        settings=predict_settings() + " --experiment main",
    shell:
        "aepromp predict --trajectories {input.trajectories} --split {input.split}"
        " {params.settings} --threads {threads} --out {output} 2> {log}"


use rule predict_joint as sweep_joint with:
    output:
        f"{PREDICTION}/joint/sweep.parquet",
    log:
        f"{LOGS}/sweep_joint.log",
    benchmark:
        f"{BENCHMARKS}/sweep_joint.tsv"
    params:
        settings=predict_settings() + " --sweep",


rule gather_prediction:
    input:
        rows=[
            *expand(
                f"{PREDICTION}/{{run}}/promp.parquet",
                run=PREDICTION_RUNS.instance_patterns,
            ),
            *expand(
                f"{PREDICTION}/{{run}}/sweep.parquet", run=SWEEP_RUNS.instance_patterns
            ),
            rules.predict_joint.output[0],
            rules.sweep_joint.output[0],
            *expand(
                f"{PREDICTION}/{{run}}/baselines.parquet",
                run=MAIN_RUNS.instance_patterns,
            ),
            f"{PREDICTION}/joint/baselines.parquet",
        ],
        runs=rules.gather_ae.output.runs,
    output:
        f"{TABLES}/prediction.parquet",
    log:
        f"{LOGS}/gather_prediction.log",
    resources:
        **RESOURCES["small"],
    shell:
        "aepromp gather-prediction {input.rows} --runs {input.runs} --out {output} 2> {log}"


rule predict_pictures:
    input:
        models=[model for *_, model in picture_strips() if model != "joint"],
        trajectories=rules.align_trim.output.trajectories,
        split=rules.split.output[0],
    output:
        f"{TABLES}/prediction_pictures.parquet",
    log:
        f"{LOGS}/predict_pictures.log",
    threads: _PREDICTION_CFG["threads"]
    resources:
        **RESOURCES["small"],
    params:
        variants=" ".join(
            "--variant " + " ".join(shlex.quote(str(part)) for part in strip)
            for strip in picture_strips()
        ),
        promp=settings("promp"),
        pictures=json.dumps(_PREDICTION_CFG["pictures"], sort_keys=True),
    shell:
        "aepromp predict-pictures {params.variants} --trajectories {input.trajectories}"
        " --split {input.split} --promp {params.promp:q} --pictures {params.pictures:q}"
        " --threads {threads} --out {output} 2> {log}"


rule time_prediction:
    input:
        models=expand(f"{AE}/{{run}}/model.pt", run=TIMING_RUNS.instance_patterns),
        baselines=[baseline for *_, baseline in timed_baselines()],
        trajectories=rules.align_trim.output.trajectories,
        split=rules.split.output[0],
    output:
        f"{TABLES}/prediction_timing.parquet",
    log:
        f"{LOGS}/time_prediction.log",
    benchmark:
        f"{BENCHMARKS}/time_prediction.tsv"
    threads: 1  # the timing's own: medians of one-thread predictions
    resources:
        **RESOURCES["small"],
    params:
        settings=predict_settings(),
        baselines=" ".join(f"--baseline {' '.join(b)}" for b in timed_baselines()),
    shell:
        "aepromp time-prediction {input.models} {params.baselines}"
        " --trajectories {input.trajectories}"
        " --split {input.split} {params.settings} --threads {threads} --out {output} 2> {log}"


rule train_baseline:
    input:
        model=f"{AE}/{MAIN_RUNS.wildcard_pattern}/model.pt",
        trajectories=rules.align_trim.output.trajectories,
        split=rules.split.output[0],
    output:
        model=f"{BASELINES}/{{method}}/{MAIN_RUNS.wildcard_pattern}/model.pt",
        config=f"{BASELINES}/{{method}}/{MAIN_RUNS.wildcard_pattern}/model.json",
        history=f"{BASELINES}/{{method}}/{MAIN_RUNS.wildcard_pattern}/history.parquet",
    log:
        f"{LOGS}/train_baseline/{{method}}/{MAIN_RUNS.wildcard_pattern}.log",
    benchmark:
        f"{BENCHMARKS}/train_baseline/{{method}}/{MAIN_RUNS.wildcard_pattern}.tsv"
    threads: config["baselines"]["threads"]
    resources:
        **RESOURCES["train"],
    params:
        run=get_run,
        settings=settings("baselines"),
        out_dir=lambda wildcards, output: str(Path(output.model).parent),
    shell:
        "aepromp train-baseline --method {wildcards.method} --model {input.model}"
        " --run {params.run:q} --trajectories {input.trajectories} --split {input.split}"
        " --settings {params.settings:q} --threads {threads} --out-dir {params.out_dir}"
        " 2> {log}"


rule predict_baselines:
    input:
        unpack(get_learned_baselines),
        model=f"{AE}/{MAIN_RUNS.wildcard_pattern}/model.pt",
        trajectories=rules.align_trim.output.trajectories,
        split=rules.split.output[0],
    output:
        f"{PREDICTION}/{MAIN_RUNS.wildcard_pattern}/baselines.parquet",
    log:
        f"{LOGS}/predict_baselines/{MAIN_RUNS.wildcard_pattern}.log",
    benchmark:
        f"{BENCHMARKS}/predict_baselines/{MAIN_RUNS.wildcard_pattern}.tsv"
    threads: _PREDICTION_CFG["threads"]
    resources:
        **RESOURCES["small"],
    params:
        run=get_run,
        baselines=baseline_arguments,
        prediction=settings("prediction"),
        epochs=config["autoencoders"]["epochs"],
    shell:
        "aepromp predict-baselines --model {input.model} --run {params.run:q}"
        " --epochs {params.epochs} {params.baselines} --trajectories {input.trajectories}"
        " --split {input.split} --prediction {params.prediction:q} --threads {threads}"
        " --out {output} 2> {log}"


rule predict_joint_baselines:
    input:
        trajectories=rules.align_trim.output.trajectories,
        split=rules.split.output[0],
    output:
        f"{PREDICTION}/joint/baselines.parquet",
    log:
        f"{LOGS}/predict_joint_baselines.log",
    resources:
        **RESOURCES["small"],
    params:
        prediction=settings("prediction"),
    shell:
        "aepromp predict-baselines --trajectories {input.trajectories} --split {input.split}"
        " --prediction {params.prediction:q} --out {output} 2> {log}"

from snakemake.utils import Paramspace

from aepromp.grid import unique_runs

AE = "results/ae"
AE_RUNS = Paramspace(unique_runs(config["autoencoders"]))


rule train_ae:
    input:
        trajectories=rules.align_trim.output.trajectories,
        split=rules.split.output[0],
    output:
        model=f"{AE}/{AE_RUNS.wildcard_pattern}/model.pt",
        config=f"{AE}/{AE_RUNS.wildcard_pattern}/model.json",
        metrics=f"{AE}/{AE_RUNS.wildcard_pattern}/metrics.parquet",
        history=f"{AE}/{AE_RUNS.wildcard_pattern}/history.parquet",
    log:
        f"{LOGS}/train_ae/{AE_RUNS.wildcard_pattern}.log",
    benchmark:
        f"{BENCHMARKS}/train_ae/{AE_RUNS.wildcard_pattern}.tsv"
    threads: config["autoencoders"]["threads"]
    resources:
        **RESOURCES["train"],
    params:
        run=get_run,
        settings=train_settings(),
        out_dir=lambda wildcards, output: str(Path(output.model).parent),
    shell:
        "aepromp train-ae --trajectories {input.trajectories} --split {input.split}"
        " --run {params.run:q} --settings {params.settings:q} --threads {threads}"
        " --out-dir {params.out_dir} 2> {log}"


rule gather_ae:
    input:
        expand(f"{AE}/{{run}}/metrics.parquet", run=AE_RUNS.instance_patterns),
    output:
        grid=f"{TABLES}/ae_grid.parquet",
        runs=f"{TABLES}/ae_runs.parquet",
    log:
        f"{LOGS}/gather_ae.log",
    resources:
        **RESOURCES["small"],
    params:
        settings=json.dumps(config["autoencoders"], sort_keys=True),
    shell:
        "aepromp gather-ae {input} --settings {params.settings:q} --grid {output.grid}"
        " --runs {output.runs} 2> {log}"


rule encode_latent2d:
    input:
        models=[f"{run}/model.pt" for run in latent2d_runs()],
        trajectories=rules.align_trim.output.trajectories,
        split=rules.split.output[0],
    output:
        f"{TABLES}/ae_latent2d.parquet",
    log:
        f"{LOGS}/encode_latent2d.log",
    resources:
        **RESOURCES["small"],
    params:
        n=config["autoencoders"]["latent2d"]["n_trajectories"],
        actions=latent2d_actions(),
    shell:
        "aepromp encode-latent2d {input.models} --trajectories {input.trajectories}"
        " --split {input.split} --actions {params.actions} --n-trajectories {params.n}"
        " --out {output} 2> {log}"

# The autoencoder grid (thesis section 4.3): the unique runs of the config's experiments
# (aepromp.grid), autoencoders.runs_per_job to a training job, gathered into ae_grid; the 2D
# latent trajectories of 4.6, A.2, A.3.


for job, batch in enumerate(AE_BATCHES):

    rule:
        name:
            f"train_ae_{job:03d}"
        input:
            trajectories=rules.gather_data.output.trajectories,
            split=rules.gather_data.output.split,
        output:
            [layout.ae_file(AE_RUN_DIRS[i], name) for i in batch for name in AE_FILES],
        log:
            layout.log("train_ae", f"job{job:03d}"),
        benchmark:
            layout.benchmark("train_ae", f"job{job:03d}")
        priority: train_priority(batch)
        threads: _AE_CFG["threads"]
        resources:
            **RESOURCES["train"],
        params:
            runs=training_runs(batch),
            settings=train_settings(),
        shell:
            "aepromp train-ae --trajectories {input.trajectories} --split {input.split}"
            " --runs {params.runs:q} --settings {params.settings:q} --threads {threads}"
            " 2> {log}"


rule gather_ae:
    input:
        expand(layout.ae_file("{run}", "metrics.parquet"), run=AE_RUN_DIRS),
    output:
        grid=layout.result_table("ae_grid"),
        runs=layout.result_table("ae_runs"),
    log:
        layout.log("gather_ae"),
    benchmark:
        layout.benchmark("gather_ae")
    localrule: True
    resources:
        **RESOURCES["small"],
    params:
        settings=settings("autoencoders"),
    shell:
        "aepromp gather-ae {input} --settings {params.settings:q} --grid {output.grid}"
        " --runs {output.runs} 2> {log}"


rule encode_latent2d:
    input:
        models=latent2d_models(),
        trajectories=rules.gather_data.output.trajectories,
        split=rules.gather_data.output.split,
    output:
        layout.result_table("ae_latent2d"),
    log:
        layout.log("encode_latent2d"),
    resources:
        **RESOURCES["small"],
    params:
        n=_AE_CFG["latent2d"]["n_trajectories"],
        actions=latent2d_actions(),
    shell:
        "aepromp encode-latent2d {input.models} --trajectories {input.trajectories}"
        " --split {input.split} --actions {params.actions} --n-trajectories {params.n}"
        " --out {output} 2> {log}"

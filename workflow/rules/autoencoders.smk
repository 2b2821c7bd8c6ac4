# The autoencoder grid (thesis section 4.3): one training job per unique run of the config's
# experiments (aepromp.grid), gathered into ae_grid; the 2D latent trajectories of 4.6, A.2, A.3.


rule train_ae:
    input:
        trajectories=rules.align_trim.output.trajectories,
        split=rules.split.output[0],
    output:
        model=layout.ae_file(AE_RUN, "model.pt"),
        config=layout.ae_file(AE_RUN, "model.json"),
        metrics=layout.ae_file(AE_RUN, "metrics.parquet"),
        history=layout.ae_file(AE_RUN, "history.parquet"),
    log:
        layout.log("train_ae", AE_RUN),
    benchmark:
        layout.benchmark("train_ae", AE_RUN)
    threads: _AE_CFG["threads"]
    resources:
        **RESOURCES["train"],
    params:
        run=get_run,
        settings=train_settings(),
    shell:
        "aepromp train-ae --trajectories {input.trajectories} --split {input.split}"
        " --run {params.run:q} --settings {params.settings:q} --threads {threads}"
        " --model {output.model} --metrics {output.metrics} --history {output.history}"
        " 2> {log}"


rule gather_ae:
    input:
        expand(
            layout.ae_file("{run}", "metrics.parquet"), run=AE_RUNS.instance_patterns
        ),
    output:
        grid=layout.result_table("ae_grid"),
        runs=layout.result_table("ae_runs"),
    log:
        layout.log("gather_ae"),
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
        trajectories=rules.align_trim.output.trajectories,
        split=rules.split.output[0],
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

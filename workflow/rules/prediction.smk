# Movement prediction (thesis section 4.4): the ProMP protocol in every space, the basis
# sweep, the learned and velocity baselines, timing and the prediction pictures
# (aepromp.prediction, aepromp.timing).


wildcard_constraints:
    method="|".join(BASELINES),


rule predict_ae:
    input:
        model=layout.ae_file(PREDICTION_RUN, "model.pt"),
        trajectories=rules.align_trim.output.trajectories,
        split=rules.split.output[0],
    output:
        rows=layout.prediction_part(PREDICTION_RUN, "promp"),
        noise=layout.prediction_part(PREDICTION_RUN, "noise"),
    log:
        layout.log("predict_ae", PREDICTION_RUN),
    benchmark:
        layout.benchmark("predict_ae", PREDICTION_RUN)
    threads: config["prediction"]["threads"]
    resources:
        **RESOURCES["small"],
    params:
        run=get_run,
        settings=sections("promp", "prediction"),
        epochs=_AE_CFG["epochs"],
        noise=noise_options,
    shell:
        "aepromp predict --model {input.model} --run {params.run:q} --epochs {params.epochs}"
        " --trajectories {input.trajectories} --split {input.split} {params.settings}"
        " --threads {threads} --out {output.rows} {params.noise} 2> {log}"


use rule predict_ae as sweep_ae with:
    output:
        rows=layout.prediction_part(PREDICTION_RUN, "sweep"),
    log:
        layout.log("sweep_ae", PREDICTION_RUN),
    benchmark:
        layout.benchmark("sweep_ae", PREDICTION_RUN)
    resources:
        **RESOURCES["large"],
    params:
        run=get_run,
        settings=sections("promp", "prediction") + " --sweep",
        epochs=_AE_CFG["epochs"],
        noise="",


rule predict_joint:
    input:
        trajectories=rules.align_trim.output.trajectories,
        split=rules.split.output[0],
    output:
        rows=layout.prediction_part("joint", "promp"),
        noise=layout.prediction_part("joint", "noise"),
    log:
        layout.log("predict_joint"),
    benchmark:
        layout.benchmark("predict_joint")
    threads: config["prediction"]["threads"]
    resources:
        **RESOURCES["large"],
    params:
        settings=sections("promp", "prediction") + " --experiment main",
        noise=lambda wildcards, output: f"--noise-out {output.noise} --calibrate",
    shell:
        "aepromp predict --trajectories {input.trajectories} --split {input.split}"
        " {params.settings} --threads {threads} --out {output.rows} {params.noise} 2> {log}"


use rule predict_joint as sweep_joint with:
    output:
        rows=layout.prediction_part("joint", "sweep"),
    log:
        layout.log("sweep_joint"),
    benchmark:
        layout.benchmark("sweep_joint")
    params:
        settings=sections("promp", "prediction") + " --sweep",
        noise="",


rule gather_prediction:
    input:
        rows=[
            *expand(
                layout.prediction_part("{run}", "promp"),
                run=PREDICTION_RUNS.instance_patterns,
            ),
            *expand(
                layout.prediction_part("{run}", "sweep"),
                run=SWEEP_RUNS.instance_patterns,
            ),
            rules.predict_joint.output.rows,
            rules.sweep_joint.output.rows,
            *expand(
                layout.prediction_part("{run}", "baselines"),
                run=MAIN_RUNS.instance_patterns,
            ),
            layout.prediction_part("joint", "baselines"),
        ],
        noise=[
            *expand(
                layout.prediction_part("{run}", "noise"),
                run=PREDICTION_RUNS.instance_patterns,
            ),
            rules.predict_joint.output.noise,
        ],
        runs=rules.gather_ae.output.runs,
    output:
        rows=layout.result_table("prediction"),
        noise=layout.result_table("promp_noise"),
    log:
        layout.log("gather_prediction"),
    resources:
        **RESOURCES["small"],
    shell:
        "aepromp gather-prediction {input.rows} --runs {input.runs} --out {output.rows}"
        " --noise {input.noise} --noise-out {output.noise} 2> {log}"


rule predict_pictures:
    input:
        models=model_files(picture_strips()),
        trajectories=rules.align_trim.output.trajectories,
        split=rules.split.output[0],
    output:
        layout.result_table("prediction_pictures"),
    log:
        layout.log("predict_pictures"),
    threads: config["prediction"]["threads"]
    resources:
        **RESOURCES["small"],
    params:
        strips=arguments.dump(picture_strips()),
        promp=settings("promp"),
        prediction=settings("prediction"),
    shell:
        "aepromp predict-pictures --strips {params.strips:q} --trajectories {input.trajectories}"
        " --split {input.split} --promp {params.promp:q} --prediction {params.prediction:q}"
        " --threads {threads} --out {output} 2> {log}"


rule time_prediction:
    input:
        models=model_files(timed_spaces(TIMING_RUNS, PREDICTION_BASELINES)),
        trajectories=rules.align_trim.output.trajectories,
        split=rules.split.output[0],
    output:
        layout.result_table("prediction_timing"),
    log:
        layout.log("time_prediction"),
    benchmark:
        layout.benchmark("time_prediction")
    threads: 1  # the timing's own: medians of one-thread predictions
    resources:
        **RESOURCES["small"],
    params:
        spaces=arguments.dump(timed_spaces(TIMING_RUNS, PREDICTION_BASELINES)),
        settings=sections("promp", "prediction"),
    shell:
        "aepromp time-prediction --spaces {params.spaces:q} --trajectories {input.trajectories}"
        " --split {input.split} {params.settings} --threads {threads} --out {output} 2> {log}"


rule train_baseline:
    input:
        model=layout.ae_file(MAIN_RUN, "model.pt"),
        trajectories=rules.align_trim.output.trajectories,
        split=rules.split.output[0],
    output:
        model=layout.baseline_file("{method}", MAIN_RUN, "model.pt"),
        config=layout.baseline_file("{method}", MAIN_RUN, "model.json"),
        history=layout.baseline_file("{method}", MAIN_RUN, "history.parquet"),
    log:
        layout.log("train_baseline", "{method}", MAIN_RUN),
    benchmark:
        layout.benchmark("train_baseline", "{method}", MAIN_RUN)
    threads: config["baselines"]["threads"]
    resources:
        **RESOURCES["train"],
    params:
        run=get_run,
        settings=settings("baselines"),
    shell:
        "aepromp train-baseline --method {wildcards.method} --model {input.model}"
        " --run {params.run:q} --trajectories {input.trajectories} --split {input.split}"
        " --settings {params.settings:q} --threads {threads} --out {output.model}"
        " --history {output.history} 2> {log}"


rule predict_baselines:
    input:
        unpack(get_prediction_baselines),
        model=layout.ae_file(MAIN_RUN, "model.pt"),
        trajectories=rules.align_trim.output.trajectories,
        split=rules.split.output[0],
    output:
        layout.prediction_part(MAIN_RUN, "baselines"),
    log:
        layout.log("predict_baselines", MAIN_RUN),
    benchmark:
        layout.benchmark("predict_baselines", MAIN_RUN)
    threads: config["prediction"]["threads"]
    resources:
        **RESOURCES["small"],
    params:
        space=space_argument,
        run=get_run,
        prediction=settings("prediction"),
        epochs=_AE_CFG["epochs"],
    shell:
        "aepromp predict-baselines --space {params.space} --run {params.run:q}"
        " --epochs {params.epochs} --trajectories {input.trajectories}"
        " --split {input.split} --prediction {params.prediction:q} --threads {threads}"
        " --out {output} 2> {log}"


rule predict_joint_baselines:
    input:
        trajectories=rules.align_trim.output.trajectories,
        split=rules.split.output[0],
    output:
        layout.prediction_part("joint", "baselines"),
    log:
        layout.log("predict_joint_baselines"),
    resources:
        **RESOURCES["small"],
    params:
        space=shlex.quote(arguments.dump_record(SpaceFiles(None, {}))),
        prediction=settings("prediction"),
    shell:
        "aepromp predict-baselines --space {params.space} --trajectories {input.trajectories}"
        " --split {input.split} --prediction {params.prediction:q} --out {output} 2> {log}"

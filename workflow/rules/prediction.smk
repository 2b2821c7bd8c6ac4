# Movement prediction (thesis section 4.4): the primitives' protocol in every space, the basis
# sweep, the learned and velocity baselines, timing and the prediction pictures
# (aepromp.prediction, aepromp.timing); the per-run steps in the AE spaces are in runs.smk.


rule predict_joint:
    input:
        trajectories=rules.gather_data.output.trajectories,
        split=rules.gather_data.output.split,
    output:
        rows=layout.prediction_part(replicate_space("joint", "{replicate}"), "promp"),
        noise=layout.prediction_part(replicate_space("joint", "{replicate}"), "noise"),
    log:
        layout.log("predict_joint", "seed~{replicate}"),
    benchmark:
        layout.benchmark("predict_joint", "seed~{replicate}")
    wildcard_constraints:
        replicate=r"\d+",
    threads: config["prediction"]["threads"]
    resources:
        **RESOURCES["large"],
    params:
        settings=shlex.join(scoring_arguments("promp", "primitives", "prediction"))
        + " --experiment main",
        data=lambda wildcards: shlex.join(replicate_arguments(wildcards.replicate)),
        noise=lambda wildcards, output: f"--noise-out {output.noise} --calibrate",
    shell:
        "aepromp predict {params.data} {params.settings} --threads {threads}"
        " --out {output.rows} {params.noise} 2> {log}"


use rule predict_joint as sweep_joint with:
    output:
        rows=layout.prediction_part(
            replicate_space("joint", config["prediction"]["sweep"]["seed"]), "sweep"
        ),
    log:
        layout.log("sweep_joint"),
    benchmark:
        layout.benchmark("sweep_joint")
    params:
        settings=shlex.join(scoring_arguments("promp", "prediction")) + " --sweep",
        data=shlex.join(replicate_arguments(config["prediction"]["sweep"]["seed"])),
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
            *expand(
                layout.prediction_part("{space}", "promp"),
                space=replicate_spaces("joint"),
            ),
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
            *expand(
                layout.prediction_part("{space}", "noise"),
                space=replicate_spaces("joint"),
            ),
        ],
        runs=rules.gather_ae.output.runs,
    output:
        rows=layout.result_table("prediction"),
        noise=layout.result_table("promp_noise"),
    log:
        layout.log("gather_prediction"),
    benchmark:
        layout.benchmark("gather_prediction")
    priority: JOB_PRIORITY["gather"]
    localrule: True
    resources:
        **RESOURCES["small"],
    shell:
        "aepromp gather-prediction {input.rows} --runs {input.runs} --out {output.rows}"
        " --noise {input.noise} --noise-out {output.noise} 2> {log}"


rule predict_pictures:
    input:
        models=model_files(picture_strips()),
        noise=list(dict.fromkeys(s.noise for s in picture_strips() if s.noise)),
        trajectories=rules.gather_data.output.trajectories,
        split=rules.gather_data.output.split,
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
        data=shlex.join(replicate_arguments()),
    shell:
        "aepromp predict-pictures --strips {params.strips:q} {params.data}"
        " --promp {params.promp:q} --prediction {params.prediction:q}"
        " --threads {threads} --out {output} 2> {log}"


rule time_prediction:
    input:
        models=model_files(timed_spaces(TIMING_RUNS, PREDICTION_BASELINES)),
        trajectories=rules.gather_data.output.trajectories,
        split=rules.gather_data.output.split,
    output:
        layout.result_table("prediction_timing"),
    log:
        layout.log("time_prediction"),
    benchmark:
        layout.benchmark("time_prediction")
    # 1 on a cluster; every core of a local run (set-threads in profiles/default), so that
    # no job runs beside the timing; the timed predictions use one thread
    threads: 1
    resources:
        **RESOURCES["small"],
    params:
        spaces=arguments.dump(timed_spaces(TIMING_RUNS, PREDICTION_BASELINES)),
        settings=sections("promp", "primitives", "prediction"),
        data=shlex.join(replicate_arguments()),
    shell:
        "aepromp time-prediction --spaces {params.spaces:q} {params.data}"
        " {params.settings} --threads 1 --out {output} 2> {log}"


rule predict_joint_baselines:
    input:
        trajectories=rules.gather_data.output.trajectories,
        split=rules.gather_data.output.split,
    output:
        layout.prediction_part("joint", "baselines"),
    log:
        layout.log("predict_joint_baselines"),
    resources:
        **RESOURCES["small"],
    params:
        space=shlex.quote(arguments.dump_record(SpaceFiles(None, {}))),
        prediction=shlex.join(scoring_arguments("prediction")),
    shell:
        "aepromp predict-baselines --space {params.space} --trajectories {input.trajectories}"
        " --split {input.split} {params.prediction} --out {output} 2> {log}"

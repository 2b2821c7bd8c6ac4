# Motion generation (thesis section 4.5): sampled ProMPs in every main-setting AE space (and
# those of the future work, gathered apart; their per-run jobs are in runs.smk) and the joint
# space, LSTM-3LR (and, ours, LSTM-3LR with the action's one-hot input) from a random first
# frame, measured with an action classifier's features (aepromp.generation); timing, examples
# and GIFs.


rule train_classifier:
    input:
        trajectories=rules.gather_data.output.trajectories,
        split=rules.gather_data.output.split,
    output:
        model=layout.classifier_file("model.pt"),
        config=layout.classifier_file("model.json"),
        history=layout.classifier_file("history.parquet"),
        accuracy=layout.classifier_file("accuracy.parquet"),
    log:
        layout.log("train_classifier"),
    benchmark:
        layout.benchmark("train_classifier")
    threads: config["generation"]["threads"]
    resources:
        **RESOURCES["train"],
    params:
        settings=json.dumps(config["generation"]["classifier"], sort_keys=True),
    shell:
        "aepromp train-classifier --trajectories {input.trajectories} --split {input.split}"
        " --settings {params.settings:q} --threads {threads} --out {output.model}"
        " --history {output.history} --accuracy {output.accuracy} 2> {log}"


rule generate_joint:
    input:
        classifier=rules.train_classifier.output.model,
        trajectories=rules.gather_data.output.trajectories,
        split=rules.gather_data.output.split,
    output:
        quality=layout.generation_part(
            replicate_space("joint", "{replicate}"), "quality"
        ),
        examples=layout.generation_part(
            replicate_space("joint", "{replicate}"), "examples"
        ),
    log:
        layout.log("generate_joint", "seed~{replicate}"),
    benchmark:
        layout.benchmark("generate_joint", "seed~{replicate}")
    wildcard_constraints:
        replicate=r"\d+",
    threads: config["generation"]["threads"]
    resources:
        **RESOURCES["small"],
    params:
        command=lambda wildcards, output: shlex.join(
            generation_arguments(
                [
                    "--spaces",
                    arguments.dump(
                        [
                            GenerationRun(
                                None, {}, None, output.quality, output.examples
                            )
                        ]
                    ),
                    *replicate_arguments(wildcards.replicate),
                ]
            )
        ),
    shell:
        "aepromp {params.command} 2> {log}"


use rule generate_joint as generation_real with:
    output:
        quality=layout.generation_part(
            replicate_space("real", "{replicate}"), "quality"
        ),
        examples=layout.generation_part(
            replicate_space("real", "{replicate}"), "examples"
        ),
    log:
        layout.log("generation_real", "seed~{replicate}"),
    benchmark:
        layout.benchmark("generation_real", "seed~{replicate}")
    params:
        command=lambda wildcards, output: shlex.join(
            generation_arguments(
                [
                    "--real",
                    "--quality",
                    output.quality,
                    "--examples",
                    output.examples,
                    *replicate_arguments(wildcards.replicate),
                ]
            )
        ),


rule gather_generation:
    input:
        quality=generation_parts("quality"),
        examples=generation_parts("examples"),
    output:
        quality=layout.result_table("generation"),
        examples=layout.result_table("generation_examples"),
    log:
        layout.log("gather_generation"),
    benchmark:
        layout.benchmark("gather_generation")
    priority: JOB_PRIORITY["gather"]
    localrule: True
    resources:
        **RESOURCES["small"],
    params:
        tables="",
    shell:
        "aepromp gather-generation {params.tables} --quality {input.quality}"
        " --examples {input.examples} --out {output.quality}"
        " --out-examples {output.examples} 2> {log}"


use rule gather_generation as gather_generation_future with:
    input:
        quality=generation_parts("quality", future=True),
        examples=generation_parts("examples", future=True),
    output:
        quality=layout.result_table("generation_future"),
        examples=layout.result_table("generation_future_examples"),
    log:
        layout.log("gather_generation_future"),
    benchmark:
        layout.benchmark("gather_generation_future")
    priority: JOB_PRIORITY["gather"]
    localrule: True
    params:
        tables="--future",


rule metric_sensitivity:
    input:
        classifier=rules.train_classifier.output.model,
        trajectories=rules.gather_data.output.trajectories,
        split=rules.gather_data.output.split,
    output:
        layout.result_table("metric_sensitivity"),
    log:
        layout.log("metric_sensitivity"),
    benchmark:
        layout.benchmark("metric_sensitivity")
    threads: config["generation"]["threads"]
    resources:
        **RESOURCES["small"],
    params:
        settings=sections("generation"),
    shell:
        "aepromp metric-sensitivity --classifier {input.classifier}"
        " --trajectories {input.trajectories} --split {input.split} {params.settings}"
        " --threads {threads} --out {output} 2> {log}"


rule time_generation:
    input:
        models=model_files(timed_spaces(GENERATION_TIMING_RUNS, GENERATION_BASELINES)),
        trajectories=rules.gather_data.output.trajectories,
        split=rules.gather_data.output.split,
    output:
        layout.result_table("generation_timing"),
    log:
        layout.log("time_generation"),
    benchmark:
        layout.benchmark("time_generation")
    # 1 on a cluster; every core of a local run (set-threads in profiles/default), so that
    # no job runs beside the timing; the timed generations use one thread
    threads: 1
    resources:
        **RESOURCES["small"],
    params:
        spaces=arguments.dump(
            timed_spaces(GENERATION_TIMING_RUNS, GENERATION_BASELINES)
        ),
        settings=sections("promp", "generation"),
        data=shlex.join(replicate_arguments()),
    shell:
        "aepromp time-generation --spaces {params.spaces:q} {params.data}"
        " {params.settings} --threads 1 --out {output} 2> {log}"

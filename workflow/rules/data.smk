wildcard_constraints:
    action="A\\d{3}",


rule synthesize:
    output:
        skeletons=directory("resources/synthetic/skeletons"),
        missing="resources/synthetic/samples_with_missing_skeletons.txt",
        manifest="resources/synthetic/manifest.parquet",
    log:
        f"{LOGS}/synthesize.log",
    threads: config["threads"]["synthesize"]
    resources:
        **RESOURCES["data"],
    params:
        settings=settings("synthetic"),
        actions=config["data"]["actions"],
    shell:
        "aepromp synthesize {output.skeletons} --settings {params.settings:q}"
        " --actions {params.actions} --missing-list {output.missing}"
        " --manifest {output.manifest} --workers {threads} 2> {log}"


rule ingest:
    input:
        get_skeleton_dir,
    output:
        samples=f"{DATA}/samples.parquet",
        frames=f"{DATA}/frames.parquet",
    log:
        f"{LOGS}/ingest.log",
    benchmark:
        f"{BENCHMARKS}/ingest.tsv"
    threads: config["threads"]["ingest"]
    resources:
        **RESOURCES["data"],
    params:
        actions=config["data"]["actions"],
        source=config["data"]["source"],
    shell:
        "aepromp ingest {input:q} --actions {params.actions} --source {params.source}"
        " --samples {output.samples} --frames {output.frames} --workers {threads} 2> {log}"


rule filter:
    input:
        samples=rules.ingest.output.samples,
        frames=rules.ingest.output.frames,
        missing=get_missing_list,
        exclusions=get_exclusions,
    output:
        report=f"{DATA}/filter_report.parquet",
        kept=f"{DATA}/kept.parquet",
        dropped=f"{DATA}/dropped_bodies.parquet",
        summary=f"{TABLES}/filter_summary.parquet",
    log:
        f"{LOGS}/filter.log",
    benchmark:
        f"{BENCHMARKS}/filter.tsv"
    resources:
        **RESOURCES["data"],
    params:
        # alignability is judged from the same reference frames that align_trim uses
        settings=json.dumps(
            {
                **config["filter"],
                "reference_frames": config["align_trim"]["reference_frames"],
            },
            sort_keys=True,
        ),
    shell:
        "aepromp filter --samples {input.samples} --frames {input.frames}"
        " --missing-list '{input.missing}' --exclusions '{input.exclusions}'"
        " --settings {params.settings:q} --report {output.report} --kept {output.kept}"
        " --dropped-bodies {output.dropped} --summary {output.summary} 2> {log}"


rule align_trim:
    input:
        kept=rules.filter.output.kept,
    output:
        trajectories=f"{DATA}/trajectories.parquet",
        trims=f"{DATA}/trims.parquet",
    log:
        f"{LOGS}/align_trim.log",
    benchmark:
        f"{BENCHMARKS}/align_trim.tsv"
    resources:
        **RESOURCES["data"],
    params:
        settings=settings("align_trim"),
    shell:
        "aepromp align-trim --kept {input.kept} --settings {params.settings:q}"
        " --trajectories {output.trajectories} --trims {output.trims} 2> {log}"


rule split:
    input:
        report=rules.filter.output.report,
        trims=rules.align_trim.output.trims,
    output:
        f"{DATA}/split.parquet",
    log:
        f"{LOGS}/split.log",
    resources:
        **RESOURCES["small"],
    params:
        settings=settings("split"),
    shell:
        "aepromp split --report {input.report} --trims {input.trims}"
        " --settings {params.settings:q}"
        " --out {output} 2> {log}"


rule measure_realism:
    input:
        kept=rules.filter.output.kept,
        report=rules.filter.output.report,
    output:
        f"{TABLES}/data_realism.parquet",
    log:
        f"{LOGS}/measure_realism.log",
    resources:
        **RESOURCES["small"],
    params:
        reference=json.dumps(config["realism"]["reference"], sort_keys=True),
        fps=config["filter"]["fps"],
    shell:
        "aepromp data-realism --kept {input.kept} --report {input.report}"
        " --reference {params.reference:q} --fps {params.fps} --out {output} 2> {log}"

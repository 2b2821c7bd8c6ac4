wildcard_constraints:
    action="A\\d{3}",


rule synthesize:
    output:
        skeletons=directory(layout.synthetic_skeletons()),
        missing=layout.synthetic_missing_list(),
        manifest=layout.synthetic_manifest(),
    log:
        layout.log("synthesize"),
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
        samples=layout.data_table("samples"),
        frames=layout.data_table("frames"),
    log:
        layout.log("ingest"),
    benchmark:
        layout.benchmark("ingest")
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
        report=layout.data_table("filter_report"),
        kept=layout.data_table("kept"),
        dropped=layout.data_table("dropped_bodies"),
        summary=layout.result_table("filter_summary"),
    log:
        layout.log("filter"),
    benchmark:
        layout.benchmark("filter")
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
        trajectories=layout.data_table("trajectories"),
        trims=layout.data_table("trims"),
    log:
        layout.log("align_trim"),
    benchmark:
        layout.benchmark("align_trim")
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
        layout.data_table("split"),
    log:
        layout.log("split"),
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
        layout.result_table("data_realism"),
    log:
        layout.log("measure_realism"),
    resources:
        **RESOURCES["small"],
    params:
        reference=json.dumps(config["realism"]["reference"], sort_keys=True),
        fps=config["filter"]["fps"],
    shell:
        "aepromp data-realism --kept {input.kept} --report {input.report}"
        " --reference {params.reference:q} --fps {params.fps} --out {output} 2> {log}"

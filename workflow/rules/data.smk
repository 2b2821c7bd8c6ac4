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
        frames=[layout.action_part("frames", a) for a in config["data"]["actions"]],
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
        frames=lambda wildcards: layout.action_part("frames", "{action}"),
    shell:
        "aepromp ingest {input:q} --actions {params.actions} --source {params.source}"
        " --samples {output.samples} --frames {params.frames:q} --workers {threads} 2> {log}"


rule filter:
    input:
        samples=rules.ingest.output.samples,
        frames=layout.action_part("frames", "{action}"),
        missing=get_missing_list,
        exclusions=get_exclusions,
    output:
        report=layout.action_part("filter_report", "{action}"),
        kept=layout.action_part("kept", "{action}"),
        dropped=layout.action_part("dropped_bodies", "{action}"),
    log:
        layout.log("filter", "{action}"),
    benchmark:
        layout.benchmark("filter", "{action}")
    resources:
        **RESOURCES["data"],
    params:
        settings=FILTER_SETTINGS,
    shell:
        "aepromp filter --samples {input.samples} --action {wildcards.action}"
        " --frames {input.frames} --missing-list '{input.missing}'"
        " --exclusions '{input.exclusions}' --settings {params.settings:q}"
        " --report {output.report} --kept {output.kept} --dropped-bodies {output.dropped}"
        " 2> {log}"


rule gather_filter:
    input:
        samples=rules.ingest.output.samples,
        reports=action_parts("filter_report"),
        dropped=action_parts("dropped_bodies"),
        missing=get_missing_list,
    output:
        report=layout.data_table("filter_report"),
        dropped=layout.data_table("dropped_bodies"),
        summary=layout.result_table("filter_summary"),
    log:
        layout.log("gather_filter"),
    benchmark:
        layout.benchmark("gather_filter")
    resources:
        **RESOURCES["data"],
    params:
        settings=FILTER_SETTINGS,
    shell:
        "aepromp gather-filter --samples {input.samples} --reports {input.reports}"
        " --dropped-bodies {input.dropped} --missing-list '{input.missing}'"
        " --settings {params.settings:q} --report {output.report}"
        " --dropped-bodies-out {output.dropped} --summary {output.summary} 2> {log}"


rule align_trim:
    input:
        kept=rules.filter.output.kept,
    output:
        trajectories=layout.action_part("trajectories", "{action}"),
        trims=layout.action_part("trims", "{action}"),
    log:
        layout.log("align_trim", "{action}"),
    benchmark:
        layout.benchmark("align_trim", "{action}")
    resources:
        **RESOURCES["data"],
    params:
        settings=settings("align_trim"),
    shell:
        "aepromp align-trim --kept {input.kept} --settings {params.settings:q}"
        " --trajectories {output.trajectories} --trims {output.trims} 2> {log}"


rule gather_trajectories:
    input:
        action_parts("trajectories"),
    output:
        layout.data_table("trajectories"),
    log:
        layout.log("gather_trajectories"),
    benchmark:
        layout.benchmark("gather_trajectories")
    resources:
        **RESOURCES["data"],
    params:
        table="trajectories",
        by="sample_id frame",
    shell:
        "aepromp gather-parts {input} --table {params.table} --by {params.by}"
        " --out {output} 2> {log}"


use rule gather_trajectories as gather_trims with:
    input:
        action_parts("trims"),
    output:
        layout.data_table("trims"),
    log:
        layout.log("gather_trims"),
    benchmark:
        layout.benchmark("gather_trims")
    params:
        table="trims",
        by="sample_id",


rule split:
    input:
        report=rules.gather_filter.output.report,
        trims=rules.gather_trims.output[0],
    output:
        layout.data_table("split"),
    log:
        layout.log("split"),
    benchmark:
        layout.benchmark("split")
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
        kept=action_parts("kept"),
        report=rules.gather_filter.output.report,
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

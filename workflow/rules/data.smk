wildcard_constraints:
    action="A\\d{3}",


rule synthesize:
    output:
        skeletons=directory(layout.synthetic_skeletons()),
        missing=layout.synthetic_missing_list(),
        manifest=layout.synthetic_manifest(),
    log:
        layout.log("synthesize"),
    benchmark:
        layout.benchmark("synthesize")
    localrule: True  # the stand-in of a download: it writes the input files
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


rule filter_align:
    input:
        samples=rules.ingest.output.samples,
        frames=layout.action_part("frames", "{action}"),
        missing=get_missing_list,
        exclusions=get_exclusions,
    output:
        report=layout.action_part("filter_report", "{action}"),
        kept=layout.action_part("kept", "{action}"),
        dropped=layout.action_part("dropped_bodies", "{action}"),
        trajectories=layout.action_part("trajectories", "{action}"),
        trims=layout.action_part("trims", "{action}"),
    log:
        layout.log("filter_align", "{action}"),
    benchmark:
        layout.benchmark("filter_align", "{action}")
    resources:
        **RESOURCES["data"],
    params:
        commands=filter_align_commands,
    shell:
        "aepromp each {params.commands:q} 2> {log}"


rule gather_data:
    input:
        samples=rules.ingest.output.samples,
        reports=action_parts("filter_report"),
        dropped=action_parts("dropped_bodies"),
        missing=get_missing_list,
        kept=action_parts("kept"),
        trajectories=action_parts("trajectories"),
        trims=action_parts("trims"),
    output:
        report=layout.data_table("filter_report"),
        dropped=layout.data_table("dropped_bodies"),
        summary=layout.result_table("filter_summary"),
        trajectories=layout.data_table("trajectories"),
        trims=layout.data_table("trims"),
        split=layout.data_table("split"),
        realism=layout.result_table("data_realism"),
    log:
        layout.log("gather_data"),
    benchmark:
        layout.benchmark("gather_data")
    resources:
        **RESOURCES["data"],
    params:
        commands=gather_data_commands,
    shell:
        "aepromp each {params.commands:q} 2> {log}"

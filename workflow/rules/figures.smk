rule fig_filter_summary:
    input:
        summary=rules.filter.output.summary,
    output:
        report(
            f"{FIGURES}/filter_summary.png",
            caption="../report/filter_summary.rst",
            category="Data",
        ),
    log:
        f"{LOGS}/fig_filter_summary.log",
    params:
        dpi=config["figures"]["dpi"],
    shell:
        "aepromp plot-filter-summary --summary {input.summary} --out {output}"
        " --dpi {params.dpi} 2> {log}"


rule fig_a1:
    input:
        trajectories=rules.align_trim.output.trajectories,
        split=rules.split.output[0],
    output:
        report(
            f"{FIGURES}/figA_1_skeleton_samples.png",
            caption="../report/figA_1.rst",
            category="Data",
        ),
    log:
        f"{LOGS}/fig_a1.log",
    params:
        dpi=config["figures"]["dpi"],
        poses=config["figures"]["poses_per_strip"],
    shell:
        "aepromp plot-fig-a1 --trajectories {input.trajectories} --split {input.split}"
        " --out {output} --poses {params.poses} --dpi {params.dpi} 2> {log}"

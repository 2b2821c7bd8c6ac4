# The thesis' claims checked against the gathered result tables (aepromp.claims).

from aepromp.commit import source_commit


rule check_claims:
    input:
        ae_grid=rules.gather_ae.output.grid,
        ae_runs=rules.gather_ae.output.runs,
        prediction=rules.gather_prediction.output[0],
        prediction_timing=rules.time_prediction.output[0],
        generation=rules.gather_generation.output.quality,
        generation_future=rules.gather_generation_future.output.quality,
        generation_timing=rules.time_generation.output[0],
    output:
        claims=report(
            layout.result_table("claims"),
            caption="../report/claims.rst",
            category=FIGURES["claims"].section,
        ),
        units=layout.result_table("claim_units"),
    log:
        layout.log("check_claims"),
    benchmark:
        layout.benchmark("check_claims")
    priority: JOB_PRIORITY["gather"]
    localrule: True
    resources:
        **RESOURCES["large"],
    params:
        data_source=config["data"]["source"],
        commit=source_commit(workflow.basedir),
    shell:
        "aepromp claims --ae-grid {input.ae_grid} --ae-runs {input.ae_runs}"
        " --prediction {input.prediction} --prediction-timing {input.prediction_timing}"
        " --generation {input.generation} --generation-future {input.generation_future}"
        " --generation-timing {input.generation_timing}"
        " --data-source {params.data_source} --commit {params.commit}"
        " --out {output.claims} --units {output.units} 2> {log}"

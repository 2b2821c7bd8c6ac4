# The per-run steps of prediction and generation (RUN_STEPS in common.smk): the ProMP protocol
# and the basis sweep in the AE spaces, the learned baselines' training and prediction, the
# generation in the AE spaces. A job runs autoencoders.runs_per_job of a step's commands one
# after the other in one `aepromp each` process; its outputs are the per-run files that the
# gather rules read.


for step in RUN_STEPS:
    for job, batch in step.jobs():

        rule:
            name:
                f"{step.name}_{job:03d}"
            input:
                step.job_inputs(batch),
            output:
                step.job_outputs(batch),
            log:
                layout.log(step.name, f"job{job:03d}"),
            benchmark:
                layout.benchmark(step.name, f"job{job:03d}")
            priority: step.priority
            threads: step.threads
            resources:
                **step.resources,
            params:
                commands=step.job_commands(batch),
            shell:
                "aepromp each {params.commands:q} 2> {log}"

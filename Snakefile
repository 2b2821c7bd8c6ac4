# aepromp: action representations of human motion with autoencoders and ProMPs.
# Reproduction of Baierl (2020). Run `snakemake --cores 2`; see README.md.


configfile: "config/config.yaml"


report: "workflow/report/workflow.rst"


include: "workflow/rules/common.smk"
include: "workflow/rules/data.smk"
include: "workflow/rules/autoencoders.smk"
include: "workflow/rules/prediction.smk"
include: "workflow/rules/generation.smk"
include: "workflow/rules/runs.smk"
include: "workflow/rules/claims.smk"
include: "workflow/rules/figures.smk"


# On a cluster the rules with `localrule: True` run on the host of the Snakemake process, not as
# jobs: the embedded data's generator (the stand-in of a download), the gathers of the result
# tables, the claims check and the figures (README, "Running on a cluster").
localrules:
    all,


rule all:
    default_target: True
    input:
        get_final_outputs(),

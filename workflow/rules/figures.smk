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


AE_FIGURES = {
    "fig4_2": "fig4_2_ae_latent_hidden",
    "fig4_3": "fig4_3_ae_batch_seq",
    "fig4_4": "fig4_4_kl_lstm_vae",
    "fig4_5": "fig4_5_kl_lstm_vae_linear",
    "fig_init_state": "fig_init_state_first_frames",
    "fig_ae_seeds": "fig_ae_main_seeds",
}
LATENT2D_FIGURES = {
    "fig4_6": ("fig4_6_latent2d_salute", "A038"),
    "figA_2": ("figA_2_latent2d_throw", "A007"),
    "figA_3": ("figA_3_latent2d_hand_waving", "A023"),
}


for figure, name in AE_FIGURES.items():

    rule:
        name:
            figure
        input:
            grid=rules.gather_ae.output.grid,
            runs=rules.gather_ae.output.runs,
        output:
            report(
                f"{FIGURES}/{name}.png",
                caption=f"../report/{figure}.rst",
                category="Autoencoders",
            ),
        log:
            f"{LOGS}/{figure}.log",
        params:
            figure=figure,
            dpi=config["figures"]["dpi"],
        shell:
            "aepromp plot-ae --figure {params.figure} --grid {input.grid} --runs {input.runs}"
            " --out {output} --dpi {params.dpi} 2> {log}"


for figure, (name, action) in LATENT2D_FIGURES.items():

    rule:
        name:
            figure
        input:
            latent=rules.encode_latent2d.output[0],
        output:
            report(
                f"{FIGURES}/{name}.png",
                caption=f"../report/{figure}.rst",
                category="Autoencoders",
            ),
        log:
            f"{LOGS}/{figure}.log",
        params:
            action=action,
            dpi=config["figures"]["dpi"],
        shell:
            "aepromp plot-latent2d --latent {input.latent} --action {params.action}"
            " --out {output} --dpi {params.dpi} 2> {log}"

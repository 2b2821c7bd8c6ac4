# One rule per figure of the registry (aepromp.figures.registry.FIGURES): its tables in, the
# figure and its caption (filled from the config and the data) out.

#: The tables that figures read, by the names the registry uses.
FIGURE_TABLES = {
    "filter_summary": rules.gather_filter.output.summary,
    "data_realism": rules.measure_realism.output[0],
    "trajectories": rules.gather_trajectories.output[0],
    "split": rules.split.output[0],
    "ae_grid": rules.gather_ae.output.grid,
    "ae_runs": rules.gather_ae.output.runs,
    "ae_latent2d": rules.encode_latent2d.output[0],
    "prediction": rules.gather_prediction.output[0],
    "prediction_timing": rules.time_prediction.output[0],
    "prediction_pictures": rules.predict_pictures.output[0],
    "generation": rules.gather_generation.output.quality,
    "classifier_accuracy": rules.train_classifier.output.accuracy,
    "metric_sensitivity": rules.metric_sensitivity.output[0],
    "generation_timing": rules.time_generation.output[0],
    "generation_examples": rules.gather_generation.output.examples,
    "generation_future": rules.gather_generation_future.output.quality,
    "generation_future_examples": rules.gather_generation_future.output.examples,
    "claims": rules.check_claims.output[0],
}


for spec in FIGURES.values():
    name = figure_file(spec, config)
    if name is None:  # a single-action figure without figures.actions entry
        continue

    rule:
        name:
            spec.id
        input:
            **{table: FIGURE_TABLES[table] for table in spec.tables},
        output:
            figure=report(
                layout.figure(name),
                caption=os.path.abspath(layout.caption(name)),
                category=spec.section,
            ),
            caption=layout.caption(name),
        log:
            layout.log("figures", spec.id),
        group:
            "report"
        resources:
            **RESOURCES["small"],
        params:
            figure=spec.id,
            tables=get_table_arguments,
            settings=json.dumps(figure_settings(spec, config), sort_keys=True),
            dpi=config["figures"]["dpi"],
        shell:
            "aepromp plot {params.figure} {params.tables} --settings {params.settings:q}"
            " --out {output.figure} --caption {output.caption} --dpi {params.dpi} 2> {log}"

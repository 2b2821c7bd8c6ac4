# The report: every figure of the registry (aepromp.figures.registry.FIGURES), its tables in,
# the figure and its caption (filled from the config and the data) out, and the GIFs of the
# generated motion of each action. figures.per_job of them share a job (rules figures_000,
# figures_001, ...), drawn one after the other by `aepromp each`: one Python and matplotlib
# start-up a job, not a figure (each figure starts from the same random state: a figure does
# not depend on its job). A job holds the figures of one report section; a figure that rule all
# does not build (asked for by its file only, e.g. the placeholder of an action that is not
# configured) has a job of its own. Naming a figure's file as the target draws its job.

#: The tables that figures read, by the names the registry uses.
FIGURE_TABLES = {
    "filter_summary": rules.gather_data.output.summary,
    "data_realism": rules.gather_data.output.realism,
    "trajectories": rules.gather_data.output.trajectories,
    "split": rules.gather_data.output.split,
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


#: The figures that rule all builds (their file names).
WANTED_FIGURES = set(wanted_figures(config))


@dataclass(frozen=True)
class ReportItem:
    """One figure, or the GIFs of one action: the report `section` it belongs to, the files
    it reads, the files it writes (those of the HTML report wrapped by `report()`), its
    `aepromp` command and whether rule all builds it (`wanted`)."""

    section: str
    inputs: list
    outputs: list
    command: list
    wanted: bool = True


def figure_item(spec, name):
    """The figure of `spec`, written as `name`.png with its caption `name`.rst."""
    figure, caption = layout.figure(name), layout.caption(name)
    settings = json.dumps(figure_settings(spec, config), sort_keys=True)
    command = ["plot", spec.id, *[f"{t}={FIGURE_TABLES[t]}" for t in spec.tables]]
    command += ["--settings", settings, "--out", figure, "--caption", caption]
    shown = report(figure, caption=os.path.abspath(caption), category=spec.section)
    return ReportItem(
        spec.section,
        [FIGURE_TABLES[table] for table in spec.tables],
        [shown, caption],
        [*command, "--dpi", str(config["figures"]["dpi"])],
        name in WANTED_FIGURES,
    )


def gif_item(action):
    """The GIFs of every generator's example of `action`."""
    slug, examples = action_slug(action), FIGURE_TABLES["generation_examples"]
    command = ["generation-gifs", "--examples", examples, "--action", action]
    command += ["--seed", str(config["generation"]["examples_seed"])]
    command += ["--dpi", str(config["generation"]["gif_dpi"])]
    return ReportItem(
        SECTION_GENERATION,
        [examples],
        [shown_gif(slug, key) for key in GIF_GENERATORS],
        [*command, "--out-dir", layout.gif_dir(slug)],
    )


def shown_gif(slug, key):
    """The GIF of the generator `key` for the action `slug`, in the report."""
    return report(
        layout.gif(slug, *key),
        caption="../report/generation_gif.rst",
        category=SECTION_GENERATION,
        subcategory=slug,
    )


def section_jobs(items):
    """`items` (of one section, in order) in as few jobs as figures.per_job allows, spread
    evenly over them (19 at 6 a job: 5, 5, 5, 4)."""
    n_jobs = -(-len(items) // config["figures"]["per_job"])
    return job_batches(items, -(-len(items) // n_jobs))


def report_jobs(items):
    """The items of each job: the wanted ones section by section (:func:`section_jobs`),
    then every other item alone."""
    wanted = [item for item in items if item.wanted]
    sections = dict.fromkeys(item.section for item in wanted)
    jobs = [
        batch
        for section in sections
        for batch in section_jobs([item for item in wanted if item.section == section])
    ]
    return jobs + [[item] for item in items if not item.wanted]


REPORT_ITEMS = [
    *[
        figure_item(spec, figure_file(spec, config))
        for spec in FIGURES.values()
        if figure_file(spec, config)
        is not None  # a single-action figure needs an action
    ],
    *[gif_item(action) for action in config["data"]["actions"]],
]


for job, batch in enumerate(report_jobs(REPORT_ITEMS)):

    rule:
        name:
            f"figures_{job:03d}"
        input:
            list(dict.fromkeys(f for item in batch for f in item.inputs)),
        output:
            [f for item in batch for f in item.outputs],
        log:
            layout.log("figures", f"job{job:03d}"),
        benchmark:
            layout.benchmark("figures", f"job{job:03d}")
        localrule: True
        resources:
            **RESOURCES["small"],
        params:
            commands=each_commands(
                f"figures_{job:03d}",
                [item.command for item in batch],
                f"figures.per_job ({config['figures']['per_job']})",
            ),
        shell:
            "aepromp each {params.commands:q} 2> {log}"

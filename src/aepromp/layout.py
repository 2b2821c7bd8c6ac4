"""Every path of ``results/`` and ``resources/``: one function per kind of artefact.

The Snakemake rules (``workflow/rules/common.smk``), the command line and the benchmarks
take their paths from here, so that no other place spells a result path. Paths are
relative to the working directory (the repository root, where Snakemake runs). ``run`` is
an autoencoder run's directory part (a :class:`snakemake.utils.Paramspace` pattern or
instance, e.g. ``model~lstm/latent~16/...``); where a function takes a ``space``, it is such
a run, ``joint`` (the joint space) or ``real`` (real motion).
"""

from __future__ import annotations

from pathlib import Path

from .tables import SCHEMAS

RESULTS = "results"
RESOURCES = "resources"
#: The tables of the data stages and of the experiments (what ``aepromp compare-runs`` compares).
DATA = f"{RESULTS}/data"
TABLES = f"{RESULTS}/tables"
FIGURES = f"{RESULTS}/figures"
LOGS = f"{RESULTS}/logs"
BENCHMARKS = f"{RESULTS}/benchmarks"
SYNTHETIC = f"{RESOURCES}/synthetic"
#: The repository's own config, its schema and the report's front page.
CONFIG = "config/config.yaml"
CONFIG_SCHEMA = "workflow/schemas/config.schema.yaml"

#: The tables of :data:`DATA` (the rest of the declared tables are in :data:`TABLES`, or per
#: run).
DATA_TABLES = ("samples", "filter_report", "dropped_bodies", "trajectories", "trims",
               "split")  # fmt: skip
RESULT_TABLES = ("filter_summary", "data_realism", "ae_grid", "ae_runs", "ae_latent2d",
                 "prediction", "promp_noise", "prediction_timing", "prediction_pictures",
                 "generation", "metric_sensitivity", "generation_timing",
                 "generation_examples", "generation_future", "generation_future_examples",
                 "claims", "claim_units")  # fmt: skip


def _table(folder: str, name: str, names: tuple[str, ...]) -> str:
    if name not in names or name not in SCHEMAS:
        raise ValueError(f"no table {name!r} in {folder}; the tables there: {', '.join(names)}")
    return f"{folder}/{name}.parquet"


def data_table(name: str, folder: str = DATA) -> str:
    """``results/data/<name>.parquet``: a table of the data stages (:data:`DATA_TABLES`), or
    the same table in another ``folder``."""
    return _table(folder, name, DATA_TABLES)


#: The data tables written once per action (:func:`action_part`): the frames of ingest, and
#: the per-action jobs' parts of filter and align_trim, which gather into the tables of the
#: same name (frames and kept stay partitioned).
ACTION_TABLES = ("frames", "kept", "filter_report", "dropped_bodies", "trajectories", "trims")


def action_part(name: str, action: str, folder: str = f"{DATA}/by_action") -> str:
    """``results/data/by_action/<name>/<action>.parquet``: one action's part of the data
    table ``name`` (:data:`ACTION_TABLES`), or the same part under another ``folder``."""
    if name not in ACTION_TABLES:
        raise ValueError(f"no per-action table {name!r}; those there: {', '.join(ACTION_TABLES)}")
    return f"{folder}/{name}/{action}.parquet"


def result_table(name: str) -> str:
    """``results/tables/<name>.parquet``: a result table (:data:`RESULT_TABLES`)."""
    return _table(TABLES, name, RESULT_TABLES)


def synthetic_skeletons() -> str:
    """The directory of the embedded data set's ``.skeleton`` files."""
    return f"{SYNTHETIC}/skeletons"


def synthetic_missing_list() -> str:
    """The embedded data set's list of samples without skeletons (the release's format)."""
    return f"{SYNTHETIC}/samples_with_missing_skeletons.txt"


def synthetic_manifest() -> str:
    """The embedded data set's ground truth (:data:`aepromp.tables.MANIFEST`)."""
    return f"{SYNTHETIC}/manifest.parquet"


#: The state dict of a trained model in its directory (its config is ``model.json`` beside).
MODEL_FILE = "model.pt"


def ae_file(run: str, name: str) -> str:
    """A file of one trained autoencoder: ``model.pt``, ``model.json``, ``metrics.parquet``,
    ``history.parquet``."""
    return f"{RESULTS}/ae/{run}/{name}"


def baseline_file(method: str, run: str, name: str) -> str:
    """A file of the learned baseline ``method`` in the space of ``run``: ``model.pt``,
    ``model.json``, ``history.parquet``."""
    return f"{RESULTS}/baselines/{method}/{run}/{name}"


def classifier_file(name: str) -> str:
    """A file of the evaluation action classifier: ``model.pt``, ``model.json``,
    ``history.parquet``, ``accuracy.parquet``."""
    return f"{RESULTS}/classifier/{name}"


def prediction_part(space: str, name: str) -> str:
    """The rows of one prediction job (``name``: ``promp``, ``sweep``, ``baselines``) in
    ``space``, gathered into ``prediction.parquet``."""
    return f"{RESULTS}/prediction/{space}/{name}.parquet"


def generation_part(space: str, name: str) -> str:
    """The rows of one generation job (``name``: ``quality``, ``examples``) in ``space``,
    gathered into ``generation.parquet`` and ``generation_examples.parquet``."""
    return f"{RESULTS}/generation/{space}/{name}.parquet"


def figure(name: str) -> str:
    """A figure of the registry: ``results/figures/<name>.png``."""
    return f"{FIGURES}/{name}.png"


def caption(name: str) -> str:
    """The caption of a figure, beside it: ``results/figures/<name>.rst``."""
    return f"{FIGURES}/{name}.rst"


def generator_file(model: str, space: str) -> str:
    """The file name (no suffix) of a generator's GIF: ``real``, ``joint_promp``,
    ``promp_<space>`` or ``<model>_<space>``."""
    if model in ("real", "joint"):
        return {"real": "real", "joint": "joint_promp"}[model]
    return f"promp_{space}" if model == space else f"{model}_{space}"


def gif(slug: str, model: str, space: str) -> str:
    """The animated GIF of a generator's example of the action whose slug is ``slug``
    (:func:`aepromp.actions.action_slug`)."""
    return f"{gif_dir(slug)}/{generator_file(model, space)}.gif"


def gif_dir(slug: str) -> str:
    """The directory of the GIFs (:func:`gif`) of the action whose slug is ``slug``."""
    return f"{FIGURES}/gifs/{slug}"


def compared_tables(root: str | Path) -> list[str]:
    """The tables of :data:`DATA` (with their per-action parts) and :data:`TABLES` under the
    run directory ``root``, as paths relative to it (what ``aepromp compare-runs`` compares)."""
    root = Path(root)
    patterns = {DATA: ("*.parquet", "by_action/*/*.parquet"), TABLES: ("*.parquet",)}
    return sorted(str(p.relative_to(root)) for folder, globs in patterns.items()
                  for pattern in globs for p in (root / folder).glob(pattern))  # fmt: skip


def log(*parts: str) -> str:
    """The log of a job: ``results/logs/<part>/.../<last part>.log``."""
    return f"{LOGS}/{'/'.join(parts)}.log"


def benchmark(*parts: str) -> str:
    """The Snakemake benchmark of a job: ``results/benchmarks/<part>/.../<last part>.tsv``."""
    return f"{benchmark_dir(*parts)}.tsv"


def benchmark_dir(*parts: str) -> str:
    """The benchmarks of a rule's jobs: ``results/benchmarks/<part>/...`` (a folder, or with
    the ``.tsv`` suffix of :func:`benchmark` one job's file)."""
    return "/".join([BENCHMARKS, *parts])

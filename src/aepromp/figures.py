"""The registry of figures: every figure the pipeline draws, declared once.

A :class:`FigureSpec` states what a figure is: its id (the thesis figure number, or a new
name), its file, the tables it reads, the config values it uses, the function that draws
it, its caption template and its report section. The Snakemake rules of
``workflow/rules/figures.smk``, ``rule all``, the choices of ``aepromp plot`` and the
captions of ``snakemake --report`` are all generated from :data:`FIGURES`.

Captions are :meth:`str.format` templates whose fields the figure's draw function fills
from the data it drew and the config values it was given, so that no caption states a
number that the config can change. A figure that shows one action takes it from
``figures.actions[<id>]``; when that action is not among ``data.actions`` the figure is
left out of ``rule all``, and drawing it anyway gives a placeholder that says why.

Importing this module is cheap (Snakemake does it when it parses the workflow): plotting
modules are imported only when a figure is drawn.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import pandas as pd

from .actions import action_label, action_name, action_slug

if TYPE_CHECKING:
    from matplotlib.figure import Figure

#: Report categories, in the order of the thesis.
DATA, AUTOENCODERS, PREDICTION = "4.1-4.2 Data", "4.3 Autoencoders", "4.4 Movement prediction"
GENERATION = "4.5 Motion generation"
#: Prediction times the thesis measured (section 4.4.2), drawn as reference marks (s).
THESIS_PREDICTION_SECONDS = {"thesis: joint-space ProMP": 5.0, "thesis: AE-ProMP": 0.1}


@dataclass(frozen=True)
class FigureInputs:
    """What a draw function gets: the ``tables`` it declared (by name), the config
    ``settings`` it declared (by dotted key) and, for a single-action figure, its
    ``action``."""

    tables: Mapping[str, pd.DataFrame]
    settings: Mapping[str, Any] = field(default_factory=dict)
    action: str | None = None


@dataclass(frozen=True)
class Drawn:
    """A drawn figure and the values that fill its caption template."""

    figure: Figure
    facts: Mapping[str, Any]


@dataclass(frozen=True)
class FigureSpec:
    """One figure of the pipeline.

    ``id``: thesis number (``fig4_2``, ``figA_1``) or a new name; the rule name.
    ``file``: file name in ``results/figures`` without ``.png``; ``{action}`` stands for
        the name of a single-action figure's action (:func:`aepromp.actions.action_slug`).
    ``section``: the report category (a thesis section).
    ``tables``: names of the tables it reads (``figures.smk`` maps them to rule outputs).
    ``draw``: turns :class:`FigureInputs` into :class:`Drawn`.
    ``caption``: the caption template, filled from ``Drawn.facts``.
    ``settings``: dotted config keys it reads (only these re-run it when changed).
    ``single_action``: it shows the one action ``figures.actions[id]``.
    ``params``: figure-specific parameters (e.g. the variants of a prediction picture).
    ``min_actions``: it is only drawn with at least this many ``data.actions``.
    """

    id: str
    file: str
    section: str
    tables: tuple[str, ...]
    draw: Callable[[FigureInputs], Drawn]
    caption: str
    settings: tuple[str, ...] = ()
    single_action: bool = False
    params: Mapping[str, Any] = field(default_factory=dict)
    min_actions: int = 1


# ---------------------------------------------------------------- caption facts


def _join(values: Sequence[object]) -> str:
    return ", ".join(str(v) for v in values)


def _count_text(counts: pd.Series, noun: str, plural: str = "") -> str:
    """``"3 seeds"``, ``"1 seed"`` or ``"2-3 seeds"`` from per-group counts."""
    low, high = int(counts.min()), int(counts.max())
    number = f"{low}" if low == high else f"{low}-{high}"
    return f"{number} {noun}" if number == "1" else f"{number} {plural or noun + 's'}"


def run_facts(rows: pd.DataFrame, vary: Sequence[str] = ()) -> dict[str, Any]:
    """Caption values of autoencoder-grid rows: models, seeds, epochs and each fixed
    setting (``latent``, ``hidden``, ``batch_size``, ``seq_len``, ``kl_factor``,
    ``init_state``) as text; a setting in ``vary`` or with several values lists them."""
    from .plots.autoencoders import model_label

    facts: dict[str, Any] = {
        "models": _join(model_label(m) for m in _ordered_models(rows["model"].unique())),
        "n_models": rows["model"].nunique(),
        "seeds": _count_text(rows.groupby(["model", *vary])["seed"].nunique(), "seed"),
        "epochs": _join(sorted(rows["epochs"].unique())),
    }
    for name in ("latent", "hidden", "batch_size", "seq_len", "kl_factor", "init_state"):
        facts[name] = _join(_number(v) for v in sorted(rows[name].unique()))
    return facts


def _number(value: object) -> str:
    """A config value as a caption shows it (``1e-6``, ``0.001``, ``16``, ``zeros``)."""
    if isinstance(value, float):
        return f"{value:g}".replace("e-0", "e-")
    return str(value)


def _ordered_models(models: Sequence[str]) -> list[str]:
    from .plots.autoencoders import MODEL_NAMES

    return [m for m in MODEL_NAMES if m in set(models)] + sorted(set(models) - set(MODEL_NAMES))


# ---------------------------------------------------------------- draw functions


def _filter_summary(inputs: FigureInputs) -> Drawn:
    from .plots.data import filter_summary_figure

    summary = inputs.tables["filter_summary"]
    dropped = summary.loc[summary["status"] != "kept"]
    reasons = dropped.groupby("status", sort=False)["count"].sum()
    return Drawn(
        filter_summary_figure(summary),
        {
            "n_samples": int(summary["count"].sum()),
            "n_kept": int(summary.loc[summary["status"] == "kept", "count"].sum()),
            "actions": _join(action_label(a) for a in sorted(summary["action"].unique())),
            "reasons": _join(f"{status} {count}" for status, count in reasons.items()) or "none",
        },
    )


def _data_realism(inputs: FigureInputs) -> Drawn:
    from .plots.realism import data_realism_figure

    table = inputs.tables["data_realism"]
    return Drawn(
        data_realism_figure(table),
        {
            "source": _join(sorted(table["source"].unique())),
            "n_samples": table["sample_id"].nunique(),
            "actions": _join(action_label(a) for a in sorted(table["action"].unique())),
        },
    )


def _fig_a1(inputs: FigureInputs) -> Drawn:
    from .plots.data import skeleton_strips_figure
    from .split import first_demonstrations
    from .tables import trajectory_tensor

    ids, tensor = trajectory_tensor(inputs.tables["trajectories"])
    index = {sample_id: i for i, sample_id in enumerate(ids)}
    chosen = first_demonstrations(inputs.tables["split"])
    strips = {
        action: tensor[index[sample_id]].reshape(tensor.shape[1], -1, 3)
        for action, sample_id in chosen.items()
    }
    n_poses = inputs.settings["figures.poses_per_strip"]
    return Drawn(
        skeleton_strips_figure(strips, n_poses),
        {
            "seq_len": tensor.shape[1],
            "n_poses": n_poses,
            "actions": _join(action_label(a) for a in strips),
            "samples": _join(chosen.values()),
        },
    )


def _ae_figure(
    experiment: str, function: str, vary: Sequence[str], **kwargs: Any
) -> Callable[[FigureInputs], Drawn]:
    """A draw function for a figure of ``experiment``'s runs: ``plots.autoencoders.<function>``
    on the ae_grid rows of those runs (``kwargs`` passed on)."""

    def draw(inputs: FigureInputs) -> Drawn:
        from .grid import experiment_rows
        from .plots import autoencoders

        rows = experiment_rows(inputs.tables["ae_grid"], inputs.tables["ae_runs"], experiment)
        figure = getattr(autoencoders, function)(rows, **kwargs)
        return Drawn(figure, run_facts(rows[rows["metric"] == "mse"], vary))

    return draw


def _latent2d(inputs: FigureInputs) -> Drawn:
    from .plots.autoencoders import fig_latent2d, model_label

    latent = inputs.tables["ae_latent2d"]
    figure = fig_latent2d(latent, str(inputs.action))
    rows = latent[latent["action"] == inputs.action]
    per_model = rows.groupby("model")["sample_id"].nunique()
    return Drawn(
        figure,
        {
            "trajectories": _count_text(per_model, "test trajectory", "test trajectories"),
            "models": _join(model_label(m) for m in _ordered_models(rows["model"].unique())),
        },
    )


def _experiment(
    inputs: FigureInputs, experiment: str, metric: str = "mse", method: str | None = "promp"
) -> pd.DataFrame:
    """The prediction rows of ``experiment``, ``metric`` and ``method`` (None: every
    method), of the posterior-mean (or deterministic) estimate."""
    rows = inputs.tables["prediction"]
    rows = rows[(rows["experiment"] == experiment) & (rows["metric"] == metric)]
    rows = rows[rows["estimate"] == "mean"]
    if method is not None:
        rows = rows[rows["method"] == method]
    if rows.empty:
        raise ValueError(f"no {metric} rows of experiment {experiment!r} in the prediction table")
    return rows


def prediction_facts(rows: pd.DataFrame) -> dict[str, Any]:
    """Caption values of prediction rows: spaces, observed frames, trajectories, seeds,
    and how many predictions were not ok."""
    from .plots.autoencoders import model_label

    present = set(rows["space"])
    spaces = [s for s in ["joint", *_ordered_models(present - {"joint"})] if s in present]
    seeds = rows.loc[rows["space"] != "joint"].groupby("space")["seed"].nunique()
    per_trajectory = rows.drop_duplicates(["space", "method", "seed", "sample_id", "observed",
                                           "n_basis", "width", "promp_basis"])  # fmt: skip
    return {
        "spaces": _join("joint space" if s == "joint" else model_label(s) for s in spaces),
        "observed": _join(sorted(rows["observed"].unique())),
        "fractions": _join(f"{f:.0%}" for f in sorted(rows["observed_fraction"].unique())),
        "n_trajectories": rows["sample_id"].nunique(),
        "actions": _join(action_label(a) for a in sorted(rows["action"].unique())),
        "seeds": _count_text(seeds, "seed") if len(seeds) else "no seed",
        "n_unstable": int((per_trajectory["status"] != "ok").sum()),
        "n_predictions": len(per_trajectory),
        "n_basis": _join(sorted(rows["n_basis"].dropna().unique())),
        "width": _join(_number(float(w)) for w in sorted(rows["width"].dropna().unique())),
        "basis": _join(sorted(rows["promp_basis"].dropna().unique())),
    }


def _basis_sweep(inputs: FigureInputs) -> Drawn:
    from .plots.prediction import fig4_7_basis_sweep

    rows = _experiment(inputs, "basis_sweep")
    return Drawn(fig4_7_basis_sweep(rows), prediction_facts(rows))


def _prediction_per_ae(inputs: FigureInputs) -> Drawn:
    from .plots.prediction import fig4_9_prediction

    rows = _experiment(inputs, "main")
    return Drawn(fig4_9_prediction(rows), prediction_facts(rows))


def _kl_prediction(model: str) -> Callable[[FigureInputs], Drawn]:
    """The draw function of figure 4.12 (``lstm_vae``) or 4.13 (``lstm_vae_linear``)."""

    def draw(inputs: FigureInputs) -> Drawn:
        from .plots.prediction import fig_kl_prediction

        rows = _experiment(inputs, "kl")
        rows = rows[rows["space"] == model]
        facts = prediction_facts(rows)
        facts["kl_factors"] = _join(_number(float(f)) for f in sorted(rows["kl_factor"].unique()))
        return Drawn(fig_kl_prediction(rows, model), facts)

    return draw


def _horizon(inputs: FigureInputs) -> Drawn:
    from .plots.prediction import fig_prediction_horizon

    rows = _experiment(inputs, "main", "mse_frame", method=None)
    return Drawn(fig_prediction_horizon(rows), prediction_facts(rows))


def _timing(inputs: FigureInputs) -> Drawn:
    from .plots.autoencoders import model_label
    from .plots.prediction import fig4_8_timing

    timing = inputs.tables["prediction_timing"]
    single = timing[(timing["mode"] == "single") & (timing["method"] == "promp")]
    fewest = single[single["observed"] == single["observed"].min()].set_index("space")["seconds"]
    reference = timing[timing["method"] == "movement_primitives"]
    return Drawn(
        fig4_8_timing(timing, THESIS_PREDICTION_SECONDS),
        {
            "observed": _join(sorted(timing["observed"].unique())),
            "repeats": _join(sorted(single["repeats"].unique())),
            "threads": _join(sorted(timing["threads"].unique())),
            "k": int(single["observed"].min()),
            "medians": _join(
                f"{'joint space' if space == 'joint' else model_label(space)} "
                f"{1e3 * seconds:.3g} ms"
                for space, seconds in fewest.items()
            ),
            "reference": (
                "movement_primitives' frame-by-frame conditioning (the thesis' way) is drawn as "
                "a reference"
                if len(reference)
                else "movement_primitives is not installed: no reference row"
            ),
        },
    )


def _prediction_pictures(inputs: FigureInputs, figure_id: str) -> Drawn:
    from .plots.prediction import prediction_strips_figure

    pictures = inputs.tables["prediction_pictures"]
    rows = pictures[pictures["figure"] == figure_id]
    if rows.empty:
        raise ValueError(f"no rows of figure {figure_id} in the prediction pictures table")
    strips = rows.drop_duplicates("label").sort_values("order")
    predicted = strips[strips["mse"].notna()]
    return Drawn(
        prediction_strips_figure(rows),
        {
            "sample_id": strips["sample_id"].iloc[0],
            "k": int(strips["observed"].iloc[0]),
            "n_frames": rows["frame"].nunique(),
            "strips": "; ".join(
                f"{label}: MSE {mse:.3g} m², {1e3 * seconds:.3g} ms"
                for label, mse, seconds in predicted[["label", "mse", "seconds"]].itertuples(
                    index=False
                )
            ),
        },
    )


def _comparison(spaces: Sequence[str], per_action: bool, half: int | None) -> Callable:
    """The draw function of figures 4.10, 4.11 and A.4-A.7: the methods in ``spaces``, for
    the first (``half`` 0) or the second (1) half of the actions (None: all, pooled)."""

    def draw(inputs: FigureInputs) -> Drawn:
        from .plots.prediction import fig_method_comparison, method_label

        rows = _experiment(inputs, "main", method=None)
        rows = rows[rows["space"].isin(spaces)]
        if half is not None:
            actions = sorted(rows["action"].unique())
            middle = -(-len(actions) // 2)
            rows = rows[rows["action"].isin(actions[:middle] if half == 0 else actions[middle:])]
        facts = prediction_facts(rows)
        methods = [m for m in ["promp", "lstm3lr", "gru", "zero_velocity", "constant_velocity"]
                   if m in set(rows["method"])]  # fmt: skip
        facts["methods"] = _join(method_label(m).replace("\n", " ") for m in methods)
        return Drawn(fig_method_comparison(rows, spaces, per_action=per_action), facts)

    return draw


def _comparison_spec(
    figure_id: str, file: str, spaces: Sequence[str], text: str, half: int | None = None
) -> FigureSpec:
    """Thesis figure 4.10/4.11 (``half`` None) or A.4-A.7: the ProMP against the baselines."""
    per_action = half is not None
    scope = "per action ({actions})" if per_action else "over the actions ({actions})"
    return FigureSpec(
        figure_id, file, PREDICTION, ("prediction",), _comparison(spaces, per_action, half),
        text + " prediction MSE (m², predicted frames, joint space) of {methods} in the latent "
        "spaces of {spaces} ({seeds} each; the learned baselines trained per seed), after "
        "observing {fractions} of the frames, " + scope + ": dots are seeds, diamonds their "
        "mean with a 95 % bootstrap interval (min-max below 3 seeds). LSTM-3LR: three stacked "
        "LSTM layers (Fragkiadaki et al. 2015); GRU: one residual GRU layer (Martinez et al. "
        "2017); zero velocity repeats the last observed frame, constant velocity extrapolates "
        "its last change. {n_unstable} of {n_predictions} predictions were not scored.",
        min_actions=2 if half == 1 else 1,
    )  # fmt: skip


def _calibration(inputs: FigureInputs) -> Drawn:
    from .plots.prediction import fig_calibration

    rows = inputs.tables["prediction"]
    rows = rows[(rows["experiment"] == "main") & (rows["estimate"] == "predictive")]
    promp = rows[rows["method"] == "promp"]
    if promp.empty:
        raise ValueError("no predictive (calibration) rows of the ProMP in the prediction table")
    facts = prediction_facts(promp)
    ok = promp[promp["status"] == "ok"]
    joint = ok[ok["space"] == "joint"].groupby("metric")["value"].mean()
    latent = ok[ok["space"] != "joint"].groupby("metric")["value"].mean()
    facts["joint"] = ", ".join(f"{m} {joint[m]:.3g}" for m in joint.index) or "none"
    facts["latent"] = ", ".join(f"{m} {latent[m]:.3g}" for m in latent.index) or "none"
    facts["deterministic"] = _join(sorted(set(rows.loc[rows["status"] == "deterministic",
                                                       "method"])))  # fmt: skip
    return Drawn(fig_calibration(promp), facts)


def _generation_rows(inputs: FigureInputs, seed: int | None = None) -> pd.DataFrame:
    """The quality rows of the generation table (of AE seed ``seed`` and the generators
    without one, if given)."""
    rows = inputs.tables["generation"]
    if seed is not None:
        rows = rows[(rows["seed"] == seed) | rows["model"].isin(["joint", "real"])]
    if rows.empty:
        raise ValueError("no rows in the generation table")
    return rows


def _metric_text(rows: pd.DataFrame, metric: str) -> str:
    """``"<generator> <mean>"`` of ``metric`` over all actions, seeds and generation seeds,
    in the figures' order of the generators."""
    from .plots.generation import generator_label, generator_order

    means = rows[(rows["metric"] == metric) & (rows["action"] == "all")].groupby(
        ["model", "space"])["value"].mean()  # fmt: skip
    return "; ".join(f"{generator_label(m, s)} {means[(m, s)]:.3g}"
                     for m, s in generator_order(means.index))  # fmt: skip


def _generation_quality(inputs: FigureInputs) -> Drawn:
    from .plots.generation import fig_generation_quality, generator_label

    rows = _generation_rows(inputs)
    every = rows[rows["action"] == "all"]
    fid = every[(every["metric"] == "fid") & (every["model"] != "real")]
    best = fid.groupby(["model", "space"])["value"].mean().idxmin()
    real = every[every["model"] == "real"].groupby("metric")["value"].mean()
    pairs = every[every["metric"] == "diversity"]["n"]
    return Drawn(
        fig_generation_quality(rows),
        {
            "seeds": _count_text(
                rows[~rows["model"].isin(["joint", "real"])]
                .groupby(["model", "space"])["seed"]
                .nunique(),
                "AE seed",
            ),  # fmt: skip
            "generation_seeds": rows["generation_seed"].nunique(),
            "actions": _join(action_label(a) for a in sorted(set(rows["action"]) - {"all"})),
            "accuracy": f"{real['accuracy']:.3f}",
            "real_fid": f"{real['fid']:.3g}",
            "pairs": _join(sorted(pairs.unique())),
            "best": generator_label(*best),
            "fid": _metric_text(rows, "fid"),
        },
    )


def _generation_time(inputs: FigureInputs) -> Drawn:
    from .plots.generation import fig4_18_generation_time, generator_label

    timing = inputs.tables["generation_timing"]
    single = timing[timing["mode"] == "single"]
    joint = single.loc[single["model"] == "joint", "seconds"]
    reference = {"joint-space ProMP, one at a time": float(joint.iloc[0])} if len(joint) else None
    return Drawn(
        fig4_18_generation_time(timing, reference),
        {
            "repeats": _join(sorted(single["repeats"].unique())),
            "threads": _join(sorted(timing["threads"].unique())),
            "batch": _join(
                sorted(timing.loc[timing["mode"] == "batched", "n_trajectories"].unique())
            ),  # fmt: skip
            "medians": "; ".join(
                f"{generator_label(m, s)} {1e3 * t:.3g} ms"
                for m, s, t in single[["model", "space", "seconds"]].itertuples(index=False)
            ),
        },
    )


def _generation_pictures(inputs: FigureInputs) -> Drawn:
    from .plots.generation import generation_strips_figure

    seed = inputs.settings["generation.examples_seed"]
    examples = inputs.tables["generation_examples"]
    examples = examples[(examples["seed"] == seed) | examples["model"].isin(["joint", "real"])]
    examples = examples[examples["action"] == inputs.action]
    if examples.empty:
        raise ValueError(f"no generated examples of {inputs.action} at AE seed {seed}")
    rows = _generation_rows(inputs, seed)
    rows = rows[rows["action"] == inputs.action]
    n_poses = inputs.settings["figures.poses_per_strip"]
    return Drawn(
        generation_strips_figure(examples, inputs.action, n_poses),
        {"seed": seed, "n_frames": examples["frame"].nunique(),
         "accuracy": _metric_text(rows.assign(action="all"), "accuracy"),
         "bones": _metric_text(rows.assign(action="all"), "bone_length_deviation")},
    )  # fmt: skip


def _generation_picture_spec(figure_id: str, number: str, finding: str) -> FigureSpec:
    """Thesis figures 4.19-4.21: the generated motions of one action."""
    return FigureSpec(
        figure_id, figure_id + "_generation_{action}", GENERATION,
        ("generation_examples", "generation"), _generation_pictures,
        f"Thesis figure {number}: generated *{{action_name}}* ({{action}}) motion of every "
        "generator (AE seed {seed}, first generation seed), {n_frames} frames from the front, "
        "beside a real test motion: the ProMPs sampled without conditioning in the latent "
        "spaces and in joint space, decoded, and LSTM-3LR rolled out from a random first "
        "latent frame. Recognised by the classifier (share of this action's generated "
        "motions): {accuracy}. Bone-length deviation: {bones}. " + finding,
        settings=("generation.examples_seed", "figures.poses_per_strip"), single_action=True,
    )  # fmt: skip


def _picture_spec(figure_id: str, number: str, variants: Sequence[str], text: str) -> FigureSpec:
    """A prediction picture (thesis figures 4.14-4.17): ground truth and the predictions of
    ``variants`` (``"joint"``, a main model, or ``"<model>@kl"``: that model at every KL
    factor of ``prediction.pictures.kl_factors``)."""
    return FigureSpec(
        figure_id, figure_id + "_prediction_{action}", PREDICTION, ("prediction_pictures",),
        lambda inputs: _prediction_pictures(inputs, figure_id),
        f"Thesis figure {number}: " + text + " *{action_name}* ({action}), test sample "
        "{sample_id}: the ground truth and the ProMP's posterior-mean prediction after "
        "observing {k} of {n_frames} frames (observed frames in grey, the prediction starts at "
        "the marker); {strips} (one prediction, one thread).",
        single_action=True, params={"variants": tuple(variants)},
    )  # fmt: skip


# ---------------------------------------------------------------- the registry


def _latent2d_spec(figure_id: str, number: str, finding: str) -> FigureSpec:
    """A 2D latent picture (thesis figures 4.6, A.2, A.3) of the action it is configured for."""
    return FigureSpec(
        figure_id, figure_id + "_latent2d_{action}", AUTOENCODERS, ("ae_latent2d",), _latent2d,
        f"Thesis figure {number}: the 2-dimensional latent trajectories of {{trajectories}} of "
        "*{action_name}* ({action}), one panel per autoencoder trained with a latent dimension "
        "of 2 ({models}); each line becomes more opaque as time goes on, open circles mark the "
        "first and black triangles the last frame. No error bars: every trajectory is drawn. "
        + finding,
        single_action=True,
    )  # fmt: skip


FIGURES: dict[str, FigureSpec] = {
    spec.id: spec
    for spec in (
        FigureSpec(
            "filter_summary", "filter_summary", DATA, ("filter_summary",), _filter_summary,
            "Samples per action ({actions}) and filter outcome: ``kept``, or the reason a "
            "sample was dropped. Every input file is counted once: {n_kept} of {n_samples} "
            "samples were kept; dropped: {reasons}.",
        ),
        FigureSpec(
            "data_realism", "data_realism", DATA, ("data_realism",), _data_realism,
            "Kinect realism of the {source} data: per-sample statistics of the main body of "
            "{n_samples} kept samples ({actions}): bone-length variation, jitter (distance to "
            "the centred 5-frame moving average) of all joints and of the hands, joint "
            "acceleration and head-to-feet height of standing performers "
            "(definitions in ``aepromp.realism``). The shaded bands are the ranges measured on "
            "real NTU RGB-D files (``realism.reference`` in the config).",
        ),
        FigureSpec(
            "figA_1", "figA_1_skeleton_samples", DATA, ("trajectories", "split"), _fig_a1,
            "Thesis figure A.1: one aligned, idle-trimmed {seq_len}-frame sample per action "
            "({actions}; the first ProMP demonstration of each: {samples}), shown as {n_poses} "
            "poses at evenly spaced frames from the front; colour darkens with time.",
            settings=("figures.poses_per_strip",),
        ),
        FigureSpec(
            "fig4_2", "fig4_2_ae_latent_hidden", AUTOENCODERS, ("ae_grid", "ae_runs"),
            _ae_figure("latent_hidden", "fig4_2_latent_hidden", ("latent", "hidden")),
            "Thesis figure 4.2: test reconstruction MSE by latent dimension (x: {latent}) and "
            "hidden dimension (y: {hidden}), one heatmap per autoencoder ({models}), at batch "
            "size {batch_size}, sequence length {seq_len}, KL factor {kl_factor} (variational "
            "models), initial state {init_state} and {epochs} epochs; each cell is the mean "
            "over {seeds} (annotated mean ± sd; the value alone for one seed), on one shared "
            "logarithmic colour scale. The thesis found the linear AE lowest for every "
            "setting, the recurrent models comparable to each other and struggling below a "
            "latent size of six, the LSTM AE Linear better than the LSTM AE and the LSTM VAE "
            "Linear the least stable; it warns that the differences are largely due to random "
            "initialization and keeps a hidden dimension of 60 and a latent dimension of 16.",
        ),
        FigureSpec(
            "fig4_3", "fig4_3_ae_batch_seq", AUTOENCODERS, ("ae_grid", "ae_runs"),
            _ae_figure("batch_seq", "fig4_3_batch_seq", ("batch_size", "seq_len")),
            "Thesis figure 4.3: test reconstruction MSE by batch size (y: {batch_size}) and "
            "sequence length (x: {seq_len}) on full-body data, one heatmap per model "
            "({models}) at hidden dimension {hidden}, latent dimension {latent} and {epochs} "
            "epochs; each cell is the mean over {seeds} (annotated mean ± sd; the value alone "
            "for one seed), on a shared logarithmic colour scale. The thesis found the MSE very "
            "high for batch sizes above 40 and best for very small batches, with the RNN doing "
            "well on short sequences where the LSTM still needs time to settle its cell state, "
            "and kept sequence length 50 and batch size 10.",
        ),
        FigureSpec(
            "fig4_4", "fig4_4_kl_lstm_vae", AUTOENCODERS, ("ae_grid", "ae_runs"),
            _ae_figure("kl", "fig4_4_kl", ("kl_factor",), model="lstm_vae"),
            "Thesis figure 4.4: test reconstruction MSE of the LSTM VAE against the KL factor "
            "(the weight of the KL loss; {kl_factor}), on a symmetric-log axis whose shaded "
            "left part holds KL factor 0, at latent {latent}, hidden {hidden} and {epochs} "
            "epochs. Dots are single seeds ({seeds} per factor); the line is the mean over "
            "seeds with seaborn's bootstrapped 95 % confidence interval (fixed bootstrap "
            "seed). The thesis found the MSE rising with the influence of the KL loss, with "
            "some randomness from initialization and test sampling, and kept a KL factor of "
            "1e-6 (dashed line, where it is on the grid) for later experiments.",
        ),
        FigureSpec(
            "fig4_5", "fig4_5_kl_lstm_vae_linear", AUTOENCODERS, ("ae_grid", "ae_runs"),
            _ae_figure("kl", "fig4_5_kl", ("kl_factor",), model="lstm_vae_linear"),
            "Thesis figure 4.5: as figure 4.4 for the LSTM VAE with the linear decoder (LSTM "
            "VAE Linear): test reconstruction MSE against the KL factor ({kl_factor}; "
            "symmetric-log axis, factor 0 in the shaded left part), single seeds ({seeds} per "
            "factor) as dots and the mean over seeds with a bootstrapped 95 % confidence "
            "interval. The thesis found it behaving like the LSTM VAE, its MSE growing as the "
            "KL factor rises, and chose a KL factor of 1e-6 (dashed line, where it is on the "
            "grid).",
        ),
        _latent2d_spec(
            "fig4_6", "4.6",
            "For *salute* the thesis found all AEs mapping the demonstrations very similarly, "
            "most ending in the same point, the linear AE with the largest spread, and the LSTM "
            "AE/VAE looking much like their linear-decoder counterparts.",
        ),
        _latent2d_spec(
            "figA_2", "A.2",
            "For *throw* the thesis found the LSTM VAE and LSTM VAE Linear ending throws in the "
            "same hook towards the top left as salutes (both motions end by lowering the right "
            "arm), the LSTM AEs less so and the linear and RNN AE least, with the chaotic middle "
            "part differing in all models.",
        ),
        _latent2d_spec(
            "figA_3", "A.3",
            "For *hand waving*, the only one of the three actions with many sitting "
            "demonstrations, the thesis found most AEs (perhaps not the LSTM AE) mapping sitting "
            "and standing waves to two separate regions, most clearly the two VAEs with the "
            "sitting variant lower.",
        ),
        FigureSpec(
            "fig_init_state", "fig_init_state_first_frames", AUTOENCODERS,
            ("ae_grid", "ae_runs"), _ae_figure("init_state", "fig_init_state", ("init_state",)),
            "Not a thesis figure: per-frame test reconstruction MSE (log scale) of the models "
            "with a recurrent decoder ({models}) when the decoder starts from a zero state "
            "versus a learned initial state, otherwise at the main setting (latent {latent}, "
            "hidden {hidden}, batch {batch_size}, {epochs} epochs); the lines are the mean over "
            "{seeds} with seaborn's bootstrapped 95 % confidence band (fixed bootstrap seed), "
            "and each panel title gives the mean MSE of the first frames for both states. It "
            "tests the thesis's explanation (sections 4.3.2 and 4.5) that the first few frames "
            "decoded by the recurrent decoders are poor because of their initial state, a "
            "disadvantage the linear-decoder models do not have.",
        ),
        FigureSpec(
            "fig_ae_seeds", "fig_ae_main_seeds", AUTOENCODERS, ("ae_grid", "ae_runs"),
            _ae_figure("main", "fig_main_seeds", ()),
            "The autoencoders at the main setting of thesis section 4.3.5 ({models}; latent "
            "{latent}, hidden {hidden}, batch {batch_size}, {seq_len} frames, KL factor "
            "{kl_factor}, {epochs} epochs), each trained with {seeds}: test reconstruction MSE "
            "of every seed (grey dots) and the mean with a 95 % bootstrap interval (bootstrap "
            "seed 0). The thesis stresses that the random initialisation of the recurrent "
            "models changes their results; this shows how much.",
        ),
        FigureSpec(
            "fig4_7", "fig4_7_promp_basis", PREDICTION, ("prediction",), _basis_sweep,
            "Thesis figure 4.7: prediction MSE (m², joint space, posterior mean) by the number "
            "of basis functions ({n_basis}) and their width ({width}), for the {basis} bases, of "
            "the ProMPs in the spaces of {spaces} (one seed), averaged over the actions "
            "({actions}), the observed fractions ({fractions}) and the test trajectories. Marked "
            "cells had predictions that were NaN, diverged (a joint farther than the "
            "configured distance from the skeleton's origin) or failed: {n_unstable} of "
            "{n_predictions} predictions; boxed cells are the thesis settings 25/0.001 "
            "(prediction) and 7/0.05 (generation). The thesis found high degrees with high "
            "widths unstable, the Von Mises basis unusable at low widths, and the recurrent "
            "AEs more tolerant of the settings.",
        ),
        FigureSpec(
            "fig4_8", "fig4_8_prediction_time", PREDICTION, ("prediction_timing",), _timing,
            "Thesis figure 4.8: wall time to predict one 50-frame trajectory (encode the "
            "observed frames, condition the ProMP, decode) per space, one at a time (median of "
            "{repeats} calls after a warm-up, {threads} thread) and batched over all test "
            "trajectories (per trajectory), log scale, for {observed} observed frames. From {k} "
            "frames, one at a time: {medians}. {reference}; the horizontal lines are the "
            "thesis' measurements (about 5 s in joint space, 0.1 s with an AE).",
        ),
        FigureSpec(
            "fig4_9", "fig4_9_prediction_per_ae", PREDICTION, ("prediction",),
            _prediction_per_ae,
            "Thesis figure 4.9: prediction MSE (m², joint space, posterior mean, predicted "
            "frames only) per action and space ({spaces}; {seeds} each, dots) after observing "
            "{fractions} of the frames ({observed}), mean over the {n_trajectories} test "
            "trajectories, then over seeds with a 95 % bootstrap interval. {n_unstable} of "
            "{n_predictions} predictions were not scored (NaN or diverged). The thesis found "
            "the error falling from 8 % to 60 % observed, hand waving and taking a selfie "
            "hardest, drink water easiest, and the LSTM VAE spaces best.",
        ),
        FigureSpec(
            "fig4_12", "fig4_12_kl_prediction_lstm_vae", PREDICTION, ("prediction",),
            _kl_prediction("lstm_vae"),
            "Thesis figure 4.12: prediction MSE (m², posterior mean) per action of the ProMPs "
            "in the spaces of LSTM VAEs trained with KL factors {kl_factors}, after observing "
            "{fractions} of the frames; mean over the test trajectories. The thesis found the "
            "opposite trend to reconstruction: the more KL loss, the lower the prediction error.",
        ),
        FigureSpec(
            "fig4_13", "fig4_13_kl_prediction_lstm_vae_linear", PREDICTION, ("prediction",),
            _kl_prediction("lstm_vae_linear"),
            "Thesis figure 4.13: as figure 4.12 for the LSTM VAE Linear (KL factors "
            "{kl_factors}; {fractions} observed). The thesis drew the same conclusion, with "
            "higher errors than the LSTM decoder below a KL factor of 1e-5.",
        ),
        _picture_spec(
            "fig4_14", "4.14", ["lstm_vae@kl"],
            "predictions in the latent spaces of LSTM VAEs trained with different KL factors, of",
        ),
        _picture_spec(
            "fig4_15", "4.15", ["lstm_vae_linear@kl"],
            "as figure 4.14 with the linear decoder (LSTM VAE Linear), for",
        ),
        _picture_spec(
            "fig4_16", "4.16", ["joint", "linear", "rnn"],
            "predictions of the joint-space ProMP and the ProMPs of the linear and the RNN AE, of",
        ),
        _picture_spec(
            "fig4_17", "4.17", ["lstm", "lstm_vae", "lstm_ae_linear", "lstm_vae_linear"],
            "predictions of the ProMPs of the four LSTM-based AEs, of",
        ),
        _comparison_spec(
            "fig4_10", "fig4_10_baselines_lstm_decoders", ["lstm", "lstm_vae"],
            "Thesis figure 4.10: the ProMP against the baselines with LSTM decoders:",
        ),
        _comparison_spec(
            "fig4_11", "fig4_11_baselines_linear_decoders", ["lstm_ae_linear", "lstm_vae_linear"],
            "Thesis figure 4.11: the ProMP against the baselines with linear decoders:",
        ),
        _comparison_spec(
            "figA_4", "figA_4_baselines_lstm_decoders_actions", ["lstm", "lstm_vae"],
            "Thesis figure A.4 (first half of the actions): as figure 4.10,", half=0,
        ),
        _comparison_spec(
            "figA_5", "figA_5_baselines_lstm_decoders_actions", ["lstm", "lstm_vae"],
            "Thesis figure A.5 (the other actions): as figure 4.10,", half=1,
        ),
        _comparison_spec(
            "figA_6", "figA_6_baselines_linear_decoders_actions",
            ["lstm_ae_linear", "lstm_vae_linear"],
            "Thesis figure A.6 (first half of the actions): as figure 4.11,", half=0,
        ),
        _comparison_spec(
            "figA_7", "figA_7_baselines_linear_decoders_actions",
            ["lstm_ae_linear", "lstm_vae_linear"],
            "Thesis figure A.7 (the other actions): as figure 4.11,", half=1,
        ),
        FigureSpec(
            "fig4_18", "fig4_18_generation_time", GENERATION, ("generation_timing",),
            _generation_time,
            "Thesis figure 4.18: wall time to generate one 50-frame motion per generator "
            "(sample the fitted ProMP, or roll out LSTM-3LR from a random first frame, then "
            "decode), one at a time (median of {repeats} calls after a warm-up, {threads} "
            "thread) and {batch} at once (per motion), log scale; the dashed line is the "
            "joint-space ProMP, the reference. One at a time: {medians}. "
            "The thesis found generation much faster than prediction (no conditioning, 7 "
            "instead of 25 bases) and the AE-ProMPs faster than LSTM-3LR.",
        ),
        _generation_picture_spec(
            "fig4_19", "4.19",
            "The thesis found the linear and LSTM-AE-linear decoders good right away but "
            "conservative, and throw the hardest action for them.",
        ),
        _generation_picture_spec(
            "fig4_20", "4.20",
            "The thesis found the VAEs more static than the other models.",
        ),
        _generation_picture_spec(
            "fig4_21", "4.21",
            "The thesis saw salutes without recognisable movement (LSTM AE Linear) and "
            "LSTM-3LR with an LSTM decoder barely of human shape.",
        ),
        FigureSpec(
            "fig_generation_quality", "fig_generation_quality", GENERATION, ("generation",),
            _generation_quality,
            "Not a thesis figure: generated motion measured as in the action-conditioned "
            "generation literature (ACTOR, Petrovich et al. 2021), over all actions "
            "({actions}); dots are AE seeds ({seeds}) x generation seeds "
            "({generation_seeds}). FID and recognition accuracy use a GRU action classifier "
            "trained on the training split (Guo et al. 2020), whose accuracy on the real test "
            "motion is {accuracy}; diversity is the mean feature distance of {pairs} random "
            "pairs, multimodality that of same-action pairs; bone-length deviation is "
            "relative to the training data's median bone lengths, jerk the mean third "
            "difference x fps³, and the seated share that of frames whose pelvis is below "
            "``generation.seated_ratio`` of a leg length above the feet. The dashed lines "
            "are real test motion measured against real training motion (FID {real_fid}). "
            "FID: {fid}. Lowest FID: {best}.",
        ),
        FigureSpec(
            "fig_calibration", "fig_prediction_calibration", PREDICTION, ("prediction",),
            _calibration,
            "Not a thesis figure: calibration of the ProMP's predictive distribution in the "
            "spaces of {spaces}, after observing {fractions} of the frames. In joint space the "
            "posterior gives every predicted coordinate a Gaussian; in a latent space the "
            "Gaussian is fitted to the decoded posterior samples (mean and variance per "
            "coordinate). Shown: the fraction of true coordinates inside the central 50 % and "
            "95 % intervals (a calibrated predictor gives 0.50 and 0.95, dashed) and the mean "
            "negative log-likelihood of the truth per coordinate. Means: joint space {joint}; "
            "latent spaces {latent}. The deterministic baselines ({deterministic}) have no "
            "predictive distribution: their rows say so (status deterministic).",
        ),
        FigureSpec(
            "fig_prediction_horizon", "fig_prediction_horizon", PREDICTION, ("prediction",),
            _horizon,
            "Not a thesis figure: prediction MSE (m², posterior mean) of each predicted frame "
            "against its distance from the last observed frame, per space ({spaces}; {seeds}), "
            "after observing {fractions} of the frames; mean over actions, test trajectories "
            "and seeds with a 95 % bootstrap band. The motion-prediction literature reports "
            "this curve (Martinez et al. 2017: 80-400 ms, that is 2-12 frames at 30 fps).",
        ),
    )
}  # fmt: skip


# ---------------------------------------------------------------- config and files


def _lookup(config: Mapping[str, Any], key: str) -> Any:
    value: Any = config
    for part in key.split("."):
        value = value[part]
    return value


def figure_action(spec: FigureSpec, config: Mapping[str, Any]) -> str | None:
    """The action a single-action figure shows (``figures.actions``), or None."""
    if not spec.single_action:
        return None
    return config.get("figures", {}).get("actions", {}).get(spec.id)


def figure_file(spec: FigureSpec, config: Mapping[str, Any]) -> str | None:
    """The figure's file name (without ``.png``); None for a single-action figure that has
    no action in ``figures.actions``."""
    if not spec.single_action:
        return spec.file
    action = figure_action(spec, config)
    return spec.file.format(action=action_slug(action)) if action else None


def figure_settings(spec: FigureSpec, config: Mapping[str, Any]) -> dict[str, Any]:
    """The config values the figure reads (its ``settings``; for single-action figures also
    ``action`` and ``data.actions``), as ``aepromp plot --settings`` takes them."""
    settings = {key: _lookup(config, key) for key in spec.settings}
    if spec.single_action:
        settings["action"] = figure_action(spec, config)
        settings["data.actions"] = list(config["data"]["actions"])
    return settings


def wanted_figures(config: Mapping[str, Any]) -> list[str]:
    """File names (without ``.png``) of the figures ``rule all`` builds: every figure but
    the single-action ones whose action is not configured or not among ``data.actions``,
    and those that need more actions than configured."""
    wanted = []
    for spec in FIGURES.values():
        action = figure_action(spec, config)
        if spec.single_action and action not in config["data"]["actions"]:
            continue
        if len(config["data"]["actions"]) < spec.min_actions:
            continue
        wanted.append(str(figure_file(spec, config)))
    return wanted


# ---------------------------------------------------------------- drawing


def draw_figure(
    figure_id: str, tables: Mapping[str, pd.DataFrame], settings: Mapping[str, Any]
) -> tuple[Figure, str]:
    """The figure ``figure_id`` drawn from its ``tables`` and ``settings``, and its caption.

    A single-action figure whose action is not among ``settings["data.actions"]`` becomes
    a placeholder whose caption says so.
    """
    spec = FIGURES[figure_id]
    missing = sorted(set(spec.tables) - set(tables))
    if missing:
        raise ValueError(
            f"figure {figure_id} reads the tables {list(spec.tables)}; missing {missing}"
        )
    action = settings.get("action") if spec.single_action else None
    if spec.single_action and action not in settings.get("data.actions", []):
        return _placeholder(spec, action, settings.get("data.actions", []))
    drawn = spec.draw(FigureInputs(tables, settings, action))
    facts = dict(drawn.facts)
    if action:
        facts.update(action=action, action_name=action_name(action))
    return drawn.figure, spec.caption.format(**facts)


def _placeholder(
    spec: FigureSpec, action: str | None, actions: Sequence[str]
) -> tuple[Figure, str]:
    import matplotlib.pyplot as plt

    from . import plots  # noqa: F401  (the Agg backend)

    reason = (
        f"Not drawn: figure {spec.id} shows action {action}, which is not among data.actions"
        f" ({_join(actions)}); set figures.actions.{spec.id} to one of them."
    )
    fig, ax = plt.subplots(figsize=(6, 1.2))
    ax.text(0.5, 0.5, reason, ha="center", va="center", wrap=True, fontsize=8)
    ax.set_axis_off()
    return fig, reason


def picture_variants(spec: FigureSpec, config: Mapping[str, Any]) -> list[tuple[str, dict | None]]:
    """``(label, run)`` of every prediction strip of a picture (its ``params["variants"]``):
    ``run`` is None for the joint space, else the autoencoder run (:data:`aepromp.grid.
    RUN_PARAMS`): the main setting at ``prediction.pictures.seed``, or for ``"<model>@kl"``
    that model at each of ``prediction.pictures.kl_factors`` (KL runs: the grid seed)."""
    from .plots.autoencoders import model_label

    ae, pictures = config["autoencoders"], config["prediction"]["pictures"]
    variants: list[tuple[str, dict | None]] = []
    for variant in spec.params["variants"]:
        model, _, kl = variant.partition("@")
        if model == "joint":
            variants.append(("joint-space ProMP", None))
        elif kl:
            variants += [
                (f"{model_label(model)}, KL {_number(float(f))}",
                 {**ae["main"], "model": model, "kl_factor": float(f), "seed": ae["grid_seed"]})
                for f in pictures["kl_factors"]
            ]  # fmt: skip
        else:
            variants.append((model_label(model), {**ae["main"], "model": model,
                                                  "seed": pictures["seed"]}))  # fmt: skip
    return variants


def read_tables(paths: Mapping[str, str | Path]) -> dict[str, pd.DataFrame]:
    """The tables named in ``paths`` (name -> Parquet file)."""
    from .tables import read_table

    return {name: read_table(path) for name, path in paths.items()}

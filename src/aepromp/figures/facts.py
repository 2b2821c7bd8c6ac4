"""Caption facts: the values that fill a figure's caption template
(:attr:`aepromp.figures.spec.FigureSpec.caption`), computed from the rows the figure
drew, so that no caption states a number that the config or the data can change."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import pandas as pd

from ..actions import action_label
from ..grid import RUN_SETTINGS
from ..methods import SAMPLED, method_spec
from ..names import (
    METHOD_NAMES,
    METRIC_NAMES,
    MODEL_NAMES,
    count_text,
    distinct,
    generator_label,
    generator_order,
    join,
    method_label,
    model_label,
    number_text,
    ordered,
)
from ..plots.calibration import (
    CALIBRATION_TARGETS,
    COVERAGE_TOLERANCE,
    SHARPNESS_LEVEL,
    VARIANTS,
    predictor_label,
    reliability_cells,
    sharpness_cells,
)
from ..plots.estimates import common_count, common_within, percent
from ..plots.style import interval_text
from ..prediction.calibration import LEVELS
from ..prediction.compare import failure_rates


def models_text(models: Sequence[str]) -> str:
    """The display names of ``models`` in display order."""
    return join(model_label(m) for m in ordered(models, list(MODEL_NAMES)))


def actions_text(actions: Sequence[str]) -> str:
    """``"A001 drink water, A007 throw"``: the sorted actions with their names."""
    return join(action_label(a) for a in sorted(set(actions)))


# ---------------------------------------------------------------- data


def filter_summary_facts(summary: pd.DataFrame) -> dict[str, Any]:
    """Samples, kept samples, actions and drop reasons of the filter summary."""
    dropped = summary.loc[summary["status"] != "kept"]
    reasons = dropped.groupby("status", sort=False)["count"].sum()
    return {
        "n_samples": int(summary["count"].sum()),
        "n_kept": int(summary.loc[summary["status"] == "kept", "count"].sum()),
        "actions": actions_text(summary["action"].unique()),
        "reasons": join(f"{status} {count}" for status, count in reasons.items()) or "none",
    }


def realism_facts(table: pd.DataFrame) -> dict[str, Any]:
    """Source, samples and actions of the realism table."""
    return {
        "source": join(sorted(table["source"].unique())),
        "n_samples": table["sample_id"].nunique(),
        "actions": actions_text(table["action"].unique()),
    }


def skeleton_samples_facts(
    chosen: Mapping[str, str], n_frames: int, n_poses: int
) -> dict[str, Any]:
    """Figure A.1: the sample shown per action (``chosen``: action -> sample id)."""
    return {
        "seq_len": n_frames,
        "n_poses": n_poses,
        "actions": join(action_label(a) for a in chosen),
        "samples": join(chosen.values()),
    }


# ---------------------------------------------------------------- autoencoders


def run_facts(rows: pd.DataFrame, vary: Sequence[str] = ()) -> dict[str, Any]:
    """Caption values of autoencoder-grid rows: models, seeds, epochs and each fixed
    setting (:data:`aepromp.grid.RUN_SETTINGS`) as text; a setting in ``vary`` or with
    several values lists them."""
    facts: dict[str, Any] = {
        "models": models_text(rows["model"].unique()),
        "n_models": rows["model"].nunique(),
        "seeds": count_text(rows.groupby(["model", *vary])["seed"].nunique(), "seed"),
        "epochs": join(sorted(rows["epochs"].unique())),
    }
    for name in RUN_SETTINGS:
        facts[name] = join(number_text(v) for v in sorted(rows[name].unique()))
    return facts


def latent2d_facts(rows: pd.DataFrame) -> dict[str, Any]:
    """Trajectories per model and the models of a 2D latent picture."""
    per_model = rows.groupby("model")["sample_id"].nunique()
    return {
        "trajectories": count_text(per_model, "test trajectory", "test trajectories"),
        "models": models_text(rows["model"].unique()),
    }


# ---------------------------------------------------------------- prediction


def prediction_facts(rows: pd.DataFrame) -> dict[str, Any]:
    """Caption values of prediction rows: spaces, observed frames, trajectories, seeds,
    methods, and how many predictions were not ok."""
    present = distinct(rows["space"])
    spaces = [s for s in ["joint", *ordered(present - {"joint"}, list(MODEL_NAMES))]
              if s in present]  # fmt: skip
    seeds = rows.loc[rows["space"] != "joint"].groupby("space")["seed"].nunique()
    per_trajectory = rows.drop_duplicates(["space", "method", "seed", "sample_id", "observed",
                                           "n_basis", "width", "promp_basis", "kl_factor",
                                           "estimate", "variant"])  # fmt: skip
    methods = ordered(rows["method"].unique(), list(METHOD_NAMES))
    return {
        "spaces": join("joint space" if s == "joint" else model_label(s) for s in spaces),
        "observed": join(sorted(rows["observed"].unique())),
        "fractions": join(f"{f:.0%}" for f in sorted(rows["observed_fraction"].unique())),
        "n_trajectories": rows["sample_id"].nunique(),
        "actions": actions_text(rows["action"].unique()),
        "seeds": count_text(seeds, "seed") if len(seeds) else "no seed",
        "n_unstable": int((per_trajectory["status"] != "ok").sum()),
        "n_predictions": len(per_trajectory),
        "n_basis": join(sorted(rows["n_basis"].dropna().unique())),
        "width": join(number_text(float(w)) for w in sorted(rows["width"].dropna().unique())),
        "basis": join(sorted(rows["promp_basis"].dropna().unique())),
        "kl_factors": join(
            number_text(float(f)) for f in sorted(rows["kl_factor"].dropna().unique())
        ),  # fmt: skip
        "methods": join(method_label(m).replace("\n", " ") for m in methods),
    }


#: How a caption names an estimate of the prediction table.
ESTIMATE_WORDS = {"sample": "sampled", "mean": "posterior mean"}


def group_label(group: Mapping[str, Any]) -> str:
    """A caption's name of one group of prediction rows (values of ``method``, ``space``,
    ``kl_factor`` and ``estimate``; a deterministic method's one estimate is not named)."""
    parts = []
    if "method" in group:
        parts.append(method_label(str(group["method"])).replace("\n", " "))
    if "space" in group:
        parts.append("joint space" if group["space"] == "joint" else model_label(group["space"]))
    if "kl_factor" in group:
        parts.append(f"KL factor {number_text(float(group['kl_factor']))}")
    if "estimate" in group and group.get("method", SAMPLED[0]) in SAMPLED:
        parts.append(ESTIMATE_WORDS.get(str(group["estimate"]), str(group["estimate"])))
    return " ".join(parts)


def comparison_facts(
    rows: pd.DataFrame,
    compared: Sequence[str],
    within: Sequence[str] = (),
) -> dict[str, Any]:
    """:func:`prediction_facts` of a comparison figure's rows and what it compares on:
    ``common``, how many trajectories (a test trajectory with a number of observed frames)
    every group of ``compared`` scored, the trajectories its means are over (``"80 of 96"``;
    with ``within``, the columns a comparison stays within, e.g. space and seed, counted per
    value of its first column: ``"LSTM AE 150 of 192, LSTM VAE 192 of 192"``),
    and ``failure_rates``: the failure rate of every group of ``compared`` (pooled over
    ``within``) that has failures, or "none" (:mod:`aepromp.prediction.compare`)."""
    facts = prediction_facts(rows)
    if not within:
        facts["common"] = common_count(rows, common_within(rows, compared))
    else:
        first, rest = within[0], list(within[1:])
        facts["common"] = join(
            f"{group_label({first: value})} "
            f"{common_count(part, common_within(part, compared, rest), rest)}"
            for value, part in rows.groupby(first, sort=True)
        )  # fmt: skip
    rates = failure_rates(rows, list(compared))
    failed = rates[rates["failures"] > 0].to_dict("records")
    text = "; ".join(f"{group_label(g)} {percent(g['failure_rate'])}" for g in failed)
    others = " (the others none)" if len(failed) < len(rates) else ""
    facts["failure_rates"] = f"{text}{others}" if failed else "none"
    return facts


def space_text(space: object) -> str:
    """A caption's name of a space: ``"joint space"`` or the model's display name."""
    return "joint space" if space == "joint" else model_label(str(space))


def calibration_facts(promp: pd.DataFrame, rows: pd.DataFrame) -> dict[str, Any]:
    """:func:`prediction_facts` of the ProMP's raw calibration rows ``promp``, with the means
    of the metrics drawn (:data:`aepromp.plots.calibration.CALIBRATION_TARGETS`) over the ok
    rows in joint and latent spaces, and the deterministic methods among ``rows``."""
    facts = prediction_facts(promp)
    ok = promp[promp["ok"] & promp["metric"].isin(list(CALIBRATION_TARGETS))]
    for name, part in (("joint", ok[ok["space"] == "joint"]),
                       ("latent", ok[ok["space"] != "joint"])):  # fmt: skip
        means = part.groupby("metric")["value"].mean()
        facts[name] = ", ".join(f"{m} {means[m]:.3g}" for m in CALIBRATION_TARGETS
                                if m in means.index) or "none"  # fmt: skip
    facts["deterministic"] = join(sorted(distinct(rows.loc[rows["status"] == "deterministic",
                                                      "method"]))) or "none"  # fmt: skip
    return facts


#: The interval levels whose coverage the reliability caption states.
STATED_LEVELS = (0.5, 0.95)


def reliability_facts(rows: pd.DataFrame) -> dict[str, Any]:
    """:func:`prediction_facts` of the reliability figure's ``rows`` (the ProMP's predictive
    rows), its nominal ``levels``, the ``interval`` over seeds, and ``coverage``: per variant
    the empirical coverage of the 50 % and 95 % intervals, the mean over the spaces x
    observed fractions of :func:`aepromp.plots.calibration.reliability_cells` (means over
    seeds), and the space whose mean over the fractions is farthest from nominal."""
    facts = prediction_facts(rows)
    cells = reliability_cells(rows)
    parts = []
    present = distinct(cells["variant"])
    for variant in [v for v in VARIANTS if v in present]:
        stated = []
        for level in STATED_LEVELS:
            part = cells[(cells["variant"] == variant) & np.isclose(cells["level"], level)]
            if part.empty:
                continue
            per_space = part.groupby("space")["value"].mean()
            worst = (per_space - level).abs().idxmax()
            stated.append(f"{100 * level:g} % interval {part['value'].mean():.3f} (farthest: "
                          f"{space_text(worst)} {per_space[worst]:.3f})")  # fmt: skip
        parts.append(f"{variant} " + ", ".join(stated))
    facts["coverage"] = "; ".join(parts)
    facts["levels"] = join(f"{level:g}" for level in LEVELS)
    facts["interval"] = interval_text(cells["n_seeds"])
    return facts


def sharpness_facts(rows: pd.DataFrame) -> dict[str, Any]:
    """:func:`prediction_facts` of the sharpness figure's ``rows``, the ``baselines`` drawn,
    the ``interval`` over seeds, and ``narrowest``: per observed fraction the point of
    :func:`aepromp.plots.calibration.sharpness_cells` (method, variant, space) with the
    narrowest 95 % interval among those whose coverage is within
    :data:`aepromp.plots.calibration.COVERAGE_TOLERANCE` of 0.95."""
    cells = sharpness_cells(rows)
    facts = prediction_facts(rows[rows["status"] != "deterministic"])
    probabilistic = {m for m in distinct(cells["method"]) if method_spec(m).probabilistic}
    baselines = ordered(distinct(cells["method"]) - probabilistic, list(METHOD_NAMES))
    facts["baselines"] = join(method_label(m).replace("\n", " ") for m in baselines) or "none"
    facts["interval"] = interval_text(cells["n_seeds"])
    low, high = SHARPNESS_LEVEL - COVERAGE_TOLERANCE, SHARPNESS_LEVEL + COVERAGE_TOLERANCE
    facts["band"] = f"[{low:g}, {high:g}]"
    texts = []
    for fraction, part in cells.groupby("observed_fraction", sort=True):
        within = part[(part["coverage"] - SHARPNESS_LEVEL).abs() <= COVERAGE_TOLERANCE + 1e-12]
        scope = f"{100 * fraction:.0f} % observed"
        if within.empty:
            texts.append(f"{scope}: none of {len(part)} points within")
            continue
        best = within.loc[within["width"].idxmin()]
        name = predictor_label(best["method"], best["variant"])
        texts.append(f"{scope}: {name} in {space_text(best['space'])} ({best['width']:.3g} m, "
                     f"coverage {best['coverage']:.3f}; {len(within)} of {len(part)} points "
                     "within)")  # fmt: skip
    facts["narrowest"] = "; ".join(texts)
    return facts


def prediction_timing_facts(timing: pd.DataFrame) -> dict[str, Any]:
    """Figure 4.8: repeats, threads and the ProMP's single-prediction medians per space
    from the fewest observed frames, on the full path (condition, then sample: the thesis')
    and through the cached map (ours), and whether the reference was timed."""
    single = timing[(timing["mode"] == "single") & (timing["method"] == "promp")]
    k = int(single["observed"].min())
    fewest = single[single["observed"] == k]
    reference = timing[timing["method"] == "movement_primitives"]

    def medians(path: str) -> str:
        seconds = fewest[fewest["path"] == path].set_index("space")["seconds"]
        return join(f"{'joint space' if s == 'joint' else model_label(s)} {1e3 * t:.3g} ms"
                    for s, t in seconds.items()) or "not timed"  # fmt: skip

    return {
        "observed": join(sorted(timing["observed"].unique())),
        "repeats": join(sorted(single["repeats"].unique())),
        "threads": join(sorted(timing["threads"].unique())),
        "k": k,
        "medians": medians("full"),
        "cached": medians("cached"),
        "reference": (
            "movement_primitives' frame-by-frame conditioning (the thesis' way) is drawn as "
            "a reference"
            if len(reference)
            else "no reference row (movement_primitives is not installed, or "
            "prediction.timing.reference_repeats is 0)"
        ),
    }


def picture_facts(rows: pd.DataFrame) -> dict[str, Any]:
    """Figures 4.14-4.17: the sample, the observed frames and each strip's MSE and time."""
    strips = rows.drop_duplicates("label").sort_values("order")
    predicted = strips[strips["mse"].notna()]
    return {
        "sample_id": strips["sample_id"].iloc[0],
        "k": int(strips["observed"].iloc[0]),
        "n_frames": rows["frame"].nunique(),
        "strips": "; ".join(
            f"{label}: MSE {mse:.3g} m², {1e3 * seconds:.3g} ms"
            for label, mse, seconds in predicted[["label", "mse", "seconds"]].itertuples(
                index=False
            )
        ),
    }


# ---------------------------------------------------------------- generation


def metric_text(rows: pd.DataFrame, metric: str) -> str:
    """``"<generator> <mean>"`` of ``metric`` over all actions, seeds and generation seeds,
    in the figures' order of the generators."""
    means = rows[(rows["metric"] == metric) & (rows["action"] == "all")].groupby(
        ["model", "space"])["value"].mean()  # fmt: skip
    return "; ".join(f"{generator_label(m, s)} {means[(m, s)]:.3g}"
                     for m, s in generator_order(means.index))  # fmt: skip


def _interval_text(row: Any) -> str:
    """``"<mean> [<low>, <high>]"`` of a ``generation`` row."""
    return f"{row['mean']:.3g} [{row['ci_low']:.3g}, {row['ci_high']:.3g}]"


def separation_text(rows: pd.DataFrame, metric: str, lower: bool) -> str:
    """Which generator is best on ``metric`` over all actions (``lower``: the lowest mean)
    with its 95 % interval, and which generators it is not separated from (their intervals
    overlap its interval) and which it is."""
    summary = rows[(rows["metric"] == metric) & (rows["action"] == "all")
                   & (rows["model"] != "real")].drop_duplicates(["model", "space"])  # fmt: skip
    if summary.empty:
        return "not measured"
    best = summary.loc[summary["mean"].idxmin() if lower else summary["mean"].idxmax()]
    others = summary.drop(index=best.name)
    tied = others[(others["ci_low"] <= best["ci_high"]) & (others["ci_high"] >= best["ci_low"])]
    text = f"best {generator_label(best['model'], best['space'])} {_interval_text(best)}"
    if tied.empty:
        return text + "; separated from every other generator"
    order = generator_order(zip(tied["model"], tied["space"], strict=True))
    return text + "; not separated from it: " + "; ".join(generator_label(*g) for g in order)


def generation_quality_facts(rows: pd.DataFrame, accuracy: pd.DataFrame) -> dict[str, Any]:
    """The quality figure: seeds, actions, the classifier's validation and test accuracy
    (``accuracy``: the ``classifier_accuracy`` table), the real row's FID and KID, the
    pairs of the diversity, and the best generator of FID, KID, precision and recall with
    the generators it is not separated from."""
    every = rows[rows["action"] == "all"]
    real = every[every["model"] == "real"].drop_duplicates("metric").set_index("metric")
    pairs = every[every["metric"] == "diversity"]["n"]
    classifier = accuracy.set_index(["part", "metric"])["value"]
    return {
        "seeds": count_text(rows.groupby(["model", "space"])["seed"].nunique(), "AE seed"),
        "generation_seeds": rows["generation_seed"].nunique(),
        "actions": actions_text(distinct(rows["action"]) - {"all"}),
        "val_accuracy": f"{classifier[('validation', 'accuracy')]:.3f}",
        "test_accuracy": f"{classifier[('test', 'accuracy')]:.3f}",
        "saturated": percent(classifier[("test", "saturated")]),
        "real_fid": _interval_text(real.loc["fid"]),
        "real_kid": _interval_text(real.loc["kid"]),
        "pairs": join(sorted(pairs.unique())),
        **{metric: separation_text(rows, metric, lower=metric in ("fid", "kid"))
           for metric in ("fid", "kid", "precision", "recall")},
    }  # fmt: skip


def magnitude_facts(rows: pd.DataFrame) -> dict[str, Any]:
    """The magnitude figure: every generator's range of motion and mean joint speed over all
    actions as a share of real motion's."""
    every = rows[(rows["action"] == "all") & rows["metric"].isin(["mean_speed", "range_of_motion"])]
    means = every.groupby(["metric", "model", "space"])["value"].mean()

    def shares(metric: str) -> str:
        real = means[(metric, "real", "real")]
        order = [g for g in generator_order(means[metric].index) if g[0] != "real"]
        return "; ".join(f"{generator_label(*g)} {percent(means[(metric, *g)] / real)}"
                         for g in order)  # fmt: skip

    return {"range": shares("range_of_motion"), "speed": shares("mean_speed"),
            "actions": actions_text(distinct(rows["action"]) - {"all"})}  # fmt: skip


def sensitivity_facts(rows: pd.DataFrame, responses: pd.DataFrame) -> dict[str, Any]:
    """The sensitivity figure: the generation seeds, and the metrics that do not respond
    monotonically to a corruption they should see (``responses``:
    :func:`aepromp.generation.sensitivity.responses`)."""
    failing = responses[~responses["monotone"]]
    pairs = failing[["corruption", "metric"]].itertuples(index=False)
    named = "; ".join(f"{METRIC_NAMES.get(m, m)} to {c}" for c, m in pairs)
    return {
        "generation_seeds": rows["generation_seed"].nunique(),
        "checked": len(responses),
        "failing": (f"{len(failing)} of the {len(responses)} expected responses are not "
                    f"monotone: {named}") if len(failing) else
                   f"All {len(responses)} expected responses are monotone",
    }  # fmt: skip


def generation_timing_facts(timing: pd.DataFrame) -> dict[str, Any]:
    """Figure 4.18: repeats, threads, batch size and the single-motion medians."""
    single = timing[timing["mode"] == "single"]
    return {
        "repeats": join(sorted(single["repeats"].unique())),
        "threads": join(sorted(timing["threads"].unique())),
        "batch": join(
            sorted(timing.loc[timing["mode"] == "batched", "n_trajectories"].unique())
        ),  # fmt: skip
        "medians": "; ".join(
            f"{generator_label(m, s)} {1e3 * t:.3g} ms"
            for m, s, t in single[["model", "space", "seconds"]].itertuples(index=False)
        ),
    }


def joint_promp_seconds(timing: pd.DataFrame) -> dict[str, float] | None:
    """The reference line of figure 4.18: the joint-space ProMP, one motion at a time."""
    single = timing[timing["mode"] == "single"]
    joint = single.loc[single["model"] == "joint", "seconds"]
    return {"joint-space ProMP, one at a time": float(joint.iloc[0])} if len(joint) else None


def generation_picture_facts(examples: pd.DataFrame, rows: pd.DataFrame, seed: int) -> dict:
    """Figures 4.19-4.21: the AE seed, frames, and per generator the share of this action's
    motions recognised and their bone-length deviation (``rows``: the action's quality)."""
    return {
        "seed": seed,
        "n_frames": examples["frame"].nunique(),
        "accuracy": metric_text(rows.assign(action="all"), "accuracy"),
        "bones": metric_text(rows.assign(action="all"), "bone_length_deviation"),
    }

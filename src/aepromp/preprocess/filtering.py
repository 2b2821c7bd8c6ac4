"""The filter step: which samples are kept, and which body of each is the performer.

Of the five actions, demonstrations that are corrupted (occlusions, "some random object"
recognised as a human) or, for *throw*, not right-handed overhead throws are discarded
(thesis section 4.1), by the criteria of :class:`FilterConfig` and a manual exclusion
list. A sample whose skeleton is too degenerate to be aligned (coinciding shoulders or
hips, all-zero or non-finite coordinates) is dropped with that reason instead of stopping
the step.
"""

from __future__ import annotations

import logging
from collections.abc import Collection, Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import pandas as pd

from ..actions import ACTION_NAMES
from ..frames import bodies_by_sample, empty_frames_table
from ..ingest import DUPLICATE, is_duplicate
from ..ntu import Body
from ..skeleton import JOINT
from .align_trim import align, alignment_problem, fill_frame_gaps
from .configs import STATUSES, ActionRule, FilterConfig
from .measures import (
    flatness,
    mean_body_speed,
    moving_average,
    require_columns,
    total_motion,
    untracked_fraction,
)

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class SampleDecision:
    """The outcome of filtering one sample.

    ``status`` is one of :data:`STATUSES`, ``detail`` a human-readable explanation
    ("" when kept), ``main_body`` the selected body (None if none was selected) and
    ``dropped_bodies`` the (body_id, reason) of every body discarded by the selection.
    """

    status: str
    detail: str
    main_body: Body | None
    dropped_bodies: tuple[tuple[int, str], ...]


@dataclass(frozen=True)
class WristMetrics:
    """Which wrist leads a motion and how high: each wrist's peak (head heights from the
    head) and path length (m)."""

    right_peak: float
    left_peak: float
    right_path: float
    left_path: float

    def peak(self, hand: str) -> float:
        return self.right_peak if hand == "right" else self.left_peak

    def path_ratio(self, hand: str) -> float:
        """The path of ``hand``'s wrist over the other's (inf if only it moves, 1 if neither)."""
        lead, other = (
            (self.right_path, self.left_path)
            if hand == "right"
            else (self.left_path, self.right_path)
        )
        if other > 0:
            return lead / other
        return np.inf if lead > 0 else 1.0


# ---------------------------------------------------------------- body selection


def body_drop_reason(body: Body, cfg: FilterConfig) -> str | None:
    """Why ``body`` is not a usable performer (one of :data:`BODY_REASONS`), or None."""
    if len(body.frames) < cfg.min_body_frames:
        return "too_short_body"
    if flatness(body.joints) > cfg.max_flatness:
        return "too_flat"
    if mean_body_speed(body, cfg.fps) < cfg.min_body_motion:
        return "too_static"
    return None


def select_main_body(
    bodies: Sequence[Body], cfg: FilterConfig
) -> tuple[Body | None, list[tuple[int, str]]]:
    """The performer among a sample's bodies, and the (body_id, reason) of dropped ones.

    Bodies that are too short, too flat (furniture-like) or too static are dropped; of
    the rest the one with the largest total joint motion is kept. None if none survives.
    """
    survivors: list[Body] = []
    dropped: list[tuple[int, str]] = []
    for body in bodies:
        reason = body_drop_reason(body, cfg)
        if reason is None:
            survivors.append(body)
        else:
            dropped.append((int(body.body_id), reason))
    if not survivors:
        return None, dropped
    return max(survivors, key=lambda body: total_motion(body.joints)), dropped


# ---------------------------------------------------------------- action rules


def wrist_metrics(
    joints: np.ndarray, smooth_frames: int = 5, reference_frames: int = 5
) -> WristMetrics:
    """Wrist peaks relative to the head and the right/left wrist path ratio of a motion.

    Computed in the body's aligned frame (:func:`align` with ``reference_frames``) on
    positions smoothed by a ``smooth_frames`` moving average, so that jitter spikes
    neither raise the peaks nor lengthen the paths; heights are divided by the median
    spine_shoulder→head distance.
    """
    aligned = moving_average(align(joints, reference_frames), smooth_frames)
    head_height = np.median(
        np.linalg.norm(aligned[:, JOINT["head"]] - aligned[:, JOINT["spine_shoulder"]], axis=1)
    )
    scale = max(float(head_height), 1e-6)
    head_y = aligned[:, JOINT["head"], 1]
    right = aligned[:, JOINT["wrist_right"]]
    left = aligned[:, JOINT["wrist_left"]]
    return WristMetrics(
        right_peak=float(np.max(right[:, 1] - head_y)) / scale,
        left_peak=float(np.max(left[:, 1] - head_y)) / scale,
        right_path=float(np.linalg.norm(np.diff(right, axis=0), axis=1).sum()),
        left_path=float(np.linalg.norm(np.diff(left, axis=0), axis=1).sum()),
    )


def rule_failures(metrics: WristMetrics, rule: ActionRule, cfg: FilterConfig) -> list[str]:
    """The criteria of ``rule`` (thresholds from ``cfg``) that a motion fails, as text."""
    if rule.hand == "any":
        lead = "right" if metrics.right_peak >= metrics.left_peak else "left"
    else:
        lead = rule.hand
    other = "left" if lead == "right" else "right"
    failures = []
    if rule.overhead and metrics.peak(lead) < cfg.wrist_min_peak:
        failures.append(
            f"{lead} wrist peak {metrics.peak(lead):.2f} < {cfg.wrist_min_peak}"
            " head heights from the head"
        )
    if rule.hand == "any":
        return failures
    margin = metrics.peak(lead) - metrics.peak(other)
    if margin < cfg.wrist_min_peak_margin:
        failures.append(
            f"{lead}-{other} wrist peak margin {margin:.2f} < {cfg.wrist_min_peak_margin}"
        )
    ratio = metrics.path_ratio(lead)
    if ratio < cfg.wrist_min_path_ratio:
        failures.append(f"{lead}/{other} wrist path ratio {ratio:.2f} < {cfg.wrist_min_path_ratio}")
    return failures


# ---------------------------------------------------------------- sample status


def sample_status(
    sample_id: str,
    action: str,
    ingest_status: str,
    bodies: Sequence[Body],
    *,
    missing: Collection[str],
    exclusions: Mapping[str, str],
    cfg: FilterConfig,
) -> SampleDecision:
    """Decide whether a sample is kept; the first failing check of :data:`STATUSES` wins.

    ``ingest_status`` is "parsed", ``duplicate: ...`` (:func:`aepromp.ingest.duplicate_row`)
    or the reader's error text; ``missing`` holds the
    official missing-skeleton sample ids and ``exclusions`` maps manually excluded
    sample ids to the reason.
    """
    if sample_id in missing:
        return SampleDecision("missing_skeleton", "on the missing-skeleton list", None, ())
    if is_duplicate(ingest_status):
        return SampleDecision(DUPLICATE, ingest_status.partition(": ")[2], None, ())
    if ingest_status != "parsed":
        return SampleDecision("parse_error", str(ingest_status), None, ())
    main, dropped_list = select_main_body(bodies, cfg)
    dropped = tuple(dropped_list)
    if main is None:
        detail = "no body in the file" if not bodies else _dropped_detail(dropped)
        return SampleDecision("no_body", detail, None, dropped)
    status, detail = _main_body_status(main, action, cfg)
    if status == "kept" and sample_id in exclusions:
        status, detail = "excluded", str(exclusions[sample_id])
    return SampleDecision(status, detail, main, dropped)


def _dropped_detail(dropped: Sequence[tuple[int, str]]) -> str:
    reasons = ", ".join(f"{body_id}: {reason}" for body_id, reason in dropped)
    return f"all {len(dropped)} bodies dropped ({reasons})"


def _main_body_status(main: Body, action: str, cfg: FilterConfig) -> tuple[str, str]:
    """Status and detail from the checks on the main body ("kept", "" if it passes)."""
    n_frames = len(main.frames)
    if n_frames < cfg.min_frames:
        return "too_short", f"main body has {n_frames} frames < {cfg.min_frames}"
    untracked = untracked_fraction(main.tracking)
    if untracked > cfg.max_untracked_fraction:
        return (
            "untracked_joints",
            f"untracked fraction {untracked:.2f} > {cfg.max_untracked_fraction}",
        )
    joints = fill_frame_gaps(main.frames, main.joints)
    problem = alignment_problem(joints, cfg.reference_frames)
    if problem:
        return "degenerate_skeleton", problem
    rule = cfg.rule_for(action)
    if rule == ActionRule():
        return "kept", ""
    metrics = wrist_metrics(joints, cfg.wrist_smooth_frames, cfg.reference_frames)
    failures = rule_failures(metrics, rule, cfg)
    if failures:
        return "action_misfit", f"not a {rule.describe()} {action}: " + "; ".join(failures)
    return "kept", ""


# ---------------------------------------------------------------- DataFrame level


def filter_samples(
    samples: pd.DataFrame,
    frames: pd.DataFrame,
    *,
    missing: Collection[str],
    exclusions: Mapping[str, str],
    cfg: FilterConfig,
) -> tuple[pd.DataFrame, pd.DataFrame, pd.DataFrame]:
    """Filter the samples and select each kept sample's performer.

    ``samples`` has one row per input file with at least ``sample_id``, ``action`` and
    ``status`` ("parsed" or the ingest error); ``frames`` is a frames table.

    Returns ``(report, kept_frames, dropped_bodies)``: ``report`` is ``samples`` (all
    columns, same rows and order) with ``status`` replaced by the final status, plus
    ``detail``, ``main_body_id`` (Int64) and ``n_frames_main`` (Int64); ``kept_frames``
    the frames-table rows of the main body of kept samples, sorted by sample and frame;
    ``dropped_bodies`` the ``sample_id``, ``body_id``, ``reason`` of discarded bodies.
    """
    require_columns(samples, ("sample_id", "action", "status"), "samples")
    require_columns(frames, ("sample_id", "body_id", "frame"), "frames")
    named = samples.loc[~samples["status"].map(is_duplicate), "sample_id"]
    duplicated = named[named.duplicated()]
    if len(duplicated):
        raise ValueError(
            f"samples has duplicate sample_id values: {sorted(set(duplicated))} (aepromp"
            f" ingest gives every file of a sample id but one the status {DUPLICATE!r})"
        )
    bodies = bodies_by_sample(frames)
    missing = set(missing)
    decisions = [
        sample_status(
            str(sample_id),
            str(action),
            str(status),
            bodies.get(str(sample_id), []),
            missing=missing,
            exclusions=exclusions,
            cfg=cfg,
        )
        for sample_id, action, status in zip(
            samples["sample_id"], samples["action"], samples["status"], strict=True
        )
    ]
    report = _report(samples, decisions)
    kept = report.loc[report["status"] == "kept", ["sample_id", "main_body_id"]]
    kept_frames = _frames_of(frames, kept["sample_id"], kept["main_body_id"])
    dropped_bodies = pd.DataFrame(
        [
            (str(sample_id), body_id, reason)
            for sample_id, decision in zip(samples["sample_id"], decisions, strict=True)
            for body_id, reason in decision.dropped_bodies
        ],
        columns=["sample_id", "body_id", "reason"],
    ).astype({"sample_id": str, "body_id": np.int64, "reason": str})
    return report, kept_frames, dropped_bodies


def _report(samples: pd.DataFrame, decisions: Sequence[SampleDecision]) -> pd.DataFrame:
    report = samples.reset_index(drop=True).copy()
    report["status"] = pd.Series([d.status for d in decisions], dtype=str)
    report["detail"] = pd.Series([d.detail for d in decisions], dtype=str)
    report["main_body_id"] = pd.array(
        [None if d.main_body is None else int(d.main_body.body_id) for d in decisions],
        dtype="Int64",
    )
    report["n_frames_main"] = pd.array(
        [None if d.main_body is None else len(d.main_body.frames) for d in decisions],
        dtype="Int64",
    )
    return report


def _frames_of(frames: pd.DataFrame, sample_ids: pd.Series, body_ids: pd.Series) -> pd.DataFrame:
    """The rows of ``frames`` of the given (sample_id, body_id) pairs, by sample and frame."""
    pairs = pd.MultiIndex.from_arrays([sample_ids.astype(str), body_ids.astype(np.int64)])
    keys = pd.MultiIndex.from_arrays(
        [frames["sample_id"].astype(str), frames["body_id"].astype(np.int64)]
    )
    selected = frames[keys.isin(pairs)]
    return selected.sort_values(["sample_id", "frame"], kind="stable").reset_index(drop=True)


def summarise_filter(report: pd.DataFrame) -> pd.DataFrame:
    """Sample counts per action and status: columns action, action_name, status, count.

    Rows are sorted by action and then by the order of :data:`STATUSES`.
    """
    require_columns(report, ("action", "status"), "report")
    counts = report.groupby(["action", "status"]).size().rename("count").reset_index()
    counts["action_name"] = counts["action"].map(lambda a: ACTION_NAMES.get(str(a), "")).astype(str)
    order = {status: i for i, status in enumerate(STATUSES)}
    counts["_order"] = counts["status"].map(lambda s: order.get(s, len(order)))
    counts = counts.sort_values(["action", "_order", "status"], kind="stable")
    counts = counts[["action", "action_name", "status", "count"]]
    return counts.astype({"count": np.int64}).reset_index(drop=True)


def filter_action(
    samples: pd.DataFrame,
    frames: pd.DataFrame,
    action: str,
    *,
    missing: Collection[str],
    exclusions: Mapping[str, str],
    cfg: FilterConfig,
) -> tuple[pd.DataFrame, pd.DataFrame, pd.DataFrame]:
    """The filter job of one ``action``: :func:`filter_samples` of its rows of ``samples``
    and its ``frames`` (one action's part of the frames table), with the exclusions of its
    samples; warns about those that match no input sample and logs the count of every
    status."""
    samples = samples[samples["action"] == action]
    exclusions = {k: v for k, v in exclusions.items() if k.endswith(action)}
    unmatched = sorted(set(exclusions) - set(samples["sample_id"]))
    if unmatched:
        log.warning("%d exclusions match no input sample: %s", len(unmatched), unmatched)
    report, kept, dropped = filter_samples(
        samples, frames, missing=missing, exclusions=exclusions, cfg=cfg
    )
    counts = report["status"].value_counts()
    log.info("filter %s: %s", action, ", ".join(f"{k} {v}" for k, v in counts.items()))
    return report, kept, dropped


def gather_filter(
    samples: pd.DataFrame,
    reports: pd.DataFrame,
    dropped_bodies: pd.DataFrame,
    *,
    missing: Collection[str],
    cfg: FilterConfig,
) -> tuple[pd.DataFrame, pd.DataFrame, pd.DataFrame]:
    """The filter report of every file, its dropped bodies and its summary
    (:func:`summarise_filter`) from the parts of the per-action jobs (``reports``,
    ``dropped_bodies``: theirs one after another). The files of no action (their name is not
    a sample name) are decided here; the report has the rows of ``samples`` in their order
    and the dropped bodies follow it, as one filter job over all actions gives them."""
    rest = samples[~samples["path"].isin(reports["path"])]
    if len(rest):
        decided, _, _ = filter_samples(rest, empty_frames_table(), missing=missing,
                                       exclusions={}, cfg=cfg)  # fmt: skip
        reports = pd.concat([reports, decided], ignore_index=True)
    position = pd.Series(np.arange(len(samples)), index=samples["path"].astype(str))
    report = reports.iloc[np.argsort(position[reports["path"].astype(str)].to_numpy(),
                                     kind="stable")].reset_index(drop=True)  # fmt: skip
    first = report.drop_duplicates("sample_id").reset_index(drop=True)
    rank = pd.Series(first.index, index=first["sample_id"].astype(str))
    order = np.argsort(rank[dropped_bodies["sample_id"].astype(str)].to_numpy(), kind="stable")
    dropped = dropped_bodies.iloc[order].reset_index(drop=True)
    counts = report["status"].value_counts()
    log.info("filter: %s", ", ".join(f"{k} {v}" for k, v in counts.items()))
    return report, dropped, summarise_filter(report)

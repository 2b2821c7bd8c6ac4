"""The filter step (:mod:`aepromp.preprocess.filtering`, thesis section 4.1): body selection,
wrist metrics and the per-action rules, the status of a sample and the summary, on the stick
figures of tests/stick_figures.py."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from aepromp.preprocess import (
    STATUSES,
    ActionRule,
    FilterConfig,
    filter_samples,
    rule_failures,
    sample_status,
    select_main_body,
    summarise_filter,
    wrist_metrics,
)
from stick_figures import (
    MISSING,
    THROW_RULES,
    arm_motion,
    body,
    furniture,
    mirrored,
    right_throw,
    sample_table,
    static_person,
    to_camera,
    wave,
)

# ---------------------------------------------------------------- body selection


def test_selection_drops_furniture_static_and_short_bodies_and_keeps_the_mover() -> None:
    bodies = [
        body(1, furniture()),
        body(2, static_person()),
        body(3, to_camera(wave())[:10]),
        body(4, to_camera(wave())),
    ]
    main, dropped = select_main_body(bodies, FilterConfig())
    assert main is not None and main.body_id == 4
    assert dropped == [(1, "too_flat"), (2, "too_static"), (3, "too_short_body")]


def test_selection_prefers_the_body_that_moves_most() -> None:
    small = arm_motion(60, [(20, 0), (40, 45)])
    main, dropped = select_main_body(
        [body(1, to_camera(small)), body(2, to_camera(wave()))], FilterConfig()
    )
    assert main is not None and main.body_id == 2 and dropped == []
    assert select_main_body([body(1, furniture())], FilterConfig()) == (None, [(1, "too_flat")])


def test_wrist_metrics_tell_right_from_left_handed() -> None:
    right = wrist_metrics(to_camera(right_throw()))
    left = wrist_metrics(to_camera(mirrored(right_throw())))
    assert right.right_peak > 0 > left.right_peak
    assert right.left_peak == pytest.approx(left.right_peak, abs=1e-9)
    assert right.path_ratio("right") > 5 and left.path_ratio("right") < 0.2
    assert left.path_ratio("left") > 5 and right.path_ratio("left") < 0.2


def test_action_rules_check_the_configured_hand_and_height() -> None:
    throw, mirror = (wrist_metrics(to_camera(j)) for j in (right_throw(), mirrored(right_throw())))
    cfg = FilterConfig()
    right_overhead, left_overhead = ActionRule("right", True), ActionRule("left", True)
    assert rule_failures(throw, right_overhead, cfg) == []
    assert rule_failures(mirror, left_overhead, cfg) == []
    failures = rule_failures(mirror, right_overhead, cfg)
    assert [f.split(" ")[0] for f in failures] == ["right", "right-left", "right/left"]
    assert rule_failures(mirror, ActionRule("any", True), cfg) == []
    low = wrist_metrics(to_camera(arm_motion(60, [(20, 0), (40, 45)])))
    assert rule_failures(low, ActionRule("any", True), cfg)[0].startswith("right wrist peak")
    assert rule_failures(low, ActionRule("right", False), cfg) == []
    assert rule_failures(low, ActionRule(), cfg) == []
    assert ActionRule("right", True).describe() == "right-handed overhead"
    with pytest.raises(ValueError, match="hand must be one of right, left, any"):
        ActionRule("both")


def test_only_the_configured_actions_are_checked() -> None:
    left_throw = [body(1, to_camera(mirrored(right_throw())))]
    for action, cfg, expected in [
        ("A007", THROW_RULES, "action_misfit"),
        ("A007", FilterConfig(), "kept"),  # no rule configured: neutral
        ("A058", THROW_RULES, "kept"),
        ("A058", FilterConfig(action_rules={"A058": ActionRule("left")}), "kept"),
        ("A058", FilterConfig(action_rules={"A058": {"hand": "right"}}), "action_misfit"),
    ]:
        decision = sample_status(
            f"S001C001P001R001{action}", action, "parsed", left_throw,
            missing=set(), exclusions={}, cfg=cfg,
        )  # fmt: skip
        assert decision.status == expected, (action, cfg)
    assert "not a right-handed A058" in decision.detail


# ---------------------------------------------------------------- sample status


def test_every_status_is_produced_once_per_input_row() -> None:
    samples, frames, expected, exclusions = sample_table()
    report, kept_frames, dropped = filter_samples(
        samples, frames, missing=MISSING, exclusions=exclusions, cfg=THROW_RULES
    )
    assert len(report) == len(samples)
    assert report["sample_id"].tolist() == samples["sample_id"].tolist()
    assert dict(zip(report["sample_id"], report["status"], strict=True)) == expected
    assert set(expected.values()) == set(STATUSES)
    assert report["path"].tolist() == samples["path"].tolist()
    details = dict(zip(report["sample_id"], report["detail"], strict=True))
    assert details["S001C001P004R001A001"] == "SkeletonFormatError: line 2: bad count"
    assert details["S001C001P009R001A038"] == "performer leaves the view"
    assert details["S001C001P008R001A032"].startswith("untracked fraction 0.")
    assert details["S001C001P001R002A007"].startswith("not a right-handed overhead A007: right")
    assert "hip/shoulder axis" in details["S001C001P010R001A038"]
    assert report["main_body_id"].dtype == "Int64" and report["n_frames_main"].dtype == "Int64"
    by_id = report.set_index("sample_id")
    assert by_id.loc["S001C001P001R001A007", "main_body_id"] == 12
    assert by_id.loc["S001C001P007R001A038", "n_frames_main"] == 20
    assert pd.isna(by_id.loc["S001C001P005R001A001", "main_body_id"])
    assert dropped.to_dict("records") == [
        {"sample_id": "S001C001P001R001A007", "body_id": 11, "reason": "too_flat"},
        {"sample_id": "S001C001P002R001A023", "body_id": 31, "reason": "too_static"},
        {"sample_id": "S001C001P006R001A001", "body_id": 61, "reason": "too_flat"},
    ]
    assert dropped["body_id"].dtype == np.int64
    assert list(kept_frames.columns) == list(frames.columns)
    assert (kept_frames.dtypes == frames.dtypes).all()
    kept_bodies = kept_frames.groupby("sample_id")["body_id"].unique().map(list).to_dict()
    assert kept_bodies == {"S001C001P001R001A007": [12], "S001C001P002R001A023": [32]}


def test_sample_status_order_missing_before_parse_error() -> None:
    decision = sample_status(
        "S001C001P001R001A001",
        "A001",
        "OSError: empty file",
        [],
        missing={"S001C001P001R001A001"},
        exclusions={},
        cfg=FilterConfig(),
    )
    assert (decision.status, decision.main_body, decision.dropped_bodies) == (
        "missing_skeleton",
        None,
        (),
    )


def test_summary_counts_per_action_and_status() -> None:
    samples, frames, _, exclusions = sample_table()
    report, _, _ = filter_samples(
        samples, frames, missing=MISSING, exclusions=exclusions, cfg=THROW_RULES
    )
    summary = summarise_filter(report)
    assert list(summary.columns) == ["action", "action_name", "status", "count"]
    assert summary["count"].sum() == len(samples)
    throw = summary[summary["action"] == "A007"].set_index("status")
    assert throw["count"].to_dict() == {"action_misfit": 1, "kept": 1}
    assert set(throw["action_name"]) == {"throw"}
    a001 = summary.loc[summary["action"] == "A001", "status"].tolist()
    assert a001 == ["missing_skeleton", "parse_error", "duplicate", "no_body"]

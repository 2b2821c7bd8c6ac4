"""Tests of the display names and orders (aepromp.names)."""

from __future__ import annotations

from aepromp.generation.metrics import METRICS
from aepromp.names import (
    METRIC_BETTER,
    METRIC_NAMES,
    generator_kind,
    generator_label,
    generator_order,
)
from generation_tables import GENERATORS, LABELS


def test_generator_labels() -> None:
    assert [generator_label(m, s) for m, s in GENERATORS] == LABELS


def test_generator_kinds() -> None:
    kinds = [generator_kind(m) for m, _ in GENERATORS]
    assert kinds == ["joint", "promp", "promp", "lstm3lr", "lstm3lr", "real"]


def test_generator_order() -> None:
    shuffled = [GENERATORS[i] for i in (5, 3, 2, 0, 4, 1)] + [GENERATORS[1]]
    assert generator_order(shuffled) == GENERATORS
    # unknown spaces after the known ones within their kind
    assert generator_order([("zz", "zz"), ("lstm", "lstm"), ("joint", "joint")]) == [
        ("joint", "joint"),
        ("lstm", "lstm"),
        ("zz", "zz"),
    ]


def test_the_action_conditioned_lstm3lr_is_a_kind_of_its_own_after_lstm3lr() -> None:
    assert generator_kind("lstm3lr_action") == "lstm3lr_action"
    assert generator_label("lstm3lr_action", "lstm") == "LSTM-3LR (action), LSTM AE"
    shuffled = [("real", "real"), ("lstm3lr_action", "linear"), ("lstm3lr", "lstm"),
                ("lstm", "lstm")]  # fmt: skip
    assert generator_order(shuffled) == [
        ("lstm", "lstm"), ("lstm3lr", "lstm"), ("lstm3lr_action", "linear"), ("real", "real"),
    ]  # fmt: skip


def test_every_metric_has_a_title_and_a_direction() -> None:
    assert tuple(METRIC_NAMES) == METRICS
    assert set(METRIC_BETTER) == set(METRICS)

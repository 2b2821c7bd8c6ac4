"""Structured command-line arguments (:mod:`aepromp.arguments`): records as one JSON document."""

from __future__ import annotations

import json
import re

import pytest

from aepromp.arguments import SpaceFiles, Strip, dump, dump_record, load, load_record

SPACES = [
    SpaceFiles(None, {}),
    SpaceFiles("results/ae/run/model.pt", {"lstm3lr": "results/baselines/lstm3lr/run/model.pt",
                                           "gru": "results/baselines/gru/run/model.pt"}),
]  # fmt: skip
STRIPS = [
    Strip("fig4_16", "A007", "joint-space ProMP", None),
    Strip("fig4_16", "A007", "LSTM AE, KL 1e-4", "results/ae/run/model.pt"),
    Strip("fig4_17", "A038", 'ProMP, "quoted" – ünïcode', "x.pt"),
]


@pytest.mark.parametrize(("records", "kind"), [(SPACES, SpaceFiles), (STRIPS, Strip)])
def test_lists_of_records_round_trip(records: list, kind: type) -> None:
    text = dump(records)
    assert isinstance(json.loads(text), list) and len(json.loads(text)) == len(records)
    assert load(text, kind) == records
    assert load(dump([]), kind) == []


@pytest.mark.parametrize("record", [*SPACES, *STRIPS])
def test_single_records_round_trip(record: SpaceFiles | Strip) -> None:
    text = dump_record(record)
    assert isinstance(json.loads(text), dict)
    assert load_record(text, type(record)) == record


def test_a_record_of_other_fields_is_refused_naming_the_record_and_the_fields() -> None:
    fields = re.escape("['figure', 'action', 'label', 'model', 'noise']")
    items = json.loads(dump(STRIPS))
    del items[1]["model"]
    expected = rf"^Strip record 1: expected an object with the fields {fields}, got "
    with pytest.raises(ValueError, match=expected):
        load(json.dumps(items), Strip)
    items = json.loads(dump(STRIPS))
    items[2]["colour"] = "red"
    with pytest.raises(ValueError, match=r"^Strip record 2: .*'colour': 'red'"):
        load(json.dumps(items), Strip)
    with pytest.raises(ValueError, match=r"^Strip record 0: expected an object .*got 'fig4_16'"):
        load('["fig4_16"]', Strip)
    with pytest.raises(ValueError, match=r"^SpaceFiles record 0: .*\['model', 'baselines'\]"):
        load_record(dump_record(STRIPS[0]), SpaceFiles)


@pytest.mark.parametrize("text", ["", "[{", "[{'model': null}]", "not json"])
def test_invalid_json_is_refused(text: str) -> None:
    with pytest.raises(ValueError, match=r"^expected a JSON list of SpaceFiles records: "):
        load(text, SpaceFiles)


def test_a_document_that_is_not_a_list_is_refused() -> None:
    with pytest.raises(ValueError, match=r"^expected a JSON list of Strip records, got '\{"):
        load(dump_record(STRIPS[0]), Strip)
    with pytest.raises(ValueError, match=r"^expected a JSON list of SpaceFiles records: "):
        load_record("{", SpaceFiles)

"""Structured command-line arguments: records passed as one JSON document.

A Snakemake rule builds the document with :func:`dump` (:func:`dump_record`) and the
``aepromp`` command parses it with :func:`load` (:func:`load_record`), so the format is
stated once, here, by the record's dataclass. A leaf module (Snakemake imports it while it
parses the workflow).
"""

from __future__ import annotations

import dataclasses
import json
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, TypeVar

T = TypeVar("T")


@dataclass(frozen=True)
class SpaceFiles:
    """A space and the baselines trained in it, as files: the ``model.pt`` of its autoencoder
    (None: the joint space) and, per learned baseline method, its ``model.pt``
    (:func:`aepromp.spaces.load_space_files`)."""

    model: str | None
    baselines: dict[str, str]


@dataclass(frozen=True)
class TrainingRun:
    """One autoencoder run of a training job: its parameters ``run`` (as in the run's
    directory name, :data:`aepromp.grid.RUN_PARAMS`) and the files it writes: ``model``
    (its ``model.pt``, ``model.json`` beside it), ``metrics`` and ``history``."""

    run: dict[str, str]
    model: str
    metrics: str
    history: str


@dataclass(frozen=True)
class BaselineTraining:
    """One learned baseline of a training job: its ``method``, the ``model.pt`` of the
    autoencoder whose latent space it trains in (``autoencoder``) and that run's parameters
    ``run``, and the files it writes: ``model`` (its ``model.pt``) and ``history``."""

    method: str
    autoencoder: str
    run: dict[str, str]
    model: str
    history: str


@dataclass(frozen=True)
class GenerationRun:
    """One space of a generation job: the ``model.pt`` of its autoencoder (None: the joint
    space) and its generation baselines (method -> ``model.pt``), the parameters ``run`` of
    the autoencoder's run (None: the joint space), and the files it writes: its ``quality``
    rows and its ``examples``."""

    model: str | None
    baselines: dict[str, str]
    run: dict[str, str] | None
    quality: str
    examples: str


@dataclass(frozen=True)
class Strip:
    """One strip of a prediction picture (thesis figures 4.14-4.17): the ``figure`` id and
    ``action`` it belongs to, its ``label``, the ``model.pt`` of its autoencoder (None: the
    joint space) and the ``noise`` table (``promp_noise`` rows) in which the prediction
    protocol chose the ProMP's noise model in that space (None: none was chosen there; the
    picture chooses it)."""

    figure: str
    action: str
    label: str
    model: str | None
    noise: str | None = None


def dump(records: Sequence[Any]) -> str:
    """The dataclass ``records`` as one JSON document (a list of objects)."""
    return json.dumps([dataclasses.asdict(record) for record in records])


def dump_record(record: Any) -> str:
    """One dataclass ``record`` as a JSON object."""
    return json.dumps(dataclasses.asdict(record))


def load_record(text: str, kind: type[T]) -> T:
    """The record of type ``kind`` in the JSON object ``text`` of :func:`dump_record`."""
    (record,) = load(f"[{text}]", kind)
    return record


def load(text: str, kind: type[T]) -> list[T]:
    """The records of type ``kind`` (a dataclass) in the JSON document ``text`` of
    :func:`dump`; ValueError naming the record and the fields expected if one does not fit."""
    fields = [field.name for field in dataclasses.fields(kind)]  # type: ignore[arg-type]
    try:
        items = json.loads(text)
    except json.JSONDecodeError as error:
        raise ValueError(f"expected a JSON list of {kind.__name__} records: {error}") from None
    if not isinstance(items, list):
        raise ValueError(f"expected a JSON list of {kind.__name__} records, got {text!r}")
    records = []
    for i, item in enumerate(items):
        if not isinstance(item, dict) or set(item) != set(fields):
            raise ValueError(
                f"{kind.__name__} record {i}: expected an object with the fields {fields},"
                f" got {item!r}"
            )
        records.append(kind(**item))
    return records

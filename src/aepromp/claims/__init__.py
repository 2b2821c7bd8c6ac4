"""The thesis' claims, checked claim by claim against the result tables (``claims.parquet``).

Every statement of the thesis' sections 4.3-4.5 (and its discussion) that the pipeline can
measure is a :class:`~aepromp.claims.rule.Claim` of :data:`CLAIMS`, in the order of the
thesis' sections: the statement, the thesis' words, what is measured and the figure that
shows it. :func:`claims_table` measures each and gives its verdict by the one rule of
:mod:`aepromp.claims.rule` (the 95 % interval of the mean effect over the AE seeds, or over
the grid cells or timed models where an experiment has one seed, against the claim's
margin). The claims are grouped by the tables they read:
:mod:`~aepromp.claims.autoencoders`, :mod:`~aepromp.claims.basis`,
:mod:`~aepromp.claims.speed`, :mod:`~aepromp.claims.prediction`, :mod:`~aepromp.claims.kl`,
:mod:`~aepromp.claims.generation`; last those of the thesis' future work
(:mod:`~aepromp.claims.future`).
"""

from __future__ import annotations

import logging
from collections.abc import Mapping
from pathlib import Path

import numpy as np
import pandas as pd

from ..tables import CLAIM_UNITS, SCHEMAS, read_table
from ..tables import CLAIMS as CLAIMS_SCHEMA
from . import autoencoders, basis, future, generation, kl, prediction, primitives, speed
from .rows import LATENT_METRIC, PREDICTION_COLUMNS, PREDICTION_METRIC
from .rule import INCONCLUSIVE, VERDICTS, Claim, Measured, NotMeasured, Tables

log = logging.getLogger(__name__)

__all__ = ["CLAIMS", "CLAIM_TABLES", "TABLE_COLUMNS", "TABLE_ROWS", "VERDICTS", "Claim",
           "Measured", "NotMeasured", "claims_table", "markdown_table",
           "read_claim_tables"]  # fmt: skip


def _section_key(claim: Claim) -> tuple[int, ...]:
    return tuple(int(part) for part in claim.section.split("."))


#: Every claim by id, in the order of the thesis' sections.
CLAIMS: dict[str, Claim] = {
    claim.id: claim
    for claim in sorted(
        (
            *autoencoders.CLAIMS,
            *basis.CLAIMS,
            *speed.CLAIMS,
            *prediction.CLAIMS,
            *primitives.CLAIMS,
            *kl.CLAIMS,
            *generation.CLAIMS,
            *future.CLAIMS,
        ),
        key=_section_key,
    )
}
#: The tables the claims read.
CLAIM_TABLES: tuple[str, ...] = ("ae_grid", "ae_runs", "prediction", "prediction_timing",
                                 "generation", "generation_future",
                                 "generation_timing")  # fmt: skip
#: The rows and columns of the tables that the claims read, where not all (``where`` and
#: ``columns`` of :func:`aepromp.tables.read_table`): of the prediction table only the error
#: rows and the columns the claims compare.
TABLE_ROWS: dict[str, dict[str, list[object]]] = {
    "prediction": {"metric": [PREDICTION_METRIC, LATENT_METRIC, *primitives.JUMPS]}
}
TABLE_COLUMNS: dict[str, tuple[str, ...]] = {"prediction": PREDICTION_COLUMNS}


def read_claim_tables(paths: Mapping[str, str | Path]) -> dict[str, pd.DataFrame]:
    """The tables of :data:`CLAIM_TABLES` at ``paths`` (name -> Parquet file), each checked
    against its schema; of those of :data:`TABLE_COLUMNS` only those columns (which the
    claims check) and the rows of :data:`TABLE_ROWS`."""
    missing = [name for name in CLAIM_TABLES if name not in paths]
    if missing:
        raise ValueError(f"the claims read the tables {list(CLAIM_TABLES)}; missing {missing}")
    tables = {}
    for name in CLAIM_TABLES:
        columns = TABLE_COLUMNS.get(name)
        tables[name] = read_table(paths[name], None if columns else SCHEMAS[name], columns,
                                  TABLE_ROWS.get(name))  # fmt: skip
    return tables


def claims_table(
    tables: Tables, data_source: str, commit: str
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The claims of :data:`CLAIMS` measured on ``tables`` (name -> result table) of a run on
    ``data_source`` (the config's ``data.source``) with the code of ``commit``: one row per
    claim (the columns of :data:`aepromp.tables.CLAIMS`), and one per unit and per condition
    of every measured claim (:data:`aepromp.tables.CLAIM_UNITS`). A claim whose comparison
    the configured experiments do not make (:class:`NotMeasured`) is inconclusive on 0 units, its
    ``quantity`` says why; a table that lacks a column or metric a claim reads (older code) is
    a ValueError naming every claim it stops."""
    rows, units, errors = [], [], []
    for claim in CLAIMS.values():
        try:
            measured = claim.evaluate(tables)
        except NotMeasured as reason:
            log.warning("claim %s not measured: %s", claim.id, reason)
            rows.append(_row(claim, None, str(reason)))
        except ValueError as error:
            errors.append(f"{claim.id}: {error}")
        else:
            rows.append(_row(claim, measured))
            units += [(claim.id, "unit", label, value, claim.timed)
                      for label, value in measured.values]  # fmt: skip
            units += [(claim.id, "condition", label, value, claim.timed)
                      for label, value in measured.conditions]  # fmt: skip
    if errors:
        raise ValueError(f"{len(errors)} claim(s) cannot be measured: " + "; ".join(errors))
    table = pd.DataFrame(rows).assign(data_source=data_source, commit=commit)
    unit_rows = pd.DataFrame(units, columns=list(CLAIM_UNITS.columns))
    return CLAIMS_SCHEMA.conform(table), CLAIM_UNITS.conform(unit_rows)


def _row(claim: Claim, measured: Measured | None, reason: str = "") -> dict[str, object]:
    quantity = claim.quantity + (f". Not measured: {reason}" if measured is None else "")
    values = {"measured": np.nan, "ci_low": np.nan, "ci_high": np.nan, "p_improvement": np.nan,
              "n_units": 0, "verdict": INCONCLUSIVE}  # fmt: skip
    if measured is not None:
        values = {"measured": measured.measured, "ci_low": measured.ci_low,
                  "ci_high": measured.ci_high, "p_improvement": measured.p_improvement,
                  "n_units": measured.units, "verdict": measured.verdict}  # fmt: skip
    return {
        "claim_id": claim.id,
        "claim": claim.claim,
        "section": claim.section,
        "quantity": quantity,
        "thesis": claim.thesis,
        "threshold": claim.threshold,
        "side": "within" if claim.equivalent else "above" if claim.greater else "below",
        "margin": claim.margin.value,
        "margin_reason": claim.margin.reason,
        **values,
        "timed": claim.timed,
        "figure": claim.figure,
    }


def markdown_table(claims: pd.DataFrame) -> str:
    """The verdict table of a run's ``claims.parquet`` in Markdown (``aepromp claims
    --markdown``; the README's): per claim its id, thesis section, statement, verdict, the
    mean effect with its 95 % interval against the margin, the probability of improvement
    and the units; above it the run's data source and commit."""
    sources = ", ".join(sorted(claims["data_source"].unique()))
    commits = ", ".join(sorted(claims["commit"].unique()))
    lines = [f"Data source: {sources}; commit {commits}.", "",
             "| claim | section | the thesis' statement | verdict | measured [95 % CI] | claimed "
             "| P(improvement) | units |",
             "| --- | --- | --- | --- | --- | --- | --- | --- |"]  # fmt: skip
    for row in claims.itertuples():
        lines.append(f"| `{row.claim_id}` | {row.section} | {row.claim} | {row.verdict} | "
                     f"{_measurement(row)} | {_claimed(row)} | {_share(row.p_improvement)} | "
                     f"{row.n_units} |")  # fmt: skip
    return "\n".join(lines) + "\n"


def _measurement(row: object) -> str:
    """``mean [low, high]``; "not measured" without units, the mean alone with one."""
    if not row.n_units:
        return "not measured"
    if not np.isfinite(row.ci_low):
        return f"{row.measured:+.3g}"
    return f"{row.measured:+.3g} [{row.ci_low:+.3g}, {row.ci_high:+.3g}]"


def _claimed(row: object) -> str:
    """``> 0 ± 0.0414``: the claimed side of the threshold (or ``within``) and the margin."""
    side = {"above": ">", "below": "<"}.get(row.side, row.side)
    return f"{side} {row.threshold:.3g} ± {row.margin:.3g}"


def _share(value: float) -> str:
    return "" if not np.isfinite(value) else f"{value:.2f}"

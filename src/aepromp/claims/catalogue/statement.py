"""A result statement of the thesis (:mod:`aepromp.claims.catalogue`)."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Statement:
    """One result statement of the thesis: its ``section``, its words (``quote``, short:
    the clause that makes the statement), and the ``claim`` id that checks it, or ``None``
    with the ``reason`` it is not checkable."""

    section: str
    quote: str
    claim: str | None = None
    reason: str = ""

"""The catalogue of the thesis' result statements (sections 4.3-4.5, 5 and 6): each is a
claim of :data:`aepromp.claims.CLAIMS` or marked not checkable, with the reason.

A test (tests/test_claims.py) keeps the catalogue and the registry in step: every claim of
the registry but ours is in the catalogue, every claim the catalogue names is in the
registry, and every statement without a claim says why it cannot be checked.
"""

from __future__ import annotations

from . import autoencoders, generation, prediction
from .statement import Statement

__all__ = ["CATALOGUE", "Statement"]

#: Every result statement, in the thesis' order.
CATALOGUE: tuple[Statement, ...] = (
    *autoencoders.STATEMENTS,
    *prediction.STATEMENTS,
    *generation.STATEMENTS,
)

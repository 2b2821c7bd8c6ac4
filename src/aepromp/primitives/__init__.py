"""The movement primitives by id (a torch-free registry) and where each one lives.

A primitive is fitted on the demonstrations of an action ``(N, T, D)`` and then, like
:class:`aepromp.promp.ProMP`, ``condition(obs, noise=, T=)`` gives its posterior given the
first ``k`` frames (``mean``, ``variance`` and ``sample`` of the trajectory: thesis eq.
2.14-2.15), ``mean_predictor(k, noise=, T=)`` the posterior mean as a cached affine map of
the observation, ``sample(n, T, generator)`` new trajectories, and ``residual_variance``
the demonstrations' variance around its fit (the noise model of
:mod:`aepromp.prediction.uncertainty`). Its settings (a frozen dataclass) have ``noise``,
``shrinkage``, ``fit(demos)`` and ``basis_columns`` (the ``promp_basis``, ``n_basis`` and
``width`` of its prediction rows).

- the ProMP (thesis section 2.6): :class:`aepromp.spaces.PrompSettings`, the ``promp``
  config section;
- the ProDMP (Li et al., RA-L 2023; ours): ``prodmp.py``, checked against the authors'
  library ``mp_pytorch`` 0.1.4 (``tests/test_prodmp.py``), the ``primitives.prodmp``
  config section;
- the DMP (Ijspeert et al. 2013; ours), deterministic: ``dmp.py``, the ProDMP's closed form
  on ``movement_primitives``' basis, checked against its integration
  (``tests/test_dmp.py``), the ``primitives.dmp`` config section. A deterministic
  primitive predicts with its ``mean_predictor`` and gets split-conformal bands, like the
  baselines.

To add a primitive: its module here with its model and settings (the ProDMP is the
example: it reuses the ProMP's weight Gaussian through a basis of its own), an entry of
:data:`PRIMITIVES`, its config section in ``workflow/schemas/config.schema.yaml`` and its id
in ``primitives.run``; the prediction, calibration and figures read the registry.
"""

from __future__ import annotations

import importlib
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, Protocol


class PrimitiveSettings(Protocol):
    """The settings of a primitive (module docstring)."""

    noise: float
    shrinkage: float

    def fit(self, demos: Any) -> Any: ...

    @property
    def basis_columns(self) -> tuple[str | None, int | None, float | None]: ...


@dataclass(frozen=True)
class Primitive:
    """One movement primitive: its display ``name``, the config ``section`` of its settings
    (``promp``, or a key of the ``primitives`` section), the ``settings`` class
    (``module:Class``, imported on use so that the registry stays torch-free), whether it
    is ``probabilistic`` (a predictive distribution of its own) and whether the ``thesis``
    has it (the thesis' figures show only those)."""

    name: str
    section: str
    settings: str
    probabilistic: bool = True
    thesis: bool = False


#: Every primitive, in display order.
PRIMITIVES: dict[str, Primitive] = {
    "promp": Primitive("ProMP", "promp", "aepromp.spaces:PrompSettings", thesis=True),
    "prodmp": Primitive("ProDMP", "prodmp", "aepromp.primitives.prodmp:ProdmpSettings"),
    "dmp": Primitive("DMP", "dmp", "aepromp.primitives.dmp:DmpSettings", probabilistic=False),
}


def run_settings(
    promp: Mapping[str, Any], primitives: Mapping[str, Any] | None
) -> dict[str, PrimitiveSettings]:
    """The settings of every primitive of ``primitives["run"]`` (the ``primitives`` config
    section; None: the ProMP alone) by id, in that order (:func:`primitive_settings`)."""
    run = ["promp"] if primitives is None else primitives["run"]
    return {primitive: primitive_settings(primitive, promp, primitives or {}) for primitive in run}


def primitive_settings(
    primitive: str, promp: Mapping[str, Any], primitives: Mapping[str, Any]
) -> PrimitiveSettings:
    """The settings of ``primitive`` from the ``promp`` and ``primitives`` config sections;
    ValueError naming the primitives there are."""
    if primitive not in PRIMITIVES:
        raise ValueError(f"unknown primitive {primitive!r}; expected one of {list(PRIMITIVES)}")
    spec = PRIMITIVES[primitive]
    module, name = spec.settings.split(":")
    section = promp if spec.section == "promp" else primitives[spec.section]
    return getattr(importlib.import_module(module), name)(**section)

"""The prediction methods by id: what each one is, in display order (torch-free, read by the
names, the plots, the caption facts and the claims).

A method is a movement primitive (:mod:`aepromp.primitives`: the ProMP of thesis section
2.2, which predicts by conditioning on the observed frames, and ours beside it), a learned
next-frame baseline (section 4.4.4: LSTM-3LR, GRU; and, for generation only, LSTM-3LR told
the action), a velocity baseline (ours: zero and constant velocity, Martinez et al. 2017)
or the frame-by-frame reference of the timing (``movement_primitives``, Fabisch 2021). Its
place in :data:`METHODS` fixes its order in figures and legends and its colour
(:func:`aepromp.plots.style.method_palette`).
"""

from __future__ import annotations

from dataclasses import dataclass

from .primitives import PRIMITIVES, Primitive

#: The kinds of method, in display order.
KINDS: tuple[str, ...] = ("primitive", "learned", "velocity", "reference")


@dataclass(frozen=True)
class Method:
    """One prediction method: its display ``name``, its ``kind`` (:data:`KINDS`), whether it
    is ``probabilistic`` (a predictive distribution of its own: the calibration variants
    "raw" and "model"; the others have the split-conformal band only), the ``estimates`` of
    its prediction rows (``mean``: the posterior mean or the deterministic prediction;
    ``sample``: the mean error of posterior samples, the thesis' prediction) and whether it
    ``predicts`` (the action-conditioned LSTM-3LR generates only)."""

    name: str
    kind: str
    probabilistic: bool = False
    estimates: tuple[str, ...] = ("mean",)
    predicts: bool = True


def _primitive_method(spec: Primitive) -> Method:
    """The method of a primitive: a probabilistic one has the sampled estimate too."""
    estimates = ("mean", "sample") if spec.probabilistic else ("mean",)
    return Method(spec.name, "primitive", probabilistic=spec.probabilistic, estimates=estimates)


#: Every method in display order: the primitives of :data:`aepromp.primitives.PRIMITIVES`
#: first (the probabilistic ones with the sampled estimate too), then the baselines.
METHODS: dict[str, Method] = {
    **{primitive: _primitive_method(spec) for primitive, spec in PRIMITIVES.items()},
    "lstm3lr": Method("LSTM-3LR", "learned"),
    "gru": Method("GRU", "learned"),
    "zero_velocity": Method("zero velocity", "velocity"),
    "constant_velocity": Method("constant velocity", "velocity"),
    "movement_primitives": Method("movement_primitives\n(reference)", "reference"),
    "lstm3lr_action": Method("LSTM-3LR (action)", "learned", predicts=False),
}
#: The methods of the thesis' comparison figures (4.10, 4.11, A.4-A.7): all but our
#: primitives, which have figures of their own.
THESIS_COMPARISON: tuple[str, ...] = tuple(
    m for m in METHODS if m not in PRIMITIVES or PRIMITIVES[m].thesis
)
#: The methods whose rows come under more than one estimate (the thesis' sampled one too).
SAMPLED: tuple[str, ...] = tuple(m for m, spec in METHODS.items() if "sample" in spec.estimates)


def method_spec(method: str) -> Method:
    """The :class:`Method` of ``method``; ValueError naming the methods there are."""
    try:
        return METHODS[method]
    except KeyError:
        raise ValueError(f"unknown prediction method {method!r}; expected one of"
                         f" {list(METHODS)}") from None  # fmt: skip

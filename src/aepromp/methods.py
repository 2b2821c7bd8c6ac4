"""The prediction methods by id: what each one is, in display order (a torch-free leaf, read
by the names, the plots, the caption facts and the claims).

A method is a movement primitive (the ProMP of thesis section 2.2, which predicts by
conditioning on the observed frames), a learned next-frame baseline (section 4.4.4: LSTM-3LR,
GRU; and, for generation only, LSTM-3LR told the action), a velocity baseline (ours: zero and
constant velocity, Martinez et al. 2017) or the frame-by-frame reference of the timing
(``movement_primitives``, Fabisch 2021). Its place in :data:`METHODS` fixes its order in
figures and legends and its colour (:func:`aepromp.plots.style.method_palette`).
"""

from __future__ import annotations

from dataclasses import dataclass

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


#: Every method in display order.
METHODS: dict[str, Method] = {
    "promp": Method("ProMP", "primitive", probabilistic=True, estimates=("mean", "sample")),
    "lstm3lr": Method("LSTM-3LR", "learned"),
    "gru": Method("GRU", "learned"),
    "zero_velocity": Method("zero velocity", "velocity"),
    "constant_velocity": Method("constant velocity", "velocity"),
    "movement_primitives": Method("movement_primitives\n(reference)", "reference"),
    "lstm3lr_action": Method("LSTM-3LR (action)", "learned", predicts=False),
}
#: The methods whose rows come under more than one estimate (the thesis' sampled one too).
SAMPLED: tuple[str, ...] = tuple(m for m, spec in METHODS.items() if "sample" in spec.estimates)


def method_spec(method: str) -> Method:
    """The :class:`Method` of ``method``; ValueError naming the methods there are."""
    try:
        return METHODS[method]
    except KeyError:
        raise ValueError(f"unknown prediction method {method!r}; expected one of"
                         f" {list(METHODS)}") from None  # fmt: skip

"""The models of the pipeline by id: the autoencoders of thesis figure 3.1 in the thesis'
order, their decoder initial states, and the learned baselines of prediction (thesis section
4.4.4) and generation (section 4.5). A leaf without torch, so that Snakemake can read it
while it parses the workflow; the display names are :mod:`aepromp.names`."""

from __future__ import annotations

#: The thesis' future work (chapters 5 and 6), not its models: nonlinear PCA, the skeleton-graph
#: decoder (with a forward-kinematic head), one LSTM VAE per action, and the linear AE with
#: its decoder fine-tuned adversarially.
FUTURE_WORK: tuple[str, ...] = ("nlpca", "graph", "graph_fk", "lstm_vae_action", "linear_adv")
#: The autoencoder architectures (:mod:`aepromp.models.autoencoders`).
AUTOENCODERS: tuple[str, ...] = (
    "linear", "rnn", "lstm", "lstm_vae", "lstm_ae_linear", "lstm_vae_linear",
    *FUTURE_WORK,
)  # fmt: skip
#: (encoder kind, decoder kind) of every autoencoder (:mod:`aepromp.models.autoencoders`); the
#: kinds are "linear", "nlpca" (per frame), "rnn", "lstm" (recurrent), "vae" (an LSTM with a
#: mean and a log-variance head) and the skeleton-graph decoders "graph", "graph_fk".
ARCHITECTURES: dict[str, tuple[str, str]] = {
    "linear": ("linear", "linear"),
    "rnn": ("rnn", "rnn"),
    "lstm": ("lstm", "lstm"),
    "lstm_vae": ("vae", "lstm"),
    "lstm_ae_linear": ("lstm", "linear"),
    "lstm_vae_linear": ("vae", "linear"),
    # not in the thesis: its future work (chapter 6; aepromp.models.skeletal)
    "nlpca": ("nlpca", "nlpca"),
    "graph": ("linear", "graph"),
    "graph_fk": ("linear", "graph_fk"),
    # one LSTM VAE per action (aepromp.models.routed); the linear AE fine-tuned adversarially
    "lstm_vae_action": ("vae", "lstm"),
    "linear_adv": ("linear", "linear"),
}
#: The kinds of encoder and decoder that train stacked (:mod:`aepromp.models.stacked`): runs of
#: such an architecture that share a shape train as one model (:func:`aepromp.grid.stack_key`).
#: Not the skeleton-graph decoders, whose per-joint features make them compute-bound already.
STACKED_KINDS: tuple[str, ...] = ("linear", "nlpca", "rnn", "lstm", "vae")
#: Initial states of a recurrent decoder: a new draw from N(0, I) on every decode
#: (``random``, the thesis' decoders, sections 4.3 and 4.4.8), zeros, or computed from the
#: first latent frame. A linear decoder has no state: its runs say ``zeros``.
INIT_STATES: tuple[str, ...] = ("random", "zeros", "learned")
#: The autoencoders whose decoder is recurrent (an RNN or LSTM; thesis figure 3.1).
RECURRENT_DECODERS: tuple[str, ...] = ("rnn", "lstm", "lstm_vae", "lstm_vae_action")
#: The autoencoders that are one model per action (:mod:`aepromp.models.routed`): each
#: action's motion is encoded and decoded by its own (thesis chapter 5).
PER_ACTION: tuple[str, ...] = ("lstm_vae_action",)
#: The autoencoders whose decoder is fine-tuned adversarially after the usual training
#: (:mod:`aepromp.adversarial`; thesis section 6.1).
ADVERSARIAL: tuple[str, ...] = ("linear_adv",)
#: The initial state of a decoder without state.
STATELESS: str = "zeros"
#: The learned next-frame baselines (:mod:`aepromp.models.baselines`).
BASELINES: tuple[str, ...] = ("lstm3lr", "gru", "lstm3lr_action")
#: The baselines whose input at every step is also the one-hot of the action (not in the
#: thesis: a generation baseline that knows which action to make).
ACTION_CONDITIONED: tuple[str, ...] = ("lstm3lr_action",)
#: The baselines of the prediction protocol (thesis section 4.4.4): the unconditioned ones,
#: whose predictor sees the observed frames only.
PREDICTION_BASELINES: tuple[str, ...] = tuple(b for b in BASELINES if b not in ACTION_CONDITIONED)
#: The baselines that generate motion from a random first latent frame (thesis section 4.5:
#: LSTM-3LR; and its action-conditioned variant).
GENERATION_BASELINES: tuple[str, ...] = ("lstm3lr", "lstm3lr_action")
